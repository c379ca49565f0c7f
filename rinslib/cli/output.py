"""What the commands write: records, files, messages, progress, each defined once.

:func:`emit` prints the JSON record or the text table (checked finite first by
:func:`check_finite`); :func:`check_out` checks an ``--out`` path before the work and
:func:`write_text` writes it atomically; :func:`cli_message` puts a library message in
command-line words on one line; :class:`Progress` is the tqdm bar on a terminal stderr;
:func:`closed_fields` the warning of a non-closed scheme. Nothing heavy is imported here.
"""
from __future__ import annotations

import json
import math
import os
import sys
import tempfile


def check_out(path, force: bool = False):
    """``path`` if ``--out`` can be written (None: no file), else ``ValueError`` naming it."""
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
    """The path (``a.b[2]``) and value of the first non-finite float in ``obj``, or None."""
    if isinstance(obj, float):
        return None if math.isfinite(obj) else (where or "value", obj)
    if isinstance(obj, dict):
        items = ((f"{where}.{k}" if where else str(k), v) for k, v in obj.items())
    elif isinstance(obj, (list, tuple)):
        items = ((f"{where}[{i}]", v) for i, v in enumerate(obj))
    else:
        return None
    for path, v in items:
        hit = _first_nonfinite(v, path)
        if hit:
            return hit
    return None


def check_finite(obj, cause: str | None = None):
    """``obj`` if every float in it is finite, else ``ValueError`` naming the field and cause."""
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
    ("reduce the experiments or hours", "reduce --experiments or --hours"),
    ("reduce hours, the scheme length or raise dt",
     "reduce --hours or the scheme length, or raise --dt"),
    ("reduce hours, raise dt or give one start position",
     "reduce --hours, raise --dt or give one --start K"),
    ("reduce hours or raise dt", "reduce --hours or raise --dt"),
    ("lengthen hours or shorten dt", "lengthen --hours or shorten --dt"),
    ("output step dt", "--dt (output step)"),
    (", or give the output times", ""),
    ("reduce the positions, the angle bound or add --block/constraints",
     "reduce --positions or --max-angle, or add --block or other constraints"),
)
"""Library wording -> command-line wording (options instead of parameters) in messages."""


def cli_message(message: str) -> str:
    """A library error message in command-line words (:data:`_CLI_WORDS`), on one line."""
    for lib, cli in _CLI_WORDS:
        message = message.replace(lib, cli)
    if message.startswith("dwell too long"):
        message = "--dwell-s: " + message
    lines = [line.strip() for line in str(message).splitlines() if line.strip()]
    return "; ".join(lines) if lines else "(no message)"


class Progress:
    """The progress bar (tqdm on a terminal stderr, not with ``--quiet``), else nothing.

    A context manager; ``active`` is False without a bar (then pass the model no callback).
    """

    def __init__(self, args, total=None, unit="run", desc=None):
        self.bar, self._stages = None, 0
        if not getattr(args, "quiet", False) and sys.stderr.isatty():
            from tqdm import tqdm

            self.bar = tqdm(total=total, unit=unit, file=sys.stderr, desc=desc, leave=False)
        self.active = self.bar is not None

    def to(self, done, total=None, note=None) -> None:
        """Move the bar to ``done`` steps (of a new ``total``, if given), with a ``note``."""
        if self.bar is not None:
            if total is not None:
                self.bar.total = total
            if note is not None:
                self.bar.set_postfix_str(note, refresh=False)
            self.bar.n = done
            self.bar.refresh()

    def stage(self, name) -> None:
        """Start the stage ``name``: the stages before it are done."""
        self.to(self._stages, note=name)
        self._stages += 1

    @property
    def callback(self):
        """:meth:`to` when the bar is shown, else None."""
        return self.to if self.active else None

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        if self.bar is not None:
            self.bar.close()


def closed_fields(scheme) -> tuple[dict, str | None]:
    """``({}, None)`` for a closed scheme, else ``({"closed": False}, warning line)``."""
    if scheme.closed():
        return {}, None
    return {"closed": False}, (
        f"warning: scheme {scheme.name!r} is not closed: one cycle does not return the IMU "
        "to its start orientation (the residuals do not repeat per cycle)")


def short(value, n: int = 60) -> str:
    """``str(value)`` on one line, cut to ``n`` characters (ending in ``...`` when cut)."""
    text = " ".join(str(value).split())
    return text if len(text) <= n else text[:n - 3] + "..."


def dumps(obj) -> str:
    """``obj`` as indented strict JSON with a trailing newline."""
    return json.dumps(obj, indent=2, allow_nan=False) + "\n"


def write_text(text: str, path: str, force: bool = False, suffix: str = ".json",
               mode: int | None = None) -> None:
    """Write ``text`` (UTF-8) to the ``--out`` file ``path`` atomically (a temporary file in
    the same directory, then a rename); ``mode`` sets its permissions."""
    check_out(path, force)
    parent = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".rinslib-", suffix=suffix + ".tmp", dir=parent)
    except OSError as exc:
        raise ValueError(f"--out {path}: cannot write: {exc.strerror or exc}") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        if mode is not None:
            os.chmod(tmp, mode)
        os.replace(tmp, path)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(exc, OSError):
            raise ValueError(f"--out {path}: cannot write: {exc.strerror or exc}") from None
        raise


def emit(obj, as_json: bool, text: str | None = None, cause: str | None = None,
         warning: str | None = None, out: str | None = None, force: bool = False) -> None:
    """Check ``obj`` finite (naming ``cause``), write it to ``out`` if given, print the
    ``warning`` line on stderr, then ``obj`` as JSON (``as_json`` or no ``text``) or ``text``."""
    payload = dumps(check_finite(obj, cause))
    if out:
        write_text(payload, out, force)
    if warning:
        print(warning, file=sys.stderr)
    sys.stdout.write(payload if as_json or text is None else text.rstrip("\n") + "\n")
