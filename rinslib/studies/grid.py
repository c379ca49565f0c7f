"""The output grid of the linear model's statistics: the step and the output times of a run.

A step the user gives is used exactly or refused (it must divide the scheme's cycle, so the
grid takes a whole number of steps per cycle); without one the step adapts: the divisor of the
cycle nearest 10 s (:func:`rinslib.errormodel.output_step`), whatever the cycle. The grid
takes whole steps and ends on the end of the run itself, so the last output is the value at
``hours``.
Times in s, durations in h.
"""
from __future__ import annotations

import math

import numpy as np

from ..errormodel import estimate_output_grid
from ..errormodel import output_step as model_step
from ..turntable import Trajectory, Turntable
from ..validation import InputError, check_budget, positive_number

__all__ = ["requested_step", "output_times"]


def requested_step(scheme, turntable: Turntable, dt: float | None = None) -> float | None:
    """The step to request for ``dt`` (s): exactly ``dt`` if it divides the cycle (relative
    1e-9), None (the default, adapted by the model) if None; :class:`InputError` on ``dt``
    naming the nearest dividing steps otherwise."""
    if dt is None:
        return None
    dt = positive_number(dt, "dt")
    cycle = Trajectory(scheme, turntable).cycle_time
    n = max(1, round(cycle / dt))
    if abs(cycle / n - dt) > 1e-9 * dt:
        k = cycle / dt
        near = sorted({cycle / max(1, math.ceil(k)), cycle / max(1, math.floor(k))})
        raise InputError("dt", f"{dt:g} s does not divide the {cycle:g} s cycle of "
                               f"{scheme.name!r} (the output grid takes a whole number of steps "
                               f"per cycle): use {' or '.join(f'{x:.10g} s' for x in near)}")
    return dt


def output_times(scheme, turntable: Turntable | None, hours: float, dt: float | None = None,
                 force: bool = False) -> np.ndarray:
    """``0, step, 2 step, ...`` and the end ``hours * 3600`` itself (s) when it is not on a step.

    The step is the divisor of the cycle nearest to ``dt`` (to 10 s if None); refused
    (:class:`InputError` on ``hours``) for a run shorter than one step, and
    (``ResourceLimitError``) for a grid over the budget unless ``force``.
    """
    hours = positive_number(hours, "hours")
    step = model_step(Trajectory(scheme, turntable or Turntable()).cycle_time, dt)
    end = hours * 3600.0
    if end * (1 + 1e-12) < step:
        raise InputError("hours", f"{hours:g} ({end:g} s) is shorter than one output step "
                                  f"({step:.6g} s): lengthen hours or shorten dt")
    n_t = math.floor(end * (1 + 1e-12) / step) + 2
    check_budget(estimate_output_grid(n_t), "the linear model", "hours or raise dt", force)
    grid = np.arange(0.0, end * (1 + 1e-12), step)
    if end - grid[-1] > 1e-9 * step:
        grid = np.append(grid, end)
    return grid
