"""The options shared by the commands of ``python -m rinslib``, each defined once.

Every command that takes a quantity spells it the same way: ``--scheme`` / ``--reading``
(the scheme and the reading of an inline sequence), ``--start`` and ``--inner-axis`` (the
cyclic start position and the turntable's axis assignment of that scheme), the simulation
case (``--hours``, ``--imu-rate``, ``--rate-dps``, ``--accel-dps2``, ``--dwell-s``), the
sensor errors (``--imu`` or ``--preset``), ``--json``, ``--out`` and ``--seed``. Degrees,
degrees per second and seconds exist at this edge only; the library receives SI values
(rad, rad/s, s). Bad values raise ``ValueError`` naming the option, which
:func:`rinslib.cli.main` turns into one ``error: ...`` line and exit status 2. What the
commands write (records, ``--out`` files, messages, progress) is in
:mod:`rinslib.cli.output`; its names are re-exported here.

This module imports nothing heavy at module level (no numba, sympy or scipy): building a
parser must stay cheap.
"""
from __future__ import annotations

import argparse

from ..validation import nonnegative_integer, nonnegative_number, positive_number
from .output import (Progress, check_finite, check_out, cli_message, closed_fields, emit,
                     short, write_json)

__all__ = ["READINGS", "INNER_AXES", "add_scheme", "add_reading", "add_turntable", "add_case",
           "add_imu", "add_start", "add_inner_axis", "add_json", "add_out", "add_seed",
           "add_force", "add_quiet", "check_choice", "rate_dwell_from_args",
           "turntable_from_args", "case_from_args", "errors_from_args", "imu_label",
           "seed_from_args", "starts_from_args", "axis_from_args", "variant_from_args",
           "scheme_fields",
           "blame_imu",
           "scheme_from_args",
           # re-exported from rinslib.cli.output
           "check_out", "check_finite", "cli_message", "Progress", "closed_fields",
           "write_json", "emit", "short"]

READINGS = ("base", "imu", "gimbal")
"""The readings of a listed sequence (see :mod:`rinslib.schemes`)."""

RATE_WHAT = "--rate-dps (turntable rate, deg/s)"
ACCEL_WHAT = "--accel-dps2 (turntable acceleration, deg/s^2)"
DWELL_WHAT = "--dwell-s (dwell per position, s)"

INNER_AXES = ("y", "x")
"""The values of ``--inner-axis`` (:attr:`rinslib.schemes.Scheme.inner_axis`)."""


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


