"""Per-term navigation objectives (rinslib.design.navigation): the closed-form cycle mean
against quadrature and the linear model."""
import math

import numpy as np
import pytest

from rinslib import get_scheme, modulation
from rinslib.design import Constraints, search, sequences_to_codes
from rinslib.design.navigation import (NAV_OBJECTIVES, equivalent_tilt, mean_residual_response,
                                       nav_objectives, nav_table, scheme_term_means,
                                       schuler_gain, term_means, term_weights)
from rinslib.errormodel import ErrorModel, unit_responses
from rinslib.terms import PARAM_GROUPS, TERMS
from rinslib.schemes import Scheme
from rinslib.studies import cycle_residuals
from rinslib.turntable import Turntable

TIMINGS = (Turntable(), Turntable.from_degrees(20.0, 5.0, 10.0))


def _group_error(mine, ref):
    """Largest difference per parameter group, relative to the group's largest entry."""
    out = []
    for sl in PARAM_GROUPS.values():
        scale = np.abs(ref[:, sl]).max()
        if scale > 1e-9:
            out.append(np.abs(mine[:, sl] - ref[:, sl]).max() / scale)
    return max(out)


@pytest.mark.parametrize("name", ["option1", "option3", "option4"])
def test_closed_form_mean_matches_quadrature_along_the_trajectory(name):
    # studies.cycle_residuals integrates the linear model's own forcing (Earth rate
    # included) with Gauss-Legendre along the turntable profile: independent of the table.
    s = get_scheme(name)
    for tt in TIMINGS:
        ref = cycle_residuals(s, tt)
        mine = scheme_term_means(s, tt, earth_rate=True)
        assert mine["cycle"] == pytest.approx(ref["period"])
        assert _group_error(mine["mean_stop1"], ref["mean_residual"]) < 1e-9
        assert np.allclose(mine["end"], ref["mean_forcing"] * ref["period"],
                           atol=1e-9 * np.abs(ref["mean_forcing"]).max() * ref["period"])


def test_closed_form_mean_matches_quadrature_of_the_modulation_residual_curves():
    # Constant rate (acceleration 1e6 rad/s^2), no Earth rate: the paper's idealisation,
    # in which modulation.residual_timeline gives the gyro residual phi = -r per component.
    for name in ("option1", "option5"):
        s = get_scheme(name)
        tt = Turntable(rate=math.radians(10.0), accel=1e6, dwell=30.0)
        segs = modulation.residual_timeline(s, tt.rate, tt.dwell, samples=64)
        T = segs[-1][0][-1]
        quad = -sum(modulation.simpson(t, R) for t, R in segs) / T          # (3, 12)
        mine = scheme_term_means(s, tt)
        assert mine["cycle"] == pytest.approx(T, rel=1e-5)
        scale = np.abs(quad).max()
        assert np.abs(mine["mean_stop1"][:3, :12] - quad).max() < 1e-5 * scale
        # the Fourier integral of the periodic part at the Schuler frequency
        w = mine["table"].omega_s
        Zq = sum(modulation.simpson(t, (-R - quad) * np.exp(-1j * w * t)[:, None, None])
                 for t, R in segs)
        assert np.abs(mine["Z"][:3, :12] - Zq).max() < 1e-5 * np.abs(Zq).max()


def test_the_earth_rate_part_is_small():
    s = get_scheme("option3")
    a = scheme_term_means(s, Turntable())["mean_stop1"]
    b = scheme_term_means(s, Turntable(), earth_rate=True)["mean_stop1"]
    inst = PARAM_GROUPS["gyro installation"]
    assert 0 < np.abs(a[:, inst] - b[:, inst]).max() < 0.01 * np.abs(b[:, inst]).max()


def test_start_phase_shifts_the_mean_by_the_residual_at_the_start():
    s = get_scheme("option1")
    full = scheme_term_means(s)
    if not hasattr(s, "with_start"):
        pytest.skip("Scheme.with_start is not available")
    for k in (2, 7, 16):
        sk = s.with_start(k)
        mine = scheme_term_means(sk)["mean"]
        closing = [j for j, t in enumerate(TERMS) if not t.optional]  # r(T) = 0 for these
        assert np.allclose(mine[:, closing], (full["mean_stop1"] - full["R"][k - 1])[:, closing],
                           atol=1e-12)
        # against the quadrature along the time-shifted trajectory (Earth rate included)
        ref = cycle_residuals(sk, Turntable())["mean_residual"]
        assert _group_error(scheme_term_means(sk, earth_rate=True)["mean"], ref) < 1e-9


def _selected_terms(tm, table, R):
    """Gyro terms that cancel over the cycle, have a mean and a small periodic part."""
    e = np.linalg.norm(equivalent_tilt(tm["mean"], table), axis=0)
    z = (table.omega_s * schuler_gain(tm["cycle"], table.omega_s)
         * np.linalg.norm(np.abs(equivalent_tilt(tm["Z"], table, horizontal=True)), axis=0))
    emax = e[:12].max()
    return [j for j in range(12) if e[j] > 1e-3 * emax and z[j] < 0.1 * e[j]
            and np.abs(tm["end"][:, j]).max() < 1e-9 * emax]


S16 = "A C B D C A D B D B C A B D A C"                   # 16 x 180 deg, cancelling
S32 = "E E G G F F H H H H F F G G E E " * 2              # 32 x 90 deg, 16-blocks cancel


@pytest.mark.parametrize("seq,dwell", [("option1", 60.0), (S16, 60.0), (S16, 10.0),
                                       (S32, 10.0)])
