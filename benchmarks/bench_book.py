"""Profile of the book and the tests: where the minutes of ``make book`` and ``make test`` go.

    python benchmarks/bench_book.py [--json] [--root DIR] [--no-chapters | --chapters 04,05]
                                    [--stored] [--no-tiers | --tiers fast,slow,nb] [--top N]
                                    [--cold] [--jobs N] [--pytest-args "..."]
                                    [--out FILE] [--records DIR]

1. **Chapters** (``make book``, a rerun in JupyterLab): every notebook of ``notebooks/`` is
   executed in memory with nbclient (kernel ``python3`` of the tree's ``.venv``, working
   directory ``notebooks/``, as the book and nbval run it; nothing is written back) and each
   cell is timed (``--stored``: the cell times recorded in the stored outputs instead, from
   their last execution, without running anything). Printed: the seconds of each chapter
   (kernel start included) and its ``--top`` slowest cells (their first source line).
   Target: every chapter within 60 s.
2. **Test tiers** (``make test-fast``, ``make test``): each tier runs as its own pytest
   process with the interpreter of the tree, exactly as the Makefile runs it:

   - ``fast``: ``pytest tests -m "not slow and not nb" -p no:nbval`` (target 90 s),
   - ``slow``: ``pytest tests -m slow``,
   - ``nb``: ``pytest notebooks --nbval`` (every chapter re-executed and compared),

   each with ``--jobs`` pytest-xdist workers (``-n N --dist loadfile``, as ``make test-fast``
   runs them; default 2 where the tree has pytest-xdist), so that ``make test`` (every tier
   in one run, target 5 min) costs about their sum.
   Printed per tier: wall and CPU seconds (collection included; CPU of the pytest process and
   everything it started, kernels included), the tests that ran, the ``--top`` slowest tests
   by wall time with their CPU seconds (the process's own plus those of the subprocesses it
   waited for: on a shared machine CPU seconds move less than wall seconds, and a test is
   called slow when it takes more than about 2 s on an idle machine), and the CPU seconds of
   the tests on each worker (on an idle machine a tier takes about the largest of them plus
   the start-up). The
   cells of the ``nb`` tier are also summed per chapter (``per_chapter``), the chapter profile
   as nbval sees it. ``--cold`` gives each tier an empty numba cache, so that the kernels
   compile as on a fresh clone (they are cached on disk after the first run). On a tree
   without markers (``--root`` pointing at older code) ``fast``
   is every unit test and ``slow`` is empty.

The machine is shared: the load average (1 min) is printed before and after each part, and
the wall times of a loaded machine are upper bounds. Compare two trees run side by side at
the same time, and read the CPU seconds beside the wall seconds.

The module is also the pytest plugin that times the tests (``-p bench_book``, loaded from
this directory by the tier runs); as a plugin it writes its records to the file named by
``BENCH_BOOK_RECORDS``.
"""
from __future__ import annotations

import argparse
import json
import os
import resource
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
RECORDS_ENV = "BENCH_BOOK_RECORDS"

TIERS = {
    "fast": ["tests", "-m", "not slow and not nb", "-p", "no:nbval"],
    "slow": ["tests", "-m", "slow"],
    "nb": ["notebooks", "--nbval", "--nbval-sanitize-with", "tests/nbval_sanitize.cfg"],
}


# ----------------------------------------------------------------------------------------
# The pytest plugin (loaded in the tier runs with -p bench_book)


def _cpu_s():
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def _timed_phase(item):
    """Measure the CPU seconds of one phase into the item's user properties."""
    start = _cpu_s()
    yield
    item.user_properties.append(("bench_cpu_s", _cpu_s() - start))
    item.user_properties.append(("bench_worker", os.environ.get("PYTEST_XDIST_WORKER", "")))


def _hook(fn):
    import pytest

    return pytest.hookimpl(hookwrapper=True)(fn)


