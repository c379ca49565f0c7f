"""Turntable profile: commanded angles, limits, timing, rates consistent with angles."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from rinslib import Scheme, Trajectory, Turntable, get_scheme
from rinslib.rotations import gimbal_dcm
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


# -- the turntable's own errors: rate resolution and positioning error ----------------------
def test_omega_p_is_the_derivative_of_the_attitude_for_x_and_with_positioning_error():
    tt = Turntable.from_degrees(10, 10, 2, positioning_error_arcsec=30.0, positioning_seed=4)
    s = Scheme.from_sequence("E G F H A C", reading="gimbal").with_inner_axis("x")
    tr = Trajectory(s, tt)
    t = np.linspace(0.1, 2 * tr.cycle_time - 0.1, 4001)
    h = 1e-5
    C = tr.dcm(t)
    dC = (tr.dcm(t + h) - tr.dcm(t - h)) / (2 * h)
    W = np.einsum("nji,njk->nik", C, dC)
    w = np.stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]], axis=-1)
    np.testing.assert_allclose(w, tr.omega_p(t), atol=1e-6)


def test_without_turntable_errors_everything_is_bitwise_unchanged():
    """Zero positioning error (any seed) and zero rate resolution: the true path is the
    commanded one bit for bit, the rate is the one given."""
    s = get_scheme("option5").with_start(9)
    base = Trajectory(s, Turntable())
    other = Trajectory(s, Turntable(positioning_seed=77, rate_resolution=0.0))
    t = np.linspace(0.0, 3 * base.cycle_time, 50001)
    for a, b, c in zip(base.state(t), other.state(t), base.commanded_state(t)):
        assert np.array_equal(a, b) and np.array_equal(a, c)
    assert np.array_equal(base.dcm(t), base.encoder_dcm(t))
    assert Turntable(rate=0.1234).rate == 0.1234 == Turntable(rate=0.1234).requested_rate
    assert not np.any(np.concatenate(base.stop_errors))


def test_positioning_error_moves_the_true_stops_by_the_drawn_angles():
    sigma = 20.0 * math.pi / 180 / 3600
    tt = Turntable(positioning_error=sigma, positioning_seed=11)
    s = get_scheme("option3")
    tr = Trajectory(s, tt)
    ea, eb = tr.stop_errors
    assert ea.shape == eb.shape == (1, s.positions + 1)          # option3 closes: period 1
    stops = tr.stop_start + 0.5 * tr.dwell                       # mid-dwell, cycle 0 and 3
    for c in (0, 3):
        t = stops + c * tr.cycle_time
        a, b = tr.angles(t)
        ac, bc = tr.commanded_state(t)[:2]
        # the drawn pattern, independently: Turntable.stop_error of the commanded angle
        np.testing.assert_allclose(a - ac, tt.stop_error(0, ac), rtol=0, atol=1e-15)
        np.testing.assert_allclose(b - bc, tt.stop_error(1, bc), rtol=0, atol=1e-15)
        np.testing.assert_allclose(a - ac, ea[0, 1:], rtol=0, atol=1e-15)
        # the true orientation is the gimbal at the true angles, the encoder at the commanded
        np.testing.assert_allclose(tr.dcm(t), gimbal_dcm(a, b), atol=1e-15)
        np.testing.assert_allclose(tr.encoder_dcm(t), gimbal_dcm(ac, bc), atol=1e-15)
        assert np.abs(tr.dcm(t) - tr.encoder_dcm(t)).max() > 0.1 * sigma
    # the same commanded angle gets the same error wherever it is met; 0 at the encoder zero
    assert tt.stop_error(0, [0.0, 2 * math.pi, -4 * math.pi]).tolist() == [0.0, 0.0, 0.0]
    x = tt.stop_error(1, [math.pi / 2, math.pi / 2 + 2 * math.pi, -1.5 * math.pi])
    assert x[0] == x[1] == x[2] != 0.0
    # at rest (dwell) the rates are zero; the move ends exactly at the true stop
    assert np.all(np.stack(tr.state(stops)[2:]) == 0.0)


def test_positioning_error_pattern_is_seeded_and_has_the_stated_sigma():
    sigma = 5e-5
    ang = np.radians(np.arange(1, 3601) * 0.1)                  # 3600 distinct stop angles
    e = Turntable(positioning_error=sigma, positioning_seed=3).stop_error(0, ang)
    assert np.array_equal(e, Turntable(positioning_error=sigma, positioning_seed=3).stop_error(0, ang))
    assert np.array_equal(e[::-1], Turntable(positioning_error=sigma, positioning_seed=3)
                          .stop_error(0, ang[::-1]))             # call order does not matter
    assert not np.allclose(e, Turntable(positioning_error=sigma, positioning_seed=4).stop_error(0, ang))
    assert not np.allclose(e, Turntable(positioning_error=sigma, positioning_seed=3).stop_error(1, ang))
    # 3600 standard normals: the sample sigma is within 5 % (about 4 standard errors)
    assert abs(e.std() / sigma - 1) < 0.05 and abs(e.mean()) < 4 * sigma / 60


def test_positioning_error_pattern_follows_absolute_angles_over_the_period():
    """A scheme whose cycle does not close (period 4 cycles): each cycle meets other absolute
    angles, so the pattern has one row per cycle of the period and repeats after it."""
    s = Scheme.from_sequence("A C G", reading="base")
    tt = Turntable(positioning_error=1e-4, positioning_seed=2)
    tr = Trajectory(s, tt)
    assert tr.period_cycles() == 4 and tr.stop_errors[1].shape == (4, 4)
    t = tr.stop_start[-1] + 0.5 * tr.dwell[-1] + np.arange(9) * tr.cycle_time
    b, bc = tr.angles(t)[1], tr.commanded_state(t)[1]
    np.testing.assert_allclose(b - bc, tt.stop_error(1, bc), atol=1e-15)
    np.testing.assert_allclose((b - bc)[:4], (b - bc)[4:8], atol=1e-15)


def test_rate_resolution_quantises_the_rate_and_says_so():
    res = 1e-4 * DEG                                              # the paper's 0.0001 deg/s
    tt = Turntable.from_degrees(10.00004, 10, 60, rate_resolution_dps=1e-4)
    assert tt.rate_quantised and tt.requested_rate == pytest.approx(10.00004 * DEG)
    assert tt.rate == pytest.approx(10.0 * DEG, abs=1e-15)
    assert abs(tt.rate / res - round(tt.rate / res)) < 1e-9
    assert tt.move_duration(math.pi) == pytest.approx(math.pi / tt.rate + tt.rate / tt.accel)
    assert Trajectory(get_scheme("option1"), tt).move_time[0] == pytest.approx(
        math.pi / tt.rate + tt.rate / tt.accel)
    exact = Turntable.from_degrees(10, 10, 60, rate_resolution_dps=1e-4)
    assert abs(exact.rate - exact.requested_rate) <= 1e-15 * exact.rate   # 10 deg/s is a multiple
    with pytest.raises(ValueError, match="quantises to 0"):
        Turntable.from_degrees(0.00004, 10, 60, rate_resolution_dps=1e-4)


@pytest.mark.parametrize("kw, words", [
    ({"rate_resolution": -1.0}, "rate resolution"), ({"rate_resolution": float("nan")}, "rate resolution"),
    ({"positioning_error": -1e-6}, "positioning error"), ({"positioning_seed": -1}, "seed"),
    ({"positioning_seed": 1.5}, "seed"), ({"positioning_error": float("inf")}, "positioning error"),
])
def test_bad_turntable_errors(kw, words):
    with pytest.raises(ValueError, match=words):
        Turntable(**kw)


def test_the_imu_truth_follows_the_true_path():
    """With a positioning error the IMU's true rotation over each move is the commanded
    increment plus the change of the stop error (the gyros see the true motion), to the
    Earth rate seen through the two paths' attitude difference: at most
    2 max|e| w_ie (window) (~1e-7 rad here, against changes of ~1e-4 rad)."""
    from rinslib.imu_truth import truth_table

    s = Scheme.from_sequence("E E F G E H", reading="gimbal")
    sigma = 1e-4
    tt0 = Turntable.from_degrees(10, 10, 3)
    tt = Turntable(tt0.rate, tt0.accel, tt0.dwell, positioning_error=sigma, positioning_seed=8)
    tr0, tr = Trajectory(s, tt0), Trajectory(s, tt)
    dt = 0.01
    d0 = truth_table(tr0, dt, n_samples=int(round(tr.cycle_time / dt))).dtheta
    d1 = truth_table(tr, dt, n_samples=int(round(tr.cycle_time / dt))).dtheta
    ea, eb = tr.stop_errors
    p = tr.path
    for j in range(s.positions):
        a = int(round(tr.move_start[j] / dt))
        b = int(round((tr.stop_start[j] + 0.5 * tr.dwell[j]) / dt))
        rot = (d1[a:b] - d0[a:b]).sum(axis=0)
        # the rotation axis in p: inner moves e_y; outer moves (-sin beta, 0, cos beta) at
        # the true inner angle beta + e_beta (the inner stop error tilts the outer axis in p)
        def axis_p(beta):
            return np.array([0.0, 1.0, 0.0]) if p.axis[j] else np.array(
                [-math.sin(beta), 0.0, math.cos(beta)])

        e = eb if p.axis[j] else ea
        de = e[0, j + 1] - e[0, j]
        assert abs(de) > 1e-6
        expect = (p.delta[j] + de) * axis_p(p.beta[j] + eb[0, j]) - p.delta[j] * axis_p(p.beta[j])
        bound = 2 * np.abs(np.concatenate([ea, eb])).max() * 7.3e-5 * (b - a) * dt
        np.testing.assert_allclose(rot, expect, rtol=0, atol=bound)


def test_navigation_output_carries_the_encoder_error_of_a_positioning_error():
    """Nonlinear simulation, perfect IMU, 1 h: the IMU moves along the true path, the output
    C_b^n = C_p^n C_b^p uses the encoder, so the attitude output error is the encoder error
    (roll, pitch, yaw of C_p^b,true C_b^p,enc, the kernel's convention), to the strapdown's
    own error (< 1e-9 rad without the turntable error)."""
    pytest.importorskip("rinslib.montecarlo")
    from rinslib.montecarlo import SimConfig, simulate_run
    from rinslib.sensors import SensorErrors

    sigma = 20.0 * DEG / 3600
    tt = Turntable(positioning_error=sigma, positioning_seed=5)
    s = get_scheme("option1").with_start(3)
    cfg = SimConfig(s, hours=1.0, imu_rate=100.0, turntable=tt)
    out = simulate_run(cfg, SensorErrors.from_preset("perfect"))
    tr = Trajectory(s, tt)
    cbn = tr.dcm(cfg.times) @ np.swapaxes(tr.encoder_dcm(cfg.times), -1, -2)
    expect = np.stack([np.arctan2(-cbn[:, 2, 0], cbn[:, 2, 2]), np.arcsin(cbn[:, 2, 1]),
                       np.arctan2(-cbn[:, 0, 1], cbn[:, 1, 1])], axis=1)
    assert np.all(np.abs(expect).max(axis=0) > 0.2 * sigma)
    np.testing.assert_allclose(out[:, 4:7], expect, rtol=0, atol=1e-4 * sigma)
    ref = simulate_run(SimConfig(s, hours=1.0, imu_rate=100.0), SensorErrors.from_preset("perfect"))
    assert np.abs(ref[:, 4:7]).max() < 1e-9


def test_with_dwell_and_with_rate_keep_the_turntable_errors():
    tt = Turntable.from_degrees(10.00004, 10, 60, rate_resolution_dps=1e-4,
                                positioning_error_arcsec=2.0, positioning_seed=9)
    d = tt.with_dwell(5.0)
    assert d.dwell == 5.0 and d.requested_rate == tt.requested_rate and d.rate == tt.rate
    assert (d.rate_resolution, d.positioning_error, d.positioning_seed) == \
        (tt.rate_resolution, tt.positioning_error, tt.positioning_seed)
    r = tt.with_rate(5.00004 * DEG)
    assert r.rate == pytest.approx(5.0 * DEG, abs=1e-15) and r.positioning_seed == 9
    with pytest.raises(ValueError, match="dwell"):
        tt.with_dwell(-1.0)
