"""The laboratory sensor model in the linear error model (Gauss-Markov states appended,
turn-on spread) against its limits and against the nonlinear Monte Carlo.

Cross-validation test (:func:`test_nonlinear_monte_carlo_matches_the_linear_model`): for
each indicator at three times, the standard deviation over the Monte Carlo runs divided by
the linear model's must lie within 2 % plus 3.5 sampling standard errors
(``1 / sqrt(2 (N - 1))``) of 1, and the mean within 2 % of the linear standard deviation
plus 4 standard errors (``std / sqrt(N)``); over all the comparisons the mean ratio must be
within 2 % plus 3.5 standard errors divided by sqrt(3) (at least three independent
comparisons) of 1. The longer version with an error well below 2 % is
``benchmarks/bench_lab_model.py``.
"""
import math

import numpy as np
import pytest

from rinslib import errormodel as em
from rinslib import get_scheme
from rinslib.errormodel.markov import markov_covariance
from rinslib.terms import N_TERMS, BIAS_PARAMS
from rinslib.evaluate import evaluate
from rinslib.montecarlo import SimConfig, run_monte_carlo
from rinslib.sensors import SensorErrors
from rinslib.units import DPH, UG

LAB_ONLY = SensorErrors(gyro_gm_sigma=0.03 * DPH, gyro_gm_tau=300.0, accel_gm_sigma=50 * UG,
                        accel_gm_tau=300.0, gyro_bias_repeat=0.005 * DPH,
                        accel_bias_repeat=20 * UG)
"""Only laboratory terms (Gauss-Markov ten times the lab preset's, a shorter correlation
time): the variance is then all theirs."""


@pytest.fixture(scope="module")
def resp1():
    return em.unit_responses(get_scheme("option1"), hours=2.0)


def test_long_correlation_time_is_a_random_constant_bias(resp1):
    """tau >> run: the Gauss-Markov bias is a constant drawn per run, the case-b variance of
    the bias parameters (unit responses, an independent computation), within 3e-5
    (expected deviation of order 2 h / tau = 7e-6)."""
    sig = np.repeat([0.01 * DPH, 30 * UG], 3)
    var = markov_covariance(resp1, sig, np.full(6, 1e9)).var
    ref = resp1.Y[:, :, list(BIAS_PARAMS)] ** 2 @ sig ** 2
    assert np.all(np.abs(var - ref).max(axis=0) < 3e-5 * ref.max(axis=0))


def test_short_correlation_time_is_white_noise(resp1):
    """tau -> 0 with 2 sigma^2 tau fixed: white noise of that density on the gyros (the
    closed-form noise covariance), within 0.3 % (rotation during tau: (omega tau)^2 ~ 1e-3)."""
    tau, s = 0.5, 1e-6
    var = markov_covariance(resp1, [s] * 3 + [0] * 3, [tau] * 3 + [0] * 3).var
    ref = em.noise_indicator_var(resp1.model, resp1.times, s * math.sqrt(2 * tau), 0.0)
    assert np.all(np.abs(var - ref).max(axis=0) < 3e-3 * ref.max(axis=0))


def test_propagation_converges_and_step_maps_are_consistent(resp1):
    """Halving the move pieces changes the variance by less than 1e-6 (Magnus order 4); the
    maps between output times reproduce the covariance."""
    sig, tau = np.repeat([0.003 * DPH, 5 * UG], 3), np.full(6, 600.0)
    a = markov_covariance(resp1, sig, tau, step_maps=True)
    b = markov_covariance(resp1, sig, tau, h_max=1.0, dtheta_max=0.025)
    assert np.all(np.abs(a.var - b.var).max(axis=0) < 1e-6 * a.var.max(axis=0))
    Phi, Q = a.step_maps
    k = 37
    assert np.allclose(Phi[k] @ a.P[k - 1] @ Phi[k].T + Q[k], a.P[k], rtol=1e-9,
                       atol=1e-12 * np.abs(a.P[k]).max())
    assert np.allclose(a.P[:, 7:, 7:], np.eye(6), atol=1e-12)            # stationary states
    # the rotation modulates the correlated bias: a static IMU would give a different answer
    static = markov_covariance(resp1, sig, np.full(6, 1e8)).var
    assert np.abs(a.var[-1] / static[-1] - 1).max() > 0.2