if os.environ.get(RECORDS_ENV):
    _RECORDS: dict[str, dict] = {}

    @_hook
    def pytest_runtest_setup(item):
        yield from _timed_phase(item)

    @_hook
    def pytest_runtest_call(item):
        yield from _timed_phase(item)

    @_hook
    def pytest_runtest_teardown(item):
        yield from _timed_phase(item)

    def pytest_runtest_logreport(report):
        rec = _RECORDS.setdefault(report.nodeid, {"wall_s": 0.0, "cpu_s": 0.0,
                                                  "outcome": "passed"})
        rec["wall_s"] += report.duration
        # user_properties accumulate over the phases: the last one is this phase's
        cpu = [v for k, v in report.user_properties if k == "bench_cpu_s"]
        if cpu:
            rec["cpu_s"] += cpu[-1]
        workers = [v for k, v in report.user_properties if k == "bench_worker"]
        if workers:
            rec["worker"] = workers[-1]
        if report.outcome != "passed" and not (report.when != "call" and report.skipped):
            rec["outcome"] = report.outcome
        elif report.skipped:
            rec["outcome"] = "skipped"

    def pytest_sessionfinish(session):
        if hasattr(session.config, "workerinput"):
            return  # an xdist worker: the controller writes the records
        Path(os.environ[RECORDS_ENV]).write_text(json.dumps(_RECORDS))


# ----------------------------------------------------------------------------------------
# The benchmark


def _load():
    return round(os.getloadavg()[0], 2)


def _python(root: Path) -> str:
    venv = root / ".venv" / "bin" / "python"
    return str(venv) if venv.exists() else sys.executable


def _first_line(source: str) -> str:
    for line in source.splitlines():
        if line.strip() and not line.lstrip().startswith("#"):
            return line.strip()[:80]
    return source.strip().splitlines()[0][:80] if source.strip() else ""


def _chapter_of(nodeid: str) -> str:
    return Path(nodeid.split("::")[0]).name.split("_")[0]


def run_tier(root: Path, tier: str, top: int, extra: list[str],
             records_dir: Path | None = None, cold: bool = False) -> dict:
    """One tier as its own pytest process in ``root``: wall time, counts, slowest tests."""
    with tempfile.TemporaryDirectory() as tmp:
        records = Path(tmp) / "records.json"
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(
            [str(HERE)] + [p for p in [os.environ.get("PYTHONPATH")] if p]))
        env[RECORDS_ENV] = str(records)
        if cold:  # an empty numba cache: the kernels compile as on a fresh clone
            env["NUMBA_CACHE_DIR"] = str(Path(tmp) / "numba")
        cmd = [_python(root), "-m", "pytest", *TIERS[tier], "-q", "-p", "no:cacheprovider",
               "-p", "bench_book", *extra]
        load_before = _load()
        cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, cwd=root, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime)
        recs = json.loads(records.read_text()) if records.exists() else {}
    if records_dir is not None:
        records_dir.mkdir(parents=True, exist_ok=True)
        (records_dir / f"{tier}.json").write_text(json.dumps(recs, indent=0))
        (records_dir / f"{tier}.log").write_text(proc.stdout + proc.stderr)
    tail = [line for line in proc.stdout.splitlines() if line.strip()][-1:] or [""]
    outcomes: dict[str, int] = {}
    for rec in recs.values():
        outcomes[rec["outcome"]] = outcomes.get(rec["outcome"], 0) + 1
    slowest = sorted(recs.items(), key=lambda kv: -kv[1]["wall_s"])[:top]
    out = {
        "command": "python -m pytest " + " ".join(shlex.quote(a) for a in TIERS[tier] + extra),
        "wall_s": round(wall, 1),
        "cpu_s": round(cpu, 1),
        "tests_s": round(sum(r["wall_s"] for r in recs.values()), 1),
        "tests": len(recs),
        "outcomes": outcomes,
        "exit_code": proc.returncode,
        "summary": tail[0],
        "load_before": load_before,
        "load_after": _load(),
        "slowest": [{"test": k, "wall_s": round(v["wall_s"], 2), "cpu_s": round(v["cpu_s"], 2)}
                    for k, v in slowest],
    }
    by_worker: dict[str, float] = {}
    for rec in recs.values():
        by_worker[rec.get("worker") or "main"] = by_worker.get(rec.get("worker") or "main",
                                                               0.0) + rec["cpu_s"]
    out["tests_cpu_s_by_worker"] = {k: round(v, 1) for k, v in sorted(by_worker.items())}
    if tier == "nb":
        per: dict[str, float] = {}
        for k, v in recs.items():
            per[_chapter_of(k)] = per.get(_chapter_of(k), 0.0) + v["wall_s"]
        out["per_chapter"] = {k: round(per[k], 1) for k in sorted(per)}
    if proc.returncode not in (0, 1, 5):
        out["stderr_tail"] = proc.stderr[-2000:]
    return out


