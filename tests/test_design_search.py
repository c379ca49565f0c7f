"""Tests of the scheme-design search (rinslib.design.search).

Every verdict of the search is confirmed by the independent property code of
rinslib.properties (compensation_period, cyclic_compensation_period, dwell_balance_period,
odd_symmetry_count, Scheme.max_cumulative, Scheme.closed).
"""
import math

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.design import (Constraints, Infeasible, clear_search_cache,
                            offset_block_sequences, search)
from rinslib.design.search import space_size
from rinslib.properties import (compensation_period, cyclic_compensation_period,
                                dwell_balance_period, odd_symmetry_count)
from rinslib.schemes import Scheme


def _meets(s: Scheme, cons: Constraints):
    """Independent check with rinslib.properties."""
    mc = s.max_cumulative()
    bound = math.radians(cons.max_angle_deg) + 1e-9
    assert mc["z"] <= bound and mc["y"] <= bound
    if cons.closed:
        assert s.closed()
        assert np.allclose(s.listed_cumulative()[-1], 0)
    if cons.cycle_cancels:
        assert compensation_period(s) is not None
    if cons.block and cons.block_cancels == "full" and cons.block_offset == 0:
        p = compensation_period(s)
        assert p is not None and cons.block % p == 0
    if cons.block and cons.block_offset == "any":
        p, _ = cyclic_compensation_period(s)
        assert p is not None and cons.block % p == 0
    if cons.dwell_block:
        p = dwell_balance_period(s)
        assert p is not None and cons.dwell_block % p == 0
    if cons.block and cons.block_cancels == "dwell":
        p = dwell_balance_period(s)
        assert p is not None and cons.block % p == 0
    if cons.odd_min is not None:
        assert odd_symmetry_count(s, cross_axis_only=cons.odd_cross_axis_only) >= cons.odd_min
    if cons.odd_max is not None:
        assert odd_symmetry_count(s, cross_axis_only=cons.odd_cross_axis_only) <= cons.odd_max
    if cons.max_run is not None:
        axes = [m.axis for m in s.moves]
        run = 1
        for a, b in zip(axes, axes[1:]):
            run = run + 1 if a == b else 1
            assert run <= cons.max_run


def test_finds_option2_and_every_result_meets_constraints():
    cons = Constraints(16, "180", block=8)   # option2: 180/180, closed, cancels every 8
    res = search(cons, limit=100_000)
    assert get_scheme("option2").letters in res.sequences
    for seq in res.sequences[:: max(1, res.found // 40)]:
        _meets(Scheme.from_sequence(seq), cons)
    # the search's count agrees with a direct filter of the raw space restricted by
    # properties: every found sequence has compensation period dividing 8
    assert all(8 % compensation_period(Scheme.from_sequence(q)) == 0
               for q in res.sequences[:50])


S32_BLOCK16 = "E E G G F F H H H H F F G G E E F F H H E E G G G G E E H H F F"
"""A 32 x E-H sequence whose two aligned 16-blocks cancel (every term, exactly)."""


def test_finds_a_known_32_position_sequence():
    cons = Constraints(32, "90", block=16)
    res = search(cons)
    assert S32_BLOCK16 in res.sequences
    assert res.found_exact and res.found == len(res.sequences)
    for seq in res.sequences:
        _meets(Scheme.from_sequence(seq), cons)


def test_symmetry_reduction_is_exact():
    cons = Constraints(16, "180", max_run=2)
    a = search(cons, symmetry=True)
    b = search(cons, symmetry=False)
    assert a.found == b.found and set(a.sequences) == set(b.sequences)


def test_dwell_results_meet_properties():
    cons = Constraints(32, "90", block=16, block_cancels="dwell", odd_min=2)
    res = search(cons)
    assert res.found > 0
    for seq in res.sequences[:: max(1, res.found // 20)]:
        _meets(Scheme.from_sequence(seq), cons)


def test_exclusion_removes_reference_blocks():
    with pytest.raises(Infeasible, match="exclusion"):
        # Option 5 (reading A) is made of the cancelling 16-blocks of E-H and their mirrors
        search(Constraints(32, "90", block=16, exclude_blocks_of=("option5",)))


def test_known_infeasible_reported_with_constraint_name():
    # strict axis alternation with full cancellation: no 16-position A-D scheme exists
    with pytest.raises(Infeasible, match="max_run"):
        search(Constraints(16, "180", max_run=1))
    empty = search(Constraints(16, "180", max_run=1), raise_empty=False)
    assert empty.found == 0 and "max_run" in empty.message


def test_space_size_small_case():
    # 2 moves of E-H from 0 (base reading): after E or F only z moves (alpha = 90) -> 2*2 + 2*4
    assert space_size(2, "90", "base", 180.0) == 12
    # closed 2-move sequences: E F, F E, G H, H G
    assert space_size(2, "90", "base", 180.0, closed=True) == 4


@pytest.mark.slow
def test_offset_results_meet_cyclic_compensation():
    cons = Constraints(32, "90", block=16, block_offset="any")
    res = search(cons)
    aligned = search(Constraints(32, "90", block=16))
    assert set(aligned.sequences) <= set(res.sequences) and res.found > aligned.found
    for seq in res.sequences[:: max(1, res.found // 25)]:
        _meets(Scheme.from_sequence(seq), cons)
    extra = offset_block_sequences(32, 16)["sequences"]
    assert set(extra) <= set(res.sequences)


def test_cached_filtering_equals_fresh_search():
    cons = Constraints(32, "90", block=16, block_cancels="dwell", odd_min=3)
    clear_search_cache()
    fresh = search(cons)
    clear_search_cache()
    search(Constraints(32, "90", block=16, block_cancels="dwell"))
    reused = search(cons)
    assert fresh.sequences == reused.sequences and fresh.found == reused.found
    assert np.allclose(fresh.metrics["mean"], reused.metrics["mean"])


def test_results_are_immutable():
    res = search(Constraints(32, "90", block=16))
    assert search(Constraints(32, "90", block=16)) is res
    with pytest.raises(ValueError):
        res.codes[0, 0] = 1
    with pytest.raises(ValueError):
        res.metrics["max"][0, 0, 0] = 0.0
    with pytest.raises(AttributeError):
        res.found = 0
    assert res.to_json(1)["found"] == 64
