"""The linear error model of one scheme at its own start or at each of several start positions.

:func:`linear_statistics` gives the exact statistics of the paper's Table 6 indicators
(:func:`rinslib.studies.linear.analyse`), :func:`error_budget` the share of each sensor-error term
(:func:`rinslib.errormodel.budget`). ``starts=None`` runs the scheme as it is; a tuple of
positions K runs ``scheme.with_start(K)`` for each (the same trajectory shifted in time), after
checking the estimate of all of them together against the budget. Both use the output grid of
:mod:`rinslib.studies.grid` (a given ``dt`` exactly or refused). SI units: m, m/s, rad; s, h.
"""
from __future__ import annotations

from ..errormodel import (budget, estimate_linear_model, noise_levels, parameter_vector,
                          unit_responses)
from ..validation import check_budget
from .linear import analyse
from .grid import output_times, requested_step

__all__ = ["LINEAR_STAGES", "linear_statistics", "error_budget"]

LINEAR_STAGES = ("unit responses", "statistics")
"""The stages of one start reported to ``progress``."""


def _by_start(scheme, turntable, hours, dt, starts, force, keep_states, progress, one):
    """``one(scheme at a start, step, say)`` for each start, after the estimate of them all."""
    step = requested_step(scheme, turntable, dt)
    schemes = [scheme] if starts is None else [scheme.with_start(k) for k in starts]
    if len(schemes) > 1:
        est = estimate_linear_model(scheme, turntable, keep_states=keep_states,
                                    times=output_times(scheme, turntable, hours, step, force))
        est["seconds"] *= len(schemes)
        check_budget(est, f"the linear model at {len(schemes)} start positions",
                     "hours, raise dt or give one start position", force)
    say = progress or (lambda name: None)
    return [one(s, step, say if starts is None else
                (lambda name, k=k: say(f"start {k}: {name}")))
            for s, k in zip(schemes, starts or (None,))]


def linear_statistics(scheme, turntable, errors, hours: float = 24.0, case: str = "a",
                      dt: float | None = None, starts=None, force: bool = False,
                      progress=None) -> list[dict]:
    """Per start: ``{"scheme", "period" (s), "expected"}`` (:func:`rinslib.errormodel.
    table6_expected` of case ``a`` or ``b``, SI); ``progress(stage name)`` as each starts."""
    def one(s, step, say):
        say(LINEAR_STAGES[0])
        resp = unit_responses(s, turntable, hours, times=output_times(s, turntable, hours,
                                                                      step, force), force=force)
        say(LINEAR_STAGES[1])
        res = analyse(s, errors, turntable, hours, case=case, responses=resp, force=force)
        return {"scheme": s, "period": res["responses"].period, "expected": res["expected"]}

    return _by_start(scheme, turntable, hours, dt, starts, force, True, progress, one)


def error_budget(scheme, turntable, errors, hours: float = 24.0, dt: float | None = None,
                 starts=None, force: bool = False, progress=None) -> list[dict]:
    """Per start: ``{"scheme", "budget"}`` (:func:`rinslib.errormodel.budget` with the
    laboratory terms of ``errors``, SI); ``progress(stage name)`` as each stage starts."""
    def one(s, step, say):
        say(LINEAR_STAGES[0])
        resp = unit_responses(s, turntable, hours, keep_states=False, force=force,
                              times=output_times(s, turntable, hours, step, force))
        say(LINEAR_STAGES[1])
        return {"scheme": s, "budget": budget(resp, parameter_vector(errors),
                                              *noise_levels(errors), lab=errors)}

    return _by_start(scheme, turntable, hours, dt, starts, force, False, progress, one)