_CHAPTER_SCRIPT = r"""
import json, sys, time
import nbformat
from nbclient import NotebookClient
path, timeout = sys.argv[1], float(sys.argv[2])
nb = nbformat.read(path, as_version=4)
client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                        resources={"metadata": {"path": str(__import__("pathlib").Path(path).parent)}})
cells = []
t0 = time.perf_counter()
with client.setup_kernel():
    started = time.perf_counter() - t0
    for index, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        c0 = time.perf_counter()
        client.execute_cell(cell, index)
        cells.append([index, time.perf_counter() - c0, cell.source])
total = time.perf_counter() - t0
print(json.dumps({"total_s": total, "kernel_start_s": started, "cells": cells}))
"""


def run_chapter(root: Path, notebook: Path, top: int, timeout: float) -> dict:
    """Execute one chapter in memory (nothing written) and time its cells."""
    load_before = _load()
    t0 = time.perf_counter()
    proc = subprocess.run([_python(root), "-c", _CHAPTER_SCRIPT, str(notebook), str(timeout)],
                          cwd=notebook.parent, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        return {"wall_s": round(wall, 1), "error": proc.stderr.strip().splitlines()[-1:],
                "load_before": load_before, "load_after": _load()}
    res = json.loads(proc.stdout.strip().splitlines()[-1])
    cells = sorted(res["cells"], key=lambda c: -c[1])[:top]
    return {
        "wall_s": round(wall, 1),
        "execute_s": round(res["total_s"], 1),
        "cells": len(res["cells"]),
        "slowest_cells": [{"cell": i, "s": round(s, 1), "source": _first_line(src)}
                          for i, s, src in cells],
        "load_before": load_before,
        "load_after": _load(),
    }


def stored_chapter(notebook: Path, top: int) -> dict:
    """The cell times of a chapter's stored outputs (its last execution, any machine)."""
    from datetime import datetime

    def when(text):
        return datetime.fromisoformat(text.replace("Z", "+00:00"))

    nb = json.loads(notebook.read_text(encoding="utf-8"))
    cells = []
    for index, cell in enumerate(nb["cells"]):
        run = cell.get("metadata", {}).get("execution", {})
        if cell["cell_type"] == "code" and {"iopub.execute_input",
                                            "shell.execute_reply"} <= run.keys():
            seconds = (when(run["shell.execute_reply"])
                       - when(run["iopub.execute_input"])).total_seconds()
            cells.append([index, seconds, "".join(cell["source"])])
    top_cells = sorted(cells, key=lambda c: -c[1])[:top]
    return {"execute_s": round(sum(c[1] for c in cells), 1), "cells": len(cells),
            "slowest_cells": [{"cell": i, "s": round(s, 1), "source": _first_line(src)}
                              for i, s, src in top_cells]}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--json", action="store_true", help="print one JSON object")
    ap.add_argument("--root", type=Path, default=HERE.parent,
                    help="the repository to profile (default: this one)")
    ap.add_argument("--chapters", default="all",
                    help="comma-separated chapter prefixes (04,05), or 'all'")
    ap.add_argument("--no-chapters", action="store_true", help="skip the chapters")
    ap.add_argument("--stored", action="store_true",
                    help="read the chapters' cell times from their stored outputs instead of "
                         "executing them (the machine and load of their last execution)")
    ap.add_argument("--tiers", default="fast,slow,nb",
                    help="comma-separated test tiers among fast,slow,nb")
    ap.add_argument("--no-tiers", action="store_true", help="skip the test tiers")
    ap.add_argument("--top", type=int, default=3, help="slowest cells/tests listed (3)")
    ap.add_argument("--cold", action="store_true",
                    help="tiers with an empty numba cache (NUMBA_CACHE_DIR), as on a fresh clone")
    ap.add_argument("--jobs", type=int,
                    help="pytest-xdist workers of every tier (-n N --dist loadfile, as make "
                         "test-fast JOBS=N); default 2 where the tree has pytest-xdist, else 1")
    ap.add_argument("--pytest-args", default="", help="extra arguments of every tier run")
    ap.add_argument("--timeout", type=float, default=3600.0, help="per-cell timeout, s")
    ap.add_argument("--out", type=Path, help="also write the JSON to this file")
    ap.add_argument("--records", type=Path,
                    help="write every test's wall and CPU seconds to DIR/<tier>.json")
    args = ap.parse_args(argv)

    root = args.root.resolve()
    if not (root / "notebooks").is_dir() or not (root / "tests").is_dir():
        print(f"bench_book: --root {args.root}: not a rinslib tree (no notebooks/, tests/)",
              file=sys.stderr)
        return 2
    tiers = [] if args.no_tiers else [t for t in args.tiers.split(",") if t]
    for t in tiers:
        if t not in TIERS:
            print(f"bench_book: --tiers: unknown tier {t!r} (fast, slow, nb)", file=sys.stderr)
            return 2
    result: dict = {"root": str(root), "cpus": os.cpu_count(), "load_start": _load(),
                    "commit": subprocess.run(["git", "-C", str(root), "rev-parse", "--short",
                                              "HEAD"], capture_output=True,
                                             text=True).stdout.strip()}
    if not args.no_chapters:
        books = sorted((root / "notebooks").glob("*.ipynb"))
        if args.chapters != "all":
            wanted = [c.strip() for c in args.chapters.split(",") if c.strip()]
            books = [b for b in books if any(b.name.startswith(w) for w in wanted)]
            if not books:
                print(f"bench_book: --chapters {args.chapters}: no notebook matches",
                      file=sys.stderr)
                return 2
        result["chapters"] = {}
        for nb in books:
            key = nb.name.split("_")[0]
            if args.stored:
                c = result["chapters"][key] = stored_chapter(nb, args.top)
            else:
                c = result["chapters"][key] = run_chapter(root, nb, args.top, args.timeout)
            if not args.json:
                print(f"chapter {nb.stem}: {c.get('execute_s', c.get('wall_s'))} s"
                      + (f" (load {c['load_before']})" if "load_before" in c else " (stored)"))
                for cell in c.get("slowest_cells", []):
                    print(f"    cell {cell['cell']:3d} {cell['s']:7.1f} s  {cell['source']}")
        result["chapters_source"] = "stored outputs" if args.stored else "executed (nbclient)"
        result["chapters_total_s"] = round(sum(c.get("wall_s", c.get("execute_s", 0.0))
                                               for c in result["chapters"].values()), 1)
    if tiers:
        jobs = args.jobs
        if jobs is None:
            probe = subprocess.run([_python(root), "-c", "import xdist"], capture_output=True)
            jobs = 2 if probe.returncode == 0 else 1
        extra = (["-n", str(jobs), "--dist", "loadfile"] if jobs > 1 else []) \
            + shlex.split(args.pytest_args)
        result["jobs"] = jobs
        result["tiers"] = {}
        result["numba_cache"] = "empty (fresh clone)" if args.cold else "as found"
        for t in tiers:
            result["tiers"][t] = r = run_tier(root, t, max(args.top, 10), extra,
                                                 args.records, args.cold)
            if not args.json:
                print(f"tier {t}: {r['wall_s']} s wall, {r['cpu_s']} s cpu, {r['tests']} tests ({r['summary']}; "
                      f"load {r['load_before']} -> {r['load_after']})")
                for s in r["slowest"]:
                    print(f"    {s['wall_s']:7.2f} s wall {s['cpu_s']:7.2f} s cpu  {s['test']}")
                if "per_chapter" in r:
                    print("    per chapter:", r["per_chapter"])
        result["tiers_total_s"] = round(sum(r["wall_s"] for r in result["tiers"].values()), 1)
    result["load_end"] = _load()
    text = json.dumps(result, indent=1)
    if args.out:
        args.out.write_text(text + "\n")
    if args.json:
        print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
