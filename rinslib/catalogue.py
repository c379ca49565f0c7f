"""The catalogue of the paper's five compared schemes (``data/schemes/option*.csv``).

``get_scheme(name)`` accepts a name (``option1``..``option5``) or an alias
(``traditional-16``, ``improved-16``, ``redundant-16``, ``32-position``, ``64-position``,
``o1``...). ``resolve_scheme(spec)`` also accepts a CSV path or an inline sequence string
(letters or tokens), which is what every command-line option ``--scheme`` takes.

Provenance: only option1 is recovered; options 2 to 5 are reconstructions (see each file's
header and the conventions chapter, ``book/conventions.md``, "The five compared schemes").

A file's ``# inner_axis:`` and ``# start:`` header lines pass through to the scheme
(:func:`rinslib.schemes.load_scheme_csv`; defaults y and 1). Other start phases and axis
assignments of a catalogue scheme are ``get_scheme(name).with_start(k)`` and
``.with_inner_axis("x")`` (the same moves; no new names).
"""
from __future__ import annotations

import os
from functools import lru_cache
from pathlib import Path

from .schemes import Scheme, load_scheme_csv

__all__ = ["data_dir", "catalogue", "paper_options", "get_scheme", "resolve_scheme",
           "scheme_names", "OPTIONS"]

OPTIONS = ("option1", "option2", "option3", "option4", "option5")


def data_dir() -> Path:
    """The project's ``data/`` folder."""
    env = os.environ.get("RINSLIB_DATA")
    return Path(env) if env else Path(__file__).resolve().parent.parent / "data"


@lru_cache(maxsize=None)
def catalogue() -> dict[str, Scheme]:
    """All catalogue schemes (``data_dir() / "schemes" / *.csv``) by name, in option order.

    The result is cached for the life of the process.

    Returns
    -------
    dict of str to Scheme
        Schemes with an option number first (by option), then the others by name.

    Raises
    ------
    FileNotFoundError
        If the folder ``schemes`` of :func:`data_dir` does not exist.
    ValueError
        If a scheme file is malformed (:func:`rinslib.schemes.load_scheme_csv`).
    """
    folder = data_dir() / "schemes"
    if not folder.is_dir():
        raise FileNotFoundError(f"the scheme catalogue folder {folder} does not exist")
    schemes = [load_scheme_csv(p) for p in sorted(folder.glob("*.csv"))]
    schemes.sort(key=lambda s: (s.option is None, s.option or 0, s.name))
    return {s.name: s for s in schemes}


def paper_options() -> list[Scheme]:
    """The five schemes the paper compares (Options 1-5), in option order.

    The catalogue also holds schemes of other provenance (status ``designed`` and the
    user's); the chapters that reproduce the paper's figures and tables use these five.

    Returns
    -------
    list of Scheme
        The catalogue schemes named in :data:`OPTIONS`.
    """
    return [get_scheme(name) for name in OPTIONS]


def scheme_names() -> list[str]:
    """The names of the catalogue schemes."""
    return list(catalogue())


def _lookup(name: str) -> Scheme | None:
    key = name.strip().lower()
    for s in catalogue().values():
        if key == s.name.lower() or key in (a.lower() for a in s.aliases):
            return s
    return None


def get_scheme(name: str) -> Scheme:
    """A catalogue scheme by name or alias.

    Parameters
    ----------
    name : str
        A scheme name (``"option1"`` .. ``"option5"``) or an alias (``"64-position"``,
        ``"o5"``, ...); case and surrounding white space are ignored.

    Returns
    -------
    Scheme
        The catalogue entry.

    Raises
    ------
    ValueError
        If ``name`` is not a string or names no catalogue scheme; the message lists the
        known names.
    """
    s = _lookup(name) if isinstance(name, str) else None
    if s is None:
        known = ", ".join(f"{s.name} ({'/'.join(s.aliases[:1])})" for s in catalogue().values())
        raise ValueError(f"unknown scheme {name!r}; known schemes: {known}")
    return s


def resolve_scheme(spec, reading: str = "base") -> Scheme:
    """A :class:`Scheme` from a Scheme, a catalogue name/alias, a CSV path or a sequence.

    Parameters
    ----------
    spec : Scheme or str
        Tried in this order: a :class:`Scheme` (returned as it is), a catalogue name or
        alias (as :func:`get_scheme`), a CSV path (a string ending in ``.csv`` or holding a
        path separator, :func:`rinslib.schemes.load_scheme_csv`), else an inline sequence
        of letters or tokens (:meth:`Scheme.from_sequence`, status ``"user"``) of any
        length. A file in the working directory never takes the place of a sequence.
    reading : {"base", "imu", "gimbal"}
        Reading of an inline sequence; catalogue entries and CSV files carry their own.

    Returns
    -------
    Scheme
        The resolved scheme.

    Raises
    ------
    ValueError
        If ``spec`` is not a Scheme or a non-empty string, if a CSV file is unreadable or
        malformed, or if the string is none of the above (the message lists the catalogue
        names and the parse error).
    """
    if isinstance(spec, Scheme):
        return spec
    if not isinstance(spec, str) or not spec.strip():
        raise ValueError(f"a scheme must be a name, a CSV path or a sequence, got {spec!r}")
    s = _lookup(spec)
    if s is not None:
        return s
    if spec.strip().lower().endswith(".csv") or "/" in spec or os.sep in spec:
        return load_scheme_csv(spec.strip())  # a file only by its name, never by a lookup
    try:
        return Scheme.from_sequence(spec, reading=reading, status="user", source="inline sequence")
    except ValueError as exc:
        known = ", ".join(scheme_names())
        raise ValueError(f"{spec!r} is not a known scheme ({known}), a CSV file, or a valid "
                         f"sequence: {exc}") from None
