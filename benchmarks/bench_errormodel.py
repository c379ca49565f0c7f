"""Benchmark of the linear error model.

Usage: ``python benchmarks/bench_errormodel.py [--json] [--xval]``.

* ``covariance_all_s``: unit responses of all constant sensor-error terms and the exact
  covariance (cases a and b, noise included) for all five options over 24 h. Target <= 5 s.
* ``sweep_s``: the sensitivity sweep, 5 options x 30 dwell values (10 s .. 600 s), 24 h
  each, Table-6 indicators with noise. Target <= 60 s.
* ``*_cpu_s``: the process CPU time of the same (wall time on a shared machine is larger).
* ``--xval``: also the cross-validation against the nonlinear simulation (24 h, 100 Hz,
  noise off): ``xval_rel_pct`` per option and indicator, the difference in % of the error
  envelope (target < 2 %), and ``xval_s``.
"""
from __future__ import annotations

import argparse
import json
import time

import numpy as np


def run(xval: bool = False) -> dict:
    from rinslib import Turntable, get_scheme
    from rinslib.catalogue import OPTIONS
    from rinslib.errormodel import (ErrorModel, noise_levels, parameter_vector, statistics,
                                    unit_responses)
    from rinslib.studies import sweep
    from rinslib.units import INDICATOR_NAMES as INDICATORS
    from rinslib.sensors import SensorErrors

    errors = SensorErrors.from_preset("default")
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    schemes = [get_scheme(o) for o in OPTIONS]
    unit_responses(schemes[0], hours=0.5)  # warm-up (imports, caches)

    t0, c0 = time.perf_counter(), time.process_time()
    model = ErrorModel()
    for s in schemes:
        r = unit_responses(s, hours=24.0, model=model)
        statistics(r, p, arw, vrw, "a")
        statistics(r, np.zeros(len(p)), arw, vrw, "b", sigma=np.abs(p))
    t_cov, c_cov = time.perf_counter() - t0, time.process_time() - c0

    dwells = np.geomspace(10.0, 600.0, 30)
    tts = [Turntable.from_degrees(10.0, 10.0, d) for d in dwells]
    t0, c0 = time.perf_counter(), time.process_time()
    for s in schemes:
        sweep(s, tts, errors, hours=24.0, model=model)
    t_sweep, c_sweep = time.perf_counter() - t0, time.process_time() - c0

    out = {"covariance_all_s": round(t_cov, 3), "covariance_target_s": 5.0,
           "sweep_s": round(t_sweep, 3), "sweep_target_s": 60.0,
           "sweep_configs": len(schemes) * len(dwells),
           "covariance_all_cpu_s": round(c_cov, 3), "sweep_cpu_s": round(c_sweep, 3)}
    if xval:
        from rinslib.studies import cross_validate

        t0 = time.perf_counter()
        rel = {}
        for s in schemes:
            x = cross_validate(s, errors, hours=24.0, imu_rate=100.0, model=model)
            rel[s.name] = {k: round(100 * float(v), 4) for k, v in zip(INDICATORS, x["rel"])}
        out["xval_s"] = round(time.perf_counter() - t0, 3)
        out["xval_rel_pct"] = rel
        out["xval_max_rel_pct"] = max(max(v.values()) for v in rel.values())
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true", help="print JSON")
    ap.add_argument("--xval", action="store_true",
                    help="also cross-validate against the nonlinear simulation (24 h, 100 Hz)")
    args = ap.parse_args(argv)
    res = run(args.xval)
    if args.json:
        print(json.dumps(res, indent=2))
    else:
        print(f"unit responses + covariance, 5 options x 24 h: {res['covariance_all_s']:.2f} s "
              f"(target <= 5 s)")
        print(f"sweep, {res['sweep_configs']} configurations x 24 h: {res['sweep_s']:.1f} s "
              f"(target <= 60 s)")
        if "xval_rel_pct" in res:
            print(f"cross-validation (24 h, 100 Hz): max difference {res['xval_max_rel_pct']:.3f} % "
                  f"of the envelope, {res['xval_s']:.1f} s")
            for name, rel in res["xval_rel_pct"].items():
                print(f"  {name}: " + ", ".join(f"{k} {v:.3f}%" for k, v in rel.items()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
