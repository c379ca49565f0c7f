"""``envelope --option option5 [--preset default|calibrated|all] [--timing all|dwell|cycle]
[--sample K] [--seed N] [--hours 24] [--quiet] [--json]``: the seven 24 h indicators of an
option (or ``all``) over its envelope (:func:`rinslib.studies.envelopes.option_envelope`):
every member of its reconstruction families (a seeded sample of ``--sample`` per family),
every cyclic start, the presets and timings, case a with the given, the worst and the best
sign pattern of the constant errors, and case b; the minimum, weighted median and maximum of
each indicator per preset, timing and case (m, m/s, arcsec). With ``--option all`` also the
share of the envelope in which each sub-claim of claim 6 holds.

JSON: ``{"option", "presets", "timings": [{"mode", "value_s"}], "cases", "members",
"configs", "sample", "seed", "hours", "rows": [{"option", "preset", "timing_mode",
"timing_s", "case", "min", "median", "max", ["best_gap_max"]}], ["shares"]}``.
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


def record(env, shares, sample, seed: int, hours: float) -> dict:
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
    if shares is not None:
        rec["shares"] = {k: {key: v[key] for key in ("text", "share", "by_preset", "by_case",
                                                     "holds_everywhere")}
                         for k, v in shares.items()}
    return rec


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
    if "shares" in rec:
        out += ["", "share of the envelope in which each sub-claim of claim 6 holds:",
                format_table([[k, v["text"], 100 * v["share"],
                               "yes" if v["holds_everywhere"] else "no"]
                              for k, v in rec["shares"].items()],
                             ["sub-claim", "statement", "share", "everywhere"],
                             [None, None, "%", None])]
    return "\n".join(out)


def run(args) -> int:
    """Evaluate the envelope and print its summary."""
    from ..studies.envelopes import option_envelope

    inputs = build(args, hours_most=HOURS)
    if args.sample is not None and args.sample < 1:
        raise ValueError(f"--sample must be an integer >= 1, got {args.sample!r}")
    with Progress(args, unit="task", desc=f"envelope {args.option}") as bar:
        env, shares, sample = option_envelope(args.option, args.preset, args.timing,
                                              args.sample, inputs.seed, inputs.hours,
                                              progress=bar.callback, force=inputs.force)
    rec = record(env, shares, sample, inputs.seed, inputs.hours)
    emit(rec, args.json, _text(rec), cause="--hours or --preset")
    return 0
