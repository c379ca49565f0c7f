"""The public API of the core modules carries numpydoc docstrings.

For every module of :data:`MODULES` the test takes the names of ``__all__`` (or, without
one, the names that do not start with ``_``) and checks the functions and classes defined in
that module:

* a function: a docstring; a ``Parameters`` section naming every parameter when it takes
  any; a ``Returns`` (or ``Yields``) section unless its return annotation is ``None``;
* a class: a docstring, with a ``Parameters`` or ``Attributes`` section naming every
  constructor argument when the constructor takes any; and for every public method,
  classmethod, staticmethod and property defined in the class itself: a docstring, a
  ``Parameters`` section naming every argument besides ``self``/``cls``, and a ``Returns``
  section unless the return annotation is ``None`` (``__init__`` and ``__post_init__`` are
  not public and are documented by the class docstring).

The failure message lists every offender. :data:`MODULES` is every module of the package,
found on disk, so a new module is covered from its first commit.
"""
from __future__ import annotations

import importlib
import inspect
import re
from functools import cached_property

import pytest

def _all_modules() -> list[str]:
    """Every module of the package (names relative to ``rinslib``), found on disk."""
    import pkgutil

    import rinslib

    names = [m.name.removeprefix("rinslib.") for m in
             pkgutil.walk_packages(rinslib.__path__, prefix="rinslib.")]
    for pkg in sorted({n.rsplit(".", 1)[0] for n in names if "." in n}):
        names.append(pkg)  # the packages' own __init__
    return sorted(n for n in set(names) if n != "__main__")


MODULES = _all_modules()
"""Modules of :mod:`rinslib` (names relative to the package) whose public API is checked."""

_SECTION = re.compile(r"^(?P<title>[A-Z][A-Za-z ]+)\n(?P<rule>-+)[ \t]*$", re.MULTILINE)


def _sections(doc: str) -> dict[str, str]:
    """Numpydoc sections of a cleaned docstring: title -> body (rule as long as the title)."""
    heads = [m for m in _SECTION.finditer(doc) if len(m["rule"]) == len(m["title"])]
    out = {}
    for m, nxt in zip(heads, heads[1:] + [None]):
        out[m["title"]] = doc[m.end():nxt.start() if nxt is not None else len(doc)]
    return out


def _documented_names(body: str) -> set[str]:
    """Names declared in a Parameters/Attributes body (``a, b : type`` lines at column 0)."""
    names = set()
    for line in body.splitlines():
        if not line.strip() or line[0].isspace():
            continue
        head = line.split(" : ", 1)[0]
        names.update(n.strip().lstrip("*") for n in head.split(","))
    return names


def _arguments(func, drop_first: bool) -> list[str]:
    params = list(inspect.signature(func).parameters.values())
    if drop_first and params:
        params = params[1:]
    return [p.name for p in params]


def _returns_none(func) -> bool:
    ann = inspect.signature(func).return_annotation
    return ann is None or ann == "None"


def _check_callable(func, label: str, drop_first: bool, problems: list[str]) -> None:
    doc = inspect.getdoc(func)
    if not doc:
        problems.append(f"{label}: no docstring")
        return
    sections = _sections(doc)
    args = _arguments(func, drop_first)
    if args:
        if "Parameters" not in sections:
            problems.append(f"{label}: no 'Parameters' section (arguments {', '.join(args)})")
        else:
            missing = [a for a in args if a not in _documented_names(sections["Parameters"])]
            if missing:
                problems.append(f"{label}: 'Parameters' does not document {', '.join(missing)}")
    if not _returns_none(func) and not ({"Returns", "Yields"} & set(sections)):
        problems.append(f"{label}: no 'Returns' (or 'Yields') section")


def _check_class(cls, label: str, problems: list[str]) -> None:
    doc = inspect.getdoc(cls) if cls.__doc__ else None
    if not doc:
        problems.append(f"{label}: no docstring")
    else:
        try:
            args = list(inspect.signature(cls).parameters)
        except (TypeError, ValueError):
            args = []
        if args:
            sections = _sections(doc)
            body = sections.get("Parameters", "") + "\n" + sections.get("Attributes", "")
            if not ({"Parameters", "Attributes"} & set(sections)):
                problems.append(f"{label}: no 'Parameters' or 'Attributes' section "
                                f"(constructor arguments {', '.join(args)})")
            else:
                missing = [a for a in args if a not in _documented_names(body)]
                if missing:
                    problems.append(f"{label}: the class docstring does not document "
                                    f"{', '.join(missing)}")
    for name, member in vars(cls).items():
        if name.startswith("_"):
            continue
        where = f"{label}.{name}"
        if isinstance(member, (property, cached_property)):
            func = member.fget if isinstance(member, property) else member.func
            _check_callable(func, where, True, problems)
        elif isinstance(member, classmethod):
            _check_callable(member.__func__, where, True, problems)
        elif isinstance(member, staticmethod):
            _check_callable(member.__func__, where, False, problems)
        elif inspect.isfunction(inspect.unwrap(member)):
            _check_callable(inspect.unwrap(member), where, True, problems)


def _public_names(module) -> list[str]:
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in vars(module) if not n.startswith("_")]
    return list(names)


def _problems(module_name: str) -> list[str]:
    module = importlib.import_module(f"rinslib.{module_name}")
    problems: list[str] = []
    for name in _public_names(module):
        obj = getattr(module, name)
        if getattr(obj, "__module__", None) != module.__name__:
            continue  # imported from its owner; checked there
        label = f"rinslib.{module_name}.{name}"
        if inspect.isclass(obj):
            _check_class(obj, label, problems)
        elif inspect.isfunction(inspect.unwrap(obj)):  # also through functools.lru_cache
            _check_callable(inspect.unwrap(obj), label, False, problems)
    return problems


def test_public_api_has_numpydoc_docstrings():
    problems = [p for m in MODULES for p in _problems(m)]
    assert not problems, (f"{len(problems)} docstring problem(s) in the public API:\n  "
                          + "\n  ".join(problems))


@pytest.mark.parametrize("doc, ok", [
    ("Summary.\n\nParameters\n----------\nx : float\n    A value (m).\n\n"
     "Returns\n-------\nfloat\n    The value (m).", True),
    ("Summary.\n\nParameters\n---\nx : float\n\nReturns\n-------\nfloat", False),
    ("Summary without sections.", False),
])
def test_the_checker_reads_numpydoc_sections(doc, ok):
    def f(x):
        return x
    f.__doc__ = doc
    problems: list[str] = []
    _check_callable(f, "f", False, problems)
    assert (not problems) == ok, problems
