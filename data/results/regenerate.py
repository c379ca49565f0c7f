"""Regenerate the command line's result files in this folder, with their digests.

    .venv/bin/python data/results/regenerate.py        (about 2 minutes on 2 cores)
    .venv/bin/python data/results/regenerate.py --out-dir /tmp/r --skip simulate

For each catalogue option it runs, through the command line a user would type (in
process): ``simulate`` (the paper-scale Monte Carlo: 50 runs x 24 h x 100 Hz, metric
max |x|), ``covariance`` (the linear model's exact statistics), ``residuals`` (drift,
scale, install) and ``velocity``, all with the assumed default sensor errors and turntable
timing (10 deg/s, 10 deg/s^2, 60 s dwell; see book chapter "Navigation simulation"). Each
JSON is written as ``<command>_<option>[_<error>].json``. These are the studies
``simulate_option1``, ``covariance_option1``, ... of :mod:`rinslib.store`: without
``--out-dir`` this script recomputes them through the store (``make results`` does the same
for the stale ones only), which records in ``provenance.json`` each file's exact command,
digest, git commit, date and package versions. The book does not read these files: it
recomputes everything on every build. They are here so that a user can compare numbers
without running anything, and diff them across versions.

``--out-dir DIR`` writes the files to ``DIR`` instead (no digests), ``--skip COMMAND``
(repeatable) leaves a command out: together they check that a change of the code leaves
the stored results unchanged (e.g. ``diff`` against this folder) without the paper-scale
simulation.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
COMMANDS = ("simulate", "covariance", "velocity", "residuals")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="regenerate data/results")
    parser.add_argument("--out-dir", type=Path,
                        help="write a scratch copy to this folder (default: data/results, "
                             "through the store, with digests)")
    parser.add_argument("--skip", action="append", default=[], choices=COMMANDS,
                        help="leave this command out (repeatable)")
    opts = parser.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    from rinslib import store

    names = [n for n, s in store.REGISTRY.items() if s.producer == "rinslib.store:cli_json"
             and n.split("_")[0] not in opts.skip]
    if opts.out_dir is None:
        return store.main(["--all", *(w for n in names for w in ("--only", n))])
    opts.out_dir.mkdir(parents=True, exist_ok=True)
    for name in names:
        print(store.REGISTRY[name].command, flush=True)
        for path, obj in store.DEFAULT.compute(name).items():
            (opts.out_dir / Path(path).name).write_text(store.serialize(path, obj),
                                                         encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
