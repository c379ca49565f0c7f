"""Benchmark of the envelope evaluation (:func:`rinslib.envelope.evaluate_envelope`).

Usage: ``python benchmarks/bench_envelope.py [--json] [--workers N] [--sample K]``.

The whole default envelope: the five options, their reconstruction families (each family's
seeded sample of ``--sample`` members, default that of ``evaluate_envelope``), every cyclic
start, the two presets, the six timings of ``rinslib.envelope.TIMINGS`` and the case columns
a, a-worst, a-best and b, 24 h at a 10 s output step. Figures:

* ``configs``: indicator sets computed (configuration x preset x timing x case column);
* ``seconds``: wall time (target under 600 s on 2 cores, aim about 180 s);
* ``configs_per_s``: ``configs / seconds``;
* ``cpu_s``: the process CPU time (on a shared machine the wall time is larger);
* ``members``, ``starts`` (per timing), ``member_timings`` (before identical timings are merged),
  ``workers``, ``families_s`` (building the families), ``load_average_1min`` at the end.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from concurrent.futures import ThreadPoolExecutor


def run(workers: int | None = None, sample: int | None = None, verbose: bool = False) -> dict:
    from rinslib.envelope import configurations, evaluate_envelope
    from rinslib.envelope.evaluate import DEFAULT_SAMPLE

    sample = DEFAULT_SAMPLE if sample is None else sample
    t0 = time.perf_counter()
    fams = configurations(sample=sample)
    t_fam = time.perf_counter() - t0
    workers = workers or os.cpu_count() or 1
    c0 = time.process_time()
    def tell(done, total):
        if verbose and (done == total or done % max(1, total // 20) == 0):
            print(f"{done}/{total} tasks, {time.perf_counter() - t0:.0f} s", file=sys.stderr)

    with ThreadPoolExecutor(max_workers=workers) as ex:
        env = evaluate_envelope(families=fams, executor=ex, sample=sample, progress=tell)
    cpu = time.process_time() - c0
    members = sum(len(m) for m in fams.values())
    starts = sum(s.positions for m in fams.values() for _, _, s in m)
    return {"configs": env.n_configs, "seconds": round(env.seconds, 2),
            "configs_per_s": round(env.n_configs / env.seconds, 1), "cpu_s": round(cpu, 2),
            "members": members, "starts": starts, "member_timings": members * len(env.timings),
            "workers": workers, "sample": sample, "families_s": round(t_fam, 2),
            "target_s": 600.0, "load_average_1min": round(os.getloadavg()[0], 2)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="print JSON")
    ap.add_argument("--workers", type=int, default=None, help="thread-pool workers")
    ap.add_argument("--sample", type=int, default=None, help="members per family")
    ap.add_argument("--verbose", action="store_true", help="task counts on stderr")
    args = ap.parse_args()
    out = run(args.workers, args.sample, args.verbose)
    if args.json:
        print(json.dumps(out))
    else:
        for k, v in out.items():
            print(f"{k:14s} {v}")


if __name__ == "__main__":
    main()
