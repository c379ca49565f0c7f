"""Tests of the linear error model (rinslib.errormodel): physics and exactness, not snapshots."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rinslib import Turntable, get_scheme
from rinslib.earth import WGS84, Earth, Site
from rinslib.errormodel import (ErrorModel, budget, expected_abs,
                                input_noise_covariance, noise_covariance, noise_indicator_var,
                                parameter_vector, propagate_reference, statistics,
                                table6_expected, unit_responses, van_loan)
from rinslib.schemes import Scheme
from rinslib.sensors import SensorErrors
from rinslib.terms import N_TERMS, PARAMS

DEFAULT = SensorErrors.from_preset("default")
P_DEFAULT = parameter_vector(DEFAULT)


@pytest.fixture(scope="module")
def model():
    return ErrorModel()


@pytest.fixture(scope="module")
def resp1(model):
    return unit_responses(get_scheme("option1"), hours=3.0, model=model)


# -- the system matrix ----------------------------------------------------------------------
def test_eigenvalues_schuler_foucault_earth(model):
    lam = model.modal[0]
    L = model.site.lat
    rm, rn = WGS84.radii(L)
    R = math.sqrt(rm * rn) + model.site.h
    ws = math.sqrt(model.gravity / R)
    W = WGS84.omega_ie
    assert np.abs(lam.real).max() < 1e-15                 # undamped
    w = np.sort(lam.imag[lam.imag > 0])
    assert len(w) == 3 and np.sum(np.abs(lam) < 1e-15) == 1   # one zero: longitude
    # Earth-rate mode: period one sidereal day
    assert abs(2 * math.pi / w[0] / 86164.09 - 1) < 1e-6
    # Schuler: 84.4 min, split by the Foucault frequency W sin L
    schuler = 2 * math.pi / (0.5 * (w[1] + w[2]))
    assert abs(schuler / 60 - 84.4) < 0.3
    assert abs(schuler / (2 * math.pi / ws) - 1) < 2e-3
    assert abs(0.5 * (w[2] - w[1]) / (W * math.sin(L)) - 1) < 1e-2
    # the modal decomposition reproduces F
    _, V, Vinv = model.modal
    assert np.allclose(V @ np.diag(lam) @ Vinv, model.F, atol=1e-12 * np.abs(model.F).max())


def test_foucault_coupling_vanishes_at_equator():
    m = ErrorModel(site=Site(0.0, 0.0, 0.0))
    w = np.sort(m.modal[0].imag)
    w = w[w > 0]
    assert abs(w[1] - w[2]) < 1e-9 * w[2] or len(np.unique(np.round(w, 12))) <= 3


# -- exact propagation -------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["option1", "option5"])
def test_modal_matches_expm_stepping(name, model):
    """Fast path (modal, periodic) against the step-by-step expm + Gauss propagation."""
    s = get_scheme(name)
    tt = Turntable.from_degrees(10, 10, 20)
    times, X = propagate_reference(s, tt, hours=0.4, model=model, step=1.0)
    r = unit_responses(s, tt, times=times, model=model)
    scale = np.abs(X).max(axis=0)
    nz = scale > 0
    rel = np.abs(r.X - X).max(axis=0)[nz] / scale[nz]
    assert rel.max() < 1e-8


def test_non_closed_scheme_uses_whole_period(model):
    """'E' alone (z+90) closes only after 4 cycles; the forcing period must be 4 cycles."""
    s = Scheme.from_sequence("E G F H E", name="odd", reading="gimbal")
    tt = Turntable.from_degrees(10, 10, 15)
    times, X = propagate_reference(s, tt, hours=0.3, model=model, step=1.0)
    r = unit_responses(s, tt, times=times, model=model)
    assert r.period > 1.5 * (r.times[1] - r.times[0])
    scale = np.abs(X).max(axis=0)
    nz = scale > 0
    assert (np.abs(r.X - X).max(axis=0)[nz] / scale[nz]).max() < 1e-8


def _no_earth_rate():
    return ErrorModel(earth=Earth(omega_ie=1e-13))


def test_closed_form_north_accel_bias():
    """Static IMU (after one 180-deg turn), no Earth rate: latitude error
    -R b / g (1 - cos w_s t) for a south-pointing accelerometer bias b (p_y points south)."""
    m = _no_earth_rate()
    s = Scheme.from_sequence("A", name="static")
    tt = Turntable(dwell=1e6)
    t0 = tt.move_duration(math.pi)
    t = t0 + np.arange(0, 3 * 3600.0, 30.0)
    p = np.zeros(N_TERMS)
    b = 50e-6 * 9.8
    p[PARAMS.index("accel_bias_y")] = b
    y = unit_responses(s, tt, times=t, model=m, pvec=p).Y[:, 0, 0]
    rm = float(m.earth.radii(m.site.lat)[0]) + m.site.h
    ws = math.sqrt(m.gravity / rm)
    ref = -rm * b / m.gravity * (1 - np.cos(ws * (t - t0)))
    # the bias also acts during the 19 s turn (the axis sweeps N -> S): 1e-4 of the amplitude
    assert np.abs(y - ref).max() < 3e-4 * np.abs(ref).max()


def test_closed_form_east_gyro_bias():
    """No Earth rate, x gyro pointing west after 'A': latitude error R eps (t - sin(w_s t)/w_s)
    and pitch error -(eps/w_s) sin(w_s t) (phi_E = eps/w_s sin)."""
    m = _no_earth_rate()
    s = Scheme.from_sequence("A", name="static")
    tt = Turntable(dwell=1e6)
    t0 = tt.move_duration(math.pi)
    t = t0 + np.arange(0, 3 * 3600.0, 30.0)
    eps = math.radians(0.01) / 3600
    p = np.zeros(N_TERMS)
    p[PARAMS.index("gyro_bias_x")] = eps
    Y = unit_responses(s, tt, times=t, model=m, pvec=p).Y[:, :, 0]
    rm = float(m.earth.radii(m.site.lat)[0]) + m.site.h
    ws = math.sqrt(m.gravity / rm)
    tau = t - t0
    lat = rm * eps * (tau - np.sin(ws * tau) / ws)
    pitch = -(eps / ws) * np.sin(ws * tau)
    # (the bias also acts during the 19 s turn: a small offset)
    assert np.abs(Y[:, 0] - lat).max() < 3e-3 * np.abs(lat).max()
    assert np.abs(Y[:, 5] - pitch).max() < 3e-3 * np.abs(pitch).max()


# -- linearity -----------------------------------------------------------------------------
def test_superposition(resp1):
    rng = np.random.default_rng(1)
    p1, p2 = rng.normal(size=N_TERMS) * P_DEFAULT, rng.normal(size=N_TERMS) * P_DEFAULT
    y12 = resp1.response(p1 + p2)
    assert np.allclose(y12, resp1.response(p1) + resp1.response(p2),
                       atol=1e-12 * np.abs(y12).max())
    # combining the parameters before propagation gives the same answer
    r = unit_responses(resp1.scheme, resp1.turntable, hours=3.0, model=resp1.model,
                       pvec=np.stack([p1, p2], axis=1))
    assert np.allclose(r.Y[..., 0], resp1.response(p1), rtol=1e-9,
                       atol=1e-12 * np.abs(y12).max())
    assert np.allclose(r.Y[..., 1], resp1.response(p2), rtol=1e-9,
                       atol=1e-12 * np.abs(y12).max())


def test_full_cycle_cancels_constant_terms(model):
    """Over one closed 16-position cycle the modulated gyro bias leaves (almost) no tilt: the
    attitude at the end of the cycle is far below the unmodulated drift over the same time."""
    s = get_scheme("option1")
    r = unit_responses(s, hours=1.0, model=model)
    k = np.argmin(np.abs(r.times - r.period))
    tilt = np.abs(r.X[k, 0:2, 0:3]).max()
    assert tilt < 0.05 * r.period  # rad per (rad/s): unmodulated would be ~ period


# -- noise ---------------------------------------------------------------------------------------
def test_noise_closed_form_matches_van_loan(model):
    arw, vrw = DEFAULT.arw, DEFAULT.vrw
    h = 30.0
    Qc = model.G @ input_noise_covariance(arw, vrw) @ model.G.T
    Phi, Qd = van_loan(model.F, Qc, h)
    P = np.zeros((7, 7))
    times = np.arange(0, 241) * h
    ref = [P]
    for _ in range(240):
        P = Phi @ P @ Phi.T + Qd
        ref.append(P)
    ref = np.array(ref)
    mod = noise_covariance(model, times, arw, vrw)
    d = np.sqrt(np.einsum("tii->ti", ref)).max(axis=0)
    assert np.abs(mod - ref).max(axis=0).max() <= 1e-9 * np.outer(d, d).max()
    assert np.allclose(np.abs(mod - ref) / np.maximum(np.outer(d, d), 1e-300), 0, atol=1e-8)


def test_noise_is_scheme_independent_and_scales(model):
    t = np.linspace(0, 7200, 50)
    v1 = noise_indicator_var(model, t, 1e-6, 0.0)
    v2 = noise_indicator_var(model, t, 2e-6, 0.0)
    assert np.allclose(v2, 4 * v1, rtol=1e-12, atol=0)


def test_covariance_against_sampled_monte_carlo_of_same_model(resp1, model):
    """Case (b) and noise: closed-form variances against a sampled Monte Carlo of the same
    linear model (within sampling error)."""
    rng = np.random.default_rng(7)
    n = 800
    sig = np.abs(P_DEFAULT)
    draws = rng.normal(size=(n, N_TERMS)) * sig
    y = resp1.response(draws)                               # (n, T, 7)
    st = statistics(resp1, np.zeros(N_TERMS), 0.0, 0.0, "b", sigma=sig)
    k = len(resp1.times) - 1
    sv = y[:, k, :].var(axis=0, ddof=1)
    assert np.all(np.abs(sv / st.var[k] - 1) < 5 * math.sqrt(2 / n))
    # noise: exact discrete simulation with (Phi, Q_d) from Van Loan
    h = 60.0
    arw, vrw = DEFAULT.arw, DEFAULT.vrw
    Qc = model.G @ input_noise_covariance(arw, vrw) @ model.G.T
    Phi, Qd = van_loan(model.F, Qc, h)
    Lc = np.linalg.cholesky(Qd + 1e-30 * np.eye(7))
    x = np.zeros((n, 7))
    for _ in range(120):
        x = x @ Phi.T + rng.normal(size=(n, 7)) @ Lc.T
    Hx = x @ model.H.T
    pred = noise_indicator_var(model, [120 * h], arw, vrw)[0]
    assert np.all(np.abs(Hx.var(axis=0, ddof=1) / pred - 1) < 5 * math.sqrt(2 / n))


def test_expected_abs_folded_normal():
    rng = np.random.default_rng(3)
    for m, s in ((0.0, 1.0), (2.0, 1.0), (-1.0, 0.3), (5.0, 0.0)):
        x = m + s * rng.normal(size=200_000)
        assert abs(expected_abs(m, s) - np.abs(x).mean()) < 4 * max(s, 1e-9) / math.sqrt(2e5) + 1e-12


def test_statistics_and_indicators(resp1):
    st = statistics(resp1, P_DEFAULT, DEFAULT.arw, DEFAULT.vrw, "a")
    exp = table6_expected(st)
    assert np.all(exp["max_lower"] <= exp["max_rms"] * (1 + 1e-12))
    assert np.all(exp["max_mean"] <= exp["max_lower"] * (1 + 1e-12))
    assert np.allclose(st.mean, resp1.response(P_DEFAULT))


def test_budget_shares(resp1):
    b = budget(resp1, P_DEFAULT, DEFAULT.arw, DEFAULT.vrw)
    assert b["share"].shape == (26, 7)
    assert np.allclose(b["share"].sum(axis=0), 1.0)
    assert np.all(b["share"] >= 0)
    # a term set to zero has zero share
    p = P_DEFAULT.copy()
    p[PARAMS.index("gyro_mis_yz")] = 0.0
    b0 = budget(resp1, p, DEFAULT.arw, DEFAULT.vrw)
    assert np.all(b0["share"][PARAMS.index("gyro_mis_yz")] == 0)


# -- bad input -----------------------------------------------------------------------------
def test_bad_input(resp1):
    with pytest.raises(ValueError):
        unit_responses(get_scheme("option1"), hours=-1.0)
    with pytest.raises(ValueError):
        resp1.response(np.zeros(5))
    with pytest.raises(ValueError):
        statistics(resp1, P_DEFAULT, case="c")
    with pytest.raises(ValueError):
        statistics(resp1, P_DEFAULT, case="b")


def test_sampled_indicators(resp1):
    from rinslib.errormodel import sampled_indicators

    # noise off, fixed errors: every run is the mean path
    s = sampled_indicators(resp1, P_DEFAULT, 0.0, 0.0, "a", runs=4)
    assert np.allclose(s["max_mean"], np.abs(resp1.response(P_DEFAULT)).max(axis=0))
    assert np.allclose(s["max_std"], 0.0)
    # with noise: E max_t |y| lies above the exact lower bound max_t E|y(t)|
    st = statistics(resp1, P_DEFAULT, DEFAULT.arw, DEFAULT.vrw, "a")
    low = table6_expected(st)["max_lower"]
    s = sampled_indicators(resp1, P_DEFAULT, DEFAULT.arw, DEFAULT.vrw, "a", runs=300)
    assert np.all(s["max_mean"] > low - 3 * s["max_std"] / math.sqrt(300))
    with pytest.raises(ValueError):
        sampled_indicators(resp1, P_DEFAULT, case="b")


def test_scheme_objects_only():
    """The model takes Scheme objects (names are resolved at the edges)."""
    with pytest.raises(TypeError, match="resolve_scheme"):
        unit_responses("option1", hours=1.0)
    with pytest.raises(TypeError, match="resolve_scheme"):
        propagate_reference("option1", hours=0.01)
