"""Studies and tables of the chapter "Designing a rotation scheme" (rinslib.report.design)."""
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from rinslib import get_scheme
from rinslib.design import Constraints, candidate_metrics, search
from rinslib.report import design as RD
from rinslib.report.plotting import book_table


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
    t = RD.strict_option3_table(({"max_run": 1},))
    assert list(t["added constraint"]) == ["max_run = 1"]
    msg = t["result of the search"].iloc[0]
    assert "infeasible" in msg and "max_run" in msg
    res = search(Constraints(32, "90", block=16))
    t = RD.ranking_table(res, 3)
    assert list(t.index) == [1, 2, 3] and t["sequence"].iloc[0] == res.sequences[0]
    st = RD.search_table(res, {"extra row": 7})
    assert list(st.columns) == ["item", "value"]
    assert "; ".join(st.loc[st["item"] == "constraint", "value"]) == res.constraints.describe()
    assert list(st["value"].iloc[-3:]) == ["64", st["value"].iloc[-2], "7"]
    s = RD.spread_table({"A": res})
    assert s.loc["max scale", ("A (64)", "min")] <= s.loc["max scale", ("A (64)", "max")]
    d = RD.max_drift_table("option4", {"A": res})
    assert d.loc["A", "admissible schemes"] == 64 and 0 <= d.iloc[0, 1] <= 64


def test_book_tables_are_complete_wrapping_and_without_a_default_index():
    seq = "E E G G F F H H H H F F G G E E " * 4
    assert RD.group_letters(seq.strip()) == " ".join(["EEGGFFHHHHFFGGEE"] * 4)
    df = RD.ranking_table(search(Constraints(16, "90")), 8)
    html = book_table(df, **RD.TABLE).data
    assert html.count("<tr") == 1 + 1 + 8  # header, index name, 8 ranks: nothing cut
    assert "white-space: normal" in html and "monospace" in html and "rl-table" in html
    assert 'class="rl-left rl-mono">EEGG' in html and "EEGG" in html.replace(" ", "")
    assert book_table(df, **RD.TABLE).data == html  # deterministic: no random ids
    plain = book_table(pd.DataFrame({"a": [1.23456], "b": ["x"]}), index=False,
                       **RD.TABLE).data
    assert "1.235" in plain and "<th>0</th>" not in plain
    f = book_table(pd.DataFrame({"a": [1.23456], "b": [2.5]}), left="text", decimals=2,
                   formats={"a": "{:.0f}"}).data
    assert "<td>1</td>" in f and "<td>2.50</td>" in f
    assert RD.offset_cut_line({"offsets": {k: 100 * k for k in range(1, 16)},
                               "sequences": [0] * 5}, width=60).count("\n") >= 2
    assert all(len(line) <= 60 for line in RD.offset_cut_line(
        {"offsets": {k: 100 * k for k in range(1, 16)}, "sequences": [0]}, width=60).split("\n"))


def test_metrics_comparison_and_spread_figure_for_the_column():
    t = RD.metrics_comparison_table([get_scheme("option1")], keys=("max_drift_x", "max_scale_z"))
    assert list(t.columns) == [("max drift", "x"), ("max scale", "z")]
    assert t.index.name == "scheme"
    res = search(Constraints(16, "90"))
    fig = RD.spread_figure({"A": res})
    w, _ = fig.get_size_inches()
    assert w <= 7 and fig.dpi == 150 and len(fig.axes) == 3
    plt.close(fig)


def test_linear_indicators_in_si_and_display_units():
    ind = RD.candidate_indicators([get_scheme("option1")], {"x": [get_scheme("option2").letters]})
    si = RD.linear_indicators(["option1"])
    assert ind["catalogue"].shape == (1, 7) and ind["x"].shape == (1, 7)
    assert np.allclose(ind["catalogue"][0, :4], si[0, :4])
    assert np.allclose(ind["catalogue"][0, 4:], np.degrees(si[0, 4:]) * 3600)


def test_book_tables_align_text_left_and_numbers_right():
    html = book_table(pd.DataFrame({"n": [1], "what": ["words"]}), index=False,
                      **RD.TABLE).data
    assert "<td>1</td>" in html and '<td class="rl-left">words</td>' in html
    assert '<th class="rl-left">what</th>' in html and "<th>n</th>" in html
    mi = pd.DataFrame([[1.0, 2.0]], columns=pd.MultiIndex.from_tuples([("a", "x"), ("a", "y")]))
    assert '<th class="rl-right">x</th>' in book_table(mi, **RD.TABLE).data
