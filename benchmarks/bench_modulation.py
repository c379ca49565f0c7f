"""Benchmark: derive every modulation closed form with sympy, lambdify, and evaluate all five
catalogue schemes (attitude residual metrics for drift / scale / install, velocity metrics).

Usage: ``python benchmarks/bench_modulation.py [--json] [--repeat N]``. Target: derivation +
evaluation of all five schemes < 30 s on the project machine.
"""
from __future__ import annotations

import argparse
import json
import time

import numpy as np


def run(repeat: int = 3) -> dict:
    t0 = time.perf_counter()
    from rinslib import closed_forms as cf  # (import time counted)
    from rinslib.catalogue import OPTIONS, get_scheme
    from rinslib.modulation import scheme_metrics
    from rinslib.velocity import SOURCES, velocity_metrics
    t_import = time.perf_counter() - t0

    cf.derive.cache_clear()
    cf.numeric_forms.cache_clear()
    t0 = time.perf_counter()
    cf.derive()
    t_derive = time.perf_counter() - t0
    t0 = time.perf_counter()
    cf.numeric_forms()
    t_lambdify = time.perf_counter() - t0

    schemes = [get_scheme(n) for n in OPTIONS]
    evals = []
    for _ in range(max(1, repeat)):
        t0 = time.perf_counter()
        for s in schemes:
            scheme_metrics(s)
            velocity_metrics(s, sources=SOURCES)
        evals.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    p = schemes[-1].gimbal_path()
    n_moves = 100_000
    k = np.arange(n_moves) % p.positions
    cf.move_contributions(p.alpha[k], p.beta[k], p.axis[k], p.delta[k])
    t_batch = time.perf_counter() - t0
    total = t_import + t_derive + t_lambdify + evals[0]
    return {
        "import_s": round(t_import, 3), "derive_s": round(t_derive, 3),
        "lambdify_s": round(t_lambdify, 3), "evaluate_five_schemes_s": round(min(evals), 4),
        "evaluate_first_s": round(evals[0], 4),
        "move_contributions_per_s": round(n_moves / t_batch),
        "total_s": round(total, 3), "target_s": 30.0, "meets_target": total < 30.0,
        "schemes": [f"{s.name} ({s.status}, {s.positions})" for s in schemes],
    }


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    r = run(a.repeat)
    if a.json:
        print(json.dumps(r, indent=2))
    else:
        print(f"derive {r['derive_s']:.2f} s, lambdify {r['lambdify_s']:.2f} s, evaluate five "
              f"schemes {r['evaluate_five_schemes_s']:.3f} s (first {r['evaluate_first_s']:.3f} s), "
              f"total incl. import {r['total_s']:.2f} s (target < 30 s: "
              f"{'met' if r['meets_target'] else 'NOT met'}); move_contributions "
              f"{r['move_contributions_per_s']:.3g} moves/s")
