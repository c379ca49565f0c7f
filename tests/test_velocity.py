"""Tests of rinslib.velocity: the velocity closed forms against a direct ODE integration,
cancellation of equal accelerometer scale factors, and the scale-factor velocity closing
exactly when the time mean of the scale-factor residual vanishes."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from rinslib import get_scheme
from rinslib.catalogue import OPTIONS
from rinslib.closed_forms import unit_error_vector
from rinslib.modulation import residual_timeline, simpson
from rinslib.schemes import Scheme
from rinslib.sensors import misalignment_matrix
from rinslib.turntable import Trajectory, Turntable
from rinslib.velocity import (SOURCES, velocity_components, velocity_curves, velocity_metrics,
                              velocity_over_horizon)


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


@pytest.mark.parametrize("name", OPTIONS)
def test_scale_factor_velocity_returns_to_zero_iff_mean_scale_residual_vanishes(name):
    """dv_E from gyro SF = -g int phi_y dt, so it closes after a cycle exactly when the
    time integral of the SF residual phi_y over the cycle is zero."""
    s = get_scheme(name)
    e = unit_error_vector("scale")
    integral = sum(simpson(t, R @ e) for t, R in residual_timeline(s, 1.0, 0.0, 32))
    v = velocity_curves(s, "gyro_scale")
    assert v[-1, 0] == pytest.approx(-integral[1], abs=1e-9)
    assert v[-1, 1] == pytest.approx(integral[0], abs=1e-9)


def test_velocity_over_horizon_repeats_the_cycle_continuously():
    s = get_scheme("option2")
    x, v = velocity_over_horizon(s, "all", 2 * math.radians(180.0) * s.positions)
    one = velocity_curves(s, "all")
    assert len(x) == 2 * s.positions + 1 and x[-1] == pytest.approx(4 * s.positions)
    assert np.allclose(v[:s.positions + 1], one, atol=1e-12)


def test_velocity_models_take_scheme_objects_only():
    with pytest.raises(TypeError, match="get_scheme"):
        velocity_components("option1")
    with pytest.raises(TypeError):
        velocity_metrics("option1", SOURCES)
    with pytest.raises(ValueError, match="source"):
        velocity_curves(get_scheme("option1"), "bias")
