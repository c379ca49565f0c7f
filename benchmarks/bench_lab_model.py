"""Benchmark of the laboratory sensor model: the linear model with the Gauss-Markov states
against the nonlinear Monte Carlo, with enough runs that the sampling error is well below
2 %, and the cost of the Gauss-Markov covariance.

Usage: ``python benchmarks/bench_lab_model.py [--json] [--runs N] [--hours H]
[--scheme S] [--imu-rate HZ] [--case a|b] [--imu lab] [--seed N]``.

* ``std_ratio``: per indicator, at three times (a third, two thirds and the end of the
  run), the standard deviation over the Monte Carlo runs divided by the linear model's
  (``rinslib.errormodel.error_statistics``); ``max_std_dev_pct`` the largest |ratio - 1|
  in %, ``se_std_pct`` the sampling standard error of one ratio (``100 / sqrt(2 (N - 1))``;
  target: ``max_std_dev_pct`` < 2 with ``se_std_pct`` well below 2).
* ``mean_dev_pct``: the largest |MC mean - linear mean| in % of the linear standard
  deviation (its sampling standard error is ``100 / sqrt(N)`` %).
* ``mc_s``, ``linear_s``: wall times of the Monte Carlo and of the linear statistics.
* ``markov_24h_s``: the Gauss-Markov covariance of the ``lab`` preset over 24 h (10 s
  outputs) for each option.
"""
from __future__ import annotations

import argparse
import json
import math
import time

import numpy as np


def run(runs: int = 16384, hours: float = 1.0, scheme: str = "option5", imu_rate: float = 50.0,
        case: str = "a", imu: str = "lab", seed: int = 0) -> dict:
    from rinslib import errormodel as em
    from rinslib import get_scheme
    from rinslib.catalogue import OPTIONS
    from rinslib.montecarlo import SimConfig, run_monte_carlo
    from rinslib.sensors import SensorErrors
    from rinslib.units import INDICATOR_NAMES

    errors = SensorErrors.from_json(imu)
    s = get_scheme(scheme)
    cfg = SimConfig(s, hours=hours, imu_rate=imu_rate)
    t0 = time.perf_counter()
    mc = run_monte_carlo(cfg, errors, runs=runs, seed=seed, case=case, force=True)
    mc_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    resp = em.unit_responses(s, hours=hours, times=np.r_[0.0, cfg.times])
    st = em.error_statistics(resp, errors, case)
    lin_s = time.perf_counter() - t0
    n = len(cfg.times)
    idx = (n // 3, 2 * n // 3, n - 1)
    ratio, mdev = {}, 0.0
    for j in idx:
        sd = mc.outputs[:, j].std(axis=0, ddof=1)
        m = mc.outputs[:, j].mean(axis=0)
        ratio[f"{cfg.times[j]:g}s"] = dict(zip(INDICATOR_NAMES, (sd / st.std[j + 1]).tolist()))
        mdev = max(mdev, float(np.max(np.abs(m - st.mean[j + 1]) / st.std[j + 1])))
    dev = max(abs(r - 1) for rec in ratio.values() for r in rec.values())
    mk = {}
    for o in OPTIONS:
        r24 = em.unit_responses(get_scheme(o), hours=24.0, keep_states=False)
        t0 = time.perf_counter()
        em.markov_covariance(r24, *em.markov_terms(SensorErrors.from_preset("lab")))
        mk[o] = time.perf_counter() - t0
    return {"scheme": scheme, "hours": hours, "imu_rate": imu_rate, "case": case, "imu": imu,
            "seed": seed, "runs": runs, "std_ratio": ratio, "max_std_dev_pct": 100 * dev,
            "se_std_pct": 100 / math.sqrt(2 * (runs - 1)), "mean_dev_pct": 100 * mdev,
            "se_mean_pct": 100 / math.sqrt(runs), "mc_s": mc_s, "linear_s": lin_s,
            "markov_24h_s": mk}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--json", action="store_true")
    p.add_argument("--runs", type=int, default=16384)
    p.add_argument("--hours", type=float, default=1.0)
    p.add_argument("--scheme", default="option5")
    p.add_argument("--imu-rate", dest="imu_rate", type=float, default=50.0)
    p.add_argument("--case", choices=("a", "b"), default="a")
    p.add_argument("--imu", default="lab")
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    res = run(a.runs, a.hours, a.scheme, a.imu_rate, a.case, a.imu, a.seed)
    if a.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"{res['runs']} runs of {res['scheme']}, {res['hours']:g} h at "
              f"{res['imu_rate']:g} Hz, case {res['case']}, --imu {res['imu']}")
        for t, rec in res["std_ratio"].items():
            print(f"  std MC / linear at {t}: " + "  ".join(f"{k} {v:.4f}" for k, v in rec.items()))
        print(f"  largest |ratio - 1| {res['max_std_dev_pct']:.2f} % (sampling s.e. "
              f"{res['se_std_pct']:.2f} %); largest mean offset {res['mean_dev_pct']:.2f} % of "
              f"the std (s.e. {res['se_mean_pct']:.2f} %)")
        print(f"  Monte Carlo {res['mc_s']:.1f} s, linear {res['linear_s']:.2f} s; Gauss-Markov "
              "covariance 24 h: " + ", ".join(f"{k} {v:.2f} s" for k, v in res["markov_24h_s"].items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
