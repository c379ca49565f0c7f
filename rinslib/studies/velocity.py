"""Velocity errors of schemes on a static base (the paper's Section 5, chapter 3), from
:mod:`rinslib.velocity`: unit turntable rate and g, ``dwell`` = omega T_dwell (rad); velocity
errors in g/omega per unit error.
"""
from __future__ import annotations

import numpy as np

from ..schemes import Scheme
from ..velocity import (source_vector, velocity_components, velocity_curves, velocity_metrics,
                        velocity_over_horizon)
from ._checks import _require_scheme
from .catalogue import schemes_by_option
from .residuals import common_horizon

__all__ = ["scheme_velocity_metrics", "position_velocities", "claim5", "velocity_horizon_curves"]


def scheme_velocity_metrics(schemes, sources, dwell=0.0, combine: str = "sum") -> list[dict]:
    """:func:`rinslib.velocity.velocity_metrics` of each scheme at unit rate and g."""
    return [velocity_metrics(s, sources, rate=1.0, dwell=dwell, g=1.0, combine=combine)
            for s in schemes]


def position_velocities(scheme: Scheme, source: str = "all", dwell=0.0,
                        combine: str = "sum") -> np.ndarray:
    """East/north velocity error (N+1, 2) after every position of one cycle, unit rate and g."""
    return velocity_curves(_require_scheme(scheme), source, rate=1.0, dwell=dwell, g=1.0,
                           combine=combine)


def claim5(schemes, dwell=0.0) -> dict:
    """Claim 5 (velocity errors) on the catalogue options among ``schemes`` (4 and 5 needed).

    Returns ``options``, ``status``; per option ``complete`` (the scale-factor velocity error
    back to 0 after a cycle, to 1e-9 of its peak), ``final`` and ``peak`` (|dv| of it) and
    ``mean`` (2,) the mean |dv| over the positions, source ``all``; ``smallest`` (east,
    north) the options with the smallest mean.
    """
    by = schemes_by_option(schemes)
    if not {4, 5} <= set(by):
        raise ValueError("claim 5 needs options 4 and 5 in the catalogue")
    opts = sorted(by)
    out = {"options": opts, "status": {o: by[o].status for o in opts}, "complete": {},
           "final": {}, "peak": {}}
    e = source_vector("scale")
    for o in opts:
        V, _ = velocity_components(by[o], 1.0, dwell, 1.0)
        final = np.abs(V[-1][:, e != 0]).max()
        peak = np.abs(V[:, :, e != 0]).max()
        out["complete"][o] = bool(final <= 1e-9 * max(1.0, peak))
        out["final"][o], out["peak"][o] = final, peak
    out["mean"] = {o: velocity_metrics(by[o], ("all",), 1.0, dwell, 1.0)["all"]["mean"]
                   for o in opts}
    out["smallest"] = []
    for k in range(2):
        lo = min(out["mean"][o][k] for o in opts)
        out["smallest"].append([o for o in opts if out["mean"][o][k] <= lo + 1e-9 * max(1.0, lo)])
    return out


def velocity_horizon_curves(schemes, source: str = "all") -> list:
    """``(x, dv)`` of each scheme over the common horizon (:func:`rinslib.velocity.
    velocity_over_horizon`)."""
    h = common_horizon(schemes)
    return [velocity_over_horizon(s, source, h) for s in schemes]
