"""The term table (rinslib.terms): its vocabularies agree, the nonlinear kernel and the
linear model inject every term as the table states, and draws over the terms keep their
streams."""
import ast
from pathlib import Path

import numpy as np
import pytest

from rinslib import Trajectory, Turntable, get_scheme
from rinslib.errormodel import ErrorModel, budget, parameter_vector, unit_forcing, unit_responses
from rinslib.sensors import PRESETS, SensorErrors
from rinslib.strapdown import lane_parameters, measured_increments
from rinslib.terms import (BIAS_PARAMS, JSON_FIELDS, KERNEL_ROWS, N_KERNEL_ROWS, N_TERMS,
                           PARAM_GROUPS, PARAMS, RANDOM_TERMS, TERMS, draw_terms, term)

PKG = Path(__file__).resolve().parents[1] / "rinslib"


def _random_errors(seed=0) -> SensorErrors:
    """Every constant term nonzero and distinct (SI, about inertial grade)."""
    rng = np.random.default_rng(seed)
    p = rng.uniform(0.5, 1.5, N_TERMS) * rng.choice([-1, 1], N_TERMS)
    scale = np.array([{"rad/s": 1e-7, "m/s^2": 5e-4, "1": 1e-5, "rad": 5e-5}.get(t.si_unit, 1e-8)
                      for t in TERMS])
    return SensorErrors.from_vector(p * scale)


def test_the_vocabularies_come_from_one_table():
    assert len(set(PARAMS)) == N_TERMS == len(TERMS)
    assert len({t.name for t in TERMS + RANDOM_TERMS}) == N_TERMS + len(RANDOM_TERMS)
    # the groups tile the parameter vector, in order
    covered = [k for sl in PARAM_GROUPS.values() for k in range(N_TERMS)[sl]]
    assert covered == list(range(N_TERMS))
    assert all(TERMS[k].input == "1" for k in BIAS_PARAMS) and len(BIAS_PARAMS) == 6
    # every JSON key is read and written, and nothing else
    e = _random_errors().replace(arw=1e-6, vrw=1e-5, gyro_gm_sigma=1e-8, gyro_gm_tau=100.0,
                                 accel_gm_sigma=1e-5, accel_gm_tau=50.0,
                                 gyro_bias_repeat=1e-8, accel_bias_repeat=1e-5)
    assert list(e.to_dict()) == list(JSON_FIELDS)
    assert SensorErrors.from_json(e.to_json()).to_dict() == e.to_dict()
    # every term's kernel slot is its own row
    rows = [t.kernel_row for t in TERMS + RANDOM_TERMS if t.kernel is not None]
    assert len(set(rows)) == len(rows) and max(KERNEL_ROWS.values(), key=lambda s: s.stop).stop \
        == N_KERNEL_ROWS


def test_the_parameter_vector_and_its_inverse():
    for name in PRESETS:
        e = SensorErrors.from_preset(name)
        assert SensorErrors.from_vector(parameter_vector(e), like=e) == e
    e = _random_errors(3)
    p = parameter_vector(e)
    assert np.array_equal(SensorErrors.from_vector(p).vector(), p)
    # entry k is the term the table names: one attribute entry set, one vector entry set
    for k, t in enumerate(TERMS):
        v = np.zeros(N_TERMS)
        v[k] = 1.0
        one = SensorErrors.from_vector(v)
        assert getattr(one, t.attr)[t.index] == 1.0
        assert np.count_nonzero(np.concatenate([np.atleast_1d(getattr(one, a)) for a in
                                                dict.fromkeys(x.attr for x in TERMS)])) == 1
    assert term("gyro_mis_yz").kernel_row == KERNEL_ROWS["gyro_matrix"].start + 5   # dA[1, 2]
    with pytest.raises(ValueError, match="parameter vector"):
        SensorErrors.from_vector(np.zeros(N_TERMS - 1))


def test_the_kernel_and_the_linear_model_inject_each_term_alike():
    """At a stop the kernel's injected error of each unit term, rotated to n, is the linear
    model's forcing of that term (two implementations of the table's statement)."""
    model = ErrorModel()
    traj = Trajectory(get_scheme("option5"), Turntable())
    t = np.array([traj.move_start[5] + traj.move_time[5] + 1.0])     # within a dwell
    C = traj.dcm(t)[0]                                                 # C_p^n
    dt = 0.01
    w = C.T @ model.omega_ie_n
    f = C.T @ np.array([0.0, 0.0, model.gravity])
    U = unit_forcing(traj, model, t)[0]                                # (5, N_TERMS)
    for k, tm in enumerate(TERMS):
        v = np.zeros(N_TERMS)
        v[k] = 1e-4
        dth, dv = measured_increments(SensorErrors.from_vector(v), (w * dt)[None], (f * dt)[None],
                                      dt, 4, key=1)
        gyro = C @ (dth[0] - w * dt) / dt
        accel = (C @ (dv[0] - f * dt) / dt)[:2]
        np.testing.assert_allclose(np.r_[gyro, accel], 1e-4 * U[:, k], rtol=1e-6,
                                   atol=1e-4 * 1e-9 * np.abs(U).max(), err_msg=tm.name)


def test_draws_over_the_terms_keep_the_streams():
    sig = np.abs(parameter_vector(SensorErrors.from_preset("default")))
    a = draw_terms(np.random.default_rng(4), sig, 5)
    b = sig * np.random.default_rng(4).standard_normal((5, N_TERMS))
    core = [k for k, t in enumerate(TERMS) if not t.optional]
    assert np.array_equal(a[:, core], b[:, :len(core)])
    assert a.shape == (5, N_TERMS) and draw_terms(np.random.default_rng(4), sig).shape == (N_TERMS,)


def test_budget_rows_are_the_terms():
    resp = unit_responses(get_scheme("option1"), hours=1.0)
    e = SensorErrors.from_preset("default")
    b = budget(resp, parameter_vector(e), 1e-6, 1e-5)
    listed = [t.name for t in TERMS if not t.optional]
    assert b["terms"] == listed + ["arw", "vrw"]
    np.testing.assert_allclose(b["share"].sum(axis=0), 1.0, rtol=1e-12)


def _modules_with_int(value: int) -> list[str]:
    out = []
    for path in sorted(PKG.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        if any(isinstance(n, ast.Constant) and type(n.value) is int and n.value == value
               for n in ast.walk(tree)):
            out.append(str(path.relative_to(PKG)))
    return out


def test_no_module_writes_the_term_count():
    """The count is ``len(TERMS)``: no module holds it (or the old count, 24) as a literal,
    except where 24 is something else (Gauss nodes, a day, a digest length)."""
    assert set(_modules_with_int(24)) <= {"quadrature.py", "units.py", "design/families.py"}
    if N_TERMS != 24:
        assert _modules_with_int(N_TERMS) == []
