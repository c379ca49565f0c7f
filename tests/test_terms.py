"""The term table (rinslib.terms): its vocabularies agree, the nonlinear kernel and the
linear model inject every term as the table states, and draws over the terms keep their
streams."""
import ast
from pathlib import Path

import numpy as np
import pytest

from rinslib import Trajectory, Turntable, get_scheme
from rinslib.errormodel import (ErrorModel, budget, discretize, parameter_vector, unit_forcing,
                                unit_responses)
from rinslib.sensors import PRESETS, SensorErrors
from rinslib.strapdown import lane_parameters, measured_increments
from rinslib.terms import (BIAS_PARAMS, JSON_FIELDS, KERNEL_ROWS, N_KERNEL_ROWS, N_TERMS,
                           PARAM_GROUPS, PARAMS, RANDOM_TERMS, TERMS, draw_terms, term)
from rinslib.units import DPHPG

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
    """The core terms take the generator's first draws, as without optional terms; the
    optional ones draw after them, and only when one of their sigmas is nonzero."""
    sig = np.abs(parameter_vector(SensorErrors.from_preset("default")))
    core = [k for k, t in enumerate(TERMS) if not t.optional]
    opt = [k for k, t in enumerate(TERMS) if t.optional]
    a = draw_terms(np.random.default_rng(4), sig, 5)
    rng = np.random.default_rng(4)
    b = sig[core] * rng.standard_normal((5, len(core)))
    assert np.array_equal(a[:, core], b) and not np.any(a[:, opt])
    sig2 = sig.copy()
    sig2[opt] = 1e-9
    c = draw_terms(np.random.default_rng(4), sig2, 5)
    assert np.array_equal(c[:, core], b)
    np.testing.assert_array_equal(c[:, opt], sig2[opt] * rng.standard_normal((5, len(opt))))
    assert draw_terms(np.random.default_rng(4), sig).shape == (N_TERMS,)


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
        text = path.read_text(encoding="utf-8")
        if str(value) not in text:
            continue
        tree = ast.parse(text)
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


# -- the term added through the table: the g-sensitive gyro bias ---------------------------
G_K = 0.05 * DPHPG                 # 0.05 deg/h per g (rad/s per m/s^2)
G_ANISO = np.diag([0.05, -0.02, 0.08]) * DPHPG


def _gsens(G) -> SensorErrors:
    return SensorErrors(gyro_gsens=np.asarray(G, dtype=float).ravel())


def _vertical_drift_response(model, times, rate):
    """Closed form: the states under a constant navigation-frame rate error (0, 0, rate),
    ``x(t) = int_0^t exp(F s) ds G u``, on a uniform grid ``0, h, 2h, ...`` or ``h, 2h, ...``
    (exact steps ``x_{k+1} = Phi(h) x_k + Gamma(h) u``, the augmented matrix exponential)."""
    u = np.array([0.0, 0.0, rate, 0.0, 0.0])
    h = times[1] - times[0]
    assert np.allclose(np.diff(times), h) and np.isclose(times[0] % h, 0.0)
    Phi, Gam = discretize(model.F, model.G, h)
    x = np.zeros(7) if times[0] == 0 else Gam @ u
    out = [x]
    for _ in times[1:]:
        x = Phi @ x + Gam @ u
        out.append(x)
    return np.array(out)


def test_the_g_sensitivity_is_an_optional_term_zero_in_every_preset():
    gs = [k for k, t in enumerate(TERMS) if t.attr == "gyro_gsens"]
    assert len(gs) == 9 and all(TERMS[k].optional for k in gs) and gs[-1] == N_TERMS - 1
    for name in PRESETS:
        e = SensorErrors.from_preset(name)
        assert not np.any(e.gyro_gsens) and "gyro_gsens_dphpg" not in e.to_dict()
    e = SensorErrors.coerce({"gyro_gsens_dphpg": [0.01, 0, 0, 0, 0.02, 0, 0, 0, 0.03]})
    np.testing.assert_allclose(e.gyro_gsens[[0, 4, 8]], np.array([0.01, 0.02, 0.03]) * DPHPG)
    assert SensorErrors.from_json(e.to_json()) == e and e.to_dict()["gyro_gsens_dphpg"][4] == 0.02
    resp = unit_responses(get_scheme("option1"), hours=1.0)
    b = budget(resp, parameter_vector(e))
    assert [n for n in b["terms"] if "gsens" in n] == ["gyro_gsens_xx", "gyro_gsens_yy",
                                                       "gyro_gsens_zz"]


