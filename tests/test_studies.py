"""Tests of the studies built on the models (rinslib.studies): the linear model against the
nonlinear simulation, the cycle residuals that explain a scheme's errors, the timing sweeps
and rankings, the one-call analysis and the noise-free breakdown by error source."""
from __future__ import annotations

import numpy as np
import pytest

from rinslib import Turntable, get_scheme
from rinslib.errormodel import (PARAMS, ErrorModel, noise_levels, parameter_vector, statistics,
                                table6_expected, unit_forcing, unit_responses)
from rinslib.montecarlo import SimConfig, simulate_run
from rinslib.sensors import SensorErrors
from rinslib.studies import (ERROR_GROUPS, analyse, cross_validate, cycle_residuals,
                             equal_cycle_turntable, error_source_breakdown, ranking,
                             sensitivity, sweep)
from rinslib.turntable import Trajectory
from rinslib.units import INDICATOR_NAMES as INDICATORS
from rinslib.terms import N_TERMS

DEFAULT = SensorErrors.from_preset("default")
PERFECT = SensorErrors.from_preset("perfect")


@pytest.fixture(scope="module")
def model():
    return ErrorModel()


# -- cross-validation with the nonlinear simulation ----------------------------------------
@pytest.mark.parametrize("name", ["option1", "option2", "option3", "option4", "option5"])
def test_cross_validation_with_nonlinear_simulation(name):
    """Same constant errors, noise off, reduced size (1.5 h, 20 Hz): the linear model stays
    within 2 % of the nonlinear simulation's error envelope for every indicator. This is
    also the check of the model's signs (a sign slip in a C_b^n block would fail it)."""
    pytest.importorskip("rinslib.montecarlo")
    x = cross_validate(get_scheme(name), DEFAULT, hours=1.5, imu_rate=20.0)
    assert np.all(x["envelope"] > 0)
    assert np.all(x["rel"] < 0.02), dict(zip(INDICATORS, np.round(x["rel"], 4)))


# -- why a scheme wins, sensitivity helpers ---------------------------------------------------
def test_cycle_residuals_against_fine_quadrature(model):
    """Cycle means of the forcing and of its integral against a fine trapezoid rule."""
    s = get_scheme("option2")
    tt = Turntable.from_degrees(10, 10, 5)
    c = cycle_residuals(s, tt, model)
    T = c["period"]
    t = np.linspace(0.0, T, 200_001)
    U = unit_forcing(Trajectory(s, tt), model, t)
    mean_u = np.trapezoid(U, t, axis=0) / T
    mean_r = np.trapezoid((T - t)[:, None, None] * U, t, axis=0) / T
    assert np.allclose(c["mean_forcing"], mean_u, atol=1e-6 * np.abs(mean_u).max() + 1e-12)
    assert np.allclose(c["mean_residual"], mean_r, atol=1e-6 * np.abs(mean_r).max())
    # a closed, cancelling scheme: the bias forcing averages to zero over the cycle
    assert np.abs(c["mean_forcing"][:, [0, 1, 2, 12, 13, 14]]).max() < 1e-12


def test_cycle_mean_residual_acts_as_initial_error():
    """Long after the start, the response to the modulated forcing equals (up to the periodic
    part) the response to an initial error -r_mean: checked for the dominant installation
    term, every indicator, one-cycle running means."""
    m = ErrorModel()
    s = get_scheme("option1")
    tt = Turntable.from_degrees(10, 10, 10)
    k = PARAMS.index("gyro_mis_yz")
    c = cycle_residuals(s, tt, m)
    r_mean = c["mean_residual"][:3, k]
    step = 8.0                                  # the 464 s cycle is 58 steps
    t = np.arange(0.0, 6 * 3600.0, step)
    Y = unit_responses(s, tt, times=t, model=m).Y[:, :, k]
    # free response to phi(0) = -r_mean, x(t) = V exp(lam t) V^-1 x0
    lam, V, Vinv = m.modal
    x0 = np.zeros(7)
    x0[:3] = -r_mean
    free = ((m.H @ V) @ (np.exp(np.outer(t, lam)) * (Vinv @ x0)).T).real.T
    # one-cycle running means remove the periodic part (measured agreement: < 0.7 %)
    w = int(round(c["period"] / step))
    for i in range(7):
        ym = np.convolve(Y[:, i], np.ones(w) / w, mode="valid")
        fm = np.convolve(free[:, i], np.ones(w) / w, mode="valid")
        assert np.abs(ym - fm).max() < 0.02 * np.abs(fm).max(), INDICATORS[i]


