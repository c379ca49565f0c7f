"""The constrained search over rotation schemes: every sequence meeting the constraints
(:class:`rinslib.design.Constraints`, or the documented set of a reconstructed option), ranked
by a residual objective (:func:`rinslib.design.search`) or by a navigation objective
(:func:`rinslib.design.navsearch.nav_search`: cycle-mean residuals as equivalent tilt, the
Schuler excitation, or the exact 24 h linear model on the best few).
"""
from __future__ import annotations

from ..design import OBJECTIVES, OPTION3, OPTION5, Constraints, search
from ..design.navsearch import nav_search

__all__ = ["residual_objectives", "constraints", "scheme_search"]

_RECONSTRUCTIONS = {"option3": OPTION3, "option5": OPTION5}
"""The documented constraint sets of the reconstructed options."""
_NAVIGATION_OBJECTIVES = ("mean_residual_worst", "mean_residual_rss", "schuler_periodic",
                          "nav_24h")
"""The navigation objectives (the others are :func:`residual_objectives`)."""


def residual_objectives() -> dict:
    """The residual objectives: name -> description (:data:`rinslib.design.OBJECTIVES`)."""
    return dict(OBJECTIVES)


def constraints(preset: str | None = None, **given) -> Constraints:
    """The constraint set of ``preset`` (``"option3"`` or ``"option5"``), else
    ``Constraints(**given)``."""
    return _RECONSTRUCTIONS[preset] if preset else Constraints(**given)


def scheme_search(cons: Constraints, objective: str = "paper", *, limit: int = 2_000_000,
                  max_candidates: int | None = None, turntable=None, errors="default",
                  rerank: int = 5, sample=None, seed: int = 0, every_start: bool = True,
                  force: bool = False, progress=None):
    """The search result: :func:`rinslib.design.search` for a residual objective;
    :func:`rinslib.design.navsearch.nav_search` for a navigation one (the cycle-mean objectives
    worst over the start stops when ``every_start``; ``sample`` None samples only when the
    enumeration exceeds the budget). Returns ``(result, objective as ranked)``."""
    if objective not in _NAVIGATION_OBJECTIVES:
        return search(cons, objective=objective, limit=limit, max_candidates=max_candidates,
                      force=force, progress=progress), objective
    if every_start and objective in ("mean_residual_worst", "mean_residual_rss"):
        objective += "_starts"
    return nav_search(cons, objective, turntable, errors, rerank=rerank,
                      sample="auto" if sample is None else sample, seed=seed,
                      max_candidates=max_candidates, force=force), objective
