"""The envelope of one paper option (or of all five): the 24 h indicators over its
reconstructions, start positions, error signs, presets and timings
(:func:`rinslib.envelope.evaluate_envelope`), and, for all five, the shares of claim 6
(:func:`rinslib.envelope.claim_shares`).
"""
from __future__ import annotations

from ..catalogue import OPTIONS
from ..envelope import DEFAULT_SAMPLE, ENVELOPE_PRESETS, TIMINGS, claim_shares, evaluate_envelope
from ..validation import one_of

__all__ = ["option_envelope"]



def option_envelope(option: str, preset: str = "all", timing: str = "all",
                    sample: int | None = None, seed: int = 0, hours: float = 24.0,
                    progress=None, force: bool = False):
    """``(envelope, shares, sample)``: ``option`` one of option1..option5 or ``all``, ``preset``
    one of the envelope's presets or ``all``, ``timing`` ``all``, ``dwell`` or ``cycle``;
    ``sample`` members per family (default :data:`rinslib.envelope.DEFAULT_SAMPLE`); shares
    only for ``all`` (else None); refused by its estimate unless ``force``."""
    one_of(option, OPTIONS + ("all",), "option")
    one_of(preset, ENVELOPE_PRESETS + ("all",), "preset")
    one_of(timing, ("all", "dwell", "cycle"), "timing")
    sample = DEFAULT_SAMPLE if sample is None else sample
    env = evaluate_envelope(options=OPTIONS if option == "all" else (option,),
                            presets=ENVELOPE_PRESETS if preset == "all" else (preset,),
                            timings=tuple(t for t in TIMINGS if timing in ("all", t[0])),
                            sample=sample, seed=seed, hours=hours, progress=progress,
                            force=force)
    return env, (claim_shares(env) if option == "all" else None), sample