def test_statistics_budget_and_absent_terms(resp1):
    lab = SensorErrors.from_preset("lab")
    p = em.parameter_vector(lab)
    arw, vrw = em.noise_levels(lab)
    plain = em.statistics(resp1, p, arw, vrw, "a")
    with_lab = em.statistics(resp1, p, arw, vrw, "a", lab=lab)
    extra = em.lab_indicator_var(resp1, lab)
    assert np.array_equal(with_lab.mean, plain.mean)
    assert np.allclose(with_lab.var, plain.var + extra)
    rs = em.repeat_sigma(lab)
    rep = resp1.Y ** 2 @ rs ** 2
    assert np.allclose(extra - em.markov_indicator_var(resp1, lab), rep)
    assert np.all(rep[-1] > 0)
    # the case b of error_statistics: |p| as sigma, the lab terms on top
    b = em.error_statistics(resp1, lab, "b")
    ref = em.statistics(resp1, np.zeros(N_TERMS), arw, vrw, "b", sigma=np.abs(p))
    assert np.allclose(b.var, ref.var + extra)
    # errors without lab terms: exactly the former results
    cal = SensorErrors.from_preset("calibrated")
    assert np.array_equal(em.statistics(resp1, p, arw, vrw, "a", lab=cal).var, plain.var)
    bud = em.budget(resp1, p, arw, vrw, lab=lab)
    assert bud["terms"][-4:] == list(em.LAB_TERMS) and bud["share"].shape == (30, 7)
    assert np.allclose(bud["share"].sum(axis=0), 1.0)
    assert len(em.budget(resp1, p, arw, vrw, lab=cal)["terms"]) == 26


def _compare(out, st, runs, idx):
    ratios = []
    for j in idx:
        s = out[:, j].std(axis=0, ddof=1)
        m = out[:, j].mean(axis=0)
        r = s / st.std[j + 1]
        ratios.append(r)
        assert np.all(np.abs(r - 1) < 0.02 + 3.5 / math.sqrt(2 * (runs - 1))), (j, r)
        assert np.all(np.abs(m - st.mean[j + 1]) < 0.02 * st.std[j + 1] + 4 * s / math.sqrt(runs))
    pooled = float(np.mean(ratios))
    assert abs(pooled - 1) < 0.02 + 3.5 / math.sqrt(2 * (runs - 1)) / math.sqrt(3), pooled
    return pooled


