"""Tests of the envelope evaluation (rinslib.envelope): the sign extremes of case a against
brute-force enumeration of the sign patterns, the responses for every start phase against the
model run from that start, and the envelope's invariance to the worker count."""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.envelope import extremes, pattern_share, sign_extremes, vary_mask
from rinslib.errormodel import (PARAMS, ErrorModel, noise_indicator_var, noise_levels,
                                parameter_vector, unit_responses)

MODEL = ErrorModel()
P_DEFAULT = parameter_vector("default")
ARW, VRW = noise_levels("default")
SMALL = ["gyro_mis_yz", "gyro_mis_zy", "gyro_bias_x", "accel_bias_y", "gyro_sf_z",
         "accel_mis_xz", "gyro_bias_z", "accel_sf_x", "gyro_mis_xy", "accel_bias_x"]


@pytest.fixture(scope="module")
def resp3():
    return unit_responses(get_scheme("option3"), hours=6.0, model=MODEL, keep_states=False)


@pytest.fixture(scope="module")
def resp5():
    return unit_responses(get_scheme("option5"), hours=6.0, model=MODEL, keep_states=False)


@pytest.fixture(scope="module")
def noise3(resp3):
    return noise_indicator_var(MODEL, resp3.times, ARW, VRW)


def _brute(resp, p, terms, vn):
    """Case-a indicator max_t sqrt(x^2 + v) of every sign pattern of ``terms``."""
    idx = [PARAMS.index(t) for t in terms]
    out = []
    for s in itertools.product([-1.0, 1.0], repeat=len(idx)):
        q = p.copy()
        q[idx] *= s
        out.append(np.sqrt((resp.Y @ q) ** 2 + vn).max(axis=0))
    return np.array(out)


def test_worst_and_best_match_brute_force_on_six_terms(resp3, noise3):
    """Six terms varied, the rest at their default signs: the worst pattern is exact, and
    with every varied term enumerated on every output time the best is exact too."""
    terms = SMALL[:6]
    J = _brute(resp3, P_DEFAULT, terms, noise3)
    e = sign_extremes(resp3, P_DEFAULT, terms=terms, noise_var=noise3, coarse=1)
    np.testing.assert_allclose(e["worst"], J.max(axis=0), rtol=1e-12)
    np.testing.assert_allclose(e["best"], J.min(axis=0), rtol=1e-12)
    np.testing.assert_allclose(e["best_lower"], J.min(axis=0), rtol=1e-12)
    # the all-positive default pattern is one of them
    np.testing.assert_allclose(e["default"], J[-1], rtol=1e-12)


def test_best_is_bracketed_when_terms_are_left_out_of_the_enumeration(resp5):
    """Ten terms varied, only five enumerated, a coarse lower bound: the brute-force best
    lies in [best_lower, best], and both reported patterns achieve their values."""
    vn = noise_indicator_var(MODEL, resp5.times, ARW, VRW)
    J = _brute(resp5, P_DEFAULT, SMALL, vn)
    e = sign_extremes(resp5, P_DEFAULT, terms=SMALL, noise_var=vn, best_terms=5, coarse=3)
    true_best = J.min(axis=0)
    assert np.all(e["best_lower"] <= true_best * (1 + 1e-12))
    assert np.all(true_best <= e["best"] * (1 + 1e-12))
    np.testing.assert_allclose(e["worst"], J.max(axis=0), rtol=1e-12)
    for key in ("worst", "best"):
        for i in range(7):
            x = resp5.Y[:, i, :] @ (P_DEFAULT * e[f"{key}_signs"][i])
            np.testing.assert_allclose(np.sqrt(x ** 2 + vn[:, i]).max(), e[key][i], rtol=1e-12)


def test_all_terms_noise_free_worst_is_the_sum_of_magnitudes(resp3):
    """All 24 terms, no noise: worst = max_t sum_k |Y_k p_k|; best <= default <= worst;
    the error bound of the best is a small fraction of it for the catalogued option 3."""
    e = sign_extremes(resp3, P_DEFAULT)
    np.testing.assert_allclose(e["worst"], (np.abs(resp3.Y) @ np.abs(P_DEFAULT)).max(axis=0),
                               rtol=1e-12)
    assert np.all(e["best_lower"] <= e["best"]) and np.all(e["best"] <= e["default"])
    assert np.all(e["default"] <= e["worst"])
    assert np.all((e["best"] - e["best_lower"]) < 0.1 * e["best"])


