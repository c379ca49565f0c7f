"""Input checks shared by the library: clear ``ValueError`` messages that name the input.

Every public entry point validates its numbers with these before any numerical kernel sees
them, so that bad input never ends as a crash inside numba or a silent NaN. A number argument
takes a number: ``"15"`` given for one is refused, not converted (only the fields of a file a
user gave, read as text, pass ``text=True`` to :func:`finite_number`).

Resource guards: :class:`ResourceLimitError` (a ``ValueError``) is the one error of a heavy
call refused by its estimate before the work (:func:`check_budget`, default budgets
:data:`MEMORY_BUDGET_BYTES` and :data:`TIME_BUDGET_S`); the estimates are
:func:`rinslib.montecarlo.estimate_monte_carlo`,
:func:`rinslib.errormodel.estimate_linear_model` and :func:`rinslib.design.estimate_search`,
and every guarded call takes ``force=True`` to run anyway.
"""
from __future__ import annotations

import math
import os
import stat

__all__ = ["MAX_FILE_BYTES", "read_text", "loads_json", "InputError", "finite_number", "positive_number", "nonnegative_number",
           "positive_integer", "nonnegative_integer", "one_of", "ResourceLimitError",
           "check_budget", "MEMORY_BUDGET_BYTES", "TIME_BUDGET_S"]


class InputError(ValueError):
    """A bad input: ``what`` names it, ``problem`` says what is wrong (message ``"what problem"``).

    The edges (the command line) name the input in their own words from ``what`` (e.g.
    ``"turntable rate (deg/s)"`` -> ``--rate-dps``) and keep ``problem`` as it is.
    """

    def __init__(self, what: str, problem: str):
        super().__init__(f"{what} {problem}")
        self.what, self.problem = what, problem


def finite_number(value, what: str, text: bool = False) -> float:
    """``float(value)``, checked to be a finite number.

    Parameters
    ----------
    value : object
        The input: a number (Python or numpy, anything ``float()`` converts) except a
        ``bool`` (Python or numpy); a number written as text (``str``, ``bytes``, a numpy string) only with
        ``text=True``.
    what : str
        What the value is, for the error message (e.g. ``"turntable rate"``).
    text : bool
        Accept a number written as text: for fields read from a file. The library's
        arguments take numbers, so ``"15"`` given for one is refused, not converted.

    Returns
    -------
    float
        ``float(value)``.

    Raises
    ------
    ValueError
        If ``value`` is a ``bool``, text (without ``text=True``), cannot be converted by
        ``float()``, or is not finite (NaN, +-inf); the message names ``what``.
    """
    kind = getattr(getattr(value, "dtype", None), "kind", None)  # numpy scalars and arrays
    if isinstance(value, bool) or kind == "b":
        raise InputError(what, f"must be a number, got {value!r}")
    if not text and (isinstance(value, (str, bytes, bytearray)) or kind in ("U", "S")):
        raise InputError(what, f"must be a number, not text: got {value!r}")
    try:
        v = float(value)
    except OverflowError:
        raise InputError(what, "must be finite, got a number too large for a float") from None
    except (TypeError, ValueError):
        raise InputError(what, f"must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise InputError(what, f"must be finite, got {value!r}")
    return v


def positive_number(value, what: str) -> float:
    """``float(value)``, checked to be a finite number > 0."""
    v = finite_number(value, what)
    if v <= 0:
        raise InputError(what, f"must be positive, got {value!r}")
    return v


def nonnegative_number(value, what: str) -> float:
    """``float(value)``, checked to be a finite number >= 0."""
    v = finite_number(value, what)
    if v < 0:
        raise InputError(what, f"must be >= 0, got {value!r}")
    return v


def nonnegative_integer(value, what: str) -> int:
    """``int(value)``, checked to be an integer >= 0 (Python or numpy; not a bool or float)."""
    import numbers
    if isinstance(value, bool) or type(value).__name__ == "bool_" \
            or not isinstance(value, numbers.Integral) or value < 0:
        raise InputError(what, f"must be a non-negative integer, got {value!r}")
    return int(value)


def positive_integer(value, what: str) -> int:
    """``int(value)``, checked to be an integer >= 1 (as :func:`nonnegative_integer`)."""
    import numbers
    if isinstance(value, bool) or type(value).__name__ == "bool_" \
            or not isinstance(value, numbers.Integral) or value < 1:
        raise InputError(what, f"must be a positive integer, got {value!r}")
    return int(value)


def one_of(value, choices, what: str):
    """``value`` if it is one of ``choices``, else :class:`InputError` naming ``what`` and them."""
    choices = tuple(choices)
    if not isinstance(value, str) or value not in choices:
        raise InputError(what, f"must be one of {', '.join(choices)}; got {value!r}")
    return value


# -- files given by a user -------------------------------------------------------------------
MAX_FILE_BYTES = 1 << 20
"""The largest input file read (bytes): 1 MiB, far above any scheme table or sensor file."""


def read_text(path, what: str, max_bytes: int = MAX_FILE_BYTES,
              encoding: str = "utf-8") -> str:
    """The text of the file ``path``, bounded before it is read: a regular file (not a FIFO,
    device or directory) of at most ``max_bytes``, without a leading UTF-8 byte-order mark;
    ``ValueError`` naming ``what`` and the file otherwise, or if it is not ``encoding`` text."""
    p = os.fspath(path)
    try:
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK)  # a FIFO does not block the open
    except OSError as exc:
        raise ValueError(f"cannot read {what} {p}: {exc.strerror or exc}") from None
    st = os.fstat(fd)
    if not stat.S_ISREG(st.st_mode):
        os.close(fd)
        kind = ("a directory" if stat.S_ISDIR(st.st_mode) else "a FIFO"
                if stat.S_ISFIFO(st.st_mode) else "a device or special file")
        raise ValueError(f"{what} {p}: {kind}, not a regular file")
    with os.fdopen(fd, "rb") as fh:
        try:
            data = fh.read(max_bytes + 1) if st.st_size <= max_bytes else b""
        except OSError as exc:
            raise ValueError(f"cannot read {what} {p}: {exc.strerror or exc}") from None
    if st.st_size > max_bytes or len(data) > max_bytes:
        raise ValueError(f"{what} {p}: larger than {max_bytes} bytes (the largest file read)")
    try:  # a UTF-8 byte-order mark (as some editors write) is not part of the text
        return data.decode("utf-8-sig" if encoding.lower() in ("utf-8", "utf8") else encoding)
    except UnicodeDecodeError as exc:
        raise ValueError(f"{what} {p}: not UTF-8 text (byte {exc.start})") from None


