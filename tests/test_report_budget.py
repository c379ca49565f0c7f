"""Presentation of the chapter "Error budget and sensitivity" (rinslib.report.budget): the
tables show the studies' SI results (rinslib.studies, tested in test_studies.py) in m, m/s and
arcsec with their stated digits, the verdict tables word the sweep verdicts, the figures have
their panels."""
import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from rinslib import get_scheme  # noqa: E402
from rinslib import studies as S  # noqa: E402
from rinslib.errormodel import STATES, ErrorModel  # noqa: E402
from rinslib.report import budget as B  # noqa: E402
from rinslib.report.plotting import scheme_label  # noqa: E402
from rinslib.sensors import SensorErrors  # noqa: E402
from rinslib.units import ARCSEC, INDICATOR_NAMES  # noqa: E402

DEFAULT = SensorErrors.from_preset("default")
O1, O2, O5 = (get_scheme(n) for n in ("option1", "option2", "option5"))


@pytest.fixture(scope="module")
def model():
    return ErrorModel()


@pytest.fixture(scope="module")
def stats(model):
    return S.linear_table6([O1, O2, O5], DEFAULT, model, hours=2.0)


def test_sig():
    assert B.sig(123456.0) == 123000.0 and B.sig(0.0012345, 2) == 0.0012
    assert math.isnan(B.sig(float("inf"))) and math.isnan(B.sig(float("nan")))
    assert B.sig_text(2883.2) == "2880" and B.sig_text(float("nan")) == "—"
    assert B.sig_text(1.5e6) == "1.5e+06"


def test_scheme_and_model_tables(model):
    t = B.scheme_table([O1, O5])
    assert t["positions"].tolist() == [16, 64] and t["status"].tolist() == [O1.status, O5.status]
    F = B.system_matrix_frame(model)
    assert list(F.index) == list(STATES) == list(F.columns)
    assert F.loc["phi_E", "phi_E"] == "0"                        # exact zeros shown as 0
    line = B.mode_periods_line(model)
    assert line.startswith("site latitude 34.") and "Schuler (mean frequency of the pair): 84." in line


def test_table6_frame_shows_the_max_rms_in_display_units(stats):
    table = B.linear_table6_frame([O1, O2, O5], stats)
    assert list(table.columns) == list(INDICATOR_NAMES)
    assert list(table.index) == [(f"Option {o}", c) for o in (1, 2, 5) for c in ("a", "b")]
    si = stats["option1", "a"]["expected"]["max_rms"]
    row = table.loc[("Option 1", "a")]
    assert row["lat_m"] == float(f"{si[0]:.3g}") and row["yaw_arcsec"] == float(f"{si[6] / ARCSEC:.3g}")


def test_estimates_table_and_summary_show_the_study(stats):
    est = {"estimates": {"option1": {"linear": (np.full(7, 1234.5), np.full(7, 0.123)),
                                     "nonlinear": (np.full(7, 1.0), np.full(7, 2.0))}},
           "median": 0.84, "largest": 3.06, "worst_indicator": "yaw_arcsec", "worst_scheme": 0,
           "linear_runs": 20, "mc_runs": 3}
    tab = B.estimates_table([O1], stats, est)
    assert list(tab.index) == [("Option 1", "exact max_t RMS"), ("Option 1", "linear, 20 runs"),
                               ("Option 1", "nonlinear, 3 runs")]
    assert tab.loc[("Option 1", "linear, 20 runs"), "lat_m"] == "1230 ± 0.12"
    assert tab.loc[("Option 1", "nonlinear, 3 runs"), "ve_mps"] == "1 ± 2"
    assert B.estimates_summary([O1], est) == ("linear vs nonlinear runs: median |difference| 0.8 "
                                              "standard errors, largest 3.1 (yaw_arcsec, Option 1)")


def test_budget_frame_and_mean_tilt_table(monkeypatch):
    b = {"terms": ["t1", "t2"], "share": np.array([[0.25] * 7, [0.75] * 7]),
         "rms_total": np.array([1234.5, 1.0, 0.5, 0.25, ARCSEC, 2 * ARCSEC, 3 * ARCSEC])}
    df = B.budget_frame(b)
    assert list(df.index) == ["t1", "t2", "rms total"] and list(df.columns) == list(INDICATOR_NAMES)
    assert df.loc["t1"].tolist() == [25.0] * 7
    assert df.loc["rms total"].tolist() == [1230.0, 1.0, 0.5, 0.25, 1.0, 2.0, 3.0]
    monkeypatch.setattr(B, "mean_tilts", lambda schemes, errors, model: [
        {"tilt": np.array([2.0, -1.0, 0.5]) * ARCSEC, "largest_terms": ["a", "b", "c"],
         "schuler_amplitude": 123.456}])
    row = B.mean_tilt_table([O1], DEFAULT).loc["Option 1"]
    assert row.tolist() == [2.0, -1.0, 0.5, "a, b, c", 123.0]


