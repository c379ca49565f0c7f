"""Benchmark of the emulated one-run-per-scheme experiments (``rinslib.experiment.rankings``).

Usage: ``python benchmarks/bench_experiment.py [--json] [--experiments N] [--workers W]``.

Emulates ``N`` experiments (default 2000) of the ``lab`` preset in both variants
(``reconstructed``: Options 1-5; ``null``: Option 1 five times), each experiment five
runs of 24 h (15-minute alignment, turn-on biases, bias instability and noise sampled
exactly on the 10 s grid of the linear model). Prints:

* ``experiments``: experiments per variant; ``experiments_total``: both variants;
  ``runs``: 24 h runs in total (5 per experiment);
* ``seconds``: wall time of the sampling (after the unit responses and the kernel's
  compilation, reported apart as ``setup_s``), ``cpu_s`` its process CPU time;
* ``experiments_per_s``: ``experiments_total / seconds``; target: thousands of experiments
  in under a minute on two cores;
* ``claim`` and ``null_claim``: the probability that Option 5 is lowest in longitude, east
  and north velocity and yaw (reconstructed, null), as a sanity check of the run.
"""
from __future__ import annotations

import argparse
import json
import time
from concurrent.futures import ThreadPoolExecutor


def run(experiments: int = 2000, workers: int | None = None) -> dict:
    from rinslib.experiment import rankings

    t0 = time.perf_counter()
    rankings("lab", experiments=1, seed=0)                 # responses, kernel compile, caches
    setup = time.perf_counter() - t0
    executor = None if workers is None else ThreadPoolExecutor(max_workers=workers)
    c0 = time.process_time()
    r = rankings("lab", experiments=experiments, seed=0, executor=executor)
    cpu = time.process_time() - c0
    if executor is not None:
        executor.shutdown()
    total = 2 * experiments
    return {"experiments": experiments, "experiments_total": total, "runs": 5 * total,
            "seconds": round(r.seconds, 3), "cpu_s": round(cpu, 3),
            "setup_s": round(setup, 3),
            "experiments_per_s": round(total / r.seconds, 1),
            "workers": workers or "one per core",
            "claim": round(r.claim["reconstructed"], 4), "null_claim": round(r.claim["null"], 4)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true", help="print JSON")
    ap.add_argument("--experiments", type=int, default=2000,
                    help="experiments per variant, default 2000")
    ap.add_argument("--workers", type=int, default=None,
                    help="threads (default one per core)")
    args = ap.parse_args(argv)
    res = run(args.experiments, args.workers)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        for k, v in res.items():
            print(f"{k:20s} {v}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
