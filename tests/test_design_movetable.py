"""The move table of the scheme-design search (rinslib.design.movetable)."""
import math

import numpy as np
import pytest

from rinslib.design import MoveTable, listed_sums, move_table, sequences_to_codes, walk
from rinslib.design.movetable import quarter_turn_sign
from rinslib.quadrature import move_integrals
from rinslib.schemes import READINGS, Scheme, reading_sign


def test_move_table_matches_quadrature():
    """The tabulated per-move terms are the quadrature integrals of a real gimbal path."""
    t = move_table("90")
    s = Scheme.from_sequence("G E E H F F G E")
    p = s.gimbal_path()
    J, K = move_integrals(p)
    codes = sequences_to_codes([s.letters], t.letters)[0]
    a = b = 0
    for k, m in enumerate(codes):
        assert np.allclose(t.J[a, b, m], J[k], atol=1e-12)
        assert np.allclose(t.K[a, b, m], K[k], atol=1e-12)
        assert np.allclose(t.stop[a, b, m], p.stop_dcm()[k], atol=1e-12)
        a, b = t.next_a[a, b, m], t.next_b[a, b, m]
    # the exact integer form reproduces the floats
    ints = t.ints_full[t.valid].reshape(-1, 45, 2)
    flo = np.concatenate([t.stop[t.valid].reshape(-1, 9), t.J[t.valid].reshape(-1, 9),
                          t.K[t.valid].reshape(-1, 27)], axis=1)
    assert np.allclose(ints[..., 0] + ints[..., 1] * math.pi / 2, flo, atol=1e-9)


@pytest.mark.parametrize("reading", READINGS)
def test_quarter_turn_table_agrees_with_the_reading_rule(reading):
    """The table's validity and gimbal increments are rinslib.schemes.reading_sign, and a
    walk through the table moves the gimbal as Scheme.gimbal_path does."""
    t = move_table("both", reading)
    for a in range(4):
        for b in range(4):
            for m, letter in enumerate(t.letters):
                axis = "z" if t.laxis[m] == 0 else "y"
                s = reading_sign(reading, axis, a * math.pi / 2, b * math.pi / 2)
                assert quarter_turn_sign(reading, axis, a, b) == s
                assert t.valid[a, b, m] == (s is not None)
                if s is not None:
                    assert t.gdelta[a, b, m] == s * t.lq[m]
    rng = np.random.default_rng(3)
    for _ in range(20):
        a = b = 0
        seq = []
        for _ in range(12):
            ok = np.nonzero(t.valid[a, b])[0]
            m = rng.choice(ok)
            seq.append(t.letters[m])
            a, b = t.next_a[a, b, m], t.next_b[a, b, m]
        p = Scheme.from_sequence(" ".join(seq), reading=reading).gimbal_path()
        codes = sequences_to_codes([" ".join(seq)], t.letters)
        A, B, _, _ = walk(t, codes)
        gd = t.gdelta[A, B, codes.astype(np.int64)][0]
        assert np.allclose(gd * math.pi / 2, p.delta)
        assert np.allclose(A[0] * math.pi / 2 % (2 * math.pi), p.alpha[:-1] % (2 * math.pi))


def test_walk_rejects_impossible_moves_and_starts_anywhere():
    t = move_table("90")
    with pytest.raises(ValueError, match="cannot be performed"):
        walk(t, sequences_to_codes(["E G"], t.letters))   # y move at alpha = 90 deg (base)
    codes = sequences_to_codes(["G E"], t.letters)
    A, B, a, b = walk(t, codes, np.array([[2, 1, 0, 0]]))
    assert (A[0, 0], B[0, 0]) == (2, 1) and (A[0, 1], B[0, 1]) == (2, 0)   # G at alpha=180
    assert (a[0], b[0]) == (3, 0)
    assert listed_sums(t, codes)[0].tolist() == [[0, 0], [0, 1], [1, 1]]


def test_table_is_cached_and_read_only():
    t = move_table("180")
    assert isinstance(t, MoveTable) and move_table("180") is t
    with pytest.raises(ValueError):
        t.J[0, 0, 0, 0, 0] = 1.0
    assert move_table.cache_info().maxsize is not None


def test_modulation_source_gives_the_same_table():
    tq = move_table("90", "base", "quadrature")
    tm = move_table("90", "base", "modulation")
    v = tq.valid
    assert np.allclose(tq.J[v], tm.J[v], atol=1e-10)
    assert np.allclose(tq.K[v], tm.K[v], atol=1e-10)
