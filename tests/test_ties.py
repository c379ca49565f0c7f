"""Discrete outcomes with a tie tolerance and the lowest index as tie-break."""
import numpy as np
import pytest

from rinslib import ties
from rinslib.sensors import SensorErrors


def test_a_rounding_difference_does_not_flip_the_winner():
    v = np.array([3.0, 1.0 + 1e-13, 1.0, 2.0])
    assert int(np.argmin(v)) == 2          # plain argmin follows the rounding
    assert ties.argmin(v) == 1             # a tie: the lowest index
    w = v.copy()
    w[1], w[2] = w[2], w[1]                # the same tie, rounded the other way
    assert ties.argmin(w) == 1


def test_a_real_difference_is_kept():
    v = np.array([1.0 + 1e-6, 1.0])
    assert ties.argmin(v) == 1 and ties.argmax(v) == 0


def test_along_an_axis():
    v = np.array([[5.0, 5.0 * (1 + 1e-12), 1.0], [0.0, 2.0, 2.0]])
    np.testing.assert_array_equal(ties.argmax(v, axis=1), [0, 1])
    np.testing.assert_array_equal(ties.argmin(v, axis=0), [1, 1, 0])


def test_winners_and_tied():
    assert list(ties.winners([2.0, 1.0, 1.0 * (1 - 1e-12), 4.0])) == [1, 2]
    assert list(ties.winners([2.0, 1.0, 4.0], lowest=False)) == [2]
    assert ties.tied(1.0, 1.0 + 1e-10) and not ties.tied(1.0, 1.0 + 1e-8)


def test_order_keeps_ties_in_index_order():
    v = np.array([2.0, 1.0 + 1e-14, 3.0, 1.0])
    assert list(ties.order(v)) == [1, 3, 0, 2]
    assert list(ties.order(v, descending=True)) == [2, 0, 1, 3]


@pytest.mark.parametrize("bad", [[], [1.0, np.nan]])
def test_no_choice_among_nothing_or_nan(bad):
    with pytest.raises(ValueError):
        ties.argmin(bad)


def test_classes_and_order_along_an_axis():
    v = np.array([[3.0, 1.0, 1.0 + 1e-13, 2.0], [0.0, 0.0, -1.0, 5.0]])
    np.testing.assert_array_equal(ties.classes(v, axis=1), [[2, 0, 0, 1], [1, 1, 0, 2]])
    np.testing.assert_array_equal(ties.order(v, axis=1), [[1, 2, 3, 0], [2, 0, 1, 3]])
    np.testing.assert_array_equal(ties.order(v, axis=1, descending=True),
                                  [[0, 3, 1, 2], [3, 0, 1, 2]])


def test_infinities_are_equal_to_themselves_only():
    assert ties.tied(np.inf, np.inf) and not ties.tied(np.inf, 1e300)
    assert ties.argmin([np.inf, 2.0, 2.0 * (1 + 1e-12), np.inf]) == 1
    assert ties.argmax([-np.inf, 3.0, -np.inf]) == 1


# ---------------------------------------------------------------------------------------
# A 1e-12 relative perturbation (what another BLAS kernel, thread count or executor does to
# a result) cannot flip a discrete outcome of the studies; each test also shows that the
# outcome is a real tie, i.e. that the plain numpy choice does flip.


def _wobble(x, seed, size=1e-12):
    x = np.asarray(x)
    return x * (1.0 + size * np.random.default_rng(seed).standard_normal(x.shape))


def test_worst_start_and_term_of_schemes_whose_stops_tie(monkeypatch):
    """Chapter 9: Option 5 and designed-64 have the same largest term at several start
    stops (25" at stop 1 and at the worst start): the worst start is stop 1, the lowest of
    the tied ones, under any rounding; np.argmax picks whichever rounding favours."""
    import dataclasses

    from rinslib import get_scheme
    from rinslib.design import navigation as nav
    from rinslib.turntable import Turntable

    def tables(s):
        moves, codes = nav.scheme_codes(s)
        t = nav.nav_table(moves, s.reading, Turntable(), s.inner_axis)
        yield codes, t
        for k in range(6):
            yield codes, dataclasses.replace(t, **{f: _wobble(getattr(t, f), k)
                                                   for f in ("G", "M", "U", "ud")})

    for name in ("option5", "designed-64"):
        s = get_scheme(name)
        got = [nav.nav_objectives(c, t) for c, t in tables(s)]
        o = got[0]
        assert o["mean_residual_worst_starts"][0] == pytest.approx(o["mean_residual_worst"][0],
                                                                   rel=1e-9)  # stop 1 ties
        assert {(int(g["worst_start"][0]), int(g["worst_term"][0])) for g in got} == {
            (1, int(o["worst_term"][0]))}
        with monkeypatch.context() as m:
            m.setattr(nav.ties, "argmax", lambda v, axis=None, **kw: np.argmax(v, axis=axis))
            plain = {int(nav.nav_objectives(c, t)["worst_start"][0]) for c, t in tables(s)}
        assert len(plain) > 1


def test_design_ranks_do_not_follow_rounding():
    """Chapter 6: the ranking of the admissible Option-3 sequences by the paper's objective
    (many exact ties, broken by the letter codes) is the same after a 1e-12 wobble of the
    objective values; a plain sort of the values is not."""
    from rinslib import design as D

    r = D.reconstruct(3)
    v = D.objective_value(r.metrics, "paper")
    ref = D.rank_order(v, r.codes)
    assert np.array_equal(ref, np.arange(len(ref)))  # the result is ranked already
    plain = np.lexsort((v[:, 1], v[:, 0]))
    flipped = 0
    for k in range(4):
        w = _wobble(v, k)
        assert np.array_equal(D.rank_order(w, r.codes), ref)
        flipped += not np.array_equal(np.lexsort((w[:, 1], w[:, 0])), plain)
    assert flipped > 0


