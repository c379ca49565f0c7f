"""The package's layout descriptions, generated from the modules' own docstrings.

Two descriptions of the layout are generated, never edited by hand: the ``Modules`` section of
the ``rinslib/__init__.py`` docstring and the ``rinslib`` table of CONTRIBUTING.md (between
its ``layout:begin`` and ``layout:end`` markers). Each entry is the first sentence of the
module's or package's docstring; modules are listed base first (a module after every module it
imports, ties alphabetical). Usage::

    python tools/layout.py            # rewrite both descriptions in place
    python tools/layout.py --check    # exit 1 (and say which) if either is out of date

``tests/test_architecture.py`` runs the check.
"""
from __future__ import annotations

import argparse
import ast
import re
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "rinslib"
INIT = PKG / "__init__.py"
CONTRIBUTING = ROOT / "CONTRIBUTING.md"
BEGIN, END = "<!-- layout:begin (python tools/layout.py) -->", "<!-- layout:end -->"
WIDTH, NAME_COLUMN = 96, 13


def units() -> dict[str, Path]:
    """Public top-level modules and packages of rinslib: name -> the file holding the docstring."""
    out = {}
    for path in sorted(PKG.iterdir()):
        if path.name.startswith(("_", ".")):
            continue
        if path.is_dir() and (path / "__init__.py").is_file():
            out[path.name] = path / "__init__.py"
        elif path.suffix == ".py":
            out[path.stem] = path
    return out


def summary(path: Path) -> str:
    """First sentence of a module's docstring (its first paragraph up to the first full stop)."""
    doc = ast.get_docstring(ast.parse(path.read_text(encoding="utf-8"))) or ""
    para = " ".join(doc.strip().split("\n\n")[0].split())
    m = re.search(r"\.(\s|$)", para)
    return para[: m.start() + 1] if m else para


def _imports(name: str, path: Path, names: set[str]) -> set[str]:
    """The other top-level units that ``name`` (a module, or every file of a package) imports."""
    files = sorted(path.parent.rglob("*.py")) if path.name == "__init__.py" else [path]
    deps = set()
    for f in files:
        rel = f.relative_to(PKG).with_suffix("").parts
        for node in ast.walk(ast.parse(f.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom):
                if node.level:
                    base = list(rel[:-1] if f.name != "__init__.py" else rel[:-1])
                    base = base[: len(base) - (node.level - 1)] if node.level > 1 else base
                    target = base + (node.module.split(".") if node.module else [])
                    heads = [target[0]] if target else [a.name for a in node.names]
                elif (node.module or "").startswith("rinslib."):
                    heads = [node.module.split(".")[1]]
                elif node.module == "rinslib":
                    heads = [a.name for a in node.names]
                else:
                    heads = []
            elif isinstance(node, ast.Import):
                heads = [a.name.split(".")[1] for a in node.names
                         if a.name.startswith("rinslib.")]
            else:
                continue
            deps.update(h for h in heads if h in names and h != name)
    return deps


def ordered() -> list[tuple[str, str, bool]]:
    """(name, summary, is a package), base first: each after what it imports, ties alphabetical
    (a circle between packages is broken at its alphabetically first member)."""
    found = units()
    deps = {n: _imports(n, p, set(found)) for n, p in found.items()}
    done: list[str] = []
    left = set(found)
    while left:
        ready = sorted(n for n in left if not (deps[n] & left))
        pick = ready[0] if ready else min(left, key=lambda n: (len(deps[n] & left), n))
        done.append(pick)
        left.remove(pick)
    return [(n, summary(found[n]), found[n].name == "__init__.py") for n in done]


def init_section() -> str:
    """The body of the ``Modules`` section of the package docstring."""
    lines = ["Generated from each module's docstring by ``python tools/layout.py``; base modules",
             "first (each after the modules it imports).", ""]
    for name, text, is_pkg in ordered():
        text = f"{text[:-1]} (package)." if is_pkg and text.endswith(".") else text
        wrapped = textwrap.wrap(text, WIDTH - NAME_COLUMN, break_on_hyphens=False) or ["-"]
        lines.append(f"{name:<{NAME_COLUMN - 1}} {wrapped[0]}".rstrip())
        lines += [" " * NAME_COLUMN + w for w in wrapped[1:]]
    return "\n".join(lines) + "\n"


def _markdown(text: str) -> str:
    """reST inline markup as Markdown: ``x`` and :role:`x` become `x`."""
    text = re.sub(r":\w+:`~?([^`]+)`", r"`\1`", text)
    return text.replace("``", "`").replace("|", "/")


def contributing_table() -> str:
    """The generated table of CONTRIBUTING.md, markers included."""
    rows = ["| module or package | what it holds (the first sentence of its docstring) |",
            "|---|---|"]
    for name, text, is_pkg in ordered():
        where = f"`rinslib/{name}/`" if is_pkg else f"`rinslib/{name}.py`"
        rows.append(f"| {where} | {_markdown(text)} |")
    return "\n".join([BEGIN, *rows, END])


_INIT_RE = re.compile(r"(\nModules\n-------\n)(.*?)(\"\"\")", re.S)
_TABLE_RE = re.compile(re.escape(BEGIN) + r".*?" + re.escape(END), re.S)


def rendered() -> dict[Path, str]:
    """The two files as they should be."""
    init = INIT.read_text(encoding="utf-8")
    if not _INIT_RE.search(init):
        raise SystemExit(f"{INIT}: no 'Modules' section before the end of the docstring")
    contributing = CONTRIBUTING.read_text(encoding="utf-8")
    if not _TABLE_RE.search(contributing):
        raise SystemExit(f"{CONTRIBUTING}: no {BEGIN} ... {END} block")
    return {INIT: _INIT_RE.sub(lambda m: m[1] + init_section() + m[3], init, count=1),
            CONTRIBUTING: _TABLE_RE.sub(lambda m: contributing_table(), contributing, count=1)}


def stale() -> list[Path]:
    """The files whose layout description differs from the generated one."""
    return [p for p, text in rendered().items() if p.read_text(encoding="utf-8") != text]


def main(argv: list[str] | None = None) -> int:
    """Rewrite the descriptions, or with ``--check`` report the stale ones (exit 1)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="only check, exit 1 if out of date")
    args = ap.parse_args(argv)
    if args.check:
        bad = stale()
        for p in bad:
            print(f"{p.relative_to(ROOT)}: layout description out of date; run "
                  "python tools/layout.py", file=sys.stderr)
        return 1 if bad else 0
    for p, text in rendered().items():
        if p.read_text(encoding="utf-8") != text:
            p.write_text(text, encoding="utf-8")
            print(f"rewrote {p.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
