"""Tests of the start phase and the axis assignment of a scheme (``Scheme.start``,
``Scheme.inner_axis``): the start-phase identity of the cycle-mean residual (closed forms
and the linear model), the time shift of the trajectory, the conjugation by T = Rz(-90 deg)
of the x assignment, the nonlinear simulation against the linear model, the CSV fields and
the scheme properties under both."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.catalogue import OPTIONS
from rinslib.closed_forms import ERROR_COMPONENTS, component_transform
from rinslib.errormodel import ErrorModel, unit_responses
from rinslib.modulation import (cycle_mean_residual, residual_components, residual_curves,
                                scheme_metrics, time_area)
from rinslib.properties import (compensation_period, cyclic_compensation_period,
                                dwell_balance_period, odd_symmetries, scale_factor_residual,
                                scheme_properties)
from rinslib.quadrature import gauss_nodes
from rinslib.rotations import gimbal_dcm, gimbal_rate, inner_axis_transform, rot_x, rot_z
from rinslib.schemes import Scheme, load_scheme_csv, scheme_to_csv
from rinslib.sensors import SensorErrors
from rinslib.studies import cross_validate, cycle_residuals
from rinslib.turntable import Trajectory, Turntable
from rinslib.velocity import velocity_curves
from rinslib.terms import MISALIGNMENT_INDEX, N_TERMS, PARAMS

RATE = math.radians(10.0)
T_X = inner_axis_transform("x")
# a practically constant-rate turntable (0.17 us acceleration phases, which lengthen each
# move by rate / accel): the closed forms' idealisation, the linear model's gyro-bias
# forcing then being theirs to ~1e-8 relative
STEP_TT = Turntable(RATE, 1e6, 60.0)


# -- the rule ------------------------------------------------------------------------------
def test_the_x_assignment_is_the_y_assignment_conjugated_by_T():
    rng = np.random.default_rng(3)
    a, b, ad, bd = rng.normal(size=(4, 50))
    Cy, Cx = gimbal_dcm(a, b), gimbal_dcm(a, b, "x")
    assert np.allclose(Cx, T_X @ Cy @ T_X.T, atol=1e-15)
    assert np.allclose(Cx, rot_z(a) @ rot_x(b), atol=1e-15)      # inner axis along base x
    assert np.allclose(gimbal_rate(ad, b, bd, "x"), gimbal_rate(ad, b, bd) @ T_X.T, atol=1e-15)
    assert np.allclose(T_X, rot_z(-math.pi / 2), atol=1e-15)
    with pytest.raises(ValueError, match="unknown inner axis 'z'"):
        gimbal_dcm(0.0, 0.0, "z")


# -- start phase: trajectory ---------------------------------------------------------------
def _non_closing():
    """A base-reading scheme whose cycle leaves alpha at 180 deg: the senses of its inner
    moves in base would flip in the next cycle; the trajectory repeats the increments."""
    return Scheme.from_sequence("A C G", reading="base")


@pytest.mark.parametrize("scheme", [get_scheme("option3"), _non_closing(),
                                    get_scheme("option2").with_inner_axis("x")],
                         ids=["option3", "non-closing", "option2-x"])
def test_start_k_is_the_catalogued_trajectory_shifted_by_t_k(scheme):
    tt = Turntable.from_degrees(10, 10, 7)
    base = Trajectory(scheme, tt)
    k = base.period_cycles()
    assert k is not None and (k > 1) == (scheme.name.startswith("A C"))
    t = np.linspace(0.0, (k + 0.5) * base.cycle_time, 30001)
    for K in range(1, scheme.positions + 1):
        tr = Trajectory(scheme.with_start(K), tt)
        assert tr.period_cycles() == k and tr.cycle_time == pytest.approx(base.cycle_time)
        assert tr.start_time == pytest.approx(base.move_start[K - 1], abs=1e-12)
        tk = t + tr.start_time
        assert np.allclose(np.stack(tr.angles(t)), np.stack(base.angles(tk)), atol=1e-12)
        assert np.allclose(tr.dcm(t), base.dcm(tk), atol=1e-12)
        assert np.allclose(tr.omega_p(t), base.omega_p(tk), atol=1e-12)
    # at t = 0 the IMU is where it is just before move K: p = b only for K = 1
    C0 = Trajectory(scheme.with_start(2), tt).dcm(0.0)
    assert np.allclose(C0, base.dcm(base.move_start[1]), atol=1e-12)
    assert not np.allclose(C0, np.eye(3))


# -- (a) the start-phase identity -----------------------------------------------------------
@pytest.mark.parametrize("name", ["option1", "option5"])
@pytest.mark.parametrize("inner", ["y", "x"])
def test_cycle_mean_residual_of_start_k_is_rbar_minus_r_of_t_k(name, inner):
    """Closed forms, every start K, every error component: the exact cycle mean of the
    residual from start K equals rbar - r(t_K) of the start-1 curve (the scheme cancels
    over its cycle; exact to rounding)."""
    s = get_scheme(name).with_inner_axis(inner)
    R1 = residual_components(s, RATE, 60.0)
    rbar = cycle_mean_residual(s, RATE, 60.0)
    scale = np.abs(R1).max()
    assert np.abs(R1[-1]).max() < 1e-12 * scale
    means = [cycle_mean_residual(s.with_start(K), RATE, 60.0) for K in range(1, s.positions + 1)]
    assert np.abs(np.array(means) - (rbar - R1[:-1])).max() < 1e-12 * scale
    # and the choice matters: the start moves the mean tilt by a residual-sized amount
    assert np.ptp(np.array(means)[:, :2, 0:3]) > 0.1 * np.abs(R1[:, :2, 0:3]).max()


@pytest.mark.parametrize("name", ["option1", "option5"])
def test_linear_models_cycle_mean_follows_the_start(name):
    """The linear model's cycle mean of the gyro-bias forcing, integrated along the
    trajectory (rinslib.studies.cycle_residuals), for every start K, is the closed forms'
    rbar - r(t_K) (its forcing is -phi_dot: the opposite sign). The only difference is the
    rate / accel = 0.17 us added to each move by the step turntable's acceleration phases
    (~1e-8 relative): 1e-7 relative is ample."""
    s = get_scheme(name)
    m = ErrorModel()
    R1 = residual_components(s, STEP_TT.rate, STEP_TT.dwell)
    rbar = cycle_mean_residual(s, STEP_TT.rate, STEP_TT.dwell)
    scale = np.abs(rbar[:, 0:3]).max()
    for K in range(1, s.positions + 1):
        c = cycle_residuals(s.with_start(K), STEP_TT, m)
        expect = -(rbar - R1[K - 1])[:, 0:3]
        assert np.abs(c["mean_residual"][:3, 0:3] - expect).max() < 1e-7 * scale, K


def _free(model, t, x0):
    lam, V, Vinv = model.modal
    return ((V @ (np.exp(np.outer(t, lam)) * (Vinv @ x0)).T).real).T


@pytest.mark.parametrize("name", ["option1", "option5"])
def test_linear_model_of_start_k_is_the_shifted_start_1_response(name):
    """Full linear model, 24 h, a single gyro-bias term: time invariance makes the start-K
    response exactly x_1(t + t_K) - exp(F t) x_1(t_K) (both sides from unit_responses, with
    the real Earth rate and Schuler coupling; the propagation is exact to ~1e-9)."""
    s = get_scheme(name)
    m = ErrorModel()
    tt = Turntable()
    k = PARAMS.index("gyro_bias_x")
    pvec = np.eye(N_TERMS)[k]
    for K in (2, s.positions // 2 + 1, s.positions):
        trk = Trajectory(s.with_start(K), tt)
        t = np.arange(0.0, 24 * 3600.0, 10.0)
        xk = unit_responses(s.with_start(K), tt, times=t, model=m, pvec=pvec).X[..., 0]
        x1 = unit_responses(s, tt, times=np.concatenate([[trk.start_time], t + trk.start_time]),
                            model=m, pvec=pvec).X[..., 0]
        expect = x1[1:] - _free(m, t, x1[0])
        scale = np.abs(xk).max(axis=0)
        assert np.all(np.abs(xk - expect).max(axis=0) <= 1e-7 * scale + 1e-15), K


@pytest.mark.parametrize("name", ["option1", pytest.param("option5", marks=pytest.mark.slow)])
def test_first_cycle_mean_tilt_of_the_linear_model_is_the_closed_form_mean(name):
    """Full linear model, a single gyro-bias term, every start K: the time mean of phi over
    the first whole cycle equals the closed-form rbar - r(t_K) up to the couplings the closed
    forms drop. To first order phi = -int C eps + delta with |delta(t)| <= (w_ie t +
    w_s^2 t^2 / 2) max|r| (Earth rate; Schuler through dv), so the means differ by at most
    B = (w_ie P / 2 + w_s^2 P^2 / 6) max|r| over a cycle P; a fast schedule (no dwell)
    keeps B at a few per cent of max|r|. Each further order of the expansion gains a factor
    of about w_s P, so the test allows B (1 + w_s P) (measured: option1 0.51 s against
    B = 0.73 s; option5 1.33 s against B = 1.22 s, allowance 2.2 s)."""
    s = get_scheme(name)
    m = ErrorModel()
    tt = Turntable(RATE, 1000.0, 0.0)
    k = PARAMS.index("gyro_bias_x")
    pvec = np.eye(N_TERMS)[k]
    R1 = residual_components(s, tt.rate, 0.0)[:, :, 0]
    rbar = cycle_mean_residual(s, tt.rate, 0.0)[:, 0]
    w_s2 = m.gravity / 6.371e6
    P = Trajectory(s, tt).cycle_time
    B = (m.earth.omega_ie * P / 2 + w_s2 * P * P / 6) * np.abs(R1).max()
    assert B < 0.15 * np.abs(R1).max()
    x, w = gauss_nodes(8)
    worst = 0.0
    for K in range(1, s.positions + 1):
        tr = Trajectory(s.with_start(K), tt)
        edges = np.concatenate([tr.move_start, [tr.cycle_time]])   # no dwell: moves only
        tq = (edges[:-1, None] + np.diff(edges)[:, None] * x).ravel()
        wq = (np.diff(edges)[:, None] * w).ravel()
        phi = unit_responses(s.with_start(K), tt, times=tq, model=m, pvec=pvec).X[:, :3, 0]
        mean = wq @ phi / tr.cycle_time
        err = np.abs(mean - (rbar - R1[K - 1])).max()
        worst = max(worst, err)
    assert worst < B * (1 + math.sqrt(w_s2) * P), (worst, B)


# -- (b) the x assignment ------------------------------------------------------------------
def _quadrature_residual(scheme, e):
    """Independent residual after every position: -int C_p^b (eps + M w_bp^p) dt along the
    Trajectory (the rule of rinslib.rotations through Trajectory.dcm / omega_p), Gauss-
    Legendre per move, dwell 0, unit rate."""
    tr = Trajectory(scheme, Turntable(1.0, 1e6, 0.0))
    eps = e[0:3]
    M = np.diag(e[3:6])
    for c, (i, j) in enumerate(MISALIGNMENT_INDEX):
        M[i, j] = e[6 + c]
    x, w = gauss_nodes(24)
    out = [np.zeros(3)]
    for k in range(scheme.positions):
        t = tr.move_start[k] + tr.move_time[k] * x
        C, om = tr.dcm(t), tr.omega_p(t)
        dphi = -np.einsum("q,qij,qj->i", w * tr.move_time[k], C, eps + om @ M.T)
        out.append(out[-1] + dphi)
    return np.array(out)


@pytest.mark.parametrize("name", OPTIONS)
def test_x_residuals_are_T_times_the_y_residuals_of_the_transformed_errors(name):
    """residual_x(eps, M) = T residual_y(T^T eps, T^T M T), and both agree with an
    independent quadrature along the x-assigned Trajectory."""
    s = get_scheme(name).with_inner_axis("y")
    sx = s.with_inner_axis("x")
    Ry, Rx = residual_components(s), residual_components(sx)
    Q = component_transform("x")
    assert np.allclose(Rx, np.einsum("ij,njk,kl->nil", T_X, Ry, Q), atol=1e-12)
    rng = np.random.default_rng(7)
    for e in (np.ones(12), rng.normal(size=12)):
        q = _quadrature_residual(sx, e)
        assert np.allclose(Rx @ e, q, atol=1e-9 * np.abs(q).max()), ERROR_COMPONENTS
        assert not np.allclose(Ry @ e, q, atol=1e-3 * np.abs(q).max())  # the rule matters


@pytest.mark.parametrize("name", OPTIONS)
def test_max_residual_per_axis_swaps_east_and_north(name):
    """For independent unit errors (rss over the components, no sign) the x assignment
    swaps the east and north residuals: max, mean and area per axis; the velocity errors
    likewise."""
    s = get_scheme(name).with_inner_axis("y")
    my = scheme_metrics(s, combine="rss")
    mx = scheme_metrics(s.with_inner_axis("x"), combine="rss")
    for err in my:
        for key in ("max", "mean"):
            assert np.allclose(mx[err][key], my[err][key][[1, 0, 2]], rtol=1e-12, atol=1e-14)
        ay = time_area(s, err, dwell=3.0, combine="rss", samples=16)
        ax = time_area(s.with_inner_axis("x"), err, dwell=3.0, combine="rss", samples=16)
        assert np.allclose(ax, ay[[1, 0, 2]], rtol=1e-12)
    vy = velocity_curves(s, "all", combine="rss")
    vx = velocity_curves(s.with_inner_axis("x"), "all", combine="rss")
    assert np.allclose(vx, vy[:, [1, 0]], rtol=1e-12, atol=1e-14)
    # with all errors equal (the paper's "sum") the swap does not hold in general: T^T eps
    # of eps = (1, 1, 1) is (-1, 1, 1), another error
    e_y = component_transform("x") @ np.ones(12)
    assert np.allclose(np.abs(e_y), 1.0) and not np.allclose(e_y, 1.0)


def test_realisability_does_not_depend_on_the_axis_assignment():
    for name in OPTIONS:
        s = get_scheme(name).with_inner_axis("y")
        for reading in ("base", "imu", "gimbal"):
            try:
                y = s.in_reading(reading)
            except ValueError:
                with pytest.raises(ValueError):
                    s.with_inner_axis("x").in_reading(reading)
                continue
            x = s.with_inner_axis("x").in_reading(reading)
            assert [m.angle for m in x.moves] == [m.angle for m in y.moves]
    with pytest.raises(ValueError, match="needs alpha = 0 or 180"):
        Scheme.from_sequence("E C", inner_axis="x")
    sx = Scheme.from_sequence("Z+180 X+90 Z-180 X-90")
    assert sx.inner_axis == "x" and sx.sequence == "A G B H"
    assert Scheme.from_sequence("Z+45 X+90", reading="imu").sequence == "Z+45 X+90"
    with pytest.raises(ValueError, match=r"move 2 \(X\+90\): a x rotation about the base"):
        Scheme.from_sequence("Z+90 X+90")
    with pytest.raises(ValueError, match="not both"):
        Scheme.from_sequence("X+90 Y+90")
    with pytest.raises(ValueError, match="inner_axis='y'"):
        Scheme.from_sequence("Z+90 X+90", inner_axis="y")


# -- (c) the nonlinear simulation ---------------------------------------------------------
def test_nonlinear_simulation_agrees_with_the_linear_model_for_start_and_axis():
    """Noise off, 2 h at 100 Hz: the linear model stays within the 2 % acceptance of the
    nonlinear simulation for a start other than 1 and for the x assignment, as it does for
    the default (the simulation's initial attitude, encoder and truth follow the scheme)."""
    pytest.importorskip("rinslib.montecarlo")
    errs = SensorErrors.from_preset("default")
    s = get_scheme("option1")
    rel = {}
    for label, sch in (("default", s), ("start 7", s.with_start(7)),
                       ("inner x", s.with_inner_axis("x")),
                       ("start 11, inner x", s.with_start(11).with_inner_axis("x"))):
        x = cross_validate(sch, errs, hours=2.0, imu_rate=100.0)
        assert np.all(x["envelope"] > 0), label
        rel[label] = x["rel"]
    for label, r in rel.items():
        assert np.all(r < 0.02), (label, np.round(r, 4))
    # the cases are different runs, not the default again
    assert not np.allclose(rel["start 7"], rel["default"])


# -- (d) CSV --------------------------------------------------------------------------------
def test_csv_round_trip_of_start_and_inner_axis(tmp_path):
    s = get_scheme("option4").with_start(9).with_inner_axis("x")
    text = scheme_to_csv(s)
    assert "# inner_axis: x" in text and "# start: 9" in text
    assert ",x," in text and ",y," not in text
    f = tmp_path / "s.csv"
    f.write_text(text)
    back = load_scheme_csv(f)
    assert back == s
    # the defaults write no extra header lines (the catalogue files are unchanged)
    plain = scheme_to_csv(get_scheme("option4"))
    assert "inner_axis" not in plain and "# start" not in plain
    # rows about x without a header: an x-assigned scheme
    f.write_text("position,axis,angle_deg\n1,z,180\n2,x,90\n3,z,-180\n4,x,-90\n")
    assert load_scheme_csv(f).inner_axis == "x"


@pytest.mark.parametrize("text, words", [
    ("# start: 5\nposition,axis,angle_deg\n1,z,90\n2,y,90\n", r"start:' must be a position 1\.\.2"),
    ("# start: 0\nposition,axis,angle_deg\n1,z,90\n", r"position 1\.\.1, got '0'"),
    ("# start: two\nposition,axis,angle_deg\n1,z,90\n", "must be a position"),
    ("# inner_axis: z\nposition,axis,angle_deg\n1,z,90\n", "inner_axis:' must be y or x"),
    ("# inner_axis: y\nposition,axis,angle_deg\n1,x,90\n", "inner moves are about x"),
    ("position,axis,angle_deg\n1,x,90\n2,y,90\n", "not both"),
])
def test_bad_start_or_axis_in_a_csv(tmp_path, text, words):
    f = tmp_path / "bad.csv"
    f.write_text(text)
    with pytest.raises(ValueError, match=words) as info:
        load_scheme_csv(f)
    assert "\n" not in str(info.value) and "bad.csv" in str(info.value)


def test_bad_start_or_axis_in_the_api():
    s = get_scheme("option1")
    with pytest.raises(ValueError, match=r"start must be a position 1\.\.16, got 17"):
        s.with_start(17)
    with pytest.raises(ValueError, match="start must be a position"):
        s.with_start(True)
    with pytest.raises(ValueError, match="unknown inner axis 'z'"):
        s.with_inner_axis("z")
    assert s.with_start(3).with_start(1) == s
    assert s.with_start(3).label == "option1 [start 3]"


# -- (e) properties ---------------------------------------------------------------------------
@pytest.mark.parametrize("name", OPTIONS)
def test_properties_under_start_and_axis(name):
    """Invariant under the axis assignment: every period, the closure, the listed cumulative
    angles and the odd symmetries (the scale-factor residual turns by T). Under the start:
    the closure, the cyclic compensation period, the listing; the compensation period from
    start K is that of the catalogued cycle cut after position K-1."""
    s = get_scheme(name).with_inner_axis("y")
    sx = s.with_inner_axis("x")
    for f in (compensation_period, dwell_balance_period, cyclic_compensation_period,
              lambda z: z.closed(), lambda z: z.max_cumulative(), lambda z: odd_symmetries(z)):
        assert f(sx) == f(s)
    assert np.allclose(scale_factor_residual(sx), scale_factor_residual(s) @ T_X.T, atol=1e-12)
    period, cut = cyclic_compensation_period(s)
    for K in range(1, s.positions + 1, max(1, s.positions // 16)):
        sk = s.with_start(K)
        assert compensation_period(sk) == compensation_period(s, cut=K - 1)
        assert dwell_balance_period(sk) == dwell_balance_period(s, cut=K - 1)
        assert sk.closed() == s.closed()
        assert cyclic_compensation_period(sk)[0] == period
        assert odd_symmetries(sk) == odd_symmetries(s)
        assert np.array_equal(sk.listed_cumulative(), s.listed_cumulative())
        rec = scheme_properties(sk.with_inner_axis("x"))
        assert rec["start"] == K and rec["inner_axis"] == "x"
        assert rec["max_gimbal_deg"] == scheme_properties(s)["max_gimbal_deg"]
    # the scale-factor residual from start K is the start-1 curve minus its value at t_K
    K = s.positions // 2 + 1
    sf1 = scale_factor_residual(s)
    sfk = scale_factor_residual(s.with_start(K))
    assert np.allclose(sfk[: s.positions - K + 2], sf1[K - 1:] - sf1[K - 1], atol=1e-9)
    assert np.allclose(residual_curves(s.with_start(K), "scale"), -sfk, atol=1e-9)


def test_sequence_table_lists_the_catalogued_moves_with_the_inner_axis_letter():
    pytest.importorskip("pandas")
    from rinslib.report.schemes import sequence_table

    s = get_scheme("option2").with_inner_axis("y")
    ty = sequence_table(s)
    tx = sequence_table(s.with_start(5).with_inner_axis("x"))
    assert list(tx["axis"]) == [a.replace("Y", "X") for a in ty["axis"]]
    assert list(tx["cum. x (deg)"]) == list(ty["cum. y (deg)"])
    for col in ("letter", "alpha (deg)", "beta (deg)", "cum. z (deg)"):
        assert list(tx[col]) == list(ty[col])
    # the conjugated orientation: the IMU axis along base up is T times the y one
    assert list(tx["IMU axis up"]) == [{"+x": "-y", "-x": "+y", "+y": "+x", "-y": "-x"}.get(a, a)
                                       for a in ty["IMU axis up"]]


@pytest.mark.parametrize("name", ["option2", "option5"])
def test_velocity_from_start_k_is_the_shifted_start_1_velocity(name):
    """Velocity errors (rinslib.velocity) from start K: the accelerometer terms shift in
    time; the gyro terms integrate phi_1(t) - phi_1(t_K), so
    V_K(j) = V_1(K-1+j) - V_1(K-1) - g (-phi_N, phi_E)(t_K) (t_{K-1+j} - t_{K-1})."""
    from rinslib.velocity import velocity_components

    s = get_scheme(name)
    dwell = 5.0
    V1, P1 = velocity_components(s, RATE, dwell)
    seg = np.abs(s.gimbal_path().delta) / RATE + dwell
    t1 = np.concatenate([[0.0], np.cumsum(seg)])
    for K in (2, s.positions // 3, s.positions):
        VK, _ = velocity_components(s.with_start(K), RATE, dwell)
        j = np.arange(s.positions - K + 2)                     # positions before the wrap
        tau = t1[K - 1 + j] - t1[K - 1]
        coupling = np.zeros((2, V1.shape[-1]))
        coupling[0, :12], coupling[1, :12] = -P1[K - 1, 1], P1[K - 1, 0]
        expect = V1[K - 1 + j] - V1[K - 1] - coupling[None] * tau[:, None, None]
        assert np.allclose(VK[j], expect, atol=1e-9 * np.abs(V1).max()), K
