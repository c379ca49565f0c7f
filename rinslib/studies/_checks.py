"""Input checks shared by the studies (private)."""
from __future__ import annotations

import numpy as np

from ..errormodel import markov_terms, repeat_sigma
from ..schemes import Scheme


def _require_scheme(scheme) -> Scheme:
    """``scheme`` itself if it is a Scheme, else a TypeError (names are resolved at the edges)."""
    if not isinstance(scheme, Scheme):
        raise TypeError(f"scheme must be a rinslib.schemes.Scheme, got {type(scheme).__name__} "
                        "(resolve names with rinslib.catalogue.resolve_scheme)")
    return scheme


def _has_lab(errors) -> bool:
    """Whether sensor errors carry laboratory terms (Gauss-Markov or turn-on spread)."""
    return bool(np.any(markov_terms(errors)[0] > 0) or np.any(repeat_sigma(errors) > 0))
