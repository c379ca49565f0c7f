"""``envelope --option option5 [--preset default|calibrated|all] [--timing all|dwell|cycle]
[--sample K] [--seed N] [--hours 24] [--force] [--quiet] [--json]``: the seven 24 h
indicators of an option (or ``all``) over its envelope
(:func:`rinslib.studies.envelopes.option_envelope`): every member of its reconstruction
families (a seeded sample of ``--sample`` per family), every cyclic start, the presets and
timings, case a with the given, the worst and the best sign pattern of the constant errors,
and case b; the minimum, weighted median and maximum of each indicator per preset, timing and
case (m, m/s, arcsec). With ``--option all`` also claim 6: first its verdict at the paper's
setting (the claim objects of :mod:`rinslib.claims`), then, setting by setting, the
probability that each sub-claim holds over the stated distribution of configurations
(:data:`rinslib.studies.envelopes.SETTING_DISTRIBUTION`); never a mean over the settings.

JSON: ``{"option", "presets", "timings": [{"mode", "value_s"}], "cases", "members",
"configs", "sample", "seed", "hours", "rows": [{"option", "preset", "timing_mode",
"timing_s", "case", "min", "median", "max", ["best_gap_max"]}], ["claim6": {sub-claim:
{"text", "paper_setting", "over", "evidence", "by_setting": {preset: {"mode value": {case:
probability}}}, "extremes", "holds_everywhere", "fails_everywhere", "all_families": {"by_setting",
"extremes", "holds_everywhere", "fails_everywhere"}}}, "distribution"]}``: ``by_setting`` over
the adopted families, ``all_families`` over every family (the sensitivity).
"""
from __future__ import annotations

from ..units import INDICATOR_NAMES
from .inputs import build
from .options import add_force, add_hours, add_json, add_quiet, add_seed
from .output import Progress, emit
from .tables import INDICATOR_UNITS, format_table

HOURS = (48.0, "--hours must be at most 48 (the envelope is a 24 h study), got {hours:g}")
"""The longest envelope run (h) and its message (as :data:`rinslib.cli.inputs.HOURS_MOST`)."""


def add_arguments(p) -> None:
    """The options of ``envelope``."""
    p.add_argument("--option", required=True,
                   help="option1 .. option5, or all (then also the shares of claim 6)")
    p.add_argument("--preset", default="all",
                   help="sensor preset: default, calibrated or all (default all)")
    p.add_argument("--timing", default="all",
                   help="timings: all, dwell (equal dwell) or cycle (equal cycle); default all")
    p.add_argument("--sample", type=int, default=None,
                   help="members per reconstruction family (seeded; default 2)")
    add_seed(p, "seed of the family samples, default 0")
    add_hours(p)
    add_force(p)
    add_quiet(p)
    add_json(p)


def _display(values) -> dict:
    """SI indicators (7,) -> ``{name: value in display units}`` (6 significant digits)."""
    from ..units import indicator_factors

    return {k: float(f"{v * s:.6g}") for k, v, s in zip(INDICATOR_NAMES, values,
                                                        indicator_factors())}


def record(env, claim6, sample, seed: int, hours: float) -> dict:
    """The JSON record of an envelope (module docstring)."""
    summ = env.summary()
    rows = []
    for o in env.options:
        for p, preset in enumerate(env.presets):
            for g, (mode, value) in enumerate(env.timings):
                for c, case in enumerate(env.cases):
                    row = {"option": o, "preset": preset, "timing_mode": mode,
                           "timing_s": value, "case": case}
                    row.update({k: _display(summ[o][k][p, g, c])
                                for k in ("min", "median", "max")})
                    if case == "a-best":
                        row["best_gap_max"] = _display(env.best_gap[o][:, p, g].max(axis=0))
                    rows.append(row)
    rec = {"option": env.options[0] if len(env.options) == 1 else "all",
           "presets": list(env.presets),
           "timings": [{"mode": m, "value_s": v} for m, v in env.timings],
           "cases": list(env.cases),
           "members": {o: sorted(env.schemes[o]) for o in env.options},
           "configs": env.n_configs, "sample": sample, "seed": seed, "hours": hours,
           "rows": rows}
    if claim6 is not None:
        from ..studies.envelopes import SETTING_DISTRIBUTION

        rec["claim6"] = claim6
        rec["distribution"] = SETTING_DISTRIBUTION
    return rec


