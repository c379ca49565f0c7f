"""The probability that each sub-claim of the paper's claim 6 holds, setting by setting.

The sub-claims are those of :data:`rinslib.claims.simulation.COMPARISONS` (Option 5 lowest
of the five in every indicator; position and velocity more than 60 % below Option 1;
longitude, east velocity and yaw more than 30 % below Option 2, and below Option 4), keyed
here by their stored names.

Probability (exact, no sampling). Within one setting (preset, timing, case column of
:class:`rinslib.envelope.evaluate.Envelope`), draw one configuration (family, member, start)
of each option independently (:func:`configuration_weights`): by default from the family the
project adopted (:func:`rinslib.envelope.evaluate.adopted_family`), uniform over its members
and start stops; with ``families="all"``, the sensitivity, over every family of the option,
equally likely, uniform within each (the envelope's weights). Configurations whose timing
cannot be set are left out and the weights renormalised. The sub-claim's probability is, for a comparison with one other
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

__all__ = ["FAMILY_WEIGHTS", "SUB_CLAIMS", "claim_shares", "configuration_weights",
           "setting_probability"]

SUB_CLAIMS = {spec["key"]: {k: spec[k] for k in ("text", "others", "indicators", "factor")}
              for spec in _CLAIM6.values()}
"""The sub-claims of claim 6 by stored name: the other options compared, the indicators
(indices into :data:`rinslib.units.INDICATORS`) and the factor: the claim holds when ``x_5 <
factor * x_other`` in every listed indicator, against every listed option."""


FAMILY_WEIGHTS = ("adopted", "all")
"""Which reconstruction families a configuration is drawn from (:func:`configuration_weights`):
the adopted family only, or every family equally (the sensitivity)."""


def configuration_weights(env, option: str, families: str = "adopted") -> np.ndarray:
    """The weights of ``option``'s configurations in a draw of one configuration.

    Parameters
    ----------
    env : rinslib.envelope.evaluate.Envelope
    option : str
        An option of the envelope.
    families : {"adopted", "all"}
        ``"adopted"``: uniform over the configurations of the adopted family
        (:func:`rinslib.envelope.evaluate.adopted_family`); ``"all"``: the envelope's weights
        (every family equally likely, uniform within each).

    Returns
    -------
    numpy.ndarray
        (C,) weights summing to 1.

    Raises
    ------
    ValueError
        For another ``families``, or an envelope that holds no configuration of the adopted
        family.
    """
    from .evaluate import adopted_family
    from ..validation import one_of

    one_of(families, FAMILY_WEIGHTS, "families")
    w = np.asarray(env.weights[option], float)
    if families == "all":
        return w
    label = adopted_family(option)
    keep = np.array([c[0] == label for c in env.configs[option]])
    if not keep.any():
        raise ValueError(f"the envelope holds no configuration of {option}'s adopted family "
                         f"{label!r}")
    w = np.where(keep, w, 0.0)
    return w / w.sum()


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


def _has_adopted(env) -> bool:
    from .evaluate import adopted_family

    configs = getattr(env, "configs", None)
    return configs is not None and all(
        o in configs and any(c[0] == adopted_family(o) for c in configs[o]) for o in env.options)


def claim_shares(env, candidate: str = "option5", families: str | None = None) -> dict:
    """The probability, per setting, that each sub-claim of claim 6 holds (module docstring).

    Parameters
    ----------
    env : rinslib.envelope.evaluate.Envelope
    candidate : str
        The option claimed best.
    families : {"adopted", "all"}, optional
        The families the configurations are drawn from (:func:`configuration_weights`).
        Default: ``"adopted"`` when every option of the envelope holds its adopted family
        (the project's families, :func:`rinslib.envelope.evaluate.option_members`), else
        ``"all"`` (families given by the caller: the envelope's own weights); each result
        names the one used.

    Returns
    -------
    dict
        ``{sub-claim: {"text", "families", "by_setting" (P, G, K) array of probabilities (preset,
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
    if families is None:
        families = "adopted" if _has_adopted(env) else "all"
    w = {o: configuration_weights(env, o, families) for o in env.options}
    vc, wc = env.values[candidate], w[candidate]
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
                        [(env.values[o][:, p, g, k], w[o]) for o in spec["others"]],
                        spec["indicators"], spec["factor"])
        out[key] = {"text": spec["text"], "families": families, "by_setting": grid,
                    "holds_everywhere": bool(tied(np.nanmin(grid), 1.0)),
                    "fails_everywhere": bool(tied(np.nanmax(grid), 0.0))}
    return out
