"""Metrics, objectives and ranking of the scheme-design search (rinslib.design.objectives)."""
import numpy as np
import pytest

from rinslib import get_scheme, modulation
from rinslib.design import Constraints, candidate_metrics, objective_value, rank_order, search
from rinslib.properties import scale_factor_residual
from rinslib.schemes import Scheme
from rinslib.velocity import velocity_metrics


def test_scale_metric_matches_properties():
    s = get_scheme("option1")
    m = candidate_metrics(s)
    r = np.abs(scale_factor_residual(s))
    for i, ax in enumerate("xyz"):
        assert m[f"max_scale_{ax}"] == pytest.approx(r[:, i].max(), abs=1e-6)
        assert m[f"mean_scale_{ax}"] == pytest.approx(r[1:, i].mean(), abs=1e-6)


def test_means_agree_with_the_modulation_metrics():
    for name in ("option1", "option4"):
        s = get_scheme(name)
        mine = candidate_metrics(s)
        theirs = modulation.scheme_metrics(s)
        for err in ("drift", "scale", "install"):
            for i, ax in enumerate("xyz"):
                assert mine[f"mean_{err}_{ax}"] == pytest.approx(theirs[err]["mean"][i], abs=1e-6)
                # mine is the max over the whole curve, theirs over the stops
                assert mine[f"max_{err}_{ax}"] >= theirs[err]["max"][i] - 1e-6


def test_candidate_metrics_takes_schemes_only():
    with pytest.raises(TypeError, match="Scheme"):
        candidate_metrics("option1")


def test_ranking_is_total_and_lexicographic():
    codes = np.array([[1, 0], [0, 1], [0, 0]])
    v = np.array([[1.0, 2.0], [1.0, 2.0], [0.5, 9.0]])
    assert rank_order(v, codes).tolist() == [2, 1, 0]
    res = search(Constraints(16, "180", block=16), objective="paper", limit=50)
    val = objective_value(res.metrics, "paper")
    assert all(tuple(np.round(a, 9)) <= tuple(np.round(b, 9)) for a, b in zip(val, val[1:]))


def test_mean_velocity_objective_ranks_by_the_independent_velocity_metrics():
    # 16 positions of 8-blocks: 64 members with 15 distinct mean velocities (the 16-block
    # space has 6,168 members and takes half a minute)
    cons = Constraints(16, "180", block=8)
    res = search(cons, objective="mean_velocity", limit=200)
    assert res.found == len(res.sequences) > 1
    values = []
    for seq in res.sequences:
        m = velocity_metrics(Scheme.from_sequence(seq, reading=cons.reading))["all"]
        values.append(np.abs(m["mean"]).sum())
    assert np.all(np.diff(values) >= -1e-9)  # ascending: best first
    assert len(set(np.round(values, 9))) > 2  # the ranking has something to order
    best = res.best(1)[0]["metrics"]
    assert np.isclose(best["mean_velocity_east"] + best["mean_velocity_north"], values[0], atol=1e-5)


def test_residual_objectives_do_not_carry_velocity_metrics():
    res = search(Constraints(16, "180", block=16), objective="paper", limit=50)
    assert "mean_velocity_east" not in res.best(1)[0]["metrics"]