@pytest.mark.slow
@pytest.mark.parametrize("scheme, errors, case, hours, runs", [
    ("option5", LAB_ONLY, "a", 0.75, 1024),
    ("option1", SensorErrors.from_preset("lab"), "a", 1.0, 512),
    ("option1", SensorErrors.from_preset("lab"), "b", 1.0, 512),
])
def test_nonlinear_monte_carlo_matches_the_linear_model(scheme, errors, case, hours, runs):
    """Nonlinear Monte Carlo (50 Hz; turn-on biases and Gauss-Markov drawn per run) against
    the linear model's exact mean and standard deviation (module docstring for the test)."""
    s = get_scheme(scheme)
    cfg = SimConfig(s, hours=hours, imu_rate=50)
    mc = run_monte_carlo(cfg, errors, runs=runs, seed=2, case=case)
    resp = em.unit_responses(s, hours=hours, times=np.r_[0.0, cfg.times])
    st = em.error_statistics(resp, errors, case)
    n = len(cfg.times)
    _compare(mc.outputs, st, runs, (n // 3, 2 * n // 3, n - 1))


def test_evaluate_accepts_lab_errors():
    s = get_scheme("option1")
    lab = evaluate(s, errors=SensorErrors.from_preset("lab"), hours=2.0)
    det = evaluate(s, errors=SensorErrors.from_preset("lab").replace(
        gyro_gm_sigma=0.0, accel_gm_sigma=0.0, gyro_bias_repeat=0.0, accel_bias_repeat=0.0),
        hours=2.0)
    for c in ("a", "b"):
        assert all(lab.linear[c]["max_rms"][k] > det.linear[c]["max_rms"][k]
                   for k in det.linear[c]["max_rms"])
    assert lab.linear["a"]["max_abs_mean"] == det.linear["a"]["max_abs_mean"]


def test_sampled_indicators_with_lab_terms(resp1):
    """The linear model's sampled runs: a Gauss-Markov bias with tau >> run samples like a
    case-b draw of the biases with the same sigma (same distribution; E max|y| within 4
    standard errors), and the runs without lab terms are unchanged."""
    sig = 0.02 * DPH
    gm = SensorErrors(gyro_gm_sigma=sig, gyro_gm_tau=1e9)
    sd = np.zeros(N_TERMS)
    sd[:3] = sig
    a = em.sampled_indicators(resp1, np.zeros(N_TERMS), runs=3000, seed=1, lab=gm)
    b = em.sampled_indicators(resp1, np.zeros(N_TERMS), case="b", sigma=sd, runs=3000, seed=2)
    se = np.hypot(a["max_std"], b["max_std"]) / math.sqrt(3000)
    assert np.all(np.abs(a["max_mean"] - b["max_mean"]) < 4 * se)
    base = em.sampled_indicators(resp1, em.parameter_vector(SensorErrors.from_preset("default")), 1e-7, 1e-5, runs=50)
    same = em.sampled_indicators(resp1, em.parameter_vector(SensorErrors.from_preset("default")), 1e-7, 1e-5, runs=50,
                                 lab=SensorErrors.from_preset("calibrated"))
    assert np.array_equal(base["max_mean"], same["max_mean"])


def test_lab_turntable_encoder_error_in_both_models():
    """The lab turntable (rate resolution 0.0001 deg/s, the paper's; encoder error assumed,
    here 5 arcsec): a perfect IMU shows the encoder error in its attitude output, the
    linear model's encoder_indicators equal it to 1e-3 arcsec; with the lab preset's
    constant errors the nonlinear simulation and the linear model agree within 0.1 % of the
    error envelope (measured 0.02 %)."""
    from rinslib.montecarlo import simulate_run
    from rinslib.sensors import LAB_TURNTABLE_PROVENANCE, lab_turntable
    from rinslib.units import ARCSEC
    assert LAB_TURNTABLE_PROVENANCE["rate_resolution_dps"].startswith("paper")
    assert math.isclose(math.degrees(lab_turntable().rate_resolution), 1e-4)
    s = get_scheme("option5")
    tt = lab_turntable(positioning_error_arcsec=5.0)
    cfg = SimConfig(s, hours=1.5, imu_rate=50, turntable=tt)
    resp = em.unit_responses(s, tt, hours=1.5, times=np.r_[0.0, cfg.times])
    enc = em.encoder_indicators(resp)[1:]
    out = simulate_run(cfg, SensorErrors.from_preset("perfect"))
    assert np.abs(out[:, 4:]).max() > 1 * ARCSEC
    assert np.abs(out[:, 4:] - enc[:, 4:]).max() < 1e-3 * ARCSEC
    e = SensorErrors.from_preset("lab").deterministic()
    st = em.statistics(resp, em.parameter_vector(e))
    out = simulate_run(cfg, e)
    env = np.abs(st.mean[1:]).max(axis=0)
    assert np.all(np.abs(out - st.mean[1:]).max(axis=0) < 1e-3 * env)
    with pytest.raises(TypeError, match="unknown lab turntable key"):
        lab_turntable(encoder=1.0)
