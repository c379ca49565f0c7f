"""Envelope evaluation: the paper's claims judged over what the paper does not state.

Built on the exact linear error model (:mod:`rinslib.errormodel`): the sign patterns of the
constant sensor errors (:mod:`rinslib.envelope.signs`: the worst pattern exactly, the best
with a stated error bound), the envelope over reconstruction families, start phases,
timings, presets and cases (:mod:`rinslib.envelope.evaluate`) and the share of it in which
each sub-claim of claim 6 holds (:mod:`rinslib.envelope.claims`).
"""
from __future__ import annotations

from .claims import FAMILY_WEIGHTS, SUB_CLAIMS, claim_shares, configuration_weights, setting_probability
from .evaluate import (CASES, adopted_family, DEFAULT_SAMPLE, ENVELOPE_PRESETS, SETTING_CASES, TIMINGS, Envelope,
                       configurations, estimate_envelope, evaluate_envelope, option_members,
                       timing_turntable)
from .signs import (BEST_TERMS, CANDIDATES, COARSE, extremes, pattern_share, sign_extremes,
                    vary_mask)

__all__ = ["sign_extremes", "pattern_share", "extremes", "vary_mask", "BEST_TERMS",
           "COARSE", "CANDIDATES", "evaluate_envelope", "estimate_envelope", "Envelope", "configurations",
           "option_members", "timing_turntable", "TIMINGS", "ENVELOPE_PRESETS", "CASES",
           "SETTING_CASES", "DEFAULT_SAMPLE", "claim_shares", "setting_probability",
           "SUB_CLAIMS", "FAMILY_WEIGHTS", "configuration_weights", "adopted_family"]
