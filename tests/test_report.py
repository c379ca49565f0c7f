"""Presentation of chapters 1-3 (rinslib.report.schemes, .residuals, .velocity): what the
tables and figures show of the studies' results (rinslib.studies.catalogue, .residuals,
.velocity, tested in test_studies.py), the words of the claim verdicts, the units shown and
names resolved at this edge."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.catalogue import OPTIONS
from rinslib.report import residuals as RR
from rinslib.report import velocity as RV
from rinslib.report.plotting import scheme_color, scheme_label
from rinslib.report.residuals import (claim4_table, component_table, readings_closed_form_table,
                                      residual_table)
from rinslib.report.schemes import catalogue_schemes, readings_cumulative_table, sequence_table
from rinslib.report.velocity import claim5_table, velocity_position_table, velocity_table

SECTION1 = {
    ("A D A D D A D A B C B C C B C B", "imu"): (0, 1, 1),
    ("A D A D D A D A B C B C C B C B", "base"): (0, 4, 4),
    ("A D A D D A D A B C B C C B C B", "gimbal"): (0, 1, 4),
    ("A C B D D B C A B D A C C A D B", "imu"): (0, 4, 4),
    ("A C B D D B C A B D A C C A D B", "base"): (0, 1, 1),
    ("A C B D D B C A B D A C C A D B", "gimbal"): (0, 4, 1),
}


def _claim4_result(equal, vs, smallest):
    rec = {"max": {o: np.full(3, o * math.pi) for o in (1, 2, 4, 5)},
           "mean": {o: np.zeros(3) for o in (1, 2, 4, 5)},
           "area": {o: np.ones(3) for o in (1, 2, 4, 5)}, "equal_32_64": equal, "vs": vs,
           "smallest": {"mean": smallest, "area": smallest},
           "option5": {"mean": "alone", "area": "ties"}}
    return {"options": [1, 2, 4, 5], "status": {o: f"s{o}" for o in (1, 2, 4, 5)},
            "drift": rec, "scale": rec, "install": rec}


def test_claim4_table_words_the_study_outcomes(monkeypatch):
    monkeypatch.setattr(RR, "claim4", lambda schemes, dwell: _claim4_result(
        True, {2: "smaller", 1: "mixed"}, [[5], [4, 5], [1]]))
    t = claim4_table()
    assert list(t.columns) == ["error", "statement", "Option 1", "Option 2", "Option 4",
                               "Option 5", "verdict"] and len(t) == 12
    first = t.iloc[0]
    assert first["verdict"] == "holds" and first["Option 2"] == "2.000π / 2.000π / 2.000π"
    assert t.iloc[1]["verdict"] == "vs Option 2: smaller; vs Option 1: mixed"
    assert t.iloc[2]["verdict"] == ("holds (Option 5 alone smallest on every axis); smallest: "
                                    "x: 5; y: 4,5; z: 1")
    assert t.iloc[2]["Option 4"] == "0 / 0 / 0"                  # exact zeros shown as 0
    assert t.iloc[3]["verdict"].startswith("partly (Option 5 ties for smallest")
    assert t.attrs["status"] == {"Option 1": "s1", "Option 2": "s2", "Option 4": "s4",
                                 "Option 5": "s5"}


def test_claim5_table_words_the_study_outcomes(monkeypatch):
    opts = [1, 4, 5]
    monkeypatch.setattr(RV, "claim5", lambda schemes, dwell: {
        "options": opts, "status": {o: "st" for o in opts},
        "complete": {1: True, 4: True, 5: True}, "final": {o: 0.0 for o in opts},
        "peak": {o: 1.5 for o in opts}, "mean": {o: np.array([o, 1.0]) for o in opts},
        "smallest": [[1], [1, 4, 5]]})
    t = claim5_table()
    assert t.iloc[0]["verdict"] == "holds, but Options 1 modulate it completely too"
    assert t.iloc[0]["Option 4"] == "final 0 to rounding (peak 1.5)"
    assert t.iloc[1]["verdict"] == "does not hold; smallest: Option 1"
    assert t.iloc[2]["verdict"] == "partly (Option 5 ties for smallest); smallest: Option 1, 4, 5"
    assert t.iloc[1]["Option 5"] == "5" and t.attrs["status"]["Option 1"] == "st"


@pytest.mark.parametrize("table", [readings_closed_form_table, readings_cumulative_table])
def test_both_readings_tables_give_the_readings_of_the_conventions_chapter(table):
    df = table(sequences=tuple(dict.fromkeys(seq for seq, _ in SECTION1)))  # the chapter's strings
    for (seq, reading), want in SECTION1.items():
        got = [float(v) for v in df.loc[seq, reading].split(", ")]
        assert np.allclose(got, want, atol=1e-9), (table.__name__, seq, reading)


def test_tables_resolve_names_at_the_edge():
    names = ["option2", "32-position"]
    assert [s.name for s in catalogue_schemes(names)] == ["option2", "option4"]
    a = residual_table("scale", schemes=names)
    b = residual_table("scale", schemes=[get_scheme(n) for n in names])
    assert a.equals(b)
    assert velocity_position_table("option4").equals(velocity_position_table(get_scheme("option4")))


def test_labels():
    s = get_scheme("option2")
    assert scheme_label(s).startswith("Option 2 (") and s.status in scheme_label(s)
    assert scheme_label(s, short=True) == "Option 2"
    assert scheme_color(s) != scheme_color(get_scheme("option5"))


def test_table_shapes():
    assert component_table().shape == (12, len(OPTIONS))
    assert len(velocity_table()) == 5 * len(OPTIONS)
    t = sequence_table(get_scheme("option1"))
    assert len(t) == 16 and t["angle (deg)"].eq(180).all()       # degrees at this edge
    assert t.loc[1, "alpha (deg)"] == 180.0 and t.loc[1, "IMU axis north"] == "-y"
    r = residual_table("scale")
    assert list(r.columns[:4]) == ["positions", "max x", "max y", "max z"]
    assert r.loc[scheme_label(get_scheme("option1")), "max z"] == round(4 * math.pi, 4)


# -- the book's presentation (tables complete and flat, figures one per cell) ----------------
def test_book_style_sets_150_dpi_and_untruncated_tables():
    import matplotlib
    import pandas as pd

    from rinslib.report.plotting import use_book_style

    use_book_style()
    assert matplotlib.rcParams["figure.dpi"] == 150 == matplotlib.rcParams["savefig.dpi"]
    assert matplotlib.rcParams["figure.figsize"][0] <= 7.0
    assert min(matplotlib.rcParams[k] for k in ("xtick.labelsize", "ytick.labelsize",
                                                "legend.fontsize")) >= 9
    for opt in ("display.max_rows", "display.max_columns", "display.max_colwidth"):
        assert pd.get_option(opt) is None


def test_option5_sequence_table_is_complete_in_the_book():
    from rinslib.report.plotting import book_table

    t = sequence_table(get_scheme("option5"))
    assert len(t) == 64 and list(t.index) == list(range(1, 65))
    html = book_table(t).data
    assert html.count("<tr") == 64 + 2  # two header rows (columns, index name)
    assert "..." not in html and "rl-table" in html


def test_properties_table_has_no_dict_valued_columns():
    from rinslib.report.schemes import properties_table

    df = properties_table()
    assert not any(isinstance(v, dict) for col in df.columns for v in df[col])
    assert {"max cum. z (deg)", "max cum. y (deg)", "max alpha (deg)",
            "max beta (deg)"} <= set(df.columns)
    assert df.loc["option1", "max cum. z (deg)"] == 720.0
    narrow = properties_table(by_property=True)
    assert list(narrow.columns) == list(df.index) and narrow.shape == df.T.shape


def test_claims_tables_have_a_meaningful_index():
    from rinslib.report.schemes import scheme_claims_table

    t = scheme_claims_table()
    assert list(t.index.names) == ["claim", "scheme"]
    assert set(t.index.get_level_values("claim")) == {1, 2, 3}


def test_book_table_formats_without_changing_values():
    import pandas as pd

    from rinslib.report.plotting import book_table, clip_noise

    df = pd.DataFrame({"x": [3.14159265, 180.0, 0.0], "t": ["a b", "c", "d"]})
    html = book_table(df, index=False, left=["t"]).data
    assert ">3.1416<" in html and ">180<" in html and ">0<" in html
    assert 'class="rl-left">a b<' in html and "<th>0</th>" not in html
    assert df["x"].iloc[0] == 3.14159265
    assert list(clip_noise([1e-15, 2.0, -3e-13])) == [0.0, 2.0, 0.0]


def test_figures_are_one_figure_with_the_expected_panels():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rinslib.report.residuals import profile_effect_figure, residual_grid_figure
    from rinslib.report.schemes import cumulative_angle_figure, odd_symmetry_figure
    from rinslib.report.velocity import velocity_horizon_figure

    n = len(OPTIONS)
    cases = [(cumulative_angle_figure(), 2 * n), (odd_symmetry_figure("option5"), 1),
             (residual_grid_figure("scale", "per unit"), 3 * n),
             (profile_effect_figure((1, 10)), 1), (velocity_horizon_figure("all"), 2)]
    for fig, panels in cases:
        assert len(fig.axes) == panels
        assert fig.get_size_inches()[0] <= 7.0 + 1e-9
        plt.close(fig)
    plt.close("all")


def test_exact_zeros_are_drawn_as_zeros():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rinslib.report.residuals import residual_grid_figure

    # base reading, unit SF: phi = -(0, theta_inner, theta_z) with the inner axis along y,
    # -(theta_inner, 0, theta_z) along x: the horizontal axis normal to the inner axis is zero
    schemes = catalogue_schemes()
    assert all(s.reading == "base" for s in schemes)
    fig = residual_grid_figure("scale", "per unit")
    for r, s in enumerate(schemes):
        zero_col = 0 if s.inner_axis == "y" else 1
        assert not np.any(fig.axes[3 * r + zero_col].lines[0].get_ydata()), s.name
    common = set("xy")
    for s in schemes:
        common &= {"x" if s.inner_axis == "y" else "y"}
    assert fig.exact_zero_axes == tuple(sorted(common))
    ys = [s.with_inner_axis("y") for s in schemes]
    assert residual_grid_figure("scale", "per unit", schemes=ys).exact_zero_axes == ("x",)
    assert residual_grid_figure("drift", "e/w").exact_zero_axes == ()
    plt.close("all")


def test_readings_closed_form_table_follows_the_axis_assignment():
    """The x-assigned Option 2 swaps the x and y columns of its y-assigned letters."""
    s = get_scheme("option2")
    df = readings_closed_form_table([s.with_inner_axis("y"), s.with_inner_axis("x")])
    y_row, x_row = df.index
    assert x_row == y_row + " (inner x)"
    for rd in ("imu", "base", "gimbal"):
        if df.loc[y_row, rd].startswith("not"):
            assert df.loc[x_row, rd].startswith("not")
            continue
        vy = [float(v) for v in df.loc[y_row, rd].split(", ")]
        vx = [float(v) for v in df.loc[x_row, rd].split(", ")]
        assert np.allclose(vx, [vy[1], vy[0], vy[2]])


@pytest.mark.slow
def test_equations_are_split_into_short_lines():
    import sympy as sp

    from rinslib.closed_forms import ERRORS
    from rinslib.report.residuals import (EQUATION_WIDTH, drift_matrix_equations,
                                          increment_equations, split_equation)

    eqs = [e for kind in ("outer", "inner") for err in ERRORS
           for e in increment_equations(kind, err)] + drift_matrix_equations("outer")
    assert len(eqs) == 2 * 3 * len(ERRORS) + 9
    for e in eqs:
        for line in e.split("\\\\"):
            assert len(line) <= EQUATION_WIDTH + 80, line
    x, y = sp.symbols("x y")
    assert split_equation("f", x + y) == "f = x + y"
