"""Presentation of the chapter "Designing a rotation scheme" (rinslib.report.design): the tables
show the scheme-search studies (rinslib.studies.design, tested in test_studies.py) complete,
deterministic and in display units."""
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from rinslib import get_scheme
from rinslib.design import Constraints, search
from rinslib.report import design as RD
from rinslib.report.plotting import book_table, group_letters
from rinslib.units import ARCSEC


def test_beyond_table_drops_the_best_sequences():
    rows = [{"space": "16 x E-H", "positions": 16, "admissible": 8, "dominate the reference": 1,
             "better objective": 2, "best": [{"sequence": "E F", "metrics": {}}]}]
    t = RD.beyond_table(rows)
    assert list(t.columns) == ["positions", "admissible", "dominate the reference",
                               "better objective"] and t.loc["16 x E-H", "admissible"] == 8
    assert RD.best_dominating(rows, "16 x E-H")["sequence"] == "E F"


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
    assert group_letters(seq.strip()) == " ".join(["EEGGFFHHHHFFGGEE"] * 4)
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
    fig = RD.metric_spread_figure({"A": res})
    w, _ = fig.get_size_inches()
    assert w <= 7 and fig.dpi == 150 and len(fig.axes) == 3
    plt.close(fig)


def test_candidate_tables_show_display_units_and_counts():
    s4, s5 = get_scheme("option4"), get_scheme("option5")
    si = np.array([1.0, 2.0, 0.5, 0.25, ARCSEC, 2 * ARCSEC, 3 * ARCSEC])
    ind = {"catalogue": np.array([si, 2 * si]), "x": np.array([0.5 * si, 4 * si]),
           "one": np.array([si])}
    t = RD.candidate_indicator_table([s4, s5], ind, {"x": "x, {n}: {stat}", "one": "first"})
    assert list(t.columns) == ["lat (m)", "lon (m)", "vE (m/s)", "vN (m/s)", "roll (arcsec)",
                               "pitch (arcsec)", "yaw (arcsec)"]
    assert t.loc["x, 2: min"].tolist() == [0.5, 1.0, 0.25, 0.125, 0.5, 1.0, 1.5]
    assert t.loc["x, 2: max"].tolist() == [4.0, 8.0, 2.0, 1.0, 4.0, 8.0, 12.0]
    assert t.loc["first"].tolist() == [1.0, 2.0, 0.5, 0.25, 1.0, 2.0, 3.0]
    c = RD.indicator_comparison_table([s4, s5], ind, {"x": "reading x"})
    assert c.loc["reading x"].tolist() == [2, 1, 1]


def test_book_tables_align_text_left_and_numbers_right():
    html = book_table(pd.DataFrame({"n": [1], "what": ["words"]}), index=False,
                      **RD.TABLE).data
    assert "<td>1</td>" in html and '<td class="rl-left">words</td>' in html
    assert '<th class="rl-left">what</th>' in html and "<th>n</th>" in html
    mi = pd.DataFrame([[1.0, 2.0]], columns=pd.MultiIndex.from_tuples([("a", "x"), ("a", "y")]))
    assert '<th class="rl-right">x</th>' in book_table(mi, **RD.TABLE).data