def _pct(x: float) -> str:
    return "-" if x != x else f"{100 * x:.1f} %"


def _claim6_text(rec: dict) -> str:
    """Claim 6: the verdicts at the paper's setting first, then the per-setting table."""
    from ..claims import PAPER_SETTING

    c6 = rec["claim6"]
    first = next(iter(c6.values()))
    lines = ["claim 6, judged first at the paper's setting; compared: " + first["over"],
             format_table([[k, v["text"], v["paper_setting"]] for k, v in c6.items()],
                          ["sub-claim", "statement", "verdict"])]
    lines += [f"  {k}: {v['evidence']}" for k, v in c6.items()]
    cases = rec["cases"]
    rows = [[k, preset, timing] + [_pct(by_case[c]) for c in cases]
            for k, v in c6.items() for preset, by_timing in v["by_setting"].items()
            for timing, by_case in by_timing.items()]
    lines += ["", f"then per setting of this envelope ({rec['hours']:g} h; the paper's setting "
              f"is {PAPER_SETTING['preset']}, dwell {PAPER_SETTING['dwell_s']:g}, case b and a): "
              "the probability that each sub-claim holds",
              format_table(rows, ["sub-claim", "preset", "timing"] + list(cases)),
              "over: " + rec["distribution"]]
    for k, v in c6.items():
        for words, x in (("", v), (" (sensitivity: every family equally likely)",
                                    v["all_families"])):
            ex = x["extremes"]
            lines.append(f"  {k}{words}: from {_pct(ex['low'][0])} to {_pct(ex['high'][0])} "
                         f"over {ex['settings']} settings"
                         + ("; holds in every setting" if x["holds_everywhere"] else "")
                         + ("; fails in every setting" if x["fails_everywhere"] else ""))
    return "\n".join(lines)


def _text(rec: dict) -> str:
    rows = []
    for r in rec["rows"]:
        timing = f"{r['timing_mode']} {r['timing_s']:g} s"
        for stat in ("min", "median", "max"):
            rows.append([r["option"], r["preset"], timing, r["case"], stat]
                        + [r[stat][n] for n in INDICATOR_NAMES])
    out = [f"envelope of {rec['option']}: {rec['configs']} indicator sets, {rec['hours']:g} h "
           f"(members per family: {rec['sample']}, seed {rec['seed']})",
           format_table(rows, ["option", "preset", "timing", "case", "stat", *INDICATOR_NAMES],
                        [None] * 5 + [INDICATOR_UNITS[n] for n in INDICATOR_NAMES])]
    if "claim6" in rec:
        out += ["", _claim6_text(rec)]
    return "\n".join(out)


def run(args) -> int:
    """Evaluate the envelope and print its summary."""
    from ..studies.envelopes import option_envelope

    inputs = build(args, hours_most=HOURS)
    if args.sample is not None and args.sample < 1:
        raise ValueError(f"--sample must be an integer >= 1, got {args.sample!r}")
    with Progress(args, unit="task", desc=f"envelope {args.option}") as bar:
        env, claim6, sample = option_envelope(args.option, args.preset, args.timing,
                                              args.sample, inputs.seed, inputs.hours,
                                              progress=bar.callback, force=inputs.force)
    rec = record(env, claim6, sample, inputs.seed, inputs.hours)
    emit(rec, args.json, _text(rec), cause="--hours or --preset")
    return 0
