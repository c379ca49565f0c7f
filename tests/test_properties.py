"""Scheme properties against the paper's statements (claims 1-3 of schemes.md section 4)."""
import math

import numpy as np
import pytest

from rinslib import Scheme, catalogue, get_scheme
from rinslib.properties import (compensation_period, cyclic_compensation_period, dwell_balance_period, odd_symmetries,
                                odd_symmetry_count, scale_factor_residual, scheme_properties)
from rinslib.quadrature import move_integrals
from rinslib.rotations import gimbal_dcm

OPT1 = "A D A D D A D A B C B C C B C B"
OPT2 = "A C B D D B C A B D A C C A D B"


def test_claim1_cumulative_angles():
    mc = {n: get_scheme(n).max_cumulative() for n in ("option1", "option2", "option4", "option5")}
    assert math.isclose(mc["option1"]["z"], 4 * math.pi) and math.isclose(mc["option1"]["y"], 4 * math.pi)
    for n in ("option2", "option4", "option5"):
        assert math.isclose(mc[n]["z"], math.pi) and math.isclose(mc[n]["y"], math.pi)


@pytest.mark.parametrize("name", ["option1", "option2", "option3", "option4", "option5"])
def test_catalogue_schemes_close_and_cancel_over_their_cycle(name):
    s = get_scheme(name)
    assert s.closed()
    assert compensation_period(s) is not None
    assert s.positions % compensation_period(s) == 0


def test_claim2_option5_compensates_every_16_at_some_cut_of_its_cycle():
    # the searched reconstruction was constrained so; this checks it with the property code
    period, cut = cyclic_compensation_period(get_scheme("option5"))
    assert period <= 16
    assert compensation_period(get_scheme("option5"), cut=cut) == period
    assert dwell_balance_period(get_scheme("option5"), cut=cut) <= 16


def test_cuts_of_the_cycle():
    s = get_scheme("option4")
    assert cyclic_compensation_period(s) == (compensation_period(s), 0)
    with pytest.raises(ValueError, match="cut must be"):
        compensation_period(s, cut=32)
    with pytest.raises(ValueError, match="not closed"):
        compensation_period(Scheme.from_sequence("E E", reading="gimbal"), cut=1)
    # a back-and-forth pair never cancels its stops, whatever the cut
    assert cyclic_compensation_period(Scheme.from_sequence("A B", reading="gimbal")) == (None, 0)


def test_move_integrals_against_brute_force_riemann_sum():
    s = Scheme.from_sequence("E G A H C F", reading="gimbal")
    p = s.gimbal_path()
    J, K = move_integrals(p)
    for k in range(p.positions):
        th = (np.arange(200000) + 0.5) / 200000
        a = p.alpha[k] + (p.delta[k] * th if p.axis[k] == 0 else 0 * th)
        b = p.beta[k] + (0 * th if p.axis[k] == 0 else p.delta[k] * th)
        C = gimbal_dcm(a, b)
        u = (np.stack([-np.sin(b), 0 * b, np.cos(b)], -1) if p.axis[k] == 0
             else np.broadcast_to([0.0, 1.0, 0.0], (len(th), 3)))
        d = p.delta[k] / len(th)
        np.testing.assert_allclose(J[k], np.abs(d) * C.sum(0), atol=1e-9)
        np.testing.assert_allclose(K[k], d * np.einsum("nij,nl->ijl", C, u), atol=1e-9)


def test_full_turn_cancels_drift_about_the_other_axes():
    J, _ = move_integrals(Scheme.from_sequence("Z+360", reading="gimbal").gimbal_path())
    np.testing.assert_allclose(J[0][:2, :2], 0, atol=1e-12)
    assert math.isclose(J[0][2, 2], 2 * math.pi)


def test_stop_balance_is_a_necessary_part_of_compensation():
    s = Scheme.from_sequence("A B", reading="gimbal")  # back and forth: moves cancel, stops not
    assert dwell_balance_period(s) is None and compensation_period(s) is None


