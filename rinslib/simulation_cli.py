"""Command ``simulate``: Monte Carlo navigation simulation of one scheme.

``python -m rinslib simulate --scheme SCHEME [--hours 24] [--runs 50] [--imu-rate 100]
[--rate-dps 10] [--accel-dps2 10] [--dwell-s 60] [--imu errors.json] [--seed 0]
[--metric max|rms|final] [--json] [--out FILE]``

Monte Carlo case (a): the constant errors of ``--imu`` (a JSON file or a preset,
``default`` or ``perfect``) in every run, independent noise per run. The site is the
assumed default (34.8 N, 113.6 E, 100 m), the Earth WGS-84, outputs every 10 s. The JSON
has ``scheme``, ``hours``, ``runs``, ``metric``, ``samples_per_s`` and ``errors``:
``{lat_m, lon_m, ve_mps, vn_mps, roll_arcsec, pitch_arcsec, yaw_arcsec}``, each
``{"mean": .., "std": ..}`` over the runs of the chosen metric. A progress bar is shown on
a terminal (stderr) only.
"""
from __future__ import annotations

import json
import sys

from .cli import COMMANDS, add_case_arguments, case_from_args, emit
from .montecarlo import METRICS, SimConfig, run_monte_carlo

__all__ = ["add_arguments", "run"]


def add_arguments(p):
    add_case_arguments(p)
    p.add_argument("--runs", type=int, default=50, help="Monte Carlo runs, default 50")
    p.add_argument("--seed", type=int, default=0, help="random seed, default 0")
    p.add_argument("--metric", default="max", choices=METRICS,
                   help="per-run indicator: max |x| (default), rms or final value")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--out", help="also write the JSON to this file")


def build(args):
    """SimConfig and SensorErrors from parsed arguments (``ValueError`` on bad input)."""
    if args.runs is None or args.runs < 1:
        raise ValueError(f"--runs must be a positive integer, got {args.runs}")
    scheme, tt, errors = case_from_args(args)
    cfg = SimConfig(scheme, hours=args.hours, imu_rate=args.imu_rate, turntable=tt)
    return cfg, errors


def run(args) -> int:
    cfg, errors = build(args)
    bar = None
    progress = None
    if sys.stderr.isatty():
        from tqdm import tqdm

        bar = tqdm(total=args.runs, unit="run", file=sys.stderr, desc=cfg.scheme.name)
        last = [0]

        def progress(n):
            bar.update(n - last[0])
            last[0] = n
    try:
        res = run_monte_carlo(cfg, errors, runs=args.runs, seed=args.seed, metric=args.metric,
                              progress=progress)
    finally:
        if bar is not None:
            bar.close()
    summary = res.summary()
    obj = {"scheme": cfg.scheme.name, "hours": cfg.hours, "runs": res.runs,
           "metric": args.metric, "samples_per_s": res.samples_per_s, "errors": summary}
    if args.out:
        with open(args.out, "w") as fh:
            json.dump(obj, fh, indent=2)
            fh.write("\n")
    lines = [f"{cfg.scheme.name} ({cfg.scheme.status}): {res.runs} runs x {cfg.hours:g} h at "
             f"{cfg.imu_rate:g} Hz, metric {args.metric}, {res.samples_per_s / 1e6:.1f} M samples/s"]
    for k, v in summary.items():
        lines.append(f"  {k:<13} {v['mean']:12.4g} +- {v['std']:.3g}")
    emit(obj, args.json, "\n".join(lines))
    return 0


COMMANDS["simulate"] = (add_arguments, run, "Monte Carlo navigation simulation of a scheme")
