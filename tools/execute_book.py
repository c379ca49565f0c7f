"""Execute the book's chapters into its execution cache, several at a time.

    python tools/execute_book.py [BOOK_DIR]

``jupyter-book build`` (``execute_notebooks: cache`` in ``book/_config.yml``) executes every
chapter whose code has no cached execution, one after the other. This script fills the same
cache (``BOOK_DIR/_build/.jupyter_cache``, jupyter-cache's project) first with one kernel per
CPU (jupyter-cache's ``local-parallel`` executor: each chapter runs in its own directory,
exactly as the build would run it), so that the build that follows only renders. The
chapters are queued longest first (by the cell times recorded in their stored outputs), so
that the longest does not start last. A chapter whose code is already cached is not run
again. A chapter that fails is reported by name and the script exits with status 1; the build
would then run it again and show its traceback.
"""
from __future__ import annotations

import datetime
import json
import sys
from pathlib import Path


def _chapters(book: Path) -> list:
    """The notebooks of the book's table of contents (``file:`` entries with an .ipynb)."""
    found = []
    for line in (book / "_toc.yml").read_text().splitlines():
        entry = line.strip().removeprefix("- ").strip()
        if entry.startswith("file:"):
            path = book / (entry.split(":", 1)[1].strip() + ".ipynb")
            if path.exists():
                found.append(path.absolute())
    return found


def _stored_seconds(notebook: Path) -> float:
    """The seconds of the notebook's last execution, from its cells' timing metadata."""
    total = 0.0
    for cell in json.loads(notebook.read_text()).get("cells", []):
        run = cell.get("metadata", {}).get("execution", {})
        if {"iopub.execute_input", "shell.execute_reply"} <= run.keys():
            start, end = (datetime.datetime.fromisoformat(run[k].replace("Z", "+00:00"))
                          for k in ("iopub.execute_input", "shell.execute_reply"))
            total += (end - start).total_seconds()
    return total


def main(argv=None) -> int:
    args = sys.argv[1:] if argv is None else argv
    book = Path(args[0] if args else "book")
    from jupyter_cache import get_cache
    from jupyter_cache.executors import load_executor

    cache = get_cache(str(book / "_build" / ".jupyter_cache"))
    for notebook in sorted(_chapters(book), key=_stored_seconds, reverse=True):
        cache.add_nb_to_project(str(notebook))
    result = load_executor("local-parallel", cache).run_and_cache(timeout=3600,
                                                                  allow_errors=False)
    failed = sorted(set(result.excepted) | set(result.errored))
    print(f"executed {len(result.succeeded)} chapters into {book}/_build/.jupyter_cache"
          + (f"; failed: {', '.join(Path(p).name for p in failed)}" if failed else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