def _unique_keys(pairs):
    keys = [k for k, _ in pairs]
    dup = sorted({k for k in keys if keys.count(k) > 1})
    if dup:
        raise ValueError(f"duplicate key {dup[0]!r}")
    return dict(pairs)


def loads_json(text: str, what: str):
    """``json.loads(text)`` refusing duplicate keys, non-finite constants and deep nesting
    (``ValueError`` naming ``what``)."""
    import json

    def constant(name):
        raise ValueError(f"non-finite constant {name} (not a number)")

    try:
        return json.loads(text, object_pairs_hook=_unique_keys, parse_constant=constant)
    except RecursionError:
        raise ValueError(f"{what}: nested too deeply") from None
    except json.JSONDecodeError as exc:
        raise ValueError(f"{what}: malformed JSON: {exc}") from None
    except ValueError as exc:
        raise ValueError(f"{what}: {exc}") from None


# -- resource budgets --------------------------------------------------------------------------
MEMORY_BUDGET_BYTES = 8 * 2**30
"""Default memory budget of one heavy call (bytes): 8 GiB, about what this machine can give."""
TIME_BUDGET_S = 3600.0
"""Default time budget of one heavy call (s): 1 hour on this machine (2 cores)."""


def _fmt_bytes(n: float) -> str:
    for unit, f in (("TiB", 2**40), ("GiB", 2**30), ("MiB", 2**20), ("KiB", 2**10)):
        if n >= f:
            return f"{n / f:.3g} {unit}"
    return f"{n:.0f} B"


def _fmt_seconds(s: float) -> str:
    if s >= 86400:
        return f"{s / 86400:.3g} days"
    if s >= 3600:
        return f"{s / 3600:.3g} h"
    if s >= 60:
        return f"{s / 60:.3g} min"
    return f"{s:.3g} s"


class ResourceLimitError(ValueError):
    """A heavy call refused before its work because its estimate exceeds the budget.

    Raised by the guards of :func:`rinslib.montecarlo.run_monte_carlo`,
    :func:`rinslib.errormodel.unit_responses` (and the functions built on it) and
    :func:`rinslib.design.search`; every one takes ``force=True`` to run anyway. The
    message is one line naming what was estimated, the estimate, the budget and what to
    change.

    Parameters
    ----------
    message : str
        The one-line message.
    estimate : dict
        The estimate (``{"bytes": .., "seconds": .., ...}``) that exceeded the budget.

    Attributes
    ----------
    estimate : dict
        As given.
    """

    def __init__(self, message: str, estimate: dict | None = None):
        super().__init__(message)
        self.estimate = dict(estimate or {})


def check_budget(estimate: dict, what: str, change: str, force: bool = False,
                 memory_budget: float | None = None, time_budget: float | None = None) -> None:
    """Refuse a heavy call whose estimate exceeds the memory or the time budget.

    Units: ``estimate`` (s).
    """
    if force:
        return
    mb = MEMORY_BUDGET_BYTES if memory_budget is None else memory_budget
    tb = TIME_BUDGET_S if time_budget is None else time_budget
    nb, ns = float(estimate.get("bytes", 0.0)), float(estimate.get("seconds", 0.0))
    about = "at least" if estimate.get("complete") is False else "about"
    if nb > mb:
        raise ResourceLimitError(
            f"{what} needs {about} {_fmt_bytes(nb)} of memory (estimate; budget "
            f"{_fmt_bytes(mb)}): reduce {change}, or force it (force=True)", estimate)
    if ns > tb:
        raise ResourceLimitError(
            f"{what} would take {about} {_fmt_seconds(ns)} (estimate; budget "
            f"{_fmt_seconds(tb)}): reduce {change}, or force it (force=True)", estimate)
