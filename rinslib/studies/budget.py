"""Error budgets: the share of each sensor-error term in the indicators (:func:`budgets`), why
a scheme wins (the cycle means of the modulated forcing, :func:`cycle_residuals`, and the mean
tilt each term leaves, :func:`mean_tilts`) and noise-free nonlinear runs with one group of
constant errors at a time (:func:`error_source_breakdown`).

SI inside (m, m/s, rad); the nonlinear breakdown in the display units of its indicator.
"""
from __future__ import annotations

import math

import numpy as np

from .. import ties
from ..errormodel import (ErrorModel, budget, cycle_segments, forcing_period_cycles,
                          noise_levels, parameter_vector, unit_forcing, unit_responses)
from ..quadrature import gauss_nodes
from ..schemes import Scheme
from ..sensors import SensorErrors
from ..terms import N_TERMS, PARAM_GROUPS, PARAMS, TERMS
from ..turntable import Trajectory, Turntable
from ..units import INDICATOR_NAMES
from ._checks import _require_scheme
from ..docparams import shared_parameters

__all__ = ["cycle_residuals", "budgets", "scheme_budget", "EARTH_RADIUS_M", "mean_tilts",
           "ERROR_GROUPS", "error_source_breakdown"]

@shared_parameters
def cycle_residuals(scheme: Scheme, turntable: Turntable | None = None,
                    model: ErrorModel | None = None, nodes: int = 8) -> dict:
    """Why a scheme wins: the cycle averages of the modulated forcing and of its integral.

    ``r(t) = int_0^t u ds`` is the cumulative residual of the periodic forcing; the model
    responds to its cycle mean as to an *initial error* ``-r_mean`` in attitude (``+r_mean``
    in velocity): a mean heading residual gives a 24 h position error of about
    ``R cos L |r_mean,U|``, a mean tilt a Schuler oscillation of about ``R |r_mean,EN|``
    (derivation in :mod:`rinslib.design.navigation`).

    Parameters
    ----------
    {scheme}
    {turntable}
    {model}
    nodes : int
        Gauss-Legendre nodes per move piece.

    Returns
    -------
    dict
        ``mean_forcing`` (5, 24) = ``(1/T) int_0^T u`` (zero for a cancelling scheme),
        ``mean_residual`` (5, 24) = ``(1/T) int_0^T (T - s) u(s) ds`` (rad or m/s per SI
        parameter unit) and ``period`` T (s); rows ``(gyro E, N, U, accel E, N)`` in n.
    """
    turntable = turntable or Turntable()
    model = model or ErrorModel()
    traj = Trajectory(_require_scheme(scheme), turntable)
    k = forcing_period_cycles(traj)
    T = k * traj.cycle_time
    pieces, dwells = cycle_segments(traj, k, 2.0, 0.2)
    s, w = gauss_nodes(nodes)
    L = pieces[:, 1] - pieces[:, 0]
    tq = (pieces[:, :1] + L[:, None] * s[None, :]).ravel()
    wq = (L[:, None] * w[None, :]).ravel()
    U = unit_forcing(traj, model, tq)                                    # (Q, 5, 24)
    Ud = unit_forcing(traj, model, dwells.mean(axis=1)) if len(dwells) else np.zeros((0, 5, N_TERMS))
    a, b = dwells[:, 0], dwells[:, 1]
    mean_u = (np.einsum("q,qij->ij", wq, U) + np.einsum("d,dij->ij", b - a, Ud)) / T
    # int_a^b (T - s) ds = (b - a) (T - (a + b) / 2)
    wr = (b - a) * (T - 0.5 * (a + b))
    mean_r = (np.einsum("q,qij->ij", wq * (T - tq), U) + np.einsum("d,dij->ij", wr, Ud)) / T
    return {"mean_forcing": mean_u, "mean_residual": mean_r, "period": T}


EARTH_RADIUS_M = 6.37e6
"""Round mean Earth radius of the ``R |mean tilt|`` estimate of the Schuler amplitude (m)."""


@shared_parameters
def budgets(schemes, stats: dict, errors) -> dict:
    """The error budget (:func:`rinslib.errormodel.budget`) of every scheme.

    Parameters
    ----------
    {schemes}
    stats : dict
        :func:`rinslib.studies.linear_table6` of the schemes (its case-a responses are reused).
    errors : rinslib.sensors.SensorErrors
        Each constant term's standard deviation and the noise levels.

    Returns
    -------
    dict
        ``{scheme name: budget dict}`` (shares, SI ``rms_total``).
    """
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    return {s.name: budget(stats[s.name, "a"]["responses"], p, arw, vrw, lab=errors)
            for s in schemes}


