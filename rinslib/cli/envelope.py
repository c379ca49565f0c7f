"""Command ``envelope``: the seven 24 h indicators of an option over its envelope.

``python -m rinslib envelope --option option5 [--preset default|calibrated|all]
[--timing all|dwell|cycle] [--sample K] [--seed N] [--hours 24] [--quiet] [--json]``
evaluates :func:`rinslib.envelope.evaluate_envelope` for one option (or ``all``): every
member of its reconstruction families (each family's seeded sample of ``--sample``
members), every cyclic start, the presets and the timings of
:data:`rinslib.envelope.TIMINGS`, case a with the given, the worst and the best sign pattern
of the constant errors, and case b; and prints the minimum, the weighted median and the
maximum of each indicator per preset, timing and case (m, m/s, arcsec). With
``--option all`` it also prints the share of the envelope in which each sub-claim of
claim 6 holds (:func:`rinslib.envelope.claim_shares`).

JSON: ``{"option", "presets", "timings": [{"mode", "value_s"}], "cases", "members",
"configs", "sample", "seed", "hours", "rows": [{"option", "preset", "timing_mode",
"timing_s", "case", "min", "median", "max": {indicator: value}, "best_gap_max":
{indicator: value} (case a-best only)}], ["shares": {sub-claim: {"text", "share",
"by_preset", "by_case", "holds_everywhere"}}]}``. Progress (tasks of member x timing) on a
terminal's stderr unless ``--quiet``.
"""
from __future__ import annotations

from ..units import INDICATOR_NAMES
from .options import Progress, add_json, add_quiet, check_choice, emit, seed_from_args
from .tables import INDICATOR_UNITS, format_table

__all__ = ["add_arguments", "run", "envelope_record"]

_OPTIONS = ("option1", "option2", "option3", "option4", "option5", "all")


def add_arguments(p) -> None:
    """The options of ``envelope``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    p.add_argument("--option", required=True,
                   help="option1 .. option5, or all (then also the shares of claim 6)")
    p.add_argument("--preset", default="all",
                   help="sensor preset: default, calibrated or all (default all)")
    p.add_argument("--timing", default="all",
                   help="timings: all, dwell (equal dwell) or cycle (equal cycle); default all")
    p.add_argument("--sample", type=int, default=None,
                   help="members per reconstruction family (seeded; default 2)")
    p.add_argument("--seed", type=int, default=0, help="seed of the family samples, default 0")
    p.add_argument("--hours", type=float, default=24.0, help="duration (h), default 24")
    add_quiet(p)
    add_json(p)


def _display(values) -> dict:
    """SI indicators (7,) -> ``{name: value in display units}`` (6 significant digits)."""
    from ..units import indicator_factors

    return {k: float(f"{v * s:.6g}") for k, v, s in zip(INDICATOR_NAMES, values,
                                                        indicator_factors())}


def envelope_record(env, shares=None, sample=None, seed: int = 0, hours: float = 24.0) -> dict:
    """The JSON record of an envelope (module docstring).

    Parameters
    ----------
    env : rinslib.envelope.Envelope
    shares : dict, optional
        :func:`rinslib.envelope.claim_shares` of it.
    sample : int or None
        Members per family.
    seed : int
    hours : float

    Returns
    -------
    dict
        The record (display units: m, m/s, arcsec).
    """
    summ = env.summary()
    rows = []
    for o in env.options:
        for p, preset in enumerate(env.presets):
            for g, (mode, value) in enumerate(env.timings):
                for c, case in enumerate(env.cases):
                    row = {"option": o, "preset": preset, "timing_mode": mode,
                           "timing_s": value, "case": case}
                    row.update({k: _display(summ[o][k][p, g, c]) for k in ("min", "median",
                                                                            "max")})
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
        rec["shares"] = {k: {"text": v["text"], "share": v["share"],
                             "by_preset": v["by_preset"], "by_case": v["by_case"],
                             "holds_everywhere": v["holds_everywhere"]}
                         for k, v in shares.items()}
    return rec


def _text(rec: dict) -> str:
    units = [INDICATOR_UNITS[n] for n in INDICATOR_NAMES]
    cols = ["option", "preset", "timing", "case", "stat"] + list(INDICATOR_NAMES)
    rows = []
    for r in rec["rows"]:
        timing = f"{r['timing_mode']} {r['timing_s']:g} s"
        for stat in ("min", "median", "max"):
            rows.append([r["option"], r["preset"], timing, r["case"], stat]
                        + [r[stat][n] for n in INDICATOR_NAMES])
    out = [f"envelope of {rec['option']}: {rec['configs']} indicator sets, {rec['hours']:g} h "
           f"(members per family: {rec['sample']}, seed {rec['seed']})",
           format_table(rows, cols, [None] * 5 + units)]
    if "shares" in rec:
        out += ["", "share of the envelope in which each sub-claim of claim 6 holds:",
                format_table([[k, v["text"], 100 * v["share"],
                               "yes" if v["holds_everywhere"] else "no"]
                              for k, v in rec["shares"].items()],
                             ["sub-claim", "statement", "share", "everywhere"],
                             [None, None, "%", None])]
    return "\n".join(out)


def run(args) -> int:
    """Run ``envelope``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (:func:`add_arguments`).

    Returns
    -------
    int
        0 on success (bad input raises ``ValueError``: one line, exit 2).
    """
    from ..envelope import DEFAULT_SAMPLE, PRESETS, TIMINGS, claim_shares, evaluate_envelope
    from ..validation import positive_number

    option = check_choice(args.option, _OPTIONS, "--option")
    preset = check_choice(args.preset, PRESETS + ("all",), "--preset")
    timing = check_choice(args.timing, ("all", "dwell", "cycle"), "--timing")
    seed = seed_from_args(args)
    sample = DEFAULT_SAMPLE if args.sample is None else args.sample
    if isinstance(sample, bool) or sample < 1:
        raise ValueError(f"--sample must be an integer >= 1, got {sample!r}")
    hours = positive_number(args.hours, "--hours")
    if hours > 48:
        raise ValueError(f"--hours must be at most 48 (the envelope is a 24 h study), got "
                         f"{hours:g}")
    options = _OPTIONS[:-1] if option == "all" else (option,)
    presets = PRESETS if preset == "all" else (preset,)
    timings = tuple(t for t in TIMINGS if timing in ("all", t[0]))
    with Progress(args, unit="task", desc=f"envelope {option}") as bar:
        env = evaluate_envelope(options=options, presets=presets, timings=timings,
                                sample=sample, seed=seed, hours=hours,
                                progress=(lambda d, t: bar.to(d, t)) if bar.active else None)
    shares = claim_shares(env) if option == "all" else None
    rec = envelope_record(env, shares, sample, seed, hours)
    emit(rec, args.json, _text(rec), cause="--hours or --preset")
    return 0
