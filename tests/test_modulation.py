"""Tests of rinslib.modulation: attitude residuals of the catalogue schemes (physical
cancellation properties, the readings of the conventions chapter, dwell and rate-profile
effects, exact areas) and the input checks."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.catalogue import OPTIONS
from rinslib.closed_forms import ERROR_COMPONENTS, move_contributions, unit_error_vector
from rinslib.modulation import (abs_linear_integral, profile_residual_curves,
                                repeat_to_horizon, residual_components, residual_curves,
                                residual_dense, residual_over_horizon, residual_timeline,
                                rotation_angle, scheme_metrics, simpson, time_area)
from rinslib.schemes import Scheme
from rinslib.sensors import misalignment_matrix
from rinslib.terms import MISALIGNMENT_ORDER
from rinslib.turntable import Turntable
from rinslib.velocity import VELOCITY_COMPONENTS

RATE = math.radians(7.0)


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
    angle, larger residual'; 720 deg -> 4 pi for option1); -(theta_x, 0, theta_z) when the
    inner axis lies along base x. Checked under both axis assignments."""
    for s in (get_scheme(name).with_inner_axis("y"), get_scheme(name).with_inner_axis("x")):
        inner = 0 if s.inner_axis == "x" else 1
        phi = residual_curves(s, "scale")
        cum = s.listed_cumulative()
        assert np.allclose(phi[:, 1 - inner], 0, atol=1e-12)
        assert np.allclose(phi[:, inner], -cum[:, 1], atol=1e-12)
        assert np.allclose(phi[:, 2], -cum[:, 0], atol=1e-12)
        m = scheme_metrics(s, errors=("scale",))["scale"]["max"]
        assert np.allclose(m[[inner, 2]], [s.max_cumulative()["y"], s.max_cumulative()["z"]])


def test_option1_scale_factor_residual_reaches_its_720_degree_angle():
    m = scheme_metrics(get_scheme("option1"), errors=("scale",))["scale"]["max"]
    assert np.allclose(m / math.pi, [0, 4, 4])


# the conventions chapter, "Frames, letters and readings": max SF residual (x, y, z) in
# units of pi per reading
SECTION1 = {
    ("A D A D D A D A B C B C C B C B", "imu"): (0, 1, 1),
    ("A D A D D A D A B C B C C B C B", "base"): (0, 4, 4),
    ("A D A D D A D A B C B C C B C B", "gimbal"): (0, 1, 4),
    ("A C B D D B C A B D A C C A D B", "imu"): (0, 4, 4),
    ("A C B D D B C A B D A C C A D B", "base"): (0, 1, 1),
    ("A C B D D B C A B D A C C A D B", "gimbal"): (0, 4, 1),
}


@pytest.mark.parametrize("seq,reading", list(SECTION1))
def test_readings_of_the_conventions_chapter(seq, reading):
    s = Scheme.from_sequence(seq, reading=reading)
    m = scheme_metrics(s, errors=("scale",))["scale"]["max"] / math.pi
    assert np.allclose(m, SECTION1[(seq, reading)], atol=1e-9)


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
    assert ERROR_COMPONENTS[6:] == tuple(f"dA_{n}" for n in MISALIGNMENT_ORDER)


def test_rotation_angle_and_area_normalisation():
    o1, o5 = get_scheme("option1"), get_scheme("option5")
    h = max(rotation_angle(o1), rotation_angle(o5))
    m = scheme_metrics(o1, errors=("drift",), horizon=h)["drift"]
    assert m["repeats"] == pytest.approx(h / rotation_angle(o1))
    single = scheme_metrics(o1, errors=("drift",))["drift"]
    assert np.allclose(m["area"], single["area"] * m["repeats"])


def test_residual_over_horizon_repeats_the_cycle():
    o2, o5 = get_scheme("option2"), get_scheme("option5")
    h = rotation_angle(o5)
    assert repeat_to_horizon(o2, h).positions == 2 * o2.positions
    x, phi = residual_over_horizon(o2, "install", h, samples=4)
    assert x[-1] == pytest.approx(h / (0.5 * math.pi))
    end = np.isclose(x, 2 * o2.positions)  # end of the first cycle: back to zero
    assert np.allclose(phi[end], residual_curves(o2, "install")[-1], atol=1e-12)


def test_bad_inputs_raise_value_error():
    with pytest.raises(ValueError, match="error type"):
        residual_curves(get_scheme("option1"), "bias")
    with pytest.raises(ValueError, match="rate"):
        move_contributions(0, 0, 0, 1.0, rate=-1)
    with pytest.raises(ValueError, match="dwell"):
        residual_components(get_scheme("option1"), dwell=-1)
    with pytest.raises(ValueError, match="misalignment"):
        misalignment_matrix([1, 2, 3])
    with pytest.raises(ValueError, match="misalignment.*finite"):
        misalignment_matrix([1, 2, 3, 4, 5, float("nan")])
    with pytest.raises(ValueError, match="combine"):
        residual_curves(get_scheme("option1"), "scale", combine="max")


@pytest.mark.parametrize("call", [
    lambda: residual_components("option1"),
    lambda: residual_curves("option1", "drift"),
    lambda: scheme_metrics("option1"),
    lambda: rotation_angle("option1"),
    lambda: time_area("option1"),
    lambda: residual_over_horizon("option1", "drift", 1.0),
])
def test_models_take_scheme_objects_only(call):
    with pytest.raises(TypeError, match="get_scheme"):
        call()


def test_exact_time_area_matches_fine_simpson():
    for name, err in (("option5", "drift"), ("option4", "install"), ("option1", "scale")):
        s = get_scheme(name)
        ex = time_area(s, err)
        e = unit_error_vector(err)
        si = sum(simpson(t, np.abs(R @ e)) for t, R in residual_timeline(s, 1.0, 0.0, 1024))
        assert np.abs(ex - si).max() < 1e-7 * np.abs(ex).max()
    # dwell segments: |linear| integrated exactly
    assert abs_linear_integral(1.0, -1.0, 2.0) == pytest.approx(1.0)
    assert abs_linear_integral(1.0, 3.0, 2.0) == pytest.approx(4.0)