def scheme_budget(evaluation) -> dict:
    """The error budget of an :class:`rinslib.Evaluation`'s scheme in its settings (SI)."""
    model = ErrorModel(site=evaluation.site)
    resp = unit_responses(evaluation.scheme, evaluation.turntable, evaluation.hours,
                          model=model, dt=evaluation.dt)
    arw, vrw = noise_levels(evaluation.errors)
    return budget(resp, parameter_vector(evaluation.errors), arw, vrw, lab=evaluation.errors)


def mean_tilts(schemes, errors, model: ErrorModel | None = None) -> list[dict]:
    """The cycle-mean attitude residual (:func:`cycle_residuals`) of each scheme for ``errors``.

    Per scheme: ``tilt`` (3,) the mean tilt E, N and yaw U summed over the terms (rad), the
    three ``largest_terms`` and ``schuler_amplitude`` = R |mean tilt| (m), the amplitude of
    the Schuler oscillation it causes.
    """
    p = parameter_vector(errors)
    out = []
    for s in schemes:
        mr = cycle_residuals(s, model=model)["mean_residual"][:3] * p[None, :]
        tilt = mr.sum(axis=1)
        out.append({"tilt": tilt,
                    "largest_terms": [PARAMS[k] for k in
                                     ties.order(np.abs(mr).max(axis=0), descending=True)[:3]],
                    "schuler_amplitude": EARTH_RADIUS_M * math.hypot(tilt[0], tilt[1])})
    return out


_GROUPS = {g: tuple(dict.fromkeys(t.attr for t in TERMS[sl])) for g, sl in PARAM_GROUPS.items()}
_OPTIONAL_GROUPS = {t.group: _GROUPS[t.group] for t in TERMS if t.optional}
ERROR_GROUPS = {g: a for g, a in _GROUPS.items() if g not in _OPTIONAL_GROUPS}
ERROR_GROUPS["all constant errors"] = tuple(dict.fromkeys(t.attr for t in TERMS))
"""The groups of constant sensor errors of :func:`error_source_breakdown` (those of
:data:`rinslib.terms.PARAM_GROUPS` but the optional terms', then all together): group name
-> the :class:`~rinslib.sensors.SensorErrors` attributes switched on together."""


def error_source_breakdown(cfg, errors: SensorErrors, indicator: str = "horizontal_m",
                           metric: str = "max") -> dict:
    """Noise-free nonlinear runs with one group of constant errors at a time.

    Parameters
    ----------
    cfg : rinslib.montecarlo.SimConfig
        The simulation case (scheme, duration, IMU rate, turntable, site).
    errors : rinslib.sensors.SensorErrors
        The error values; each group of :data:`ERROR_GROUPS` takes its attributes from it,
        every other error (and the noise) is zero.
    indicator : str
        ``"horizontal_m"`` (the horizontal position error ``hypot(lat, lon)``, m) or one of
        :data:`rinslib.units.INDICATOR_NAMES` (in its display unit: m, m/s or arcsec).
    metric : str
        ``"max"`` (max |x| over the run), ``"rms"`` or ``"final"``
        (:data:`rinslib.montecarlo.METRICS`).

    Returns
    -------
    dict
        ``{group name: value}`` in the order of :data:`ERROR_GROUPS`, with the group of an
        optional term (:mod:`rinslib.terms`) before the last when ``errors`` has it.
    """
    from ..montecarlo import compute_metrics, simulate_batch

    extra = {g: attrs for g, attrs in _OPTIONAL_GROUPS.items()
             if any(np.any(getattr(errors, a)) for a in attrs)}
    *single, (last, every) = ERROR_GROUPS.items()
    groups = {**dict(single), **extra, last: every}
    errs = [SensorErrors(**{a: getattr(errors, a) for a in attrs}) for attrs in groups.values()]
    out = simulate_batch(cfg, errs, np.zeros(len(errs), dtype=np.uint64))
    if indicator == "horizontal_m":
        h = np.hypot(out[:, :, 0], out[:, :, 1])
        vals = {"max": h.max(1), "rms": np.sqrt((h * h).mean(1)), "final": h[:, -1]}[metric]
    else:
        vals = compute_metrics(out, metric)[:, INDICATOR_NAMES.index(indicator)]
    return dict(zip(groups, (float(v) for v in vals)))
