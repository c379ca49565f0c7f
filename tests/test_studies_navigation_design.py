"""The study of the navigation-design chapter (rinslib.studies.navigation_design): repeated
blocks are the same motion, the start-stop criteria are consistent, and the verdicts on the
margins follow the model's agreement."""
import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.design.navigation import scheme_term_means
from rinslib.design.navsearch import indicators_24h, repeated_block
from rinslib.schemes import Scheme
from rinslib.studies import navigation_design as study
from rinslib.terms import TERMS
from rinslib.turntable import Trajectory, Turntable


@pytest.mark.parametrize("sequence, block, repeats", [
    ("A D B C C B D A A D B C C B D A", "A D B C C B D A", 2),
    ("E E E E E E E E", "E E E E", 2),        # "E" and "E E" do not return the IMU
    ("A D A D D A D A B C B C C B C B", "A D A D D A D A B C B C C B C B", 1)])
def test_repeated_block_is_the_shortest_closed_repeat(sequence, block, repeats):
    assert repeated_block(sequence) == (block, repeats)


@pytest.mark.parametrize("name, block, repeats", [
    ("designed-16", "ADBCCBDA", 2), ("designed-32", "ADBCCBDABDACCADB", 2),
    ("designed-64", "FFHHEEGGGGEEHHFF", 4)])
def test_the_catalogue_names_each_designed_scheme_as_its_repeated_block(name, block, repeats):
    s = get_scheme(name)
    b, n = repeated_block(s.letters)
    assert (b.replace(" ", ""), n) == (block, repeats)
    times = {2: "twice", 4: "four times"}[repeats]
    assert f"the {len(block)}-position block {block} run {times}" in s.notes


def test_a_block_run_twice_is_the_same_motion_as_the_block():
    """designed-16 and its 8-position block: the same cycle-mean residual of every term and
    the same indicators (over 4 h) at the starts evaluated."""
    s16 = get_scheme("designed-16")
    s8 = Scheme.from_sequence(repeated_block(s16.letters)[0])
    m16, m8 = scheme_term_means(s16)["mean_stop1"], scheme_term_means(s8)["mean_stop1"]
    closing = [j for j, t in enumerate(TERMS) if not t.optional]   # r(T) = 0 for these
    np.testing.assert_allclose(m16[:, closing], m8[:, closing], rtol=1e-9,
                               atol=1e-12 * np.abs(m8[:, closing]).max())
    tt = Turntable()
    dt = Trajectory(s8, tt).cycle_time / 10   # the same output instants for both
    a = indicators_24h(s16, tt, "default", hours=4.0, starts=[1, 4], dt=dt)
    b = indicators_24h(s8, tt, "default", hours=4.0, starts=[1, 4], dt=dt)
    for key in ("a_worst", "b", "a_worst_min_start", "b_min_start"):
        np.testing.assert_allclose(a[key], b[key], rtol=1e-9)


def test_best_and_worst_start_are_the_extremes_over_the_starts():
    s = get_scheme("option2")
    starts = [1, 5, 9]
    r = indicators_24h(s, Turntable(), "default", hours=4.0, starts=starts, dt=60.0)
    one = {k: indicators_24h(s, Turntable(), "default", hours=4.0, starts=[k], dt=60.0)["b"][0]
           for k in starts}
    assert one[int(r["best_start_b"][0])] == pytest.approx(r["b_min_start"][0], rel=1e-12)
    assert one[int(r["worst_start_b"][0])] == pytest.approx(r["b"][0], rel=1e-12)
    assert r["b_min_start"][0] <= r["b_start1"][0] <= r["b"][0]
    assert r["b_start1"][0] == pytest.approx(one[1], rel=1e-12)


def _raw(values):
    """A stand-in of study.indicators: latitude per scheme, the same at every start."""
    schemes = [get_scheme("option1"), get_scheme("option2"), get_scheme("designed-16"),
               get_scheme("designed-32"), get_scheme("designed-64")]
    keys = ("a_worst", "b", "a_worst_start1", "b_start1", "a_worst_min_start", "b_min_start")
    raw = {"default": {s.name: {k: np.array([v] + [0.0] * 6) for k in keys}
                       for s, v in zip(schemes, values)}}
    raw["schemes"], raw["setting"] = schemes, ("dwell", 60.0)
    return raw


def test_margins_are_resolved_only_beyond_the_agreement():
    rows = study.margins(_raw([100.0, 100.0, 96.0, 98.0, 104.0]), agreement=3.3)
    assert len(rows) == 6
    for r in rows:
        assert r["best_option"].name == "option1"      # a tie between options: the first
        assert r["best_value"] == 100.0
        assert [v for _, _, _, v in r["designed"]] == ["lower", "within", "higher"]
        assert [round(m, 9) for _, _, m, _ in r["designed"]] == [-4.0, -2.0, 4.0]


def test_rank_by_keeps_ties_in_the_listed_order():
    order = study.rank_by(_raw([3.0, 1.0, 2.0, 1.0 + 1e-12, 1.0]))
    assert [s.name for s, _ in order] == ["option2", "designed-32", "designed-64",
                                          "designed-16", "option1"]


def test_model_agreement_is_the_largest_single_term_difference():
    assert study.model_agreement([{"free_vs_model": -1.0}, {"free_vs_model": 3.25},
                                  {"free_vs_model": -2.0}]) == 3.25
