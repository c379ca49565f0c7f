"""``covariance --scheme S [--start K|all] [--inner-axis y|x] [--hours 24] [--imu FILE |
--preset NAME] [--rate-dps 10] [--accel-dps2 10] [--dwell-s 60] [--imu-rate 100] [--case a|b]
[--dt 10] [--force] [--quiet] [--json]``: the exact statistics of the linear error model
(:func:`rinslib.studies.starts.linear_statistics`): ``rms_max``, the maximum over the run of
the exact RMS of each Table 6 indicator, and the ``expected`` indicators.

``--start K`` starts the navigation at cyclic position K and adds ``start`` to the record,
``--inner-axis`` adds ``inner_axis``; ``--start all`` runs every start position: the record is
``{"scheme", "status", "hours", "case", "start": "all", "starts": [record of each start]}``,
after the estimate of all of them is checked against the budget. Units: m, m/s, arcsec.
``--imu-rate`` is accepted for symmetry with ``simulate`` and unused (the linear model is
continuous). A given ``--dt`` is used exactly or refused naming the nearest dividing steps;
``--hours`` is used exactly (:mod:`rinslib.studies.grid`). A non-closed scheme gets a warning
and ``closed: false``; the run is refused by its estimate unless ``--force``.
"""
from __future__ import annotations

from ..units import INDICATOR_NAMES, MC_CASE_DESCRIPTIONS, MC_CASES
from .inputs import build
from .options import add_case, add_force, add_json, add_quiet
from .output import Progress, closed_fields, emit
from .tables import INDICATOR_UNITS, cell, format_table, variant_label


def add_linear_options(p) -> None:
    """The options of ``budget`` (and of ``covariance`` but ``--case``)."""
    add_case(p, imu_rate_help="IMU rate (Hz); accepted for symmetry with simulate, "
                              "unused (the linear model is continuous)", start_all=True)
    p.add_argument("--dt", type=float, default=None,
                   help="output step (s); a given step must divide the scheme's cycle exactly "
                        "(else the message names the nearest dividing steps); default: the "
                        "step nearest 10 s that divides the cycle")
    add_force(p)
    add_quiet(p)
    add_json(p)


def add_arguments(p) -> None:
    """The options of ``covariance``."""
    add_linear_options(p)
    p.add_argument("--case", default="a", choices=MC_CASES,
                   help="; ".join(MC_CASE_DESCRIPTIONS[c] for c in MC_CASES)
                   + " (default a; in b the values of --imu are the standard deviations)")


def display(values) -> dict:
    """SI indicator values (7,) -> ``{name: value in display units, rounded to 1e-6}``."""
    from ..units import indicator_factors

    return {k: float(round(v * s, 6))
            for k, v, s in zip(INDICATOR_NAMES, values, indicator_factors())}


def linear_study(args, study, **options):
    """``(inputs, records per start)`` of ``study`` (a function of :mod:`rinslib.studies.
    starts`) on the options, one start or every start, under a progress bar."""
    from ..studies.starts import LINEAR_STAGES

    inputs = build(args, allow_all=True)
    n = 1 if inputs.starts is None else len(inputs.starts)
    with Progress(args, total=len(LINEAR_STAGES) * n, unit="stage", desc=inputs.scheme.name) as bar, \
            inputs.blamed():
        return inputs, study(inputs.scheme, inputs.turntable, inputs.errors, inputs.hours,
                             dt=args.dt, starts=inputs.starts, force=inputs.force,
                             progress=bar.stage, **options)


def render(args, inputs, pairs, key: str, title: str, single) -> None:
    """Emit the record of one start (``single(record)`` its text) or of every start, from the
    ``(scheme run, record)`` pairs; ``title`` (fields of the record) heads the table of
    ``key`` per start."""
    extra, warning = closed_fields(inputs.scheme)
    cause = (f"{inputs.errors_option}, --hours {args.hours:g} or --dwell-s {args.dwell_s:g} (the "
             "result overflows double precision)")
    entries = [{**r, **inputs.scheme_fields(s)} for s, r in pairs]
    if inputs.starts is None:
        rec = {**entries[0], **extra}
        return emit(rec, args.json, single(rec), cause=cause, warning=warning)
    head = {k: entries[0][k] for k in ("scheme", "status", "hours", "case") if k in entries[0]}
    axis = {"inner_axis": entries[0]["inner_axis"]} if "inner_axis" in entries[0] else {}
    rec = {**head, **axis, "start": "all", "starts": entries, **extra}
    rows = [[e["start"], *(e[key][k] for k in INDICATOR_NAMES)] for e in entries]
    units = ["count", *(INDICATOR_UNITS[k] for k in INDICATOR_NAMES)]
    text = "\n".join([title.format(**rec), format_table(rows, ["start", *INDICATOR_NAMES], units)])
    return emit(rec, args.json, text, cause=cause, warning=warning)


def _single(rec) -> str:
    low = rec["expected"]["max_lower_bound"]
    rows = [[k, cell(v, INDICATOR_UNITS[k]), cell(low[k], INDICATOR_UNITS[k])]
            for k, v in rec["rms_max"].items()]
    return "\n".join([f"{rec['scheme']} ({rec['status']}{variant_label(rec)}), {rec['hours']:g} "
                      f"h, case {rec['case']}, cycle {rec['cycle_s']:.0f} s: max over the run "
                      "of the exact RMS",
                      format_table(rows, ["indicator", "rms max", "E|x| max >="],
                                   [None, "m", "m"], indent="  ")])


def run(args) -> int:
    """Print the exact statistics of the linear error model."""
    from ..studies.starts import linear_statistics

    inputs, results = linear_study(args, linear_statistics, case=args.case)
    pairs = [(r["scheme"], {
        "scheme": r["scheme"].name, "status": r["scheme"].status, "hours": inputs.hours,
        "case": args.case, "cycle_s": round(r["period"], 6),
        "rms_max": display(r["expected"]["max_rms"]),
        "expected": {"max_lower_bound": display(r["expected"]["max_lower"]),
                     "max_abs_mean": display(r["expected"]["max_mean"]),
                     "final": display(r["expected"]["final"]),
                     "rms": display(r["expected"]["rms"])},
        "note": "exact moments of the linear error model; E[max_t |x|] has no closed form: "
                "max_lower_bound = max_t E|x(t)| <= E[max_t |x|]"}) for r in results]
    render(args, inputs, pairs, "rms_max",
           "{scheme} ({status}), {hours:g} h, case {case}: max over the run of the exact RMS, "
           "per start position (m, m/s, arcsec)", _single)
    return 0
