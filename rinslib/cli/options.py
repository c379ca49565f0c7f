"""The options shared by the commands of ``python -m rinslib``, each defined once.

Every command that takes a quantity spells it the same way: ``--scheme`` / ``--reading``
(the scheme and the reading of an inline sequence), the simulation case (``--hours``,
``--imu-rate``, ``--rate-dps``, ``--accel-dps2``, ``--dwell-s``, ``--imu``), ``--json``,
``--out`` and ``--seed``. Degrees, degrees per second and seconds exist at this edge only;
the library receives SI values (rad, rad/s, s). Bad values raise ``ValueError`` naming the
option, which :func:`rinslib.cli.main` turns into one ``error: ...`` line and exit status 2.

This module imports nothing heavy at module level (no numba, sympy or scipy): building a
parser must stay cheap.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile

from ..validation import nonnegative_integer, nonnegative_number, positive_number

__all__ = ["READINGS", "add_scheme", "add_reading", "add_turntable", "add_case", "add_json",
           "add_out", "add_seed", "add_force", "add_quiet", "check_choice",
           "rate_dwell_from_args", "turntable_from_args", "case_from_args", "errors_from_args",
           "seed_from_args",
           "check_out", "check_finite", "cli_message", "Progress", "closed_fields",
           "write_json", "emit", "short", "blame_imu", "scheme_from_args"]

READINGS = ("base", "imu", "gimbal")
"""The readings of a listed sequence (see :mod:`rinslib.schemes`)."""

RATE_WHAT = "--rate-dps (turntable rate, deg/s)"
ACCEL_WHAT = "--accel-dps2 (turntable acceleration, deg/s^2)"
DWELL_WHAT = "--dwell-s (dwell per position, s)"


def add_reading(p: argparse.ArgumentParser,
                help: str = "reading of an inline sequence (default: base)") -> None:
    """Add ``--reading {base,imu,gimbal}`` (default ``base``).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    help : str
        Help text (the design command reads its generated sequences this way).

    Returns
    -------
    None
    """
    p.add_argument("--reading", default="base", choices=READINGS, help=help)


def add_scheme(p: argparse.ArgumentParser, required: bool = True,
               repeatable: bool = False) -> None:
    """Add ``--scheme`` and ``--reading``.

    ``--scheme`` takes a catalogue name or alias, a CSV file or an inline sequence
    (``'E G F H ...'``); resolve it with :func:`rinslib.catalogue.resolve_scheme` and the
    ``--reading`` value.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    required : bool
        Whether ``--scheme`` must be given.
    repeatable : bool
        Accept ``--scheme`` several times (a list in ``args.scheme``).

    Returns
    -------
    None
    """
    what = "catalogue name or alias, CSV file, or inline sequence ('E G F H ...')"
    if repeatable:
        p.add_argument("--scheme", action="append", required=required,
                       help=what + "; repeatable (default: the whole catalogue)")
    else:
        p.add_argument("--scheme", required=required, help=what)
    add_reading(p)


def add_turntable(p: argparse.ArgumentParser, dwell_default: float = 60.0,
                  dwell_help: str = "dwell per position (s), default 60 (assumed)",
                  rate_help: str = "turntable rate (deg/s), default 10 (assumed)",
                  accel: bool = True, legacy_aliases: bool = False) -> None:
    """Add the turntable timing ``--rate-dps``, ``--accel-dps2`` (optional) and ``--dwell-s``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    dwell_default : float
        Default of ``--dwell-s``, s.
    dwell_help, rate_help : str
        Help texts of ``--dwell-s`` and ``--rate-dps``.
    accel : bool
        Add ``--accel-dps2`` (deg/s^2, default 10).
    legacy_aliases : bool
        Also accept ``--rate`` and ``--dwell`` (hidden from the help) for ``--rate-dps`` and
        ``--dwell-s``: the spelling of ``residuals`` and ``velocity`` before the options
        were unified, kept for one release.

    Returns
    -------
    None
    """
    p.add_argument("--rate-dps", dest="rate_dps", type=float, default=10.0, help=rate_help)
    if accel:
        p.add_argument("--accel-dps2", dest="accel_dps2", type=float, default=10.0,
                       help="turntable angular acceleration (deg/s^2), default 10 (assumed)")
    p.add_argument("--dwell-s", dest="dwell_s", type=float, default=dwell_default,
                   help=dwell_help)
    if legacy_aliases:
        p.add_argument("--rate", dest="rate_dps", type=float, default=argparse.SUPPRESS,
                       help=argparse.SUPPRESS)
        p.add_argument("--dwell", dest="dwell_s", type=float, default=argparse.SUPPRESS,
                       help=argparse.SUPPRESS)


def add_case(p: argparse.ArgumentParser,
             imu_rate_help: str = "IMU rate (Hz), default 100") -> None:
    """Add the simulation case shared by ``simulate``, ``covariance`` and ``budget``.

    The case is the scheme (:func:`add_scheme`), ``--hours`` (h, default 24),
    ``--imu-rate`` (Hz, default 100), the turntable timing (:func:`add_turntable`: 10 deg/s,
    10 deg/s^2, 60 s dwell, assumed) and ``--imu`` (sensor errors: a JSON file or a preset,
    ``default`` or ``perfect``). Read it back with :func:`case_from_args`.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    imu_rate_help : str
        Help text of ``--imu-rate``.

    Returns
    -------
    None
    """
    add_scheme(p)
    p.add_argument("--hours", type=float, default=24.0, help="duration (h), default 24")
    p.add_argument("--imu-rate", dest="imu_rate", type=float, default=100.0, help=imu_rate_help)
    add_turntable(p)
    p.add_argument("--imu", default="default",
                   help="sensor errors: JSON file or preset (default, perfect); default: default")


def add_json(p: argparse.ArgumentParser, help: str = "print JSON") -> None:
    """Add ``--json`` (print the command's JSON record instead of the text table).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    help : str
        Help text.
    """
    p.add_argument("--json", action="store_true", help=help)


def add_out(p: argparse.ArgumentParser) -> None:
    """Add ``--out FILE`` (also write the JSON record to ``FILE``; see :func:`write_json`).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    p.add_argument("--out", help="also write the JSON to this file (checked before the work, "
                                 "written atomically; an existing file is kept unless --force)")


def add_seed(p: argparse.ArgumentParser) -> None:
    """Add ``--seed N`` (integer random seed, default 0).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    p.add_argument("--seed", type=int, default=0,
                   help="random seed, a non-negative integer, default 0")


def add_force(p: argparse.ArgumentParser, out: bool = False) -> None:
    """Add ``--force``: run even if the resource estimate exceeds the budget (8 GiB, 1 h).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    out : bool
        The command has ``--out``: ``--force`` also overwrites an existing ``--out`` file.
    """
    what = ("run even if the estimated memory or time exceeds the budget (8 GiB, 1 h); "
            "refused runs print the estimate")
    if out:
        what += "; also overwrite an existing --out file"
    p.add_argument("--force", action="store_true", help=what)


def add_quiet(p: argparse.ArgumentParser) -> None:
    """Add ``--quiet`` (no progress bar; the bar is shown on a terminal stderr only).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    p.add_argument("--quiet", action="store_true",
                   help="no progress bar (it is shown only when stderr is a terminal)")


def seed_from_args(args) -> int:
    """The checked ``--seed``: an integer >= 0 (``ValueError`` naming ``--seed``).

    Parameters
    ----------
    args : argparse.Namespace
        With ``seed``.

    Returns
    -------
    int
    """
    seed = nonnegative_integer(args.seed, "--seed")
    if seed >= 2**128:
        raise ValueError(f"--seed must be below 2**128, got {seed}")
    return seed


def check_out(path, force: bool = False):
    """Check an ``--out`` path before any work: ``ValueError`` naming ``--out`` if not usable.

    Refused: an empty name, an existing directory, a missing or non-directory parent, a
    parent without write permission, and an existing file unless ``force``.

    Parameters
    ----------
    path : str or None
        The ``--out`` value (None: no file, nothing checked).
    force : bool
        Allow overwriting an existing file.

    Returns
    -------
    str or None
        The path, or None.
    """
    if path is None:
        return None
    if not path.strip():
        raise ValueError("--out: empty file name")
    if "\0" in path:
        raise ValueError("--out: the file name contains a NUL character")
    if os.path.isdir(path):
        raise ValueError(f"--out {path}: is a directory")
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise ValueError(f"--out {path}: the directory {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise ValueError(f"--out {path}: the directory {parent} is not writable")
    if os.path.lexists(path):
        if not force:
            raise ValueError(f"--out {path}: the file exists (pass --force to overwrite it)")
        if not os.path.isfile(path):
            raise ValueError(f"--out {path}: exists and is not a regular file")
    return path


def _first_nonfinite(obj, where: str = ""):
    """The path (``a.b[2]``) of the first non-finite float in ``obj``, or None."""
    if isinstance(obj, float):
        return None if math.isfinite(obj) else (where or "value", obj)
    if isinstance(obj, dict):
        for k, v in obj.items():
            hit = _first_nonfinite(v, f"{where}.{k}" if where else str(k))
            if hit:
                return hit
    elif isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            hit = _first_nonfinite(v, f"{where}[{i}]")
            if hit:
                return hit
    return None


def check_finite(obj, cause: str | None = None):
    """``obj`` if every float in it is finite, else ``ValueError`` naming the field and cause.

    Parameters
    ----------
    obj : JSON-serialisable
        The command's record.
    cause : str, optional
        The inputs that can cause an overflow, for the message (e.g. ``"--dwell-s 1e+300"``).

    Returns
    -------
    object
        ``obj``.
    """
    hit = _first_nonfinite(obj)
    if hit:
        field, value = hit
        raise ValueError(f"{cause or 'the input (too large for double precision)'}: the "
                         f"result is not finite ({field} = {value})")
    return obj


_CLI_WORDS = (
    ("or force it (force=True)", "or pass --force"),
    ("(force=True)", "(--force)"),
    ("raise max_candidates", "raise --max-candidates"),
    ("more than max_candidates", "more than --max-candidates"),
    ("reduce the runs, hours or IMU rate", "reduce --runs, --hours or --imu-rate"),
    ("reduce hours, the scheme length or raise dt",
     "reduce --hours or the scheme length, or raise --dt"),
    ("reduce hours or raise dt", "reduce --hours or raise --dt"),
    ("lengthen hours or shorten dt", "lengthen --hours or shorten --dt"),
    ("output step dt", "--dt (output step)"),
    (", or give the output times", ""),
    ("reduce the positions, the angle bound or add --block/constraints",
     "reduce --positions or --max-angle, or add --block or other constraints"),
)
"""Library wording -> command-line wording (options instead of parameters) in messages."""


def cli_message(message: str) -> str:
    """A library error message in command-line words, on one line.

    Parameters
    ----------
    message : str

    Returns
    -------
    str
        ``message`` with the parameters named as options (``force=True`` -> ``--force``,
        ``max_candidates`` -> ``--max-candidates``, ``hours``/``dt`` of the known
        refusals -> ``--hours``/``--dt``) and line breaks joined by ``"; "``.
    """
    for lib, cli in _CLI_WORDS:
        message = message.replace(lib, cli)
    if message.startswith("dwell too long"):
        message = "--dwell-s: " + message
    lines = [line.strip() for line in str(message).splitlines() if line.strip()]
    return "; ".join(lines) if lines else "(no message)"


class Progress:
    """The progress bar of every command that shows one: tqdm on stderr, or nothing.

    A context manager; a bar only when stderr is a terminal and not ``--quiet`` (tqdm is
    imported then only), never on stdout. Without a bar the methods do nothing and the
    attribute ``active`` is False (then pass the model no callback).

    Parameters
    ----------
    args : argparse.Namespace
        With ``quiet`` (optional).
    total : int, optional
        Number of steps (runs, blocks or stages).
    unit, desc : str
        tqdm's unit and label.
    """

    def __init__(self, args, total=None, unit="run", desc=None):
        self.bar, self._stages = None, 0
        if not getattr(args, "quiet", False) and sys.stderr.isatty():
            from tqdm import tqdm

            self.bar = tqdm(total=total, unit=unit, file=sys.stderr, desc=desc, leave=False)
        self.active = self.bar is not None

    def to(self, done, total=None, note=None) -> None:
        """Move the bar to ``done`` steps (of a new ``total``, if given), with a ``note``.

        Parameters
        ----------
        done, total : int
            Steps done; the new number of steps (optional).
        note : str, optional
            Text after the bar.
        """
        if self.bar is not None:
            if total is not None:
                self.bar.total = total
            if note is not None:
                self.bar.set_postfix_str(note, refresh=False)
            self.bar.n = done
            self.bar.refresh()

    def stage(self, name) -> None:
        """Start the stage ``name``: the stages before it are done.

        Parameters
        ----------
        name : str
            The stage that starts.
        """
        self.to(self._stages, note=name)
        self._stages += 1

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        if self.bar is not None:
            self.bar.close()


def closed_fields(scheme) -> tuple[dict, str | None]:
    """The ``closed: false`` field and one-line warning of a non-closed scheme.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme

    Returns
    -------
    tuple
        ``({}, None)`` for a closed scheme (its record is unchanged), else
        ``({"closed": False}, warning line)``.
    """
    if scheme.closed():
        return {}, None
    return {"closed": False}, (
        f"warning: scheme {scheme.name!r} is not closed: one cycle does not return the IMU "
        "to its start orientation (the residuals do not repeat per cycle)")


def check_choice(value: str, choices, option: str) -> str:
    """``value`` if it is one of ``choices``, else ``ValueError`` naming ``option``.

    Used for choices owned by a heavy module (checked in ``run``, after its import, so
    that building the parser imports nothing heavy).

    Parameters
    ----------
    value : str
        The parsed value.
    choices : iterable of str
        The admissible values.
    option : str
        The option's name, e.g. ``"--metric"``.

    Returns
    -------
    str
        ``value``.
    """
    choices = tuple(choices)
    if value not in choices:
        raise ValueError(f"{option} must be one of {', '.join(choices)}; got {value!r}")
    return value


def rate_dwell_from_args(args) -> tuple[float, float]:
    """The checked ``--rate-dps`` and ``--dwell-s`` of :func:`add_turntable`.

    Parameters
    ----------
    args : argparse.Namespace
        With ``rate_dps`` (deg/s) and ``dwell_s`` (s).

    Returns
    -------
    tuple of float
        ``(rate_dps, dwell_s)``, deg/s and s; ``ValueError`` naming the option if the rate
        is not positive or the dwell is negative.
    """
    return (positive_number(args.rate_dps, RATE_WHAT),
            nonnegative_number(args.dwell_s, DWELL_WHAT))


def turntable_from_args(args):
    """The :class:`rinslib.turntable.Turntable` of :func:`add_turntable`'s options.

    Parameters
    ----------
    args : argparse.Namespace
        With ``rate_dps`` (deg/s), ``accel_dps2`` (deg/s^2) and ``dwell_s`` (s).

    Returns
    -------
    rinslib.turntable.Turntable
        Rate and acceleration in rad/s and rad/s^2, dwell in s; ``ValueError`` naming the
        option if the rate or acceleration is not positive or the dwell is negative.
    """
    from ..turntable import Turntable

    rate, dwell = rate_dwell_from_args(args)
    return Turntable.from_degrees(rate, positive_number(args.accel_dps2, ACCEL_WHAT), dwell)


def case_from_args(args):
    """``(scheme, turntable, sensor_errors)`` of :func:`add_case`'s options.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_case`.

    Returns
    -------
    tuple
        (:class:`rinslib.schemes.Scheme`, :class:`rinslib.turntable.Turntable`,
        :class:`rinslib.sensors.SensorErrors`), after checking ``--hours`` (h) and
        ``--imu-rate`` (Hz) are positive (``ValueError`` naming the option).
    """
    hours = positive_number(args.hours, "--hours")
    if hours > 1e5:
        raise ValueError(f"--hours must be at most 1e5 (about 11 years), got {args.hours!r}")
    rate = positive_number(args.imu_rate, "--imu-rate")
    if rate > 1e6:
        raise ValueError(f"--imu-rate must be at most 1e6 Hz, got {args.imu_rate!r}")
    return scheme_from_args(args.scheme, args.reading), turntable_from_args(args), \
        errors_from_args(args)


def errors_from_args(args):
    """The :class:`rinslib.sensors.SensorErrors` of ``--imu`` (a JSON file, JSON text or preset).

    Parameters
    ----------
    args : argparse.Namespace
        With ``imu``.

    Returns
    -------
    rinslib.sensors.SensorErrors
        SI values; ``ValueError`` naming ``--imu`` and its value if they are bad.
    """
    from ..sensors import SensorErrors

    try:
        return SensorErrors.from_json(args.imu)
    except ValueError as exc:
        raise ValueError(f"--imu {short(args.imu)}: {exc}") from None


def scheme_from_args(value, reading: str = "base"):
    """The scheme of a ``--scheme`` value (:func:`rinslib.catalogue.resolve_scheme`).

    Parameters
    ----------
    value : str
        A catalogue name or alias, a CSV file or an inline sequence.
    reading : str
        The ``--reading`` of an inline sequence.

    Returns
    -------
    rinslib.schemes.Scheme
        ``ValueError`` starting with ``--scheme <value>:`` if it cannot be resolved.
    """
    from ..catalogue import resolve_scheme

    try:
        return resolve_scheme(value, reading)
    except ValueError as exc:
        raise ValueError(f"--scheme {short(value)!r}: {exc}") from None


def short(value, n: int = 60) -> str:
    """``str(value)`` cut to ``n`` characters (an inline JSON or sequence in a message).

    Parameters
    ----------
    value : object
    n : int

    Returns
    -------
    str
        One line, ending in ``...`` when cut.
    """
    text = " ".join(str(value).split())
    return text if len(text) <= n else text[:n - 3] + "..."


class blame_imu:
    """Context: a model's overflow ``ValueError`` (too large sensor errors) names ``--imu``.

    Parameters
    ----------
    args : argparse.Namespace
        With ``imu``.
    """

    def __init__(self, args):
        self.imu = args.imu

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        from ..validation import ResourceLimitError

        if (kind is not None and issubclass(kind, ValueError)
                and not isinstance(exc, ResourceLimitError) and "overflow" in str(exc)
                and not str(exc).startswith("--")):
            raise ValueError(f"--imu {short(self.imu)}: {exc}") from None
        return False


def write_json(obj, path: str, force: bool = False) -> None:
    """Write ``obj`` to ``path`` as indented strict JSON with a trailing newline (``--out``).

    Atomic: a temporary file in the same directory, then ``os.replace``; an existing file is
    refused unless ``force`` (:func:`check_out`).

    Parameters
    ----------
    obj : JSON-serialisable
        The command's record (finite: ``allow_nan=False``).
    path : str
        File name.
    force : bool
        Overwrite an existing file.
    """
    check_out(path, force)
    text = json.dumps(obj, indent=2, allow_nan=False) + "\n"
    parent = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".rinslib-", suffix=".json.tmp", dir=parent)
    except OSError as exc:
        raise ValueError(f"--out {path}: cannot write: {exc.strerror or exc}") from None
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except OSError as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise ValueError(f"--out {path}: cannot write: {exc.strerror or exc}") from None
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def emit(obj, as_json: bool, text: str | None = None, out=None, cause: str | None = None,
         warning: str | None = None) -> None:
    """Print ``obj`` as indented strict JSON, or ``text`` (JSON too when ``text`` is None).

    The record is checked first (:func:`check_finite`): a NaN or infinity anywhere raises
    ``ValueError`` naming the field and ``cause``, so nothing non-finite is printed.

    Parameters
    ----------
    obj : JSON-serialisable
        The command's record.
    as_json : bool
        The ``--json`` flag.
    text : str, optional
        The human-readable table.
    out : file, optional
        Stream (default ``sys.stdout``).
    cause : str, optional
        The inputs to blame for a non-finite result.
    warning : str, optional
        One line printed on stderr (e.g. a non-closed scheme), after the checks.

    Returns
    -------
    None
    """
    check_finite(obj, cause)
    payload = json.dumps(obj, indent=2, allow_nan=False) + "\n"
    if warning:
        print(warning, file=sys.stderr)
    out = out or sys.stdout
    if as_json or text is None:
        out.write(payload)
    else:
        out.write(text.rstrip("\n") + "\n")
