"""Benchmark of the nonlinear navigation simulation, with pyins side by side.

    python benchmarks/bench_simulation.py [--json] [--hours H] [--full] [--pyins-hours H]

1. End to end (IMU truth built from scratch, error injection with noise, navigation,
   metrics), all five options x 50 runs at 100 Hz for ``--hours`` (default 2.4 h = 10 % of
   the paper-scale job, 5 x 50 x 24 h x 100 Hz = 2.16e9 samples); ``--full`` runs 24 h.
   ``paper_scale_s`` is measured with ``--full``, otherwise extrapolated linearly (the
   work is linear in the duration; the truth build is a fixed cost, so the extrapolation
   is slightly pessimistic) -- the JSON says which.
2. pyins (PyPI ``python-ins`` 1.0.1, a benchmark dependency only) integrates the same IMU
   increments (same truth, same sensor errors, the same noise samples regenerated from the
   run's counter-based stream) for one Option 1 run of ``--pyins-hours`` (default 2 h):
   ENU/right-forward-up -> NED/forward-right-down conversion of the increments, vertical
   channel held in both. Printed: the speed ratio (our end-to-end Monte Carlo throughput
   over pyins' single-run throughput of ``compute_increments_from_imu`` + ``Integrator``)
   and the maximum horizontal position difference of the two solutions.

The machine is shared; timings are medians of ``--repeat`` repetitions (default 1 for the
Monte Carlo, 3 for pyins).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import resource
import statistics
import sys
import time

import numpy as np

from rinslib import get_scheme
from rinslib.catalogue import OPTIONS
from rinslib.montecarlo import SimConfig, clear_caches, run_keys, run_monte_carlo, simulate_run
from rinslib.sensors import SensorErrors
from rinslib.strapdown import splitmix_normals

PAPER_SAMPLES = 5 * 50 * 24 * 3600 * 100


def _rss_gb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024 ** 2


def bench_mc(hours, runs=50, rate=100.0):
    errors = SensorErrors.from_preset("default")
    clear_caches()
    # compile / load the kernel outside the timing
    simulate_run(SimConfig(get_scheme("option1"), hours=0.01, imu_rate=rate), errors, 1)
    clear_caches()
    t0 = time.perf_counter()
    samples = 0
    for name in OPTIONS:
        cfg = SimConfig(get_scheme(name), hours=hours, imu_rate=rate)
        res = run_monte_carlo(cfg, errors, runs=runs, seed=0)
        res.summary()
        samples += res.samples
    wall = time.perf_counter() - t0
    return samples, wall


def _measured_increments(cfg, errors, key):
    """The increments our kernel sees for run ``key`` (truth + errors + the same noise)."""
    truth = cfg.truth()
    n = cfg.n_samples
    idx = np.arange(n) % truth.n
    th, dv = truth.dtheta[idx], truth.dv[idx]
    z = splitmix_normals(np.uint64(key), 0, 6 * n).reshape(n, 6)
    dt = cfg.dt
    th_m = th + th @ errors.gyro_matrix().T + errors.gyro_bias * dt + errors.arw * math.sqrt(dt) * z[:, :3]
    dv_m = dv + dv @ errors.accel_matrix().T + errors.accel_bias * dt + errors.vrw * math.sqrt(dt) * z[:, 3:]
    return th_m, dv_m


def bench_pyins(hours, repeat=3):
    import pandas as pd
    from pyins import strapdown, transform
    from pyins.util import ACCEL_COLS, GYRO_COLS

    errors = SensorErrors.from_preset("default")
    cfg = SimConfig(get_scheme("option1"), hours=hours, imu_rate=100.0, output_interval=10.0)
    keys, _ = run_keys(0, 1)
    ours = simulate_run(cfg, errors, keys[0])
    th, dv = _measured_increments(cfg, errors, keys[0])
    # ENU / RFU -> NED / FRD: swap x and y, negate z (the same matrix for both frames)
    T = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    th_b, dv_b = th @ T.T, dv @ T.T
    n = len(th_b)
    t = np.arange(n + 1) * cfg.dt
    imu = pd.DataFrame(np.vstack([np.zeros((1, 6)), np.hstack([th_b, dv_b])]), index=t,
                       columns=GYRO_COLS + ACCEL_COLS)
    site = cfg.site
    cpn0 = cfg.trajectory().dcm(np.zeros(1))[0]
    rph0 = transform.mat_to_rph(T @ cpn0 @ T)
    pva = pd.Series({"lat": math.degrees(site.lat), "lon": math.degrees(site.lon),
                     "alt": site.h, "VN": 0.0, "VE": 0.0, "VD": 0.0, "roll": rph0[0],
                     "pitch": rph0[1], "heading": rph0[2]})
    times = []
    traj = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        inc = strapdown.compute_increments_from_imu(imu, "increment")
        integ = strapdown.Integrator(pva, with_altitude=False)
        traj = integ.integrate(inc)
        times.append(time.perf_counter() - t0)
    wall = statistics.median(times)
    # compare at our output times
    step = cfg.dec
    lla = traj[["lat", "lon"]].values[step::step][: cfg.n_out]
    rm = cfg.earth.radii(site.lat)[0] + site.h
    rn = cfg.earth.radii(site.lat)[1] + site.h
    dn = np.radians(lla[:, 0] - math.degrees(site.lat)) * rm
    de = np.radians(lla[:, 1] - math.degrees(site.lon)) * rn * math.cos(site.lat)
    diff = np.hypot(dn - ours[: len(dn), 0], de - ours[: len(de), 1])
    vel = traj[["VE", "VN"]].values[step::step][: cfg.n_out]
    vdiff = np.abs(vel - ours[: len(vel), 2:4]).max()
    return {"samples": n, "wall_s": wall, "samples_per_s": n / wall,
            "max_position_diff_m": float(diff.max()), "max_velocity_diff_mps": float(vdiff),
            "max_position_error_m": float(np.hypot(ours[:, 0], ours[:, 1]).max())}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--hours", type=float, default=2.4)
    ap.add_argument("--full", action="store_true", help="run the full paper-scale job (24 h)")
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--pyins-hours", type=float, default=2.0)
    ap.add_argument("--no-pyins", action="store_true")
    args = ap.parse_args(argv)
    hours = 24.0 if args.full else args.hours
    walls = []
    for _ in range(args.repeat):
        samples, wall = bench_mc(hours)
        walls.append(wall)
    wall = statistics.median(walls)
    rss = _rss_gb()
    sps = samples / wall
    out = {
        "samples": samples, "wall_s": round(wall, 2), "wall_s_each": [round(w, 2) for w in walls],
        "samples_per_s": round(sps),
        "paper_scale_s": round(PAPER_SAMPLES / sps, 1),
        "paper_scale_kind": "measured" if samples >= PAPER_SAMPLES else
        f"extrapolated from {samples / PAPER_SAMPLES:.1%} of the paper-scale job",
        "peak_rss_gb": round(rss, 3), "threads": os.cpu_count(),
        "load_average_1min": os.getloadavg()[0],
    }
    if not args.no_pyins:
        p = bench_pyins(args.pyins_hours)
        out.update({"pyins_samples_per_s": round(p["samples_per_s"]),
                    "pyins_speed_ratio": round(sps / p["samples_per_s"], 1),
                    "pyins_max_position_diff_m": p["max_position_diff_m"],
                    "pyins_max_velocity_diff_mps": p["max_velocity_diff_mps"],
                    "pyins_case": f"option1, default errors + noise, {args.pyins_hours:g} h, "
                                  f"100 Hz; max horizontal error of the run "
                                  f"{p['max_position_error_m']:.1f} m"})
    if args.json:
        json.dump(out, sys.stdout, indent=2)
        sys.stdout.write("\n")
    else:
        for k, v in out.items():
            print(f"{k:>28}: {v}")


if __name__ == "__main__":
    main()
