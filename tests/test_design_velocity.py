"""The search's velocity objectives rank the admissible set by the Section-5 velocity errors."""
import numpy as np

from rinslib.design import Constraints, search
from rinslib.schemes import Scheme
from rinslib.velocity import velocity_metrics


def test_mean_velocity_objective_ranks_by_the_independent_velocity_metrics():
    cons = Constraints(16, "180", block=16)
    res = search(cons, objective="mean_velocity", limit=200)
    assert res.found > 1
    values = []
    for seq in res.sequences:
        m = velocity_metrics(Scheme.from_sequence(seq, reading=cons.reading))["all"]
        values.append(np.abs(m["mean"]).sum())
    assert np.all(np.diff(values) >= -1e-9)  # ascending: best first
    best = res.best(1)[0]["metrics"]
    assert np.isclose(best["mean_velocity_east"] + best["mean_velocity_north"], values[0], atol=1e-5)


def test_residual_objectives_do_not_carry_velocity_metrics():
    res = search(Constraints(16, "180", block=16), objective="paper", limit=50)
    assert "mean_velocity_east" not in res.best(1)[0]["metrics"]
