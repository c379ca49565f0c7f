"""Docstrings where readers need them.

* The curated public API, the names that :mod:`rinslib` and each of its packages export
  (their ``__all__``), carries full numpydoc: every function a ``Parameters`` section naming
  every parameter and a ``Returns`` (or ``Yields``) section unless it returns None; every class
  a ``Parameters`` or ``Attributes`` section naming every constructor argument, and the same
  rules for its public methods and properties.
* Every other public function and class of every module has at least a one-line docstring.

The failure message lists every offender. :data:`PACKAGES` and :data:`MODULES` are found on
disk, so a new package or module is covered from its first commit.
"""
from __future__ import annotations

import importlib
import importlib.util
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


PACKAGES = [""] + sorted({m.rsplit(".", 1)[0] for m in MODULES if "." in m} |
                        {m for m in MODULES if "." not in m and
                         importlib.util.find_spec(f"rinslib.{m}").submodule_search_locations})
"""The packages (names relative to ``rinslib``; "" is the top level) whose ``__all__`` is the
curated public API."""


def _curated_problems(package: str) -> list[str]:
    module = importlib.import_module("rinslib" + (f".{package}" if package else ""))
    problems: list[str] = []
    for name in getattr(module, "__all__", []):
        obj = getattr(module, name)
        label = f"{module.__name__}.{name}"
        if inspect.isclass(obj):
            _check_class(obj, label, problems)
        elif inspect.isfunction(inspect.unwrap(obj)):  # also through functools.lru_cache
            _check_callable(inspect.unwrap(obj), label, False, problems)
    return problems


def _undocumented(module_name: str) -> list[str]:
    module = importlib.import_module(f"rinslib.{module_name}")
    out = []
    for name, obj in vars(module).items():
        if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
            continue
        if (inspect.isclass(obj) or inspect.isfunction(inspect.unwrap(obj))) and not obj.__doc__:
            out.append(f"{module.__name__}.{name}")
    return out


def test_curated_public_api_has_numpydoc_docstrings():
    problems = [p for m in PACKAGES for p in _curated_problems(m)]
    assert not problems, (f"{len(problems)} docstring problem(s) in the public API:\n  "
                          + "\n  ".join(problems))


def test_every_public_definition_has_a_docstring():
    missing = [p for m in MODULES for p in _undocumented(m)]
    assert not missing, "no docstring:\n  " + "\n  ".join(missing)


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
