"""One cycle of one scheme at unit turntable rate: the attitude residuals of a unit gyro error
(the paper's Section 4) and the east/north velocity errors (Section 5).

The timing enters as omega times the dwell after each stop (rad), the only timing that
matters once the numbers are normalised: residuals per unit error (drift in eps/omega),
velocity errors in g/omega per unit error (:mod:`rinslib.modulation`, :mod:`rinslib.velocity`).
The dwell after a stop is the scheme's own where its table gives one (a ``dwell_s`` column),
the turntable's elsewhere, as in the trajectory of every other study.
"""
from __future__ import annotations

import numpy as np

from ..catalogue import paper_options
from ..turntable import Turntable
from ..modulation import rotation_angle, scheme_metrics
from ..validation import one_of
from ..velocity import SOURCES, velocity_metrics

__all__ = ["omega_dwells", "attitude_residuals", "velocity_errors"]


def omega_dwells(scheme, turntable: Turntable | None = None) -> np.ndarray:
    """Omega times the dwell after each stop (rad): the move's own dwell, else the turntable's."""
    tt = turntable or Turntable()
    return tt.rate * np.array([tt.dwell if m.dwell is None else m.dwell for m in scheme.moves])


def attitude_residuals(scheme, error: str, turntable: Turntable | None = None,
                       combine: str = "sum") -> dict:
    """:func:`rinslib.modulation.scheme_metrics` of one unit gyro ``error`` (``max``, ``mean``,
    ``area`` per axis, ``repeats``) over the longest rotation of the paper's options
    (``horizon``, rad), plus the scheme's own ``rotation`` (rad)."""
    horizon = max(rotation_angle(s) for s in paper_options())
    m = scheme_metrics(scheme, errors=(error,), rate=1.0, dwell=omega_dwells(scheme, turntable),
                       horizon=horizon, combine=combine)[error]
    return {**m, "horizon": horizon, "rotation": rotation_angle(scheme)}


def velocity_errors(scheme, source: str = "all", turntable: Turntable | None = None,
                    combine: str = "sum") -> dict:
    """:func:`rinslib.velocity.velocity_metrics` of one error ``source`` (``max``, ``mean``,
    ``final``: east, north) at unit rate and g."""
    one_of(source, SOURCES, "source")
    return velocity_metrics(scheme, sources=(source,), rate=1.0,
                            dwell=omega_dwells(scheme, turntable), g=1.0, combine=combine)[source]
