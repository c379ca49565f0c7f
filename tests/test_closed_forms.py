"""Tests of rinslib.closed_forms: the per-move closed forms against independent quadrature
along the turntable trajectory and against rinslib.quadrature, the symbolic derivation, the
physical cancellation of a full turn, the grid table and input checks."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad_vec

from rinslib import get_scheme
from rinslib.catalogue import OPTIONS
from rinslib.closed_forms import derive, grid_contributions, move_contributions
from rinslib.closed_forms import closed_move_integrals
from rinslib.modulation import component_matrix
from rinslib.quadrature import move_integrals
from rinslib.schemes import Move, Scheme
from rinslib.turntable import Trajectory, Turntable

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
    for name in OPTIONS:  # the per-move forms are the y assignment's (to_inner_axis maps them)
        p = get_scheme(name).with_inner_axis("y").gimbal_path()
        J, K = move_integrals(p)
        mc = move_contributions(p.alpha[:-1], p.beta[:-1], p.axis, p.delta, rate=1.0)
        assert np.abs(mc.J - J).max() < 1e-12 * np.abs(J).max()
        assert np.abs(mc.K - K).max() < 1e-12 * np.abs(K).max()


@pytest.mark.parametrize("name", ["option2", "option5"])
def test_quadrature_of_an_x_assigned_path_is_the_conjugate_and_matches_closed_forms(name):
    """Inner axis x: the quadrature follows the path's assignment, like the closed forms."""
    y = get_scheme(name).with_inner_axis("y")
    x = y.with_inner_axis("x")
    Jy, Ky = move_integrals(y.gimbal_path())
    Jx, Kx = move_integrals(x.gimbal_path())
    T = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # Rz(-90 deg)
    assert np.allclose(Jx, np.einsum("ia,nab,jb->nij", T, Jy, T), atol=1e-12)
    assert np.allclose(Kx, np.einsum("ia,jb,lc,nabc->nijl", T, T, T, Ky), atol=1e-12)
    J1, K1 = closed_move_integrals(x.gimbal_path())
    assert np.abs(J1 - Jx).max() < 1e-12 and np.abs(K1 - Kx).max() < 1e-12
    assert not np.allclose(Jx, Jy)  # the assignment matters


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


@pytest.mark.parametrize("bad", [
    dict(alpha0=0.0, beta0=0.0, axis=0, delta=0.0),
    dict(alpha0=0.0, beta0=0.0, axis=2, delta=1.0),
    dict(alpha0=float("nan"), beta0=0.0, axis=0, delta=1.0),
    dict(alpha0=0.0, beta0=0.0, axis="x", delta=1.0),
])
def test_bad_moves_raise_value_error(bad):
    with pytest.raises(ValueError):
        move_contributions(**bad)


def test_bad_rate_raises_value_error():
    with pytest.raises(ValueError, match="rate"):
        move_contributions(0, 0, 0, 1.0, rate=-1)


def test_grid_table_matches_scheme_increments():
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


def test_move_integrals_drop_in_matches_quadrature_module():
    for name in OPTIONS:
        p = get_scheme(name).gimbal_path()
        J0, K0 = move_integrals(p)
        J1, K1 = closed_move_integrals(p, rate=0.3)
        assert np.allclose(J1, J0, atol=1e-12) and np.allclose(K1, K0, atol=1e-12)
