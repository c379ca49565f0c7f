"""The fast constraint checks of the scheme-design search (rinslib.design.constraints),
confirmed by the independent property code of rinslib.properties."""
import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.design import (Constraints, cancelling_offsets, check_constraints, listed_sums,
                            move_table, odd_counts, sequences_to_codes)
from rinslib.properties import cyclic_compensation_period, odd_symmetry_count
from rinslib.schemes import Scheme


def test_vectorised_odd_count_matches_properties():
    t = move_table("90")
    seqs = [get_scheme(n).letters for n in ("option4",)] + [
        "E E G G F F H H H H F F G G E E F F H H E E G G G G E E H H F F"]
    codes = sequences_to_codes(seqs, t.letters)
    th = listed_sums(t, codes)
    for cross in (False, True):
        got = odd_counts(th, 4, cross)
        want = [odd_symmetry_count(Scheme.from_sequence(s), cross_axis_only=cross) for s in seqs]
        assert list(got) == want


def test_rejected_sequence_and_catalogue_verdicts():
    cons = Constraints(32, "90", block=16, block_cancels="dwell", odd_min=2)
    t = move_table("90")
    bad = ["E E G G F F H H E E G G F F H H E E G G F F H H E E G G F F H H"]
    assert not check_constraints(bad, cons, t)[0]
    # the catalogued Option 4 meets the Section 5 period statement: it compensates over its
    # 32 positions but not over 16 (twice the 64-position scheme's 16)
    assert check_constraints(get_scheme("option4"), Constraints(32, "90", block=32))[0]
    assert not check_constraints(get_scheme("option4"), Constraints(32, "90", block=16))[0]
    assert not check_constraints(get_scheme("option4"), Constraints(
        32, "90", block=16, exclude_blocks_of=("option4",)))[0]


def test_cancelling_offsets_match_cyclic_compensation():
    s = get_scheme("option5")
    t = move_table("90")
    off = cancelling_offsets(sequences_to_codes([s.letters], t.letters), 16, t)[0]
    period, cut = cyclic_compensation_period(s)
    assert period is not None and 16 % period == 0 and off[cut % 16]
    assert off[0]   # the catalogued Option 5 is of reading A: its aligned 16-blocks cancel
    from rinslib.design.families import family

    b = family(5, "B").schemes[0]   # reading B: cancels at some cut, not at the aligned one
    off_b = cancelling_offsets(sequences_to_codes([b.letters], t.letters), 16, t)[0]
    period_b, cut_b = cyclic_compensation_period(b)
    assert off_b[cut_b % 16] and not off_b[0]


def test_contradictory_and_malformed_constraints():
    with pytest.raises(ValueError, match="contradictory"):
        Constraints(16, odd_min=5, odd_max=3)
    with pytest.raises(ValueError, match="does not divide"):
        Constraints(64, block=24)
    with pytest.raises(ValueError, match="multiple of 90"):
        Constraints(16, max_angle_deg=100)
    with pytest.raises(ValueError, match="unknown reading"):
        Constraints(16, reading="sideways")
    assert np.array_equal(check_constraints(["E F"], Constraints(4)), [False])
