"""What the commands of ``python -m rinslib`` write: records, files, messages, progress.

Each defined once and shared by every command: :func:`emit` (the JSON record or the text
table on stdout, checked finite first by :func:`check_finite`), :func:`check_out` and
:func:`write_json` (the ``--out`` file, checked before the work and written atomically),
:func:`cli_message` (a library message in command-line words, one line), :class:`Progress`
(the tqdm bar on a terminal stderr), :func:`closed_fields` (the warning of a non-closed
scheme) and :func:`short` (a value cut for a message). :mod:`rinslib.cli.options` re-exports
them, so ``from .options import emit`` keeps working.

This module imports no other module of the command line and nothing heavy (tqdm only when a
bar is shown).
"""
from __future__ import annotations

import json
import math
import os
import sys
import tempfile

__all__ = ["check_out", "check_finite", "cli_message", "Progress", "closed_fields", "short",
           "write_json", "emit"]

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
