"""The Attitude value object: its Euler convention against an independent construction, the
geometry of each angle, the small-angle map of the error model and the navigation kernel."""
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from rinslib.attitude import Attitude
from rinslib.errormodel.system import output_matrix
from rinslib.montecarlo import SimConfig, simulate_run
from rinslib.rotations import skew
from rinslib.units import ARCSEC
from rinslib.sensors import SensorErrors

RNG = np.random.default_rng(11)
RPY = np.column_stack([RNG.uniform(-math.pi, math.pi, 200),
                       RNG.uniform(-1.5, 1.5, 200),
                       RNG.uniform(-math.pi, math.pi, 200)])


def test_euler_matches_scipys_intrinsic_zxy():
    """C_b^n = Rz(yaw) Rx(pitch) Ry(roll) is scipy's intrinsic Z-X'-Y'' sequence."""
    ref = Rotation.from_euler("ZXY", RPY[:, [2, 1, 0]]).as_matrix()
    np.testing.assert_allclose(Attitude.from_euler(RPY).dcm, ref, atol=1e-14)
    np.testing.assert_allclose(Attitude.from_rotation(Rotation.from_matrix(ref)).euler, RPY,
                               atol=1e-12)


def test_round_trips():
    np.testing.assert_allclose(Attitude.from_euler(RPY).euler, RPY, atol=1e-12)
    dcm = Rotation.random(100, random_state=3).as_matrix()
    back = Attitude.from_euler(Attitude(dcm).euler).dcm
    np.testing.assert_allclose(back, dcm, atol=1e-12)
    np.testing.assert_allclose(Attitude(dcm).rotation.as_matrix(), dcm, atol=1e-14)


@pytest.mark.parametrize("rpy, body, expected", [
    ((0.0, math.radians(30), 0.0), (0, 1, 0), (0, math.cos(math.radians(30)),
                                                math.sin(math.radians(30)))),  # nose up
    ((0.0, 0.0, math.radians(90)), (0, 1, 0), (-1, 0, 0)),  # yaw +90: nose to the west
    ((math.radians(90), 0.0, 0.0), (1, 0, 0), (0, 0, -1)),  # roll +90: right wing down
    ((0.0, 0.0, 0.0), (0, 1, 0), (0, 1, 0))])                # level, heading north
def test_each_angle_turns_the_carrier_as_the_convention_says(rpy, body, expected):
    v = Attitude.from_euler(rpy).dcm @ np.array(body, float)
    np.testing.assert_allclose(v, expected, atol=1e-15)


def test_small_angles_are_the_error_models_output_rows():
    """C = I - [phi x]: roll, pitch, yaw = the attitude rows of H (to third order)."""
    phi = np.array([3.0, -5.0, 8.0]) * ARCSEC
    att = Attitude(np.eye(3) - skew(phi))
    H = output_matrix()[4:7, 0:3]
    np.testing.assert_allclose(att.euler, H @ phi, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(att.euler, [-phi[1], -phi[0], -phi[2]], rtol=1e-9)


def test_rotated_is_a_turn_in_n():
    a = Attitude.from_euler([0.01, 0.02, 0.3])
    r = a.rotated([0.0, 0.0, 0.1])  # a turn about Up adds to the yaw
    np.testing.assert_allclose(r.euler, [0.01, 0.02, 0.4], atol=1e-15)


def test_the_kernel_reports_the_attitude_it_starts_from():
    """A perfect IMU at rest (no turntable), navigation started from a given attitude: the
    kernel's first output (after 0.02 s) gives the same Euler angles back."""
    rpy = (math.radians(2.0), math.radians(-3.0), math.radians(40.0))
    cfg = SimConfig(None, hours=0.02 / 3600, output_interval=0.02, initial_attitude_error=rpy)
    out = simulate_run(cfg, SensorErrors.from_preset("perfect"))
    np.testing.assert_allclose(out[0, 4:7], rpy, atol=1e-6)  # 0.2" of 20 ms of Earth rate


@pytest.mark.parametrize("bad", [np.eye(2), np.full((3, 3), np.nan)])
def test_bad_matrices_are_refused(bad):
    with pytest.raises(ValueError):
        Attitude(bad)


def test_equality_and_read_only():
    a, b = Attitude.from_euler([0.1, 0.2, 0.3]), Attitude.from_euler([0.1, 0.2, 0.3])
    assert a == b and a != Attitude.from_euler([0.1, 0.2, 0.31])
    with pytest.raises(ValueError):
        a.dcm[0, 0] = 2.0
