"""``velocity --scheme S [--error SOURCE] [--json]``: the east and north velocity errors of one
cycle (:func:`rinslib.studies.cycle.velocity_errors`, the paper's Section 5), with the options
of ``residuals`` (:mod:`rinslib.cli.residuals`).
"""
from __future__ import annotations

from .output import closed_fields, emit
from .residuals import add_cycle_options, cycle_inputs, head, rounded
from .tables import format_table, variant_label


def add_arguments(p) -> None:
    """The options of ``velocity``."""
    add_cycle_options(p)
    p.add_argument("--error", "--source", dest="source", default="all",
                   help="error source: gyro_drift, gyro_scale, gyro_install, accel_bias, "
                        "accel_scale, accel_install, scale, install or all (default all = "
                        "gyro and accelerometer scale factor and installation)")


def _unit(source: str) -> str:
    if source == "gyro_drift":
        return "g*eps/omega^2 per rad/s of drift"
    if source == "accel_bias":
        return "bias/omega per m/s^2 of bias"
    return "g/omega per unit error (scale factor 1, misalignment 1 rad)"


def run(args) -> int:
    """Print the velocity errors of ``--scheme``."""
    from ..studies.cycle import velocity_errors

    inputs, wd, cause = cycle_inputs(args)
    m = velocity_errors(inputs.scheme, args.source, inputs.turntable, args.combine)
    en = ("east", "north")
    extra, warning = closed_fields(inputs.scheme)
    r = {**head(args, inputs, wd), "error": args.source, "unit": _unit(args.source),
         "max": rounded(m["max"], en), "mean": rounded(m["mean"], en),
         "final": rounded(m["final"], en),
         "east": {"max": float(round(m["max"][0], 12)), "mean": float(round(m["mean"][0], 12))},
         "north": {"max": float(round(m["max"][1], 12)), "mean": float(round(m["mean"][1], 12))},
         **inputs.scheme_fields(), **extra}
    lines = [f"{r['scheme']} [{r['status']}, {r['positions']} positions{variant_label(r)}] "
             f"velocity error, source {r['error']}, {r['unit']}",
             format_table([[a, r["max"][a], r["mean"][a], r["final"][a]] for a in en],
                          ["axis", "max", "mean", "final"], [None, "norm", "norm", "norm"])]
    emit(r, args.json, "\n".join(lines), cause=cause, warning=warning)
    return 0