@pytest.mark.parametrize("seq, reading, expected", [
    (OPT1, "imu", (0, 1, 1)), (OPT1, "base", (0, 4, 4)), (OPT1, "gimbal", (0, 1, 4)),
    (OPT2, "imu", (0, 4, 4)), (OPT2, "base", (0, 1, 1)), (OPT2, "gimbal", (0, 4, 1)),
])
def test_readings_table_of_schemes_md(seq, reading, expected):
    r = scale_factor_residual(Scheme.from_sequence(seq, reading=reading))
    np.testing.assert_allclose(np.abs(r).max(axis=0) / math.pi, expected, atol=1e-9)


def test_odd_symmetry_definition_on_a_constructed_example():
    # z rises by two moves, then y rises by two moves: the y curve after c=2 is the point
    # reflection of the z curve before it; E E H H (y falling) is not
    assert odd_symmetry_count(Scheme.from_sequence("E E H H", reading="gimbal"), 2) == 0
    s = Scheme.from_sequence("E E G G", reading="gimbal")
    rel = odd_symmetries(s, half_width=2)
    assert [(r.axis_in, r.axis_out, r.center) for r in rel] == [("z", "y", 2)]
    # a ramp on one axis is odd about every interior point (that is what the definition says)
    assert odd_symmetry_count(Scheme.from_sequence("E E E E", reading="gimbal"), 1) == 3
    assert odd_symmetry_count(s, 2, cross_axis_only=True) == 1
    with pytest.raises(ValueError):
        odd_symmetries(s, half_width=0)


def test_properties_record_has_the_cli_keys():
    rec = scheme_properties(get_scheme("option4"))
    for key in ("name", "aliases", "positions", "max_cumulative_deg", "closed",
                "compensation_period", "odd_symmetry", "status", "source"):
        assert key in rec
    assert rec["max_cumulative_deg"] == {"z": 180.0, "y": 180.0}


def test_alternative_odd_symmetry_definitions():
    # E E F F: z goes up and comes back -> the second window retraces the first (mirror)
    back = Scheme.from_sequence("E E F F", reading="gimbal")
    assert [(r.center, r.kind) for r in odd_symmetries(back, 2, kind="mirror")] == [(2, "mirror")]
    assert odd_symmetry_count(back, 2, kind="point") == 0
    # E G F H: each axis repeats its first window with reversed senses (negated copy, z and y)
    neg = Scheme.from_sequence("E G F H", reading="gimbal")
    assert odd_symmetry_count(neg, 2, kind="negated-copy") == 2
    assert odd_symmetry_count(neg, 2, kind="negated-copy", cross_axis_only=True) == 0
    assert odd_symmetry_count(neg, 2, kind="mirror", cross_axis_only=True) == 2  # z->y and y->z retrace
    with pytest.raises(ValueError, match="unknown odd-symmetry kind"):
        odd_symmetries(neg, 2, kind="even")


def _cyclic_by_cuts(scheme):
    """Reference: the smallest compensation period over every cut, one search per cut."""
    from rinslib.properties import compensation_period
    best = (None, 0)
    for cut in range(scheme.positions):
        n = compensation_period(scheme, cut)
        if n is not None and (best[0] is None or n < best[0]):
            best = (n, cut)
    return best


@pytest.mark.parametrize("seq", [
    "A D A D D A D A B C B C C B C B", "A C B D D B C A B D A C C A D B",
    "E E G G F F H H H H F F G G E E F F H H E E G G G G E E H H F F",
    "E G F H H F G E", "A B", "E E E E", "G H E F", "E G E G F H F H",
])
def test_cyclic_period_equals_the_search_over_every_cut(seq):
    from rinslib.properties import cyclic_compensation_period
    s = Scheme.from_sequence(seq, reading="gimbal")
    assert cyclic_compensation_period(s) == _cyclic_by_cuts(s)


def test_cyclic_period_of_the_catalogue_equals_the_search_over_every_cut():
    from rinslib.properties import cyclic_compensation_period
    for s in catalogue().values():
        assert cyclic_compensation_period(s) == _cyclic_by_cuts(s)