def test_mean_residual_predicts_the_linear_model_24h_position_error(seq, dwell):
    s = get_scheme(seq) if seq.startswith("option") else Scheme.from_sequence(seq)
    tt = Turntable(dwell=dwell)
    model = ErrorModel()
    resp = unit_responses(s, tt, 24.0, keep_states=False)
    tm = scheme_term_means(s, tt, earth_rate=True)
    pred = mean_residual_response(tm["mean"], resp.times, model)
    terms = _selected_terms(tm, tm["table"], model)
    assert len(terms) >= 3
    R = float(model.earth.radii(model.site.lat)[0])
    for j in terms:
        ref = np.hypot(resp.Y[:, 0, j], resp.Y[:, 1, j]).max()
        got = np.hypot(pred[:, 0, j], pred[:, 1, j]).max()
        assert got == pytest.approx(ref, rel=0.05), j
        if abs(tm["mean"][2, j]) < 1e-9 * abs(tm["mean"][:2, j]).max():   # a pure tilt
            assert got == pytest.approx(2 * R * np.hypot(*tm["mean"][:2, j]), rel=0.05)


def test_vectorised_objectives_match_the_per_scheme_closed_form():
    res = search(Constraints(16, "180"), "mean", limit=40)
    tb = nav_table("180")
    o = nav_objectives(res.codes, tb)
    w = term_weights()
    for k in (0, 17, 39):
        s = Scheme.from_sequence(res.sequences[k])
        tm = scheme_term_means(s)
        e = np.linalg.norm(equivalent_tilt(tm["mean_stop1"], tb), axis=0) * w
        assert o["mean_residual_worst"][k] == pytest.approx(e.max(), rel=1e-12)
        assert o["mean_residual_rss"][k] == pytest.approx(np.sqrt((e ** 2).sum()), rel=1e-12)
        eK = np.linalg.norm(equivalent_tilt(tm["mean_stop1"][None] - tm["R"], tb), axis=1) * w
        assert o["mean_residual_worst_starts"][k] == pytest.approx(eK.max(), rel=1e-12)
        assert eK.max(axis=1)[o["worst_start"][k] - 1] == pytest.approx(eK.max(), rel=1e-12)
    for key in NAV_OBJECTIVES:
        assert o[key].shape == (len(res.codes),) and np.all(o[key] >= 0)
    assert np.all(o["mean_residual_worst_starts"] >= o["mean_residual_worst"] - 1e-18)
    assert np.all(o["closure"] < 1e-15)   # the search imposed cancellation


def test_term_means_vectorised_equals_single():
    res = search(Constraints(16, "180"), "mean", limit=5)
    tb = nav_table("180")
    many = term_means(res.codes, tb, offsets=True)
    for k in range(5):
        one = term_means(sequences_to_codes([res.sequences[k]], tb.letters), tb, offsets=True)
        assert np.allclose(many["mean"][k], one["mean"][0], rtol=0, atol=1e-13)
        assert np.allclose(many["R"][k], one["R"][0], rtol=0, atol=1e-12)


def test_timing_changes_the_mean():
    s = get_scheme("option1")
    a = scheme_term_means(s, Turntable())["mean_stop1"]
    b = scheme_term_means(s, Turntable(dwell=5.0))["mean_stop1"]
    assert np.abs(a - b).max() > 1e-3 * np.abs(a).max()


def test_schuler_gain_is_the_largest_partial_geometric_sum():
    w = 2 * math.pi / 5064.0
    for T in (1264.0, 5064.0, 2532.0, 4480.0):
        M = int(86400 // T)
        brute = max(abs(np.exp(-1j * w * T * np.arange(m)).sum()) for m in range(1, M + 1))
        assert schuler_gain(T, w) == pytest.approx(brute, rel=1e-9)


PAIR_DIFFERENCES = {("yz", "zy"): (-1.0, 0.0, 0.0), ("zx", "xz"): (0.0, -1.0, 0.0),
                    ("xy", "yx"): (0.0, 0.0, -1.0)}
"""r(ij) - r(ji) of a unit installation angle pair: twice the triad rotation (-e_E, -e_N, -e_U)."""


def _mis(name):
    from rinslib.terms import MISALIGNMENT_ORDER
    return 6 + MISALIGNMENT_ORDER.index(name)


@pytest.mark.slow
def test_triad_rotation_mean_is_the_same_in_every_cancelling_scheme():
    # the antisymmetric part of dA is a rotation w of the triad: r = (I - C(t)) w, mean w
    for cons in (Constraints(16, "180"), Constraints(64, "90", block=16)):
        codes = search(cons, "mean").codes
        for tt in (Turntable(), Turntable.from_degrees(20.0, 5.0, 5.0)):
            m = term_means(codes, nav_table(cons.moves, turntable=tt))["mean"]
            for (a, b), d in PAIR_DIFFERENCES.items():
                diff = m[:, :3, _mis(a)] - m[:, :3, _mis(b)]
                assert np.abs(diff - np.array(d)).max() < 1e-12
            # and with the inner axis along y the x/z pair never splits (measured floor)
            assert np.abs(m[:, :3, _mis("xz")] - np.array([0.0, 1.0, 0.0])).max() < 1e-12
    s = Scheme.from_sequence("A C B D D B C A C A D B B D A C").with_inner_axis("x")
    m = scheme_term_means(s)["mean_stop1"]
    for (a, b), d in PAIR_DIFFERENCES.items():
        assert np.allclose(m[:3, _mis(a)] - m[:3, _mis(b)], d, atol=1e-12)
