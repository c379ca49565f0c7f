"""Studies and tables of the chapter "Designing a rotation scheme" (rinslib.report.design)."""
import numpy as np

from rinslib import get_scheme
from rinslib.design import Constraints, candidate_metrics, search
from rinslib.report import design as RD


def test_dominance_is_strict_pareto():
    m = candidate_metrics(get_scheme("option2"))
    assert not RD.dominates(m, m)
    better = dict(m, mean_drift_x=m["mean_drift_x"] - 0.5)
    assert RD.dominates(better, m) and not RD.dominates(m, better)


def test_beyond_paper_counts_dominating_schemes():
    spaces = {"16 x E-H": Constraints(16, "90")}
    (row,) = RD.beyond_paper(get_scheme("option1"), spaces=spaces, top=2)
    assert row["admissible"] == 8 and row["positions"] == 16
    ref = candidate_metrics(get_scheme("option1"))
    for b in row["best"]:
        assert RD.dominates(b["metrics"], ref)
    assert RD.beyond_table([row]).loc["16 x E-H", "admissible"] == 8


def test_strict_option3_is_infeasible_and_tables_show_the_ranking():
    (kw, msg), = RD.strict_option3(({"max_run": 1},))
    assert kw == {"max_run": 1} and "infeasible" in msg and "max_run" in msg
    res = search(Constraints(32, "90", block=16))
    t = RD.ranking_table(res, 3)
    assert list(t.index) == [1, 2, 3] and t["sequence"].iloc[0] == res.sequences[0]
    assert res.constraints.describe() in RD.result_header(res)
    s = RD.spread_table({"A": res})
    assert s.loc["max scale", ("A (64)", "min")] <= s.loc["max scale", ("A (64)", "max")]


def test_linear_indicators_in_si_and_display_units():
    ind = RD.candidate_indicators([get_scheme("option1")], {"x": [get_scheme("option2").letters]})
    si = RD.linear_indicators(["option1"])
    assert ind["catalogue"].shape == (1, 7) and ind["x"].shape == (1, 7)
    assert np.allclose(ind["catalogue"][0, :4], si[0, :4])
    assert np.allclose(ind["catalogue"][0, 4:], np.degrees(si[0, 4:]) * 3600)
