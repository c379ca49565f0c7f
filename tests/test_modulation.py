"""Tests of rinslib.modulation / rinslib.velocity: closed forms against independent quadrature
along the turntable trajectory, physical cancellation properties, the readings table of
schemes.md section 1, and the CLI."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.integrate import quad_vec, solve_ivp

from rinslib import get_scheme
from rinslib.catalogue import OPTIONS
from rinslib.cli import main
from rinslib.modulation import (ERROR_COMPONENTS, MISALIGNMENT_ORDER, derive, misalignment_matrix,
                                move_contributions, profile_residual_curves, residual_components,
                                residual_curves, residual_dense, rotation_angle, scheme_metrics)
from rinslib.quadrature import move_integrals
from rinslib.schemes import Move, Scheme
from rinslib.turntable import Trajectory, Turntable
from rinslib.velocity import VELOCITY_COMPONENTS, velocity_components, velocity_curves

RATE = math.radians(7.0)
STEEP = Turntable(rate=RATE, accel=1e12, dwell=0.0)  # constant rate to ~1e-14 rad


def _case_scheme(a0, b0, axis, delta):
    """A gimbal-reading scheme reaching (a0, b0), then the move under test (index 2)."""
    moves = (Move("z", a0), Move("y", b0), Move(axis, delta))
    return Scheme(name="case", moves=moves, reading="gimbal")


def _integrand_factory(traj, t1):
    def f(t):
        C = traj.dcm(np.array([t]))[0]
        w = traj.omega_p(np.array([t]))[0]
        Cw = np.einsum("ij,l->ijl", C, w)
        L = np.einsum("ij,l->ijl", C[0:2], C[2])
        r = t1 - t
        return np.concatenate([C.ravel(), Cw.ravel(), r * C.ravel(), r * Cw.ravel(), L.ravel()])
    return f


def _cases():
    rng = np.random.default_rng(20261796)
    out = []
    for axis in ("z", "y"):
        for sense in (1, -1):
            for deg in (90.0, 180.0):
                for _ in range(2):
                    a0, b0 = np.radians(rng.uniform(5, 355, 2))
                    out.append((a0, b0, axis, sense * math.radians(deg)))
    return out


@pytest.mark.parametrize("a0,b0,axis,delta", _cases())
def test_closed_forms_match_trajectory_quadrature(a0, b0, axis, delta):
    traj = Trajectory(_case_scheme(a0, b0, axis, delta), STEEP)
    t0, t1 = traj.move_start[2], traj.stop_start[2]
    ref, _ = quad_vec(_integrand_factory(traj, t1), t0, t1, epsabs=1e-14, epsrel=1e-14,
                      norm="max")
    mc = move_contributions(a0, b0, 0 if axis == "z" else 1, delta, RATE)
    parts = [("J", mc.J, 9), ("K", mc.K, 27), ("J2", mc.J2, 9), ("K2", mc.K2, 27), ("L", mc.L, 18)]
    i = 0
    for name, val, n in parts:
        r = ref[i:i + n]
        i += n
        err = np.abs(val.ravel() - r).max() / np.abs(r).max()
        assert err < 1e-10, (name, err)


def test_closed_forms_match_library_quadrature_for_catalogue():
    for name in OPTIONS:
        p = get_scheme(name).gimbal_path()
        J, K = move_integrals(p)
        mc = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate=1.0)
        assert np.abs(mc.J - J).max() < 1e-12 * np.abs(J).max()
        assert np.abs(mc.K - K).max() < 1e-12 * np.abs(K).max()


def test_derivation_is_symbolic_and_cached():
    cf = derive()
    assert derive() is cf
    a0, b0, th, s, w = cf.symbols
    J = cf.forms["outer"]["J"]
    assert J.free_symbols <= {a0, b0, th, s, w}
    # rate independence of K; 1/omega scaling of J
    assert all(w not in e.free_symbols for e in np.array(cf.forms["inner"]["K"]).ravel())
    assert "\\omega" in cf.latex("outer", "J")


@pytest.mark.parametrize("axis", [0, 1])
def test_full_turn_cancels_drift_about_the_other_axes(axis):
    rng = np.random.default_rng(1)
    for a0, b0 in np.radians(rng.uniform(0, 360, (4, 2))):
        for sense in (1, -1):
            mc = move_contributions(a0, b0, axis, sense * 2 * math.pi, RATE)
            # rotation axis in p: outer (-sin b0, 0, cos b0), inner e_y
            u = np.array([-math.sin(b0), 0.0, math.cos(b0)]) if axis == 0 else np.array([0, 1.0, 0])
            perp = np.linalg.svd(u[None, :])[2][1:]       # two unit vectors normal to u
            for v in perp:
                assert np.abs(mc.J @ v).max() < 1e-12
            # the component along the axis is not modulated: J u = T * (axis in b)
            T = 2 * math.pi / RATE
            axis_b = (np.array([0, 0, 1.0]) if axis == 0 else
                      np.array([-math.sin(a0), math.cos(a0), 0.0]))
            assert np.allclose(mc.J @ u, T * axis_b, atol=1e-9)


@pytest.mark.parametrize("name", ["option1", "option2", "option4"])
@pytest.mark.parametrize("dwell", [0.0, 37.0])
def test_options_1_2_4_cancel_every_gyro_term_over_their_cycle(name, dwell):
    R = residual_components(get_scheme(name), rate=RATE, dwell=dwell)
    scale = np.abs(R).max()
    assert np.abs(R[-1]).max() < 1e-12 * scale


@pytest.mark.parametrize("name", OPTIONS)
def test_scale_factor_residual_is_minus_the_cumulative_listed_angle(name):
    """Unit SF on all gyros: phi = -int w_bp^b dt, in the base reading exactly
    -(0, theta_y, theta_z) of the listed running sums (the paper's 'larger cumulative
    angle, larger residual'; 720 deg -> 4 pi for option1)."""
    s = get_scheme(name)
    phi = residual_curves(s, "scale")
    cum = s.listed_cumulative()
    assert np.allclose(phi[:, 0], 0, atol=1e-12)
    assert np.allclose(phi[:, 1], -cum[:, 1], atol=1e-12)
    assert np.allclose(phi[:, 2], -cum[:, 0], atol=1e-12)
    m = scheme_metrics(s, errors=("scale",))["scale"]["max"]
    assert np.allclose(m[1:], [s.max_cumulative()["y"], s.max_cumulative()["z"]])


def test_option1_scale_factor_residual_reaches_its_720_degree_angle():
    m = scheme_metrics(get_scheme("option1"), errors=("scale",))["scale"]["max"]
    assert np.allclose(m / math.pi, [0, 4, 4])


# schemes.md section 1: max SF residual (x, y, z) in units of pi per reading
_SECTION1 = {
    ("A D A D D A D A B C B C C B C B", "imu"): (0, 1, 1),
    ("A D A D D A D A B C B C C B C B", "base"): (0, 4, 4),
    ("A D A D D A D A B C B C C B C B", "gimbal"): (0, 1, 4),
    ("A C B D D B C A B D A C C A D B", "imu"): (0, 4, 4),
    ("A C B D D B C A B D A C C A D B", "base"): (0, 1, 1),
    ("A C B D D B C A B D A C C A D B", "gimbal"): (0, 4, 1),
}


@pytest.mark.parametrize("seq,reading", list(_SECTION1))
def test_schemes_md_section1_readings_table(seq, reading):
    s = Scheme.from_sequence(seq, reading=reading)
    m = scheme_metrics(s, errors=("scale",))["scale"]["max"] / math.pi
    assert np.allclose(m, _SECTION1[(seq, reading)], atol=1e-9)


def test_same_motion_in_two_readings_gives_same_residuals():
    a = Scheme.from_sequence("A D A D D A D A B C B C C B C B", reading="base")
    b = Scheme.from_sequence("A C B D D B C A B D A C C A D B", reading="imu")
    assert np.allclose(residual_components(a, dwell=5.0), residual_components(b, dwell=5.0),
                       atol=1e-12)


def test_dwell_adds_minus_C_eps_T():
    s = get_scheme("option2")
    G0 = residual_components(s, rate=RATE, dwell=0.0)
    G1 = residual_components(s, rate=RATE, dwell=10.0)
    stops = s.gimbal_path().stop_dcm()
    extra = -np.cumsum(stops, axis=0) * 10.0
    assert np.allclose(G1[1:, :, 0:3] - G0[1:, :, 0:3], extra, atol=1e-10)
    assert np.allclose(G1[:, :, 3:], G0[:, :, 3:], atol=1e-12)


def test_trapezoid_profile_scale_and_install_exact_drift_converges():
    s = get_scheme("option4")
    for err in ("scale", "install"):
        tt = Turntable.from_degrees(10.0, 2.0, 0.0)
        assert np.allclose(profile_residual_curves(s, tt, err), residual_curves(s, err),
                           atol=1e-10)
    const = residual_curves(s, "drift", rate=math.radians(10.0))
    diffs = []
    for acc in (2.0, 20.0, 200.0, 2e4):
        tt = Turntable.from_degrees(10.0, acc, 0.0)
        diffs.append(np.abs(profile_residual_curves(s, tt, "drift") - const).max())
    assert all(a > b for a, b in zip(diffs, diffs[1:]))
    assert diffs[-1] < 1e-3 * np.abs(const).max()


def test_dense_curve_passes_through_positions():
    s = get_scheme("option5")
    x, phi = residual_dense(s, "install", samples=8)
    pos = residual_curves(s, "install")
    idx = np.isclose(x, np.round(x))
    assert np.allclose(phi[idx], pos, atol=1e-12)


def test_velocity_against_ode_integration_along_trajectory():
    """Velocity closed forms vs a direct ODE integration of phi_dot, dv_dot (solve_ivp)."""
    s = Scheme.from_sequence("Z+90 Y-180 Z-90 Y+90 Z+180 Y+90", reading="gimbal")
    rate, dwell, g = math.radians(10.0), 3.0, 9.8
    tt = Turntable(rate=rate, accel=1e12, dwell=dwell)
    traj = Trajectory(s, tt)
    rng = np.random.default_rng(7)
    eg, ea = rng.normal(size=12), rng.normal(size=12)
    eps, dMg = eg[0:3], np.diag(eg[3:6]) + misalignment_matrix(eg[6:12])
    bias, dMa = ea[0:3], np.diag(ea[3:6]) + misalignment_matrix(ea[6:12])

    def rhs(t, y):
        al, be, ad, bd, _, _ = traj.state(np.array([t]))
        ca, sa, cb, sb = math.cos(al[0]), math.sin(al[0]), math.cos(be[0]), math.sin(be[0])
        C = np.array([[ca * cb, -sa, ca * sb], [sa * cb, ca, sa * sb], [-sb, 0.0, cb]])
        w = np.array([-ad[0] * sb, bd[0], ad[0] * cb])
        phi = y[0:3]
        dphi = -C @ (dMg @ w + eps)
        acc = g * (C @ dMa @ C.T)[0:2, 2] + (C @ bias)[0:2]
        dv = acc + np.array([-g * phi[1], g * phi[0]])
        return np.concatenate([dphi, dv])

    y = np.zeros(5)
    ends = []
    for k in range(s.positions):
        for a, b in ((traj.move_start[k], traj.stop_start[k]),
                     (traj.stop_start[k], traj.stop_start[k] + traj.dwell[k])):
            if b > a:
                y = solve_ivp(rhs, (a, b), y, rtol=1e-10, atol=1e-13, method="DOP853").y[:, -1]
        ends.append(y.copy())
    ends = np.array(ends)
    V, Phi = velocity_components(s, rate=rate, dwell=dwell, g=g)
    v_cf = V[1:] @ np.concatenate([eg, ea])
    phi_cf = Phi[1:] @ eg
    assert np.abs(phi_cf - ends[:, 0:3]).max() < 1e-8 * np.abs(ends[:, 0:3]).max()
    assert np.abs(v_cf - ends[:, 3:5]).max() < 1e-8 * np.abs(ends[:, 3:5]).max()


def test_equal_accelerometer_scale_factors_do_not_couple_into_velocity():
    for name in OPTIONS:
        v = velocity_curves(get_scheme(name), "accel_scale", dwell=2.0)
        assert np.abs(v).max() < 1e-12


def test_rss_combination_is_nonnegative_and_dominates_single_components():
    s = get_scheme("option5")
    rss = residual_curves(s, "install", combine="rss")
    R = residual_components(s)
    assert np.all(rss >= -1e-15)
    assert np.all(rss + 1e-12 >= np.abs(R[..., 6:12]).max(axis=-1))


def test_component_names_and_conventions():
    assert len(ERROR_COMPONENTS) == 12 and len(VELOCITY_COMPONENTS) == 24
    m = misalignment_matrix([1, 2, 3, 4, 5, 6])
    assert (m[1, 2], m[2, 1], m[2, 0], m[0, 2], m[0, 1], m[1, 0]) == (1, 2, 3, 4, 5, 6)
    assert np.all(np.diag(m) == 0)
    try:
        from rinslib import sensors
    except ImportError:
        return
    assert tuple(sensors.MISALIGNMENT_ORDER) == MISALIGNMENT_ORDER


def test_rotation_angle_and_area_normalisation():
    o1, o5 = get_scheme("option1"), get_scheme("option5")
    h = max(rotation_angle(o1), rotation_angle(o5))
    m = scheme_metrics(o1, errors=("drift",), horizon=h)["drift"]
    assert m["repeats"] == pytest.approx(h / rotation_angle(o1))
    single = scheme_metrics(o1, errors=("drift",))["drift"]
    assert np.allclose(m["area"], single["area"] * m["repeats"])


@pytest.mark.parametrize("bad", [
    dict(alpha0=0.0, beta0=0.0, axis=0, delta=0.0),
    dict(alpha0=0.0, beta0=0.0, axis=2, delta=1.0),
    dict(alpha0=float("nan"), beta0=0.0, axis=0, delta=1.0),
    dict(alpha0=0.0, beta0=0.0, axis="x", delta=1.0),
])
def test_bad_moves_raise_value_error(bad):
    with pytest.raises(ValueError):
        move_contributions(**bad)


def test_bad_inputs_raise_value_error():
    with pytest.raises(ValueError, match="error type"):
        residual_curves("option1", "bias")
    with pytest.raises(ValueError, match="rate"):
        move_contributions(0, 0, 0, 1.0, rate=-1)
    with pytest.raises(ValueError, match="dwell"):
        residual_components("option1", dwell=-1)
    with pytest.raises(ValueError, match="misalignment"):
        misalignment_matrix([1, 2, 3])
    with pytest.raises(ValueError, match="combine"):
        residual_curves("option1", "scale", combine="max")


def test_cli_residuals_json(capsys):
    assert main(["residuals", "--scheme", "option1", "--error", "scale", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    for key in ("scheme", "error", "unit", "max", "mean"):
        assert key in r
    assert set(r["max"]) == set(r["mean"]) == {"x", "y", "z"}
    assert r["max"]["z"] == pytest.approx(4 * math.pi)


def test_cli_inline_scheme_and_velocity(capsys):
    assert main(["residuals", "--scheme", "A C B D", "--error", "drift", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["scheme"] == "A C B D" and r["status"] == "user"
    assert main(["velocity", "--scheme", "option2", "--json"]) == 0
    v = json.loads(capsys.readouterr().out)
    assert set(v["max"]) == set(v["mean"]) == {"east", "north"}
    assert set(v["east"]) == {"max", "mean"}
    assert main(["velocity", "--scheme", "option2"]) == 0
    assert "east" in capsys.readouterr().out


def test_cli_bad_input(capsys):
    assert main(["residuals", "--scheme", "Q Q", "--error", "drift"]) == 2
    assert "error:" in capsys.readouterr().err
    assert main(["velocity", "--scheme", "option1", "--dwell", "-3"]) == 2


def test_grid_table_matches_scheme_increments():
    from rinslib.modulation import component_matrix, grid_contributions

    ang, moves, mc = grid_contributions()
    assert mc.G.shape == (4, 4, len(moves), 3, 12)
    s = get_scheme("option5")
    p = s.gimbal_path()
    G = component_matrix(s)
    for k in range(s.positions):
        ia = int(round(p.alpha[k] / (math.pi / 2))) % 4
        ib = int(round(p.beta[k] / (math.pi / 2))) % 4
        m = moves.index((int(p.axis[k]), float(p.delta[k])))
        assert np.allclose(mc.G[ia, ib, m], G[k], atol=1e-12)


def test_exact_time_area_matches_fine_simpson():
    from rinslib.modulation import _simpson, residual_timeline, time_area, unit_error_vector

    for name, err in (("option5", "drift"), ("option4", "install"), ("option1", "scale")):
        ex = time_area(name, err)
        e = unit_error_vector(err)
        si = sum(_simpson(t, np.abs(R @ e)) for t, R in residual_timeline(name, 1.0, 0.0, 1024))
        assert np.abs(ex - si).max() < 1e-7 * np.abs(ex).max()
    # dwell segments: |linear| integrated exactly
    from rinslib.modulation import _abs_linear_integral

    assert _abs_linear_integral(1.0, -1.0, 2.0) == pytest.approx(1.0)
    assert _abs_linear_integral(1.0, 3.0, 2.0) == pytest.approx(4.0)


def test_move_integrals_drop_in_matches_quadrature_module():
    from rinslib import modulation

    for name in OPTIONS:
        p = get_scheme(name).gimbal_path()
        J0, K0 = move_integrals(p)
        J1, K1 = modulation.move_integrals(p, rate=0.3)
        assert np.allclose(J1, J0, atol=1e-12) and np.allclose(K1, K0, atol=1e-12)


@pytest.mark.parametrize("name", OPTIONS)
def test_scale_factor_velocity_returns_to_zero_iff_mean_scale_residual_vanishes(name):
    """dv_E from gyro SF = -g int phi_y dt, so it closes after a cycle exactly when the
    time integral of the SF residual phi_y over the cycle is zero."""
    from rinslib.modulation import residual_timeline, unit_error_vector, _simpson

    s = get_scheme(name)
    e = unit_error_vector("scale")
    integral = sum(_simpson(t, R @ e) for t, R in residual_timeline(s, 1.0, 0.0, 32))
    v = velocity_curves(s, "gyro_scale")
    assert v[-1, 0] == pytest.approx(-integral[1], abs=1e-9)
    assert v[-1, 1] == pytest.approx(integral[0], abs=1e-9)


def test_claim_tables_are_computed_from_the_catalogue():
    from rinslib.modulation import claim4_table
    from rinslib.velocity import claim5_table

    c4 = claim4_table()
    assert set(c4["error"]) == {"drift", "scale", "install"}
    assert all(isinstance(v, str) and v for v in c4["verdict"])
    c5 = claim5_table()
    assert len(c5) == 3 and "Option 5" in c5.columns
    assert c5.attrs["status"]["Option 1"] == get_scheme("option1").status
