"""Insert or update the install cell of every chapter: rinslib from the repository, if missing.

A chapter opened in Colab (the launch button of the book) has no rinslib; its first code
cell then clones the repository and installs the library from it (editable, so that it
finds ``data/`` beside the package). Where rinslib is importable (the project's ``.venv``,
Binder, nbval, the book's executor) the cell does nothing and prints nothing. The cell is
tagged ``remove-cell``: the book does not show it.

Usage: ``python tools/colab_cell.py [--repository URL] [--check] [NOTEBOOK ...]``
(default every ``notebooks/*.ipynb``; the repository default is ``repository.url`` of
``book/_config.yml``). The cell goes before the first code cell, or replaces the cell of
id ``install-rinslib`` if there is one, so running it again changes nothing. Only that
cell is written; the other cells and their outputs are kept byte for byte. ``--check``
writes nothing and exits 1 when a notebook would change.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CELL_ID = "install-rinslib"

_TEMPLATE = '''\
# Run online (Colab): install rinslib from its repository if it is missing. Does nothing where
# rinslib is installed (the project's environment, Binder).
import importlib.util
if importlib.util.find_spec("rinslib") is None:
    import os, subprocess, sys
    _src = os.path.abspath("rinslib-src")
    if not os.path.isdir(_src):
        subprocess.run(["git", "clone", "-q", "--depth", "1", "{url}", _src], check=True)
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "-e", _src], check=True)
    sys.path.insert(0, _src)'''


def repository_url(config: Path = ROOT / "book" / "_config.yml") -> str:
    """``repository.url`` of the book's configuration."""
    text = config.read_text(encoding="utf-8")
    m = re.search(r"^repository:\s*\n(?:[ \t]+.*\n)*?[ \t]+url:\s*(\S+)", text, re.M)
    if not m:
        raise ValueError(f"{config}: no repository.url")
    return m.group(1)


def cell_source(url: str) -> str:
    """The text of the install cell for the repository ``url``."""
    return _TEMPLATE.format(url=url)


def _lines(text: str) -> list[str]:
    return text.splitlines(keepends=True)


def apply(nb: dict, url: str) -> bool:
    """Insert or update the install cell in a notebook (its JSON dict); True if it changed."""
    cell = {"cell_type": "code", "execution_count": None, "id": CELL_ID,
            "metadata": {"tags": ["remove-cell"]}, "outputs": [], "source": _lines(cell_source(url))}
    cells = nb["cells"]
    for k, c in enumerate(cells):
        if c.get("id") == CELL_ID:
            new = {**c, "source": cell["source"], "metadata": {**c.get("metadata", {}),
                                                               "tags": ["remove-cell"]}}
            if "".join(c["source"]) == "".join(new["source"]) and c.get("metadata") == new["metadata"]:
                return False
            cells[k] = new
            return True
    first = next((k for k, c in enumerate(cells) if c["cell_type"] == "code"), len(cells))
    cells.insert(first, cell)
    return True


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("notebooks", nargs="*", type=Path)
    ap.add_argument("--repository", help="repository URL (default: repository.url of book/_config.yml)")
    ap.add_argument("--check", action="store_true", help="write nothing; exit 1 if a notebook would change")
    args = ap.parse_args(argv)
    url = args.repository or repository_url()
    if not re.fullmatch(r"https://\S+", url):
        print(f"error: --repository {url}: not an https URL", file=sys.stderr)
        return 2
    paths = args.notebooks or sorted((ROOT / "notebooks").glob("*.ipynb"))
    stale = []
    for path in paths:
        try:
            nb = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as e:
            print(f"error: {path}: not a readable notebook ({e})", file=sys.stderr)
            return 2
        if apply(nb, url):
            stale.append(path)
            if not args.check:
                path.write_text(json.dumps(nb, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    verb = "would change" if args.check else "updated"
    for path in stale:
        print(f"{verb}: {path}")
    return 1 if (args.check and stale) else 0


if __name__ == "__main__":
    sys.exit(main())