def test_best_sign_pattern_is_the_same_under_rounding():
    """Chapter 8: at Option 1's starts 7 and 15 (default preset) the greedy completion of the
    best sign pattern meets ties in the longitude; the pattern does not change when the unit
    responses are wobbled by 1e-12, and the values move by rounding only."""
    from rinslib import get_scheme
    from rinslib.envelope.signs import extremes
    from rinslib.errormodel import ErrorModel, noise_indicator_var, noise_levels, parameter_vector
    from rinslib.errormodel.propagation import unit_responses_all_starts

    p = parameter_vector(SensorErrors.from_preset("default"))
    for k, r in unit_responses_all_starts(get_scheme("option1"), None, 2.0, model=ErrorModel(),
                                          starts=[7, 15]):
        vn = noise_indicator_var(r.model, r.times, *noise_levels(SensorErrors.from_preset("default")))
        ref = extremes(r.Y, p, vn, best_terms=6, coarse=8)
        for seed in range(4):
            e = extremes(_wobble(r.Y, seed), p, vn, best_terms=6, coarse=8)
            for key in ("worst_signs", "best_signs"):
                assert np.array_equal(e[key], ref[key]), (k, seed, key)
            for key in ("default", "worst", "best"):
                np.testing.assert_allclose(e[key], ref[key], rtol=1e-9)


def _fake_envelope(values):
    """An envelope of one option whose configurations are the starts 1..K of one scheme."""
    from types import SimpleNamespace

    K = values.shape[0]
    return SimpleNamespace(options=("option1",), presets=("default",), timings=(("dwell", 60.0),),
                           cases=("a", "a-worst", "a-best", "b"),
                           configs={"option1": [("catalogue", "option1", k) for k in
                                                range(1, K + 1)]},
                           values={"option1": values},
                           worst_signs={"option1": np.ones((K, 1, 1, 7, 24), np.int8)},
                           best_signs={"option1": -np.ones((K, 1, 1, 7, 24), np.int8)})


def test_start_spans_and_extremes_pick_the_lowest_tied_start():
    """Chapter 8: a start span's lowest and highest start, and the envelope's best and worst
    points, are the lowest-numbered of starts tied within 1e-9, however the rounding goes."""
    from rinslib.envelope.phases import start_spans
    from rinslib.envelope.spot import envelope_extremes

    base = np.linspace(1.0, 2.0, 8)
    base[[2, 6]] = 0.5          # the lowest, at starts 3 and 7
    base[[1, 5]] = 3.0          # the highest, at starts 2 and 6
    seen, plain = set(), set()
    for seed in range(6):
        x = _wobble(base, seed)
        v = np.broadcast_to(x[:, None, None, None, None], (8, 1, 1, 4, 7)).copy()
        env = _fake_envelope(v)
        d = start_spans(env, case="b")["option1"]["option1"]
        ext = envelope_extremes(env, 0)
        seen.add((d["argmin"], d["argmax"], ext[0]["start"], ext[1]["start"]))
        plain.add((int(np.argmin(x)) + 1, int(np.argmax(x)) + 1))
    assert seen == {(3, 2, 3, 2)} and len(plain) > 1


def test_rankings_share_the_credit_of_a_rounding_tie():
    """Chapter 7: two options whose maxima differ by rounding are both lowest (half the
    credit each), whichever way the rounding goes; exact equality gives it to one."""
    from rinslib.experiment import rank_maxima

    m = np.random.default_rng(2).lognormal(size=(200, 5, 7))
    m[:, 1] = m[:, 0]
    ref = rank_maxima(m)
    for seed in range(4):
        w = m.copy()
        w[:, 1] = _wobble(m[:, 0], seed)
        got = rank_maxima(w)
        for key in ("lowest", "joint", "all7"):
            assert np.array_equal(got[key], ref[key])
    np.testing.assert_array_equal(ref["lowest"][:, 0], ref["lowest"][:, 1])
    assert np.all(ref["lowest"][:, 0] > 0)
    low = w == w.min(axis=1, keepdims=True)   # the plain rule on the last wobble
    assert not np.array_equal(low[:, 0], low[:, 1])


def test_claim_shares_count_a_rounding_tie_as_not_below():
    """Chapter 8: "Option 5 below Option 1" is false for equal values, whichever way a
    1e-12 rounding difference goes."""
    from rinslib.envelope.claims import setting_probability

    x = np.random.default_rng(4).lognormal(size=(6, 7))
    w = np.full(6, 1 / 6)
    for seed in range(4):
        p = setting_probability(_wobble(x, seed), w, [(x, w)], range(7))
        assert p == 0.0
    assert setting_probability(x * 0.5, w, [(x, w)], range(7)) > 0


def test_lowest_scheme_of_a_sweep_is_the_first_of_tied_schemes():
    """Chapter 5: along a timing sweep, the lowest scheme of each setting is the first of
    the schemes tied within 1e-9 (option5 before a copy of itself), and "beats" needs more
    than a rounding difference."""
    from rinslib.studies import ranking

    rng = np.random.default_rng(6)
    a5 = rng.lognormal(size=(5, 7))
    for seed in range(4):
        res = {"option1": {"a_max_rms": a5 * 3}, "option5": {"a_max_rms": a5},
               "copy": {"a_max_rms": _wobble(a5, seed)}}
        rk = ranking({"results": res}, reference="option1", second="copy")
        assert np.all(rk["best"] == "option5") and np.all(rk["candidate_best_all"])
        assert not rk["beats_pv"]["copy"].any() and rk["beats_pv"]["option1"].all()