@pytest.mark.parametrize("name", ["option5", "option2", "option1"])
def test_an_isotropic_g_sensitivity_is_a_constant_vertical_rate_error(name):
    """``G = k I``: the bias ``k f^p`` follows gravity, so in n it is ``(0, 0, k g)`` at
    every instant of the cycle, moves included, whatever the scheme (inner axis y or x)."""
    model = ErrorModel()
    traj = Trajectory(get_scheme(name), Turntable())
    t = np.linspace(0.0, traj.cycle_time, 5001)
    u = unit_forcing(traj, model, t) @ parameter_vector(_gsens(G_K * np.eye(3)))
    want = np.broadcast_to([0.0, 0.0, G_K * model.gravity, 0.0, 0.0], u.shape)
    np.testing.assert_allclose(u, want, rtol=0, atol=1e-14 * G_K * model.gravity)


def test_no_rotation_modulates_an_isotropic_g_sensitivity():
    """The linear model and the nonlinear simulation of a rotating INS with ``G = k I``
    against the closed form of a constant vertical rate error ``k g`` (the yaw grows as it
    would on a non-rotating IMU)."""
    from rinslib.montecarlo import SimConfig, simulate_run

    model = ErrorModel()
    scheme = get_scheme("option5")
    e = _gsens(G_K * np.eye(3))
    resp = unit_responses(scheme, hours=1.0, model=model, pvec=parameter_vector(e))
    x_cf = _vertical_drift_response(model, resp.times, G_K * model.gravity)
    np.testing.assert_allclose(resp.X[:, :, 0], x_cf, rtol=0, atol=1e-9 * np.abs(x_cf).max())
    cfg = SimConfig(scheme, hours=0.5)
    nl = simulate_run(cfg, e) - simulate_run(cfg, SensorErrors())
    times = (np.arange(cfg.n_out) + 1) * cfg.output_interval
    lin = _vertical_drift_response(model, times, G_K * model.gravity) @ model.H.T
    err = np.abs(nl - lin).max(axis=0) / np.abs(lin).max(axis=0)
    assert err[6] < 0.002 and np.all(err[[0, 1, 2, 3, 6]] < 0.02), err   # yaw, position, velocity


def _stop_mean_closed_form(scheme, turntable, k):
    """The cycle mean of ``sum_i k_i (C_p^n)_{U i}^2``: at a stop each term is 0 or 1; over a
    90-degree move with the (symmetric) trapezoidal profile, ``t -> T - t`` exchanges
    ``cos^2`` and ``sin^2`` of the moving angle, so the move's mean is the mean of its two
    stops' values (and a move about the vertical changes nothing)."""
    traj = Trajectory(scheme, turntable)
    assert np.allclose(np.abs(np.degrees(scheme.gimbal_path().delta)), 90.0)
    stops = traj.dcm(traj.move_start + traj.move_time + 0.5 * traj.dwell)[:, 2, :] ** 2 @ k
    before = np.roll(stops, 1)
    total = np.sum(traj.dwell * stops + traj.move_time * 0.5 * (before + stops))
    return total / traj.cycle_time


@pytest.mark.slow
def test_an_anisotropic_g_sensitivity_is_partly_modulated():
    """``G = diag(k)``: the vertical rate error ``g sum_i k_i C_{Ui}^2`` changes with the
    orientation (modulated) but keeps a nonzero cycle mean, which the closed form of the
    stops and the 90-degree moves gives: the linear model's forcing and the nonlinear
    kernel's injected error over one cycle against it."""
    model = ErrorModel()
    scheme, tt = get_scheme("option5"), Turntable()
    traj = Trajectory(scheme, tt)
    g = model.gravity
    want = g * _stop_mean_closed_form(scheme, tt, np.diag(G_ANISO))
    p = parameter_vector(_gsens(G_ANISO))
    # the linear model: its forcing along the cycle (quadrature of the cycle studies)
    from rinslib.studies.budget import cycle_residuals

    mean_u = cycle_residuals(scheme, tt, model)["mean_forcing"] @ p
    np.testing.assert_allclose(mean_u[2], want, rtol=1e-9)
    t = np.linspace(0.0, traj.cycle_time, 20001)
    u_up = (unit_forcing(traj, model, t) @ p)[:, 2]
    assert np.ptp(u_up) > 0.99 * g * np.ptp(np.diag(G_ANISO)[[0, 2]])   # x or z vertical
    assert abs(want - g * np.trace(G_ANISO) / 3) > 0.01 * g * np.abs(G_ANISO).max()
    # the kernel: the injected rate error of one cycle of IMU samples, rotated to n
    from rinslib.imu_truth import truth_table

    dt = 0.01
    tab = truth_table(traj, dt, n_samples=round(traj.cycle_time / dt))
    n = round(traj.cycle_time / dt)
    dth, _ = measured_increments(_gsens(G_ANISO), tab.dtheta, tab.dv, dt, n, key=3)
    C = traj.dcm((np.arange(n) + 0.5) * dt)
    rate_n = np.einsum("kij,kj->ki", C, dth - tab.dtheta[:n]).sum(axis=0) / traj.cycle_time
    np.testing.assert_allclose(rate_n[2], want, rtol=1e-4)


