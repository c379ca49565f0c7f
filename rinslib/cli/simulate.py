"""``simulate --scheme S [--hours 24] [--runs 50] [--imu-rate 100] [--rate-dps 10]
[--accel-dps2 10] [--dwell-s 60] [--imu FILE | --preset NAME] [--start K] [--inner-axis y|x]
[--seed 0] [--metric max|rms|final] [--json] [--out FILE] [--force] [--quiet]``: the Monte
Carlo navigation simulation of one scheme (:func:`rinslib.studies.runs.monte_carlo`).

Case (a): the constant errors of ``--imu`` / ``--preset`` in every run, independent noise per
run; the assumed site (34.8 N, 113.6 E, 100 m), WGS-84, outputs every 10 s. ``--start all``
is refused (one Monte Carlo per start). The JSON has ``scheme``, ``hours``, ``runs``,
``metric``, ``samples_per_s`` and ``errors``: per indicator ``{"mean", "std"}`` over the runs
of the chosen metric (plus ``start`` / ``inner_axis`` when given, ``closed: false`` with a
warning for a non-closed scheme). Before any work the options are checked and the run is
refused when its estimate exceeds the budget (8 GiB or 1 h) unless ``--force``.
"""
from __future__ import annotations

from .inputs import build
from .options import add_case, add_force, add_json, add_metric, add_out, add_quiet, add_seed
from .output import Progress, closed_fields, emit
from .tables import INDICATOR_UNITS, cell, format_table, variant_label


def add_arguments(p) -> None:
    """The options of ``simulate``."""
    add_case(p)
    p.add_argument("--runs", type=int, default=50, help="Monte Carlo runs, default 50")
    add_seed(p)
    add_metric(p)
    add_json(p)
    add_out(p)
    add_force(p, out=True)
    add_quiet(p)


def indicator_table(errors: dict) -> str:
    """The mean and standard deviation of each indicator over the runs."""
    return format_table([[k, cell(v["mean"], INDICATOR_UNITS[k]), cell(v["std"], INDICATOR_UNITS[k])]
                         for k, v in errors.items()],
                        ["indicator", "mean", "std"], [None, "m", "m"], indent="  ")


def run(args) -> int:
    """Run the Monte Carlo simulation and print its summary."""
    from ..studies.runs import monte_carlo

    inputs = build(args)
    s = inputs.scheme
    with Progress(args, total=inputs.runs, unit="run", desc=s.name) as bar, inputs.blamed():
        cfg, res = monte_carlo(s, inputs.turntable, inputs.errors, inputs.hours,
                               inputs.imu_rate, inputs.runs, inputs.seed, args.metric,
                               bar.callback, inputs.force)
    extra, warning = closed_fields(s)
    obj = {"scheme": s.name, "hours": cfg.hours, "runs": res.runs, "metric": args.metric,
           "samples_per_s": res.samples_per_s, "errors": res.summary(),
           **inputs.scheme_fields(), **extra}
    title = (f"{s.name} ({s.status}{variant_label(obj)}): {res.runs} runs x {cfg.hours:g} h "
             f"at {cfg.imu_rate:g} Hz, metric {args.metric}, "
             f"{res.samples_per_s / 1e6:.1f} M samples/s")
    emit(obj, args.json, "\n".join([title, indicator_table(obj["errors"])]),
         cause=f"{inputs.errors_option} (sensor errors too large for double precision)",
         warning=warning, out=inputs.out, force=inputs.force)
    return 0
