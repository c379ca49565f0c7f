"""Envelope evaluation: the paper's claims judged over what the paper does not state.

Built on the exact linear error model (:mod:`rinslib.errormodel`). The sign patterns of the
constant sensor errors (:mod:`rinslib.envelope.signs`: the worst pattern exactly, the best
with a stated error bound).
"""
from __future__ import annotations

from .signs import (BEST_TERMS, CANDIDATES, COARSE, extremes, pattern_share, sign_extremes,
                    vary_mask)

__all__ = ["sign_extremes", "pattern_share", "extremes", "vary_mask", "BEST_TERMS",
           "COARSE", "CANDIDATES"]
