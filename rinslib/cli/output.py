"""What the commands write: records, files, messages, progress, each defined once.

A record is checked finite before it is printed; an ``--out`` path is checked before the work
and written atomically; a library message is put in command-line words on one line. Nothing
heavy is imported here.
"""
from __future__ import annotations

import json
import math
import os
import re
import sys
import tempfile


_RESERVED: set = set()
"""``--out`` files created empty by :func:`check_out` and not yet written (removed on failure)."""
_SPECIAL = ("/proc", "/sys", "/dev")
"""Folders of the system's special files, never an output."""


def check_out(path, force: bool = False, option: str = "--out"):
    """``path`` if it can be written (None: no file), else ``ValueError`` naming ``option``.

    Checked before the work: a file name (no trailing slash, not in /proc, /sys or /dev), a
    writable folder, and no existing file unless ``force``. A new file is created empty at
    once (exclusively), so that a second run writing the same file is refused before its work;
    :func:`release` removes it if the run fails.
    """
    if path is None:
        return None
    if not path.strip():
        raise ValueError(f"{option}: empty file name")
    if "\0" in path:
        raise ValueError(f"{option}: the file name contains a NUL character")
    if path.endswith(("/", os.sep)) or os.path.isdir(path):
        raise ValueError(f"{option} {path}: is a directory")
    real = os.path.realpath(path)
    if any(real == d or real.startswith(d + "/") for d in _SPECIAL):
        raise ValueError(f"{option} {path}: a system file ({real.split('/')[1]}), not an output")
    parent = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(parent):
        raise ValueError(f"{option} {path}: the directory {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise ValueError(f"{option} {path}: the directory {parent} is not writable")
    if os.path.lexists(path):
        if os.path.abspath(path) in _RESERVED:
            return path
        if not force:
            busy = os.path.isfile(path) and os.path.getsize(path) == 0
            raise ValueError(f"{option} {path}: the file exists"
                             + (" (empty: another run may be writing it)" if busy else "")
                             + " (pass --force to overwrite it)")
        if not os.path.isfile(path):
            raise ValueError(f"{option} {path}: exists and is not a regular file")
        return path
    try:
        os.close(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o644))
    except FileExistsError:
        raise ValueError(f"{option} {path}: another run is writing this file") from None
    except OSError as exc:
        raise ValueError(f"{option} {path}: cannot write: {exc.strerror or exc}") from None
    _RESERVED.add(os.path.abspath(path))
    return path


def release() -> None:
    """Remove the files :func:`check_out` created and nothing wrote (a run that failed)."""
    while _RESERVED:
        path = _RESERVED.pop()
        try:
            if os.path.getsize(path) == 0:
                os.unlink(path)
        except OSError:
            pass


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


def _check_finite(obj, cause: str | None = None):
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
    ("reduce the sample, the options or hours", "reduce --sample, --option or --hours"),
    ("reduce the sample", "reduce --sample"),
    ("reduce rerank or hours, or raise the turntable rate",
     "reduce --rerank or raise the --timing rate"),
    ("reduce rerank", "reduce --rerank"),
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


def cli_message(message: str, options=None, given=()) -> str:
    """A library error message in command-line words (:data:`_CLI_WORDS`), on one line;
    with the command's ``options``, an option it lacks is not suggested; ``given`` are the
    words the user typed."""
    for lib, cli in _CLI_WORDS:
        message = message.replace(lib, cli)
    if message.startswith("dwell too long"):
        blamed = "--dwell-s" if "--dwell-s" in given or "--dwell" in given else "--scheme"
        message = f"{blamed}: " + message
    if options is not None:
        for name in sorted(set(re.findall(r"--[a-z][a-z0-9-]*", message)) - set(options)):
            word = re.escape(name)
            message = re.sub(rf"(,? or pass {word}|,? or [a-z]+ {word}\b|\({word}\)|, {word}\b"
                             rf"| or {word}\b)", "", message)
            message = re.sub(rf"{word}(, | or )", "", message).replace(name, name[2:])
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
    """``str(value)`` on one line, cut to ``n`` characters in the middle when longer (``...``
    between its first third and its end, so that a long path keeps its file name)."""
    text = " ".join(str(value).split())
    if len(text) <= n:
        return text
    head = (n - 3) // 3
    return text[:head] + "..." + text[len(text) - (n - 3 - head):]


def dumps(obj) -> str:
    """``obj`` as indented strict JSON with a trailing newline."""
    return json.dumps(obj, indent=2, allow_nan=False) + "\n"


def write_text(text: str, path: str, force: bool = False, suffix: str = ".json",
               option: str = "--out") -> None:
    """Write ``text`` (UTF-8) to the file ``path`` checked by :func:`check_out`, atomically (a
    temporary file in the same directory, then a rename), readable by all (mode 0644)."""
    check_out(path, force, option)
    parent = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".rinslib-", suffix=suffix + ".tmp", dir=parent)
    except OSError as exc:
        raise ValueError(f"{option} {path}: cannot write: {exc.strerror or exc}") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
        _RESERVED.discard(os.path.abspath(path))
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(exc, OSError):
            raise ValueError(f"{option} {path}: cannot write: {exc.strerror or exc}") from None
        raise


def emit(obj, as_json: bool, text: str | None = None, cause: str | None = None,
         warning: str | None = None, out: str | None = None, force: bool = False) -> None:
    """Check ``obj`` finite (naming ``cause``), write it to ``out`` if given, print the
    ``warning`` line on stderr, then ``obj`` as JSON (``as_json`` or no ``text``) or ``text``."""
    payload = dumps(_check_finite(obj, cause))
    if out:
        write_text(payload, out, force)
    if warning:
        print(warning, file=sys.stderr)
    sys.stdout.write(payload if as_json or text is None else text.rstrip("\n") + "\n")
