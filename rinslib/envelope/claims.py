"""The probability that each sub-claim of the paper's claim 6 holds, setting by setting.

The sub-claims are those of :data:`rinslib.claims.simulation.COMPARISONS` (Option 5 lowest
of the five in every indicator; position and velocity more than 60 % below Option 1;
longitude, east velocity and yaw more than 30 % below Option 2, and below Option 4), keyed
here by their stored names.

Probability (exact, no sampling). Within one setting (preset, timing, case column of
:class:`rinslib.envelope.evaluate.Envelope`), draw one configuration (family, member, start)
of each option independently with the envelope's weights (uniform within a family, the
option's families equal; configurations whose timing cannot be set are left out and the
weights renormalised). The sub-claim's probability is, for a comparison with one other
option ``o``, ``sum_{c5, co} w_c5 w_co [claim holds for (c5, co)]``; for "lowest in every
indicator" the other options are independent given ``c5``, so it is
``sum_c5 w_c5 prod_o sum_co w_co [x_c5,i < x_co,i for every i]``. The settings are a grid
the book chose, not a distribution: :func:`claim_shares` gives the probability per setting
and never a mean over the grid. The case columns ``a-worst`` and ``a-best`` put each scheme's
worst or best sign pattern (chosen per scheme and indicator) into the same draws: a
sensitivity, not a distribution of sensors.
"""
from __future__ import annotations

import numpy as np

from ..claims.simulation import COMPARISONS as _CLAIM6
from ..ties import tied

__all__ = ["SUB_CLAIMS", "claim_shares", "setting_probability"]

SUB_CLAIMS = {spec["key"]: {k: spec[k] for k in ("text", "others", "indicators", "factor")}
              for spec in _CLAIM6.values()}
"""The sub-claims of claim 6 by stored name: the other options compared, the indicators
(indices into :data:`rinslib.units.INDICATORS`) and the factor: the claim holds when ``x_5 <
factor * x_other`` in every listed indicator, against every listed option."""


def _finite(x, w):
    ok = np.all(np.isfinite(x), axis=1)
    w = np.where(ok, w, 0.0)
    total = w.sum()
    return x, (w / total if total > 0 else w), total > 0


def setting_probability(cand, cand_w, others, indicators, factor: float = 1.0) -> float:
    """Probability that the candidate is below ``factor`` times every other option.

    Parameters
    ----------
    cand : array_like
        (C, 7) the candidate's indicators (SI) at one setting, one row per configuration.
    cand_w : array_like
        (C,) weights of the candidate's configurations.
    others : sequence of (array_like, array_like)
        ``(x (Co, 7), w (Co,))`` of each other option at the same setting.
    indicators : sequence of int
        Indicator indices compared.
    factor : float
        The claim is ``cand_i < factor * other_i`` (and not a tie within
        :data:`rinslib.ties.TIE_RTOL`) for every listed indicator and option.

    Returns
    -------
    float
        The probability in [0, 1] over independent weighted draws of one configuration per
        option (NaN when an option has no finite configuration).
    """
    idx = list(indicators)
    x, w, ok = _finite(np.asarray(cand, float), np.asarray(cand_w, float))
    if not ok:
        return float("nan")
    prob = np.ones(len(x))
    for xo, wo in others:
        xo, wo, ok = _finite(np.asarray(xo, float), np.asarray(wo, float))
        if not ok:
            return float("nan")
        a, b = x[:, None, idx], factor * xo[None, :, idx]
        holds = np.all((a < b) & ~tied(a, b), axis=2)  # (C, Co); a tie is not "below"
        prob *= holds @ wo
    return float(w @ prob)


def claim_shares(env, candidate: str = "option5") -> dict:
    """The share of the envelope in which each sub-claim of claim 6 holds (module docstring).

    Parameters
    ----------
    env : rinslib.envelope.evaluate.Envelope
    candidate : str
        The option claimed best.

    Returns
    -------
    dict
        ``{sub-claim: {"text", "by_setting" (P, G, K) array of probabilities (preset,
        timing, case column), "holds_everywhere" (bool: probability 1 in every setting, within
        :data:`rinslib.ties.TIE_RTOL`), "fails_everywhere" (probability 0 in every
        setting)}}`` for the sub-claims of :data:`SUB_CLAIMS` whose options are all in the
        envelope.

    Raises
    ------
    ValueError
        If the candidate is not in the envelope.
    """
    if candidate not in env.options:
        raise ValueError(f"the candidate {candidate!r} is not in the envelope")
    vc, wc = env.values[candidate], env.weights[candidate]
    P, G, K = vc.shape[1:4]
    out = {}
    for key, spec in SUB_CLAIMS.items():
        if not all(o in env.options for o in spec["others"]):
            continue
        grid = np.full((P, G, K), np.nan)
        for p in range(P):
            for g in range(G):
                for k in range(K):
                    grid[p, g, k] = setting_probability(
                        vc[:, p, g, k], wc,
                        [(env.values[o][:, p, g, k], env.weights[o]) for o in spec["others"]],
                        spec["indicators"], spec["factor"])
        out[key] = {"text": spec["text"], "by_setting": grid,
                    "holds_everywhere": bool(tied(np.nanmin(grid), 1.0)),
                    "fails_everywhere": bool(tied(np.nanmax(grid), 0.0))}
    return out