def test_several_parameter_vectors_at_once_equal_one_at_a_time(resp3, noise3):
    p2 = parameter_vector("calibrated")
    both = extremes(resp3.Y, np.stack([P_DEFAULT, p2]), noise3)
    one = extremes(resp3.Y, p2, noise3)
    for k in ("default", "worst", "best", "best_lower"):
        np.testing.assert_allclose(both[k][1], one[k], rtol=1e-13)


def test_pattern_share_estimates_the_enumerated_share(resp3, resp5):
    """Over the 2^6 patterns of six terms, the share in which option 5 is below option 3
    (exact by enumeration) is within four standard errors of the sampled estimate; a scheme
    is never strictly below itself."""
    terms = SMALL[:6]
    va = noise_indicator_var(MODEL, resp5.times, ARW, VRW)
    vb = noise_indicator_var(MODEL, resp3.times, ARW, VRW)
    exact = (_brute(resp5, P_DEFAULT, terms, va) < _brute(resp3, P_DEFAULT, terms, vb)).mean(0)
    est = pattern_share(resp5, resp3, P_DEFAULT, ARW, VRW, terms=terms, samples=2000, seed=3)
    tol = 4 * np.sqrt(np.maximum(exact * (1 - exact), 1e-4) / 2000)
    assert np.all(np.abs(est["share"] - exact) <= tol), (est["share"], exact)
    same = pattern_share(resp3, resp3, P_DEFAULT, terms=terms, samples=64)
    assert np.all(same["share"] == 0)


def test_bad_terms_and_settings_are_refused(resp3):
    with pytest.raises(ValueError, match="unknown sensor-error term"):
        vary_mask(["gyro_bias_w"])
    with pytest.raises(ValueError, match="given twice"):
        vary_mask(["gyro_bias_x", 0])
    with pytest.raises(ValueError, match="best_terms"):
        sign_extremes(resp3, P_DEFAULT, best_terms=40)
    with pytest.raises(ValueError, match="arw"):
        sign_extremes(resp3, P_DEFAULT, arw=float("nan"))


# -- responses for every start phase ---------------------------------------------------------
def test_every_start_matches_the_step_by_step_reference_from_that_start():
    """Start K: x_K(t) = x_1(t_K + t) - exp(F t) x_1(t_K), the step-by-step reference
    (expm steps of 1 s, Gauss nodes) of the catalogued start; a 61 s dwell makes the 1280 s
    cycle of option 1 a whole number of 10 s output steps and every t_K a whole second."""
    from scipy.linalg import expm

    from rinslib import Turntable
    from rinslib.errormodel import propagate_reference
    from rinslib.errormodel.propagation import unit_responses_all_starts
    from rinslib.turntable import Trajectory

    s, tt = get_scheme("option1"), Turntable(dwell=61.0)
    traj = Trajectory(s, tt)
    assert traj.cycle_time == 1280.0
    starts = [2, 7, 16]
    got = dict(unit_responses_all_starts(s, tt, hours=0.5, model=MODEL, starts=starts))
    t_ref, X = propagate_reference(s, tt, hours=0.5 + traj.cycle_time / 3600, model=MODEL)
    for k in starts:
        r = got[k]
        i0 = int(round(traj.move_start[k - 1]))
        assert t_ref[i0] == traj.move_start[k - 1]
        ref = np.stack([MODEL.H @ (X[i0 + int(round(t))] - expm(MODEL.F * t) @ X[i0])
                        for t in r.times])
        scale = np.abs(ref).max(axis=(0, 2))
        assert np.all(np.abs(r.Y - ref).max(axis=(0, 2)) < 1e-6 * scale), k


def test_every_start_matches_the_model_run_from_that_start():
    """The responses of every start at once equal unit_responses of the scheme started
    there (the time-shifted trajectory), for both axis assignments."""
    from rinslib.errormodel.propagation import unit_responses_all_starts

    s = get_scheme("option3")
    if not hasattr(s, "with_start"):
        pytest.skip("Scheme.with_start is not available")
    for sch in (s, s.with_inner_axis("x")):
        for k, r in unit_responses_all_starts(sch, hours=3.0, model=MODEL, starts=[1, 5, 16]):
            ref = unit_responses(sch.with_start(k), hours=3.0, model=MODEL, keep_states=False)
            np.testing.assert_allclose(r.Y, ref.Y, rtol=0, atol=1e-9 * np.abs(ref.Y).max())
            assert r.scheme.start == k


def test_bad_starts_are_refused():
    from rinslib.errormodel.propagation import unit_responses_all_starts

    s = get_scheme("option1")
    for bad in ([0], [17], [True], []):
        with pytest.raises(ValueError, match="starts must be integers in 1..16"):
            unit_responses_all_starts(s, hours=1.0, starts=bad)
