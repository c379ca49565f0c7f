"""Start phases and families of the envelope: the identity behind the start phase, the
spread over the start positions of the catalogued schemes and the families evaluated.

Start phase. Navigation that starts at stop K of the cycle sees the same physical
trajectory with the clock shifted by ``t_K`` (the start of move K). Two consequences are
checked here on one scheme (:func:`start_phase_identity`): the cycle-mean attitude residual
from start K is ``rbar - r(t_K)`` (``rbar`` the mean from start 1, ``r(t_K)`` the start-1
residual when move K begins; closed forms, :func:`rinslib.modulation.cycle_mean_residual`),
and the responses of the full linear model from start K computed from the one cycle
integration of start 1 (:func:`rinslib.errormodel.propagation.unit_responses_all_starts`)
are those of the model run on the started scheme (:func:`rinslib.errormodel.unit_responses`
of ``scheme.with_start(K)``).
"""
from __future__ import annotations

import numpy as np

from .. import ties
from ..catalogue import OPTIONS, get_scheme
from ..closed_forms import ERROR_COMPONENTS
from ..errormodel import ErrorModel, noise_indicator_var, noise_levels, parameter_vector
from ..errormodel import unit_responses
from ..errormodel.propagation import unit_responses_all_starts
from ..modulation import cycle_mean_residual, residual_components
from ..sensors import SensorErrors
from ..turntable import Trajectory, Turntable
from .evaluate import DEFAULT_SAMPLE

__all__ = ["catalogue_families", "family_summary", "start_phase_identity", "start_spans"]


def catalogue_families(options=OPTIONS) -> dict:
    """The catalogue's scheme of each option as a one-member family (for
    :func:`rinslib.envelope.evaluate_envelope`'s ``families``).
    """
    return {o: [("catalogue", 1.0, get_scheme(o))] for o in options}


def family_summary(options=OPTIONS, sample: int | None = DEFAULT_SAMPLE, seed: int = 0) -> list:
    """The reconstruction families behind the envelope, one row per family."""
    try:
        from ..design.families import families
    except ImportError:
        return []
    rows = []
    for o in options:
        for f in families(OPTIONS.index(o) + 1, sample=sample, seed=seed):
            rows.append({"option": o, "reading": f.reading, "inner_axis": f.inner_axis,
                         "size": int(f.size), "evaluated": len(f.schemes),
                         "members": [s.name for s in f.schemes],
                         "representative": getattr(f.representative, "name",
                                                   str(f.representative)),
                         "rule": f.rule})
    return rows


def start_phase_identity(scheme, component: str = "dA_yz", preset: str = "default",
                         turntable: Turntable | None = None, hours: float = 24.0,
                         model: ErrorModel | None = None) -> dict:
    """The start-phase identity on one scheme (module docstring).

    Units: ``turntable`` (rad/s; s), ``hours`` (h); returns (s; rad; m).
    """
    if component not in ERROR_COMPONENTS:
        raise ValueError(f"unknown error component {component!r}; known: "
                         f"{', '.join(ERROR_COMPONENTS)}")
    tt = turntable or Turntable()
    model = model or ErrorModel()
    j = ERROR_COMPONENTS.index(component)
    traj = Trajectory(scheme, tt)
    rbar = cycle_mean_residual(scheme, tt.rate, tt.dwell)[:, j]
    r = residual_components(scheme, tt.rate, tt.dwell)[:, :, j]          # (N+1, 3)
    errors = SensorErrors.from_preset(preset)
    p = parameter_vector(errors)
    arw, vrw = noise_levels(errors)
    N = scheme.positions
    out = {k: [] for k in ("mean_from_start", "rbar_minus_r", "lat_all_starts",
                           "lat_started", "max_rel_diff")}
    vn = None
    for k, resp in unit_responses_all_starts(scheme, tt, hours, model=model):
        started = scheme.with_start(k)
        out["mean_from_start"].append(cycle_mean_residual(started, tt.rate, tt.dwell)[:, j])
        out["rbar_minus_r"].append(rbar - r[k - 1])
        ref = unit_responses(started, tt, hours, model=model, keep_states=False)
        if vn is None:
            vn = noise_indicator_var(model, resp.times, arw, vrw)
        for key, rr in (("lat_all_starts", resp), ("lat_started", ref)):
            out[key].append(float(np.sqrt((rr.Y[:, 0, :] ** 2) @ (p * p) + vn[:, 0]).max()))
        scale = np.abs(ref.Y).max(axis=(0, 2))
        out["max_rel_diff"].append(float((np.abs(resp.Y - ref.Y).max(axis=(0, 2))
                                          / np.where(scale > 0, scale, 1.0)).max()))
    res = {k: np.array(v) for k, v in out.items()}
    res["starts"] = np.arange(1, N + 1)
    res["t_start"] = np.asarray(traj.move_start, dtype=float)
    return res


def start_spans(env, preset: str = "default", timing=("dwell", 60.0), case: str = "b",
                indicator: int = 0) -> dict:
    """The spread of one indicator over the start positions, per option and member."""
    for name, val, axis in (("preset", preset, env.presets), ("timing", tuple(timing),
                                                               env.timings),
                            ("case", case, env.cases)):
        if val not in axis:
            raise ValueError(f"{name} {val!r} is not in the envelope ({axis})")
    p, g, c = env.presets.index(preset), env.timings.index(tuple(timing)), env.cases.index(case)
    out = {}
    for o in env.options:
        per = {}
        for row, (_, name, k) in enumerate(env.configs[o]):
            per.setdefault(name, {})[k] = env.values[o][row, p, g, c, indicator]
        out[o] = {}
        for name, d in per.items():
            v = np.array([d[k] for k in sorted(d)])
            out[o][name] = {"values": v, "catalogued": float(v[0]), "min": float(v.min()),
                            "argmin": ties.argmin(v) + 1, "max": float(v.max()),
                            "argmax": ties.argmax(v) + 1}
    return out
