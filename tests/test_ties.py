"""Discrete outcomes with a tie tolerance and the lowest index as tie-break."""
import numpy as np
import pytest

from rinslib import ties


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
