"""Attitude residuals of schemes (the paper's Section 4, chapter 2) and the cycle means of the
navigation forcing that explain a scheme's 24 h errors (:func:`cycle_residuals`).

Built on the closed forms (:mod:`rinslib.modulation`, :mod:`rinslib.closed_forms`) and the
linear error model. Residual curves run at unit turntable rate (``dwell`` = omega T_dwell, rad):
drift in eps/omega, scale factor per unit, installation per rad; areas in rad times rad swept.
"""
from __future__ import annotations

import numpy as np

from ..catalogue import get_scheme
from ..closed_forms import ERROR_COMPONENTS, ERRORS, derive, unit_increment
from ..modulation import (profile_effect, profile_residual_curves, residual_components,
                          residual_curves, residual_over_horizon, rotation_angle, scheme_metrics)
from ..schemes import Scheme
from ..turntable import Turntable
from ._checks import _require_scheme
from .catalogue import schemes_by_option

__all__ = ["swept_angles", "common_horizon", "residual_metrics", "component_maxima", "reading_maxima",
           "profile_effect_percent", "profile_effects", "claim4", "horizon_curves",
           "increment_expressions", "drift_matrix_entries"]


def swept_angles(schemes) -> list[float]:
    """The angle each scheme's cycle sweeps (rad, :func:`rinslib.modulation.rotation_angle`)."""
    return [rotation_angle(s) for s in schemes]


def common_horizon(schemes) -> float:
    """The longest cycle among ``schemes`` (rad of swept angle), the horizon of areas and curves."""
    return max(swept_angles(schemes))


def residual_metrics(schemes, error: str, dwell=0.0, combine: str = "sum") -> dict:
    """``scheme_metrics`` of each scheme for one unit error over their common horizon.

    Returns ``{"horizon": rad, "metrics": [max, mean, area (3,), repeats per scheme]}``.
    """
    h = common_horizon(schemes)
    return {"horizon": h, "metrics": [
        scheme_metrics(s, (error,), rate=1.0, dwell=dwell, horizon=h, combine=combine)[error]
        for s in schemes]}


def component_maxima(schemes, dwell=0.0) -> dict:
    """Max |phi| over the cycle and axes of every single gyro error component, per scheme."""
    return {"components": list(ERROR_COMPONENTS),
            "maxima": [np.abs(residual_components(s, 1.0, dwell)).max(axis=(0, 1))
                       for s in schemes]}


def reading_maxima(sequences=None) -> list[dict]:
    """Max scale-factor residual (x, y, z) of letter strings or schemes under each reading.

    Default the catalogue's options 1 and 2; one record per item: ``string``, ``inner``
    (axis assignment), ``max`` ``{reading: (3,)}`` and ``unrealisable`` ``{reading: why}``.
    """
    if sequences is None:
        sequences = [get_scheme("option1"), get_scheme("option2")]
    out = []
    for item in sequences:
        seq, inner = (item.sequence, item.inner_axis) if isinstance(item, Scheme) else (item, "y")
        rec = {"string": seq, "inner": inner, "max": {}, "unrealisable": {}}
        for rd in ("imu", "base", "gimbal"):
            try:
                sch = Scheme.from_sequence(seq, reading=rd, inner_axis=inner)
                rec["max"][rd] = scheme_metrics(sch, ("scale",))["scale"]["max"]
            except ValueError as exc:
                rec["unrealisable"][rd] = str(exc)
        out.append(rec)
    return out


def profile_effect_percent(scheme: Scheme, accels, rate: float, dwell=0.0) -> np.ndarray:
    """``100 max |phi_trapezoid - phi_constant| / max |phi_constant|`` (unit drift) per acceleration."""
    d, ref = profile_effect(_require_scheme(scheme), accels, rate, dwell)
    return 100 * d / ref


def profile_effects(schemes, accels, rate: float) -> list[dict]:
    """Per scheme: the drift ``percent`` (:func:`profile_effect_percent`) and the largest profile
    change of the scale-factor and installation residuals at the smallest acceleration (rad)."""
    out = []
    for s in schemes:
        tt = Turntable(rate=rate, accel=min(accels), dwell=0.0)
        worst = max(np.abs(profile_residual_curves(s, tt, e) - residual_curves(s, e)).max()
                    for e in ("scale", "install"))
        out.append({"percent": profile_effect_percent(s, accels, rate), "scale_install": worst})
    return out


def _word(smaller, equal) -> str:
    return ("smaller" if all(smaller) else "equal" if all(equal) else
            "larger" if not any(smaller) and not any(equal) else "mixed")


def claim4(schemes, dwell=0.0, tol: float = 1e-9) -> dict:
    """Claim 4 (attitude residuals) on options 1, 2, 4 and 5 of ``schemes``.

    Returns ``{"options", "status", error: {"max" | "mean" | "area": {option: (3,)},
    "equal_32_64": bool, "vs": {2 | 1: smaller | equal | larger | mixed (y and z of options 4
    and 5)}, "smallest": {"mean" | "area": [winning options per axis]}, "option5": {"mean" |
    "area": alone | ties | not}}}``, residuals at unit rate over the common horizon.
    """
    by = schemes_by_option(schemes)
    if not {1, 2, 4, 5} <= set(by):
        raise ValueError("claim 4 needs options 1, 2, 4 and 5 in the catalogue")
    h = common_horizon(schemes)
    met = {o: scheme_metrics(s, rate=1.0, dwell=dwell, horizon=h) for o, s in by.items()}
    opts = sorted(by)
    out = {"options": opts, "status": {o: by[o].status for o in opts}}
    for err in ERRORS:
        rec = {k: {o: met[o][err][k] for o in opts} for k in ("max", "mean", "area")}
        mx = rec["max"]
        rec["equal_32_64"] = bool(np.allclose(mx[4], mx[5], rtol=1e-9, atol=tol))
        yz = [(o, k) for o in (4, 5) for k in (1, 2)]
        rec["vs"] = {ref: _word([bool(mx[o][k] < mx[ref][k] - tol) for o, k in yz],
                                [bool(abs(mx[o][k] - mx[ref][k]) <= tol) for o, k in yz])
                     for ref in (2, 1)}
        rec["smallest"], rec["option5"] = {}, {}
        for key in ("mean", "area"):
            val = rec[key]
            best = []
            for k in range(3):
                lo = min(val[o][k] for o in opts)
                best.append([o for o in opts if val[o][k] <= lo + 1e-6 * max(1.0, lo)])
            rec["smallest"][key] = best
            rec["option5"][key] = ("alone" if all(b == [5] for b in best) else
                                   "ties" if all(5 in b for b in best) else "not")
        out[err] = rec
    return out


def horizon_curves(schemes, error: str) -> list:
    """``(x, phi)`` of each scheme over the common horizon (:func:`rinslib.modulation.
    residual_over_horizon`)."""
    h = common_horizon(schemes)
    return [residual_over_horizon(s, error, h) for s in schemes]


def increment_expressions(kind: str, error: str) -> list:
    """The sympy attitude increment (x, y, z) of one move of the ``kind`` gimbal, unit ``error``."""
    v = unit_increment(kind, error)
    return [v[k] for k in range(3)]


def drift_matrix_entries(kind: str = "outer") -> list:
    """The nine simplified sympy entries ``J_ij`` of the drift matrix ``int C_p^b dt`` of one move."""
    import sympy as sp

    J = derive().forms[kind]["J"]
    J = sp.Matrix(J) if isinstance(J, list) else J
    return [sp.simplify(J[i, j]) for i in range(3) for j in range(3)]