def test_cross_validation_frame_and_figure():
    t = np.linspace(0, 3600.0, 5)
    xval = {"option1": {"rel": np.array([0.01234, 0.5, 0, 0, 0, 0, 1e-4]), "times": t,
                        "linear": np.ones((5, 7)), "nonlinear": np.ones((5, 7))}}
    df = B.cross_validation_frame([O1], xval)
    assert df.index.name == "max |linear - nonlinear| / envelope (%)"
    assert df.columns.tolist() == list(INDICATOR_NAMES)
    assert df.loc["Option 1"].tolist()[:2] == [1.2, 50.0]
    fig = B.cross_validation_figure([O1, O1], xval)
    assert len(fig.get_axes()) == 8 and fig.get_figwidth() <= 7.0


def _verdicts():
    vals = np.array([10.0, 60.0, 300.0])
    case = {"best_all": np.array([True, False, True]), "claim60": np.array([False, False, True]),
            "worst_pv_reduction": np.array([0.1, 0.2, 0.65]), "best_setting": 2,
            "lowest_pv_counts": {"option1": 2, "option5": 10},
            "beats_pv": {"option1": np.array([True, True, False])}}
    other = dict(case, beats_pv={"option1": np.array([False, False, False])})
    return {m: {"values": vals if m != "rate" else np.radians([5.0, 20.0, 40.0]), "a": case,
                "b": other} for m in ("dwell", "cycle", "rate")}


def test_verdict_and_beats_tables_word_the_sweep_verdicts():
    vt = B.verdict_table(_verdicts())
    assert list(vt.index)[:2] == [("dwell (s)", "a"), ("dwell (s)", "b")] and len(vt) == 6
    row = vt.loc[("dwell (s)", "a")]
    assert row["Option 5 lowest in all 7"] == "2/3" and row["at"] == "10, 300"
    assert row["and > 60 % below Option 1"] == "1/3"
    assert row["best reduction vs Option 1 (all four pos./vel.)"] == ">= 65 % at 300"
    assert row["lowest pos./vel. indicator (counts)"] == "option1 2, option5 10"
    assert vt.loc[("rate (deg/s)", "a"), "at"] == "5.0, 40.0"       # the rate shown in deg/s
    beats = B.beats_table(_verdicts())
    assert beats.loc[("dwell (s)", "option1"), "case a"] == "10, 60"
    assert beats.loc[("dwell (s)", "option1"), "case b"] == "none"


@pytest.mark.slow
def test_sweep_figures_and_small_multiples(stats, model):
    schemes = [O1, O2, O5]
    sens = S.timing_sweeps(schemes, DEFAULT, model, dwells=[10.0, 300.0], cycles=[1500.0, 6000.0],
                           rates=np.radians([5.0, 20.0]), hours=1.0)
    assert B.sweep_size_line(sens, schemes, hours=1.0) == \
        "sweeps done: {'dwell': 2, 'cycle': 2, 'rate': 2} settings x 3 schemes, 1 h each"
    for mode in ("dwell", "cycle", "rate"):
        fig = B.sens_figure(sens, schemes, mode, "x", "log", "t")
        assert len(fig.get_axes()) == 8 and fig.get_axes()[0].get_yscale() == "log"
    x = B.sens_figure(sens, schemes, "rate", "x", "log").get_axes()[0].lines[0].get_xdata()
    assert np.allclose(x, [5.0, 20.0])                                # deg/s at this edge
    fig = B.mean_std_figure(schemes, stats)
    assert len(fig.get_axes()) == 4 * len(schemes) and fig.get_figwidth() <= 7.0
    assert fig.get_axes()[0].get_ylim() == fig.get_axes()[len(schemes) - 1].get_ylim()
    bud = S.budgets(schemes, stats, DEFAULT)
    bfig = B.budgets_figure(schemes, bud)
    assert [a.get_title(loc="left") for a in bfig.get_axes()[:len(schemes)]] == \
        [scheme_label(s) for s in schemes]
    tabs = B.budget_tables(schemes, bud)
    assert len(tabs) == 2 * len(schemes) and scheme_label(schemes[0]) in tabs[0].data
