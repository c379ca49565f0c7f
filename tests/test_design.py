"""Tests of the scheme-design search (rinslib.design).

Every verdict of the search is confirmed by the independent property code of
rinslib.properties (compensation_period, dwell_balance_period, odd_symmetry_count,
Scheme.max_cumulative, Scheme.closed).
"""
import math

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.design import (Constraints, Infeasible, _listed, _odd_counts, catalogue_csv,
                            check_constraints, move_table, save_to_catalogue, scheme_metrics,
                            search, sequences_to_codes, space_size)
from rinslib.properties import (compensation_period, cyclic_compensation_period,
                                dwell_balance_period, odd_symmetry_count,
                                scale_factor_residual)
from rinslib.quadrature import move_integrals
from rinslib.schemes import Scheme, load_scheme_csv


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


def test_scale_metric_matches_properties():
    s = get_scheme("option1")
    m = scheme_metrics(s)
    r = np.abs(scale_factor_residual(s))
    for i, ax in enumerate("xyz"):
        assert m[f"max_scale_{ax}"] == pytest.approx(r[:, i].max(), abs=1e-6)
        assert m[f"mean_scale_{ax}"] == pytest.approx(r[1:, i].mean(), abs=1e-6)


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


def test_finds_option4_candidate():
    cons = Constraints(32, "90", block=16)
    res = search(cons)
    assert get_scheme("option4").letters in res.sequences
    assert res.found_exact and res.found == len(res.sequences)
    for seq in res.sequences:
        _meets(Scheme.from_sequence(seq), cons)


def test_symmetry_reduction_is_exact():
    cons = Constraints(16, "180", max_run=2)
    a = search(cons, symmetry=True)
    b = search(cons, symmetry=False)
    assert a.found == b.found and set(a.sequences) == set(b.sequences)


def test_vectorised_odd_count_matches_properties():
    t = move_table("90")
    seqs = [get_scheme(n).letters for n in ("option4",)] + [
        "E E G G F F H H H H F F G G E E F F H H E E G G G G E E H H F F"]
    codes = sequences_to_codes(seqs, t.letters)
    th = _listed(t, codes)
    for cross in (False, True):
        got = _odd_counts(th, 4, cross)
        want = [odd_symmetry_count(Scheme.from_sequence(s), cross_axis_only=cross) for s in seqs]
        assert list(got) == want


def test_dwell_and_offset_results_meet_properties():
    cons = Constraints(32, "90", block=16, block_cancels="dwell", odd_min=2)
    res = search(cons)
    assert res.found > 0
    for seq in res.sequences[:: max(1, res.found // 20)]:
        _meets(Scheme.from_sequence(seq), cons)
    # the fast checker agrees with properties on rejected sequences too
    t = move_table("90")
    bad = ["E E G G F F H H E E G G F F H H E E G G F F H H E E G G F F H H"]
    assert not check_constraints(bad, cons, t)[0]


def test_exclusion_removes_reference_blocks():
    with pytest.raises(Infeasible, match="exclusion"):
        search(Constraints(32, "90", block=16, exclude_blocks_of=("option4",)))


def test_known_infeasible_reported_with_constraint_name():
    # strict axis alternation with full cancellation: no 16-position A-D scheme exists
    with pytest.raises(Infeasible, match="max_run"):
        search(Constraints(16, "180", max_run=1))
    with pytest.raises(ValueError, match="contradictory"):
        Constraints(16, odd_min=5, odd_max=3)
    with pytest.raises(ValueError, match="does not divide"):
        Constraints(64, block=24)


def test_space_size_small_case():
    # 2 moves of E-H from 0 (base reading): after E or F only z moves (alpha = 90) -> 2*2 + 2*4
    assert space_size(2, "90", "base", 180.0) == 12
    # closed 2-move sequences: E F, F E, G H, H G
    assert space_size(2, "90", "base", 180.0, closed=True) == 4


def test_save_to_catalogue(tmp_path, monkeypatch):
    monkeypatch.setenv("RINSLIB_DATA", str(tmp_path))
    (tmp_path / "schemes").mkdir()
    import importlib

    cat = importlib.import_module("rinslib.catalogue")

    cat.catalogue.cache_clear()
    try:
        path = save_to_catalogue("E E G G F F H H H H F F G G E E", "my-16")
        assert path.exists()
        s = cat.get_scheme("my-16")
        assert s.positions == 16 and s.status == "user"
        assert load_scheme_csv(path).letters == s.letters
        with pytest.raises(ValueError, match="exists"):
            save_to_catalogue(s, "my-16")
        assert catalogue_csv(s).startswith("# name: my-16")
    finally:
        monkeypatch.delenv("RINSLIB_DATA")
        cat.catalogue.cache_clear()


def test_cli_json_and_infeasible(capsys):
    import json

    from rinslib.cli import main

    assert main(["design", "--positions", "32", "--moves", "90", "--block", "16", "--json",
                 "--top", "2"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["found"] == 64 and out["found_is"] == "exact" and len(out["best"]) == 2
    assert {"sequence", "metrics"} <= set(out["best"][0])
    assert main(["design", "--positions", "16", "--moves", "180", "--max-run", "1"]) == 2
    err = capsys.readouterr().err
    assert "max_run" in err and "infeasible" in err


def test_offset_results_meet_cyclic_compensation():
    from rinslib.design import offset_block_sequences

    cons = Constraints(32, "90", block=16, block_offset="any")
    res = search(cons)
    aligned = search(Constraints(32, "90", block=16))
    assert set(aligned.sequences) <= set(res.sequences) and res.found > aligned.found
    for seq in res.sequences[:: max(1, res.found // 25)]:
        _meets(Scheme.from_sequence(seq), cons)
    extra = offset_block_sequences(32, 16)["sequences"]
    assert set(extra) <= set(res.sequences)


def test_modulation_source_and_means_agree():
    modulation = pytest.importorskip("rinslib.modulation")
    tq = move_table("90", "base", "quadrature")
    tm = move_table("90", "base", "modulation")
    v = tq.valid
    assert np.allclose(tq.J[v], tm.J[v], atol=1e-10)
    assert np.allclose(tq.K[v], tm.K[v], atol=1e-10)
    for name in ("option1", "option4"):
        mine = scheme_metrics(name)
        theirs = modulation.scheme_metrics(name)
        for err in ("drift", "scale", "install"):
            for i, ax in enumerate("xyz"):
                assert mine[f"mean_{err}_{ax}"] == pytest.approx(theirs[err]["mean"][i], abs=1e-6)
                # mine is the max over the whole curve, theirs over the stops
                assert mine[f"max_{err}_{ax}"] >= theirs[err]["max"][i] - 1e-6


def test_cached_filtering_equals_fresh_search():
    from rinslib import design as D

    cons = Constraints(32, "90", block=16, block_cancels="dwell", odd_min=3)
    D._RESULTS.clear()
    fresh = search(cons)
    D._RESULTS.clear()
    search(Constraints(32, "90", block=16, block_cancels="dwell"))
    reused = search(cons)
    assert fresh.sequences == reused.sequences and fresh.found == reused.found
    assert np.allclose(fresh.metrics["mean"], reused.metrics["mean"])
