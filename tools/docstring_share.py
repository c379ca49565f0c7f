"""Share of docstring lines in the library, per package and in total.

A docstring line is a source line spanned by a module, class or function docstring or by an
attribute docstring (a string statement right after an assignment); the share is those lines
over all lines of the files (blank and comment lines included). Usage::

    python tools/docstring_share.py [ROOT] [--json]

``ROOT`` is the package directory (default ``rinslib`` beside this script's parent).
"""
from __future__ import annotations

import argparse
import ast
import json
from pathlib import Path


def _is_string(node: ast.AST) -> bool:
    return (isinstance(node, ast.Expr) and isinstance(node.value, ast.Constant)
            and isinstance(node.value.value, str))


def docstring_lines(source: str) -> int:
    """Number of lines spanned by the docstrings of one module's source."""
    tree = ast.parse(source)
    lines: set[int] = set()
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if not isinstance(body, list):
            continue
        for i, stmt in enumerate(body):
            own = i == 0 and isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef,
                                                 ast.AsyncFunctionDef))
            after_assign = i > 0 and isinstance(body[i - 1], (ast.Assign, ast.AnnAssign))
            if _is_string(stmt) and (own or after_assign):
                lines.update(range(stmt.lineno, stmt.end_lineno + 1))
    return len(lines)


def group_of(path: Path, root: Path) -> str:
    """The package of a file (``design/``), or ``(top level)`` for a module of ``root``."""
    rel = path.relative_to(root)
    return f"{rel.parts[0]}/" if len(rel.parts) > 1 else "(top level)"


def shares(root: Path) -> dict[str, tuple[int, int]]:
    """Group -> (docstring lines, all lines), with the key ``total`` for the whole package."""
    out: dict[str, list[int]] = {}
    for path in sorted(root.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        counts = (docstring_lines(text), len(text.splitlines()))
        for key in (group_of(path, root), "total"):
            acc = out.setdefault(key, [0, 0])
            acc[0] += counts[0]
            acc[1] += counts[1]
    return {k: (d, n) for k, (d, n) in out.items()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root", nargs="?", type=Path,
                        default=Path(__file__).resolve().parents[1] / "rinslib")
    parser.add_argument("--json", action="store_true", help="one JSON object")
    args = parser.parse_args(argv)
    table = shares(args.root)
    if args.json:
        print(json.dumps({k: {"docstring": d, "lines": n, "share": round(d / n, 4)}
                          for k, (d, n) in table.items()}, indent=1))
        return 0
    print(f"{'package':<16}{'docstring':>10}{'lines':>8}{'share':>8}")
    for key in sorted(table, key=lambda k: (k == "total", k)):
        d, n = table[key]
        print(f"{key:<16}{d:>10}{n:>8}{d / n:>8.1%}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
