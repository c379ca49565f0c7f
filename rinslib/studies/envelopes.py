"""The envelope of one paper option (or of all five): the 24 h indicators over its
reconstructions, start positions, error signs, presets and timings
(:func:`rinslib.envelope.evaluate_envelope`), and, for all five, claim 6 judged first at the
paper's setting (the claim objects, :data:`rinslib.claims.CLAIMS`) and then per setting of
the envelope (:func:`rinslib.envelope.claim_shares`, never averaged over the settings).
"""
from __future__ import annotations

from ..catalogue import OPTIONS
from ..envelope import DEFAULT_SAMPLE, ENVELOPE_PRESETS, TIMINGS, claim_shares, evaluate_envelope
from ..validation import one_of

__all__ = ["option_envelope", "SETTING_DISTRIBUTION"]

SETTING_DISTRIBUTION = (
    "within one setting (preset, timing, case column), one configuration of each option drawn "
    "independently from the reconstruction family the project adopted (its reading and "
    "inner-axis assignment; Option 1's recovered sequence): a member uniform over the "
    "family's seeded sample, a start stop uniform over the cycle; exact over that "
    "distribution. The sensitivity (all_families) draws the family too, every reading and "
    "assignment equally likely, the rejected ones included. The columns a-worst and a-best "
    "put each scheme's worst or best sign pattern (chosen per scheme and indicator, so no "
    "sensor has them) into the same draws: a sensitivity, not a probability over sensors. "
    "The settings are a grid, not a distribution: no mean over them.")
"""The distribution over which the per-setting probabilities of claim 6 are exact."""


def _claim6(env) -> dict:
    """Claim 6 at the paper's setting (the claim objects' verdicts) and per setting."""
    from ..claims import CLAIMS
    from ..claims.simulation import COMPARISONS
    from ..envelope.results import shares_record
    from .envelope import setting_extremes
    from .scorecard import scorecard

    record = shares_record(env, claim_shares(env), claim_shares(env, families="all"))
    rows = scorecard(claims=[c for c in CLAIMS if c.id in COMPARISONS])
    out = {}
    for r in rows:
        key = COMPARISONS[r["claim"]]["key"]
        stored, every = record["shares"][key], record["shares_all_families"][key]
        out[r["claim"]] = {"text": r["short"], "paper_setting": r["verdict"],
                           "over": r["over"], "evidence": r["evidence"],
                           "by_setting": stored["by_setting"],
                           "extremes": setting_extremes(stored["by_setting"]),
                           "holds_everywhere": stored["holds_everywhere"],
                           "fails_everywhere": stored["fails_everywhere"],
                           "all_families": {
                               "by_setting": every["by_setting"],
                               "extremes": setting_extremes(every["by_setting"]),
                               "holds_everywhere": every["holds_everywhere"],
                               "fails_everywhere": every["fails_everywhere"]}}
    return out


def option_envelope(option: str, preset: str = "all", timing: str = "all",
                    sample: int | None = None, seed: int = 0, hours: float = 24.0,
                    progress=None, force: bool = False):
    """``(envelope, claim6, sample)``: ``option`` one of option1..option5 or ``all``, ``preset``
    one of the envelope's presets or ``all``, ``timing`` ``all``, ``dwell`` or ``cycle``;
    ``sample`` members per family (default :data:`rinslib.envelope.DEFAULT_SAMPLE`); refused
    by its estimate unless ``force``. ``claim6`` only for ``all`` (else None): per sub-claim
    ``text``, ``paper_setting`` (the verdict at the paper's setting), ``over``,
    ``evidence``, ``by_setting`` (preset -> "mode value" -> case column -> probability over
    :data:`SETTING_DISTRIBUTION`), ``extremes`` (:func:`rinslib.studies.envelope.
    setting_extremes`), ``holds_everywhere``, ``fails_everywhere``, and ``all_families`` (the
    same four over every family, the sensitivity)."""
    one_of(option, OPTIONS + ("all",), "option")
    one_of(preset, ENVELOPE_PRESETS + ("all",), "preset")
    one_of(timing, ("all", "dwell", "cycle"), "timing")
    sample = DEFAULT_SAMPLE if sample is None else sample
    env = evaluate_envelope(options=OPTIONS if option == "all" else (option,),
                            presets=ENVELOPE_PRESETS if preset == "all" else (preset,),
                            timings=tuple(t for t in TIMINGS if timing in ("all", t[0])),
                            sample=sample, seed=seed, hours=hours, progress=progress,
                            force=force)
    return env, (_claim6(env) if option == "all" else None), sample
