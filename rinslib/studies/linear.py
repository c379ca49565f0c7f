"""The exact linear error model in one call: the Table-6 statistics of schemes.

Built on :mod:`rinslib.errormodel`; every quantity is SI (m, m/s, rad).
"""
from __future__ import annotations

import numpy as np

from ..errormodel import (STATES, ErrorModel, Responses, noise_levels, parameter_vector,
                          statistics, table6_expected, unit_responses)
from ..schemes import Scheme
from ..sensors import SensorErrors
from ..terms import N_TERMS
from ..turntable import Turntable
from ..units import MC_CASES
from ._checks import _require_scheme
from ..docparams import shared_parameters

__all__ = ["analyse", "linear_table6", "linear_indicators", "error_model_summary"]


@shared_parameters
def analyse(scheme: Scheme, errors, turntable: Turntable | None = None, hours: float = 24.0,
            case: str = "a", model: ErrorModel | None = None, dt: float | None = None,
            responses: Responses | None = None, force: bool = False) -> dict:
    """Exact Monte Carlo statistics of one scheme (the linear model's Table 6).

    Parameters
    ----------
    {scheme}
    errors : rinslib.sensors.SensorErrors
        Case ``"a"``: the constant errors, fixed in every run, noise per run; case ``"b"``:
        the standard deviations of constant errors drawn per run with zero mean
        (``SensorErrors.draw``), plus noise; plus the laboratory terms (Gauss-Markov bias
        states, turn-on bias spread: ``statistics(..., lab=errors)``) when it has them.
    {turntable}
    {hours}
    {case}
    {model}
    dt : float or None
        Output step (s).
    responses : rinslib.errormodel.Responses, optional
        Unit responses already computed for this scheme and turntable (reused).
    {force}

    Returns
    -------
    dict
        ``responses`` (:class:`~rinslib.errormodel.Responses`), ``stats``
        (:class:`~rinslib.errormodel.Statistics`) and ``expected``
        (:func:`~rinslib.errormodel.table6_expected`), SI units (m, m/s, rad).
    """
    _require_scheme(scheme)
    if case not in MC_CASES:
        raise ValueError(f"unknown Monte Carlo case {case!r}; known: {', '.join(MC_CASES)}")
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    resp = responses or unit_responses(scheme, turntable, hours, model=model, dt=dt,
                                       force=force)
    if case == "a":  # lab=errors: the laboratory terms (Gauss-Markov, turn-on spread), if any
        st = statistics(resp, p, arw, vrw, "a", lab=errors)
    else:
        st = statistics(resp, np.zeros(N_TERMS), arw, vrw, "b", sigma=np.abs(p), lab=errors)
    return {"responses": resp, "stats": st, "expected": table6_expected(st)}


@shared_parameters
def linear_table6(schemes, errors, model: ErrorModel | None = None, hours: float = 24.0) -> dict:
    """The Table-6 analogue of the linear model for several schemes, both Monte Carlo cases.

    Parameters
    ----------
    {schemes}
    errors : rinslib.sensors.SensorErrors
        Case a: the fixed error values; case b: the standard deviations of the draws.
    {model}
    {hours}

    Returns
    -------
    dict
        ``{(scheme name, case): analysis}`` of :func:`analyse` (SI), cases ``"a"`` then
        ``"b"`` per scheme.
    """
    return {(s.name, case): analyse(s, errors, hours=hours, case=case, model=model)
            for s in schemes for case in ("a", "b")}


def linear_indicators(schemes, errors: SensorErrors | None = None, case: str = "b",
                      metric: str = "max_rms", hours: float = 24.0,
                      turntable: Turntable | None = None) -> np.ndarray:
    """The (n, 7) SI indicators ``metric`` of :func:`analyse` for each scheme (default preset)."""
    errors = SensorErrors.from_preset("default") if errors is None else errors
    out = []
    for s in schemes:
        r = analyse(s, errors, turntable=turntable, hours=hours, case=case)
        if metric not in r["expected"]:
            raise ValueError(f"unknown metric {metric!r}; known: {', '.join(r['expected'])}")
        out.append(np.asarray(r["expected"][metric], dtype=float))
    return np.array(out).reshape(len(out), -1)


def error_model_summary(model: ErrorModel) -> dict:
    """The system matrix ``F`` (SI), its ``states``, the mode ``periods`` (s), the site ``lat`` (rad)."""
    return {"F": model.F, "states": list(STATES), "periods": model.periods(), "lat": model.site.lat}