def test_equal_cycle_and_sensitivity(model):
    s1, s5 = get_scheme("option1"), get_scheme("option5")
    assert equal_cycle_turntable(s5, 100.0) is None          # moves alone take longer
    tt = equal_cycle_turntable(s5, 2000.0)
    assert abs(Trajectory(s5, tt).cycle_time - 2000.0) < 1e-9
    sens = sensitivity([s1, s5], [100.0, 2000.0], "cycle", DEFAULT, hours=1.0, model=model)
    assert np.isnan(sens["results"]["option5"]["a_max_rms"][0]).all()
    assert abs(sens["results"]["option1"]["cycle_s"][1] - 2000.0) < 1e-9
    rk = ranking(sens)
    assert not rk["candidate_best_all"][0]                  # infeasible setting never wins
    assert rk["reduction_ref"].shape == (2, 7)
    with pytest.raises(ValueError):
        sensitivity([s1], [10.0], "speed")


def test_analyse_matches_statistics(model):
    """The one-call analysis is the model's statistics for both Monte Carlo cases."""
    s = get_scheme("option2")
    p = parameter_vector(DEFAULT)
    arw, vrw = noise_levels(DEFAULT)
    ra = analyse(s, DEFAULT, hours=1.0, case="a", model=model)
    st = statistics(ra["responses"], p, arw, vrw, "a")
    assert np.array_equal(ra["stats"].mean, st.mean) and np.array_equal(ra["stats"].var, st.var)
    rb = analyse(s, DEFAULT, hours=1.0, case="b", model=model, responses=ra["responses"])
    stb = statistics(ra["responses"], np.zeros(N_TERMS), arw, vrw, "b", sigma=np.abs(p))
    assert np.array_equal(rb["expected"]["max_rms"], table6_expected(stb)["max_rms"])
    with pytest.raises(ValueError, match="case"):
        analyse(s, DEFAULT, hours=1.0, case="c", model=model)


def test_sweep_noise_free_indicator_is_the_mean_path(model):
    """a_max_mean of a sweep is max_t |Y p| of the unit responses; None settings are NaN."""
    s = get_scheme("option1")
    tt = Turntable.from_degrees(10, 10, 20)
    sw = sweep(s, [tt, None], DEFAULT, hours=1.0, model=model)
    resp = unit_responses(s, tt, 1.0, model=model)
    assert np.allclose(sw["a_max_mean"][0], np.abs(resp.response(parameter_vector(DEFAULT))).max(axis=0))
    assert np.isnan(sw["a_max_rms"][1]).all() and np.isnan(sw["cycle_s"][1])


def test_error_source_breakdown():
    cfg = SimConfig(get_scheme("option1"), hours=0.5, imu_rate=20)
    b = error_source_breakdown(cfg, DEFAULT)
    assert set(b) == set(ERROR_GROUPS)
    perfect = simulate_run(cfg, PERFECT)
    # equal scale factors keep f vertical: only the algorithm error of the perfect IMU remains
    assert abs(b["accel scale factor"] - np.hypot(perfect[:, 0], perfect[:, 1]).max()) < 1e-4
    assert all(v > 0 for k, v in b.items() if k != "accel scale factor")


def test_studies_take_scheme_objects_only():
    for call in (lambda: analyse("option1", DEFAULT, hours=1.0),
                 lambda: cycle_residuals("option1"),
                 lambda: equal_cycle_turntable("option5", 2000.0),
                 lambda: sweep("option1", [None], DEFAULT, hours=1.0),
                 lambda: sensitivity(["option1"], [10.0], "dwell", DEFAULT, hours=1.0)):
        with pytest.raises(TypeError, match="resolve_scheme"):
            call()