def add_imu(p: argparse.ArgumentParser) -> None:
    """Add the sensor errors: ``--imu SOURCE`` or ``--preset NAME`` (mutually exclusive).

    ``--imu`` takes a JSON file, a JSON text or a preset name (as before); ``--preset``
    takes a preset name only (:data:`rinslib.sensors.PRESETS`: ``default``, ``calibrated``,
    ``perfect``, ...), so a typo is never read as a file name. Giving both is a usage error
    (exit status 2, whatever the values); giving neither means the ``default`` preset
    (``args.imu`` and ``args.preset`` are then None). Read them back with
    :func:`errors_from_args`. The sensor presets are not the design command's ``--preset``
    (its constraint sets; that command takes no sensor errors).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    group = p.add_mutually_exclusive_group()
    group.add_argument("--imu", default=None,
                       help="sensor errors: JSON file, JSON text or preset name; "
                            "default: default")
    group.add_argument("--preset", default=None, metavar="NAME",
                       help="sensor-error preset (default, calibrated, perfect, ...; "
                            "assumed values, see the conventions chapter); not with --imu")


def add_start(p: argparse.ArgumentParser, allow_all: bool = True) -> None:
    """Add ``--start K`` (or ``K|all``): the cyclic position at which navigation starts.

    ``K`` is 1..N (N the scheme's positions; 1 = the catalogued start, before move 1): the
    same physical trajectory shifted in time, starting just before move K
    (:meth:`rinslib.schemes.Scheme.with_start`). ``all`` (when ``allow_all``) runs every
    start position. Read it back with :func:`starts_from_args`.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    allow_all : bool
        Whether ``all`` is accepted (commands whose run is cheap enough N times).
    """
    what = "K|all" if allow_all else "K"
    p.add_argument("--start", default=None, metavar=what,
                   help="cyclic start position 1..N (1 = catalogued: before move 1; K: just "
                        "before move K, the same trajectory shifted in time)"
                        + ("; all: one result per start position" if allow_all else "")
                        + "; default: the scheme's own (1)")


def add_inner_axis(p: argparse.ArgumentParser) -> None:
    """Add ``--inner-axis {y,x}``: the base axis of the turntable's inner axis at outer 0.

    (:meth:`rinslib.schemes.Scheme.with_inner_axis`; the outer axis is always z.) Read it
    back with :func:`axis_from_args`.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    p.add_argument("--inner-axis", dest="inner_axis", default=None, choices=INNER_AXES,
                   help="inner turntable axis along base y or x when the outer angle is 0 "
                        "(the inner-axis moves C/D/G/H turn about it); default: the "
                        "scheme's own (y unless its CSV says x)")


def add_case(p: argparse.ArgumentParser,
             imu_rate_help: str = "IMU rate (Hz), default 100",
             start_all: bool = False) -> None:
    """Add the simulation case shared by ``simulate``, ``covariance`` and ``budget``.

    The case is the scheme (:func:`add_scheme`, :func:`add_start`, :func:`add_inner_axis`),
    ``--hours`` (h, default 24), ``--imu-rate`` (Hz, default 100), the turntable timing
    (:func:`add_turntable`: 10 deg/s, 10 deg/s^2, 60 s dwell, assumed) and the sensor errors
    (:func:`add_imu`: ``--imu`` or ``--preset``). Read it back with :func:`case_from_args`
    and :func:`starts_from_args`.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    imu_rate_help : str
        Help text of ``--imu-rate``.
    start_all : bool
        Whether ``--start all`` is accepted.
    """
    add_scheme(p)
    add_start(p, allow_all=start_all)
    add_inner_axis(p)
    p.add_argument("--hours", type=float, default=24.0, help="duration (h), default 24")
    p.add_argument("--imu-rate", dest="imu_rate", type=float, default=100.0, help=imu_rate_help)
    add_turntable(p)
    add_imu(p)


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


def case_from_args(args, allow_all: bool = True):
    """``(scheme, turntable, sensor_errors)`` of :func:`add_case`'s options.

    The scheme has ``--inner-axis`` applied (:func:`axis_from_args`) and, when ``--start``
    is one position K, starts there; with ``--start all`` (or none) it keeps its own start:
    loop over :func:`starts_from_args`.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_case`.
    allow_all : bool
        Whether ``--start all`` is accepted (else ``ValueError`` naming ``--start``).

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
    scheme = variant_from_args(args, scheme_from_args(args.scheme, args.reading), allow_all)
    return scheme, turntable_from_args(args), errors_from_args(args)


def variant_from_args(args, scheme, allow_all: bool = True):
    """``scheme`` with the ``--inner-axis`` and a single ``--start K`` of the options.

    Parameters
    ----------
    args : argparse.Namespace
        With ``start`` and ``inner_axis`` (missing = not given).
    scheme : rinslib.schemes.Scheme
    allow_all : bool
        Whether ``--start all`` is accepted (the scheme then keeps its own start: loop over
        :func:`starts_from_args`); else ``ValueError`` naming ``--start``.

    Returns
    -------
    rinslib.schemes.Scheme
        :func:`axis_from_args`, then ``with_start(K)`` for one ``--start K``.
    """
    scheme = axis_from_args(args, scheme)
    starts = starts_from_args(args, scheme, allow_all)
    if starts is not None and len(starts) == 1:
        scheme = scheme.with_start(starts[0])
    return scheme


def axis_from_args(args, scheme):
    """``scheme`` with the ``--inner-axis`` of :func:`add_inner_axis` (if given).

    Parameters
    ----------
    args : argparse.Namespace
        With ``inner_axis`` (``"y"``, ``"x"`` or None; missing = None).
    scheme : rinslib.schemes.Scheme

    Returns
    -------
    rinslib.schemes.Scheme
        ``scheme.with_inner_axis(axis)``, or ``scheme`` itself without ``--inner-axis``;
        ``ValueError`` naming ``--inner-axis`` if the scheme cannot take that assignment.
    """
    axis = getattr(args, "inner_axis", None)
    if axis is None:
        return scheme
    check_choice(axis, INNER_AXES, "--inner-axis")
    try:
        return scheme.with_inner_axis(axis)
    except ValueError as exc:
        raise ValueError(f"--inner-axis {axis}: {exc}") from None


def starts_from_args(args, scheme, allow_all: bool = True):
    """The start positions of ``--start`` (:func:`add_start`) for ``scheme``.

    Parameters
    ----------
    args : argparse.Namespace
        With ``start`` (a string ``"K"`` or ``"all"``, or None; missing = None).
    scheme : rinslib.schemes.Scheme
        The scheme whose N positions bound K.
    allow_all : bool
        Whether ``all`` is accepted.

    Returns
    -------
    tuple of int or None
        None without ``--start``; ``(K,)`` for one position; ``(1, ..., N)`` for ``all``.

    Raises
    ------
    ValueError
        Naming ``--start`` if the value is not a whole number 1..N (NaN, negative, 0, above
        N, a fraction) nor ``all`` (where allowed).
    """
    value = getattr(args, "start", None)
    if value is None:
        return None
    n = len(scheme.moves)
    text = str(value).strip()
    if text.lower() == "all":
        if not allow_all:
            raise ValueError("--start all: this command takes one start position K (1.."
                             f"{n}); run it once per position")
        return tuple(range(1, n + 1))
    try:
        k = int(text, 10)
    except ValueError:
        forms = f"a whole number 1..{n}" + (" or 'all'" if allow_all else "")
        raise ValueError(f"--start must be {forms}, got {short(value)!r}") from None
    if not 1 <= k <= n:
        raise ValueError(f"--start {k} is out of range: scheme {scheme.name!r} has {n} "
                         f"positions, so K is 1..{n}")
    return (k,)


def scheme_fields(args, scheme) -> dict:
    """The ``start`` and ``inner_axis`` fields of a command's record for ``scheme``.

    Each is present when its option was given or the scheme's own value is not the default
    (start 1, inner axis y; e.g. a catalogue scheme whose CSV adopts inner axis x), so a
    record always says how the scheme was run and the other records keep their shape.

    Parameters
    ----------
    args : argparse.Namespace
        With ``start`` and ``inner_axis`` (missing = not given).
    scheme : rinslib.schemes.Scheme

    Returns
    -------
    dict
        ``{"start": K}`` and/or ``{"inner_axis": "y" | "x"}``, or ``{}``.
    """
    start, axis = getattr(scheme, "start", 1), getattr(scheme, "inner_axis", "y")
    out = {}
    if getattr(args, "start", None) is not None or start != 1:
        out["start"] = int(start)
    if getattr(args, "inner_axis", None) is not None or axis != "y":
        out["inner_axis"] = axis
    return out


def errors_from_args(args):
    """The :class:`rinslib.sensors.SensorErrors` of ``--imu`` or ``--preset`` (:func:`add_imu`).

    Parameters
    ----------
    args : argparse.Namespace
        With ``imu`` (a JSON file, JSON text or preset) and ``preset`` (a preset name); None
        or missing: not given (neither: the ``default`` preset).

    Returns
    -------
    rinslib.sensors.SensorErrors
        SI values; ``ValueError`` naming ``--preset`` (and the known presets) or ``--imu``
        and its value if they are bad.
    """
    from ..sensors import PRESETS, SensorErrors

    preset = getattr(args, "preset", None)
    if preset is not None:
        if preset not in PRESETS:
            raise ValueError(f"--preset {short(preset)!r}: unknown sensor-error preset; known: "
                             f"{', '.join(PRESETS)}")
        return SensorErrors.from_preset(preset)
    source = "default" if getattr(args, "imu", None) is None else args.imu
    try:
        return SensorErrors.coerce(source)
    except ValueError as exc:
        raise ValueError(f"--imu {short(args.imu)}: {exc}") from None


def imu_label(args) -> str:
    """The sensor-error option as given, for messages: ``"--preset NAME"`` or ``"--imu X"``.

    Parameters
    ----------
    args : argparse.Namespace
        With ``imu`` and (optionally) ``preset``.

    Returns
    -------
    str
    """
    preset, imu = getattr(args, "preset", None), getattr(args, "imu", None)
    if preset is not None:
        return f"--preset {short(preset)}"
    return f"--imu {short('default' if imu is None else imu)}"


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


class blame_imu:
    """Context: a model's overflow ``ValueError`` (too large sensor errors) names its option.

    The option is ``--imu`` or ``--preset``, whichever gave the errors (:func:`imu_label`).

    Parameters
    ----------
    args : argparse.Namespace
        With ``imu`` and (optionally) ``preset``.
    """

    def __init__(self, args):
        self.label = imu_label(args)

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        from ..validation import ResourceLimitError

        if (kind is not None and issubclass(kind, ValueError)
                and not isinstance(exc, ResourceLimitError) and "overflow" in str(exc)
                and not str(exc).startswith("--")):
            raise ValueError(f"{self.label}: {exc}") from None
        return False
