"""Turntable profile: commanded angles, limits, timing, rates consistent with angles."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from rinslib import Scheme, Trajectory, Turntable, get_scheme
from rinslib.turntable import move_duration, profile_distance

DEG = math.pi / 180


@pytest.mark.parametrize("angle_deg", [1.0, 5.0, 10.0, 90.0, 180.0, -90.0])
@pytest.mark.parametrize("rate_dps, acc_dps2", [(10, 10), (20, 5), (3, 50)])
def test_profile_reaches_the_commanded_angle_within_limits(angle_deg, rate_dps, acc_dps2):
    th, w, a = angle_deg * DEG, rate_dps * DEG, acc_dps2 * DEG
    T = move_duration(th, w, a)
    tau = np.linspace(0, T, 20001)
    s, rate, acc = profile_distance(tau, th, w, a)
    assert s[0] == 0 and math.isclose(s[-1], abs(th), rel_tol=1e-12)
    assert rate.max() <= w * (1 + 1e-12) and np.abs(acc).max() <= a * (1 + 1e-12)
    assert np.all(np.diff(s) >= -1e-15)
    # the rate integrates to the angle, the acceleration to the rate (independent check)
    assert math.isclose(quad(lambda t: profile_distance(t, th, w, a)[1], 0, T, points=[w / a, T - w / a],
                             limit=200)[0], abs(th), rel_tol=1e-10)
    np.testing.assert_allclose(np.gradient(s, tau)[1:-1], rate[1:-1], atol=max(w * 1e-3, a * (tau[1] - tau[0])))


def test_closed_form_durations():
    w, a = 10 * DEG, 10 * DEG
    assert math.isclose(move_duration(180 * DEG, w, a), 18 + 1)     # trapezoid
    assert math.isclose(move_duration(90 * DEG, w, a), 9 + 1)
    assert math.isclose(move_duration(4 * DEG, w, a), 2 * math.sqrt(0.4))  # triangle


def test_trajectory_timing_and_stops():
    tt = Turntable.from_degrees(10, 10, 60)
    tr = Trajectory(get_scheme("option1"), tt)
    assert math.isclose(tr.cycle_time, 16 * (19 + 60))
    a, b = tr.angles(tr.stop_times(2))
    path = tr.path
    np.testing.assert_allclose(a[:16], path.alpha[1:])
    np.testing.assert_allclose(b[:16], path.beta[1:])
    # the cycle repeats, continuing from where it left (option1 returns to 0)
    np.testing.assert_allclose(a[16:], path.alpha[1:] + path.alpha[-1])


def test_per_move_dwell_overrides_default():
    s = Scheme.from_sequence("E F", reading="gimbal")
    from dataclasses import replace
    s2 = replace(s, moves=(replace(s.moves[0], dwell=5.0), s.moves[1]))
    tr = Trajectory(s2, Turntable.from_degrees(10, 10, 60))
    assert math.isclose(tr.cycle_time, 10 + 5 + 10 + 60)


def test_omega_p_is_the_derivative_of_the_attitude():
    tr = Trajectory(Scheme.from_sequence("E G F H A C", reading="gimbal"), Turntable.from_degrees(10, 10, 2))
    t = np.linspace(0.1, tr.cycle_time - 0.1, 4001)
    h = 1e-5
    C = tr.dcm(t)
    dC = (tr.dcm(t + h) - tr.dcm(t - h)) / (2 * h)
    W = np.einsum("nji,njk->nik", C, dC)  # C^T dC = [w x]
    w = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=-1)
    np.testing.assert_allclose(w, tr.omega_p(t), atol=1e-6)


@pytest.mark.parametrize("args, words", [
    ((0, 10, 60), "rate"), ((-1, 10, 60), "rate"), ((10, 0, 60), "acceleration"),
    ((10, 10, -1), "dwell"), ((float("nan"), 10, 60), "rate"), ((10, 10, float("inf")), "dwell"),
])
def test_bad_turntable(args, words):
    with pytest.raises(ValueError, match=words):
        Turntable.from_degrees(*args)


def test_bad_times():
    tr = Trajectory(get_scheme("option2"))
    with pytest.raises(ValueError, match=">= 0"):
        tr.angles(-1.0)
    with pytest.raises(ValueError, match="finite"):
        tr.angles(np.array([1.0, np.nan]))