@pytest.mark.slow
def test_the_nonlinear_simulation_follows_the_linear_model_with_a_full_g_sensitivity():
    from rinslib.montecarlo import SimConfig, simulate_run

    rng = np.random.default_rng(8)
    G = rng.uniform(-0.05, 0.05, (3, 3)) * DPHPG
    e = _gsens(G)
    for name in ("option4", "option2"):
        cfg = SimConfig(get_scheme(name), hours=1.0)
        nl = simulate_run(cfg, e) - simulate_run(cfg, SensorErrors())
        times = (np.arange(cfg.n_out) + 1) * cfg.output_interval
        lin = unit_responses(get_scheme(name), times=times, pvec=parameter_vector(e)).Y[..., 0]
        err = np.abs(nl - lin).max(axis=0) / np.abs(lin).max(axis=0)
        assert np.all(err < 0.005), (name, err)


# -- sensor errors: one conversion at the edge, SensorErrors inside ------------------------
def test_library_functions_take_sensor_errors_and_name_themselves_otherwise():
    from rinslib.errormodel import error_statistics, noise_levels, repeat_sigma
    from rinslib.montecarlo import SimConfig, run_monte_carlo

    resp = unit_responses(get_scheme("option1"), hours=0.5)
    for call, name in ((lambda e: parameter_vector(e), "parameter_vector"),
                       (lambda e: noise_levels(e), "noise_levels"),
                       (lambda e: repeat_sigma(e), "repeat_sigma"),
                       (lambda e: error_statistics(resp, e), "error_statistics"),
                       (lambda e: lane_parameters([e], 0.01), "lane_parameters"),
                       (lambda e: run_monte_carlo(SimConfig(get_scheme("option1"), hours=0.1), e,
                                                  runs=1), "run_monte_carlo")):
        for given in ("default", {"gyro_bias_dph": [0.01] * 3}):
            with pytest.raises(TypeError, match=name):
                call(given)


@pytest.mark.slow
def test_coerce_is_the_one_conversion_and_evaluate_uses_it(tmp_path):
    import rinslib

    e = SensorErrors.from_preset("lab")
    path = tmp_path / "lab.json"
    e.to_json(path)
    for source in (e, "lab", e.to_json(), str(path), path, e.to_dict()):
        assert SensorErrors.coerce(source) == e
    with pytest.raises(ValueError, match="neither a preset"):
        SensorErrors.coerce("no_such_preset")
    with pytest.raises(ValueError, match="expected a JSON text"):
        SensorErrors.from_json(3)
    s = get_scheme("option1")
    a = rinslib.evaluate(s, errors="calibrated", hours=0.5).linear["b"]["max_rms"]
    b = rinslib.evaluate(s, errors=SensorErrors.from_preset("calibrated"), hours=0.5)
    assert a == b.linear["b"]["max_rms"]


def test_the_kernel_injects_the_g_sensitivity_per_lane_as_measured():
    """Static, non-rotating, 10 s, with a Gauss-Markov bias too: the yaw error is the
    integral of the z-gyro error that measured_increments gives (Earth-rate coupling below
    1 %); a lane without the term is bitwise the same alone and beside lanes with it."""
    from rinslib.montecarlo import SimConfig, run_keys, simulate_batch

    e = SensorErrors(gyro_gsens=(20 * G_ANISO).ravel(), gyro_gm_sigma=0.5 * DPHPG * 9.80665,
                     gyro_gm_tau=100.0)
    plain = SensorErrors.from_preset("default")
    cfg = SimConfig(None, hours=10 / 3600, imu_rate=100)
    keys, _ = run_keys(0, 3)
    out = simulate_batch(cfg, [e, plain, e], keys)
    assert np.array_equal(out[1], simulate_batch(cfg, [plain], keys[1:2])[0])
    tab = cfg.truth()
    for j in (0, 2):
        dth, _ = measured_increments(e, tab.dtheta, tab.dv, cfg.dt, 1000, keys[j])
        dz = (dth - tab.dtheta[0])[:, 2].sum()
        assert abs(dz) > 0.5 * 20 * 0.08 * DPHPG * 9.8 * 10.0
        assert abs(out[j, 0, 6] - dz) < 0.01 * abs(dz)
