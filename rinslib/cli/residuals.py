"""``residuals --scheme S --error drift|scale|install [--json]``: the maximum and mean
cumulative attitude residual per axis of one cycle for a unit gyro error
(:func:`rinslib.studies.cycle.attitude_residuals`, the paper's Section 4).

``--rate-dps`` (deg/s, default 10) and ``--dwell-s`` (s, default 0: rotation phases only, the
paper's idealisation) enter only as omega * dwell, since the numbers are normalised (the
``unit`` field says by what); a scheme file's ``dwell_s`` column gives the dwell at its
positions, as in every command; ``--rate`` and ``--dwell`` are still accepted. ``--start K`` and
``--inner-axis y|x`` run the same scheme started elsewhere or with the other axis assignment
(the record then has ``start`` / ``inner_axis``). A non-closed scheme gets a one-line warning
and ``closed: false``; a result that is not finite is refused naming the options.
"""
from __future__ import annotations

import math

from .inputs import build
from .options import add_inner_axis, add_json, add_scheme, add_start, add_turntable
from .output import closed_fields, emit
from .tables import format_table, variant_label

_ERROR_UNITS = {
    "drift": "eps/omega: rad of attitude per (rad/s of drift on each gyro / rad/s turntable rate)",
    "scale": "rad of attitude per unit gyro scale factor (dKg = I)",
    "install": "rad of attitude per rad of gyro installation error (all six dAg angles = 1)",
}
"""The gyro errors of ``--error`` and the normalisation of their residuals."""


def add_cycle_options(p) -> None:
    """The options of ``residuals`` and ``velocity`` (all but ``--error``)."""
    add_scheme(p)
    add_start(p, allow_all=False)
    add_inner_axis(p)
    add_turntable(p, dwell_default=0.0, accel=False, legacy_aliases=True,
                  dwell_help="dwell per stop in s (default 0: rotation phases only, the "
                             "paper's idealisation)",
                  rate_help="turntable rate in deg/s; only the ratio omega*dwell matters "
                            "(default 10)")
    p.add_argument("--combine", default="sum", choices=["sum", "rss"],
                   help="sum: all components equal to 1 (paper); rss: independent unit errors")
    add_json(p)


def cycle_inputs(args):
    """``(inputs, omega * dwell (rad), the options blamed for a non-finite record)``."""
    inputs = build(args)
    own = any(m.dwell is not None for m in inputs.scheme.moves)  # a table's dwell_s column
    cause = (f"{f'--scheme {args.scheme} (its dwell_s)' if own else f'--dwell-s {args.dwell_s:g}'}"
             f" with --rate-dps {args.rate_dps:g} (omega * dwell too large for double precision)")
    from ..studies.cycle import omega_dwells

    wd = inputs.turntable.rate * inputs.turntable.dwell
    if not math.isfinite(wd):
        raise ValueError(cause + ": omega * dwell is not finite")
    if not all(math.isfinite(x) for x in omega_dwells(inputs.scheme, inputs.turntable)):
        raise ValueError(f"--scheme {args.scheme}: the dwell_s of its table with --rate-dps "
                         f"{args.rate_dps:g} is too large for double precision")
    return inputs, wd, cause


def head(args, inputs, wd: float) -> dict:
    """The fields of a cycle record before its numbers."""
    s = inputs.scheme
    return {"scheme": s.name, "status": s.status, "positions": s.positions,
            "reading": s.reading, "error": None, "unit": None, "combine": args.combine,
            "dwell_s": args.dwell_s, "rate_dps": args.rate_dps, "omega_dwell_rad": wd}


def rounded(values, keys) -> dict:
    """``{key: value rounded to 1e-12}``."""
    return {k: float(round(x, 12)) for k, x in zip(keys, values)}


def add_arguments(p) -> None:
    """The options of ``residuals``."""
    add_cycle_options(p)
    p.add_argument("--error", required=True, choices=list(_ERROR_UNITS), help="gyro error type")


def run(args) -> int:
    """Print the attitude residuals of ``--scheme``."""
    from ..studies.cycle import attitude_residuals

    inputs, wd, cause = cycle_inputs(args)
    s = inputs.scheme
    m = attitude_residuals(s, args.error, inputs.turntable, args.combine)
    extra, warning = closed_fields(s)
    r = {**head(args, inputs, wd), "error": args.error, "unit": _ERROR_UNITS[args.error],
         "max": rounded(m["max"], "xyz"), "mean": rounded(m["mean"], "xyz"),
         "area": rounded(m["area"], "xyz"), "area_repeats": m["repeats"],
         "area_note": ("time integral of |phi| (units of the residual times 1/omega) over the "
                       "cycle replicated to the longest rotation of the paper's options "
                       f"({math.degrees(m['horizon']):.0f} deg swept; the paper doubles the "
                       "16-position curve)"),
         "rotation_deg": math.degrees(m["rotation"]), **inputs.scheme_fields(), **extra}
    lines = [f"{r['scheme']} [{r['status']}, {r['positions']} positions{variant_label(r)}] "
             f"gyro {r['error']}, {r['unit']}",
             format_table([[a, r["max"][a], r["max"][a] / math.pi, r["mean"][a],
                            r["mean"][a] / math.pi] for a in "xyz"],
                          ["axis", "max", "max/pi", "mean", "mean/pi"],
                          [None, "norm", "norm", "norm", "norm"])]
    emit(r, args.json, "\n".join(lines), cause=cause, warning=warning)
    return 0
