"""Tables, figures and claim verdicts of the chapter "Error budget and sensitivity"
(rinslib.report.budget): their content follows from the library's results."""
import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from rinslib import get_scheme  # noqa: E402
from rinslib import errormodel as em  # noqa: E402
from rinslib.report.plotting import scheme_label  # noqa: E402
from rinslib.report import budget as B  # noqa: E402
from rinslib.sensors import SensorErrors  # noqa: E402
from rinslib.studies import cycle_residuals, ranking  # noqa: E402
from rinslib.units import ARCSEC, INDICATOR_NAMES, indicator_factors  # noqa: E402

DEFAULT = SensorErrors.from_preset("default")
P = em.parameter_vector(DEFAULT)
SC = indicator_factors()


@pytest.fixture(scope="module")
def model():
    return em.ErrorModel()


@pytest.fixture(scope="module")
def schemes():
    return [get_scheme(n) for n in ("option1", "option2", "option5")]


@pytest.fixture(scope="module")
def linear(schemes, model):
    return B.linear_table6(schemes, DEFAULT, model, hours=2.0)


@pytest.fixture(scope="module")
def sens(schemes, model):
    return B.timing_sweeps(schemes, DEFAULT, model, dwells=np.array([10.0, 60.0, 300.0]),
                           cycles=np.array([1500.0, 6000.0]), rates=np.radians([5.0, 20.0]),
                           hours=2.0)


def test_sig():
    assert B.sig(123456.0) == 123000.0 and B.sig(0.0012345, 2) == 0.0012
    assert math.isnan(B.sig(float("inf"))) and math.isnan(B.sig(float("nan")))


def test_scheme_and_model_tables(schemes, model):
    t = B.scheme_table(schemes)
    assert t["positions"].tolist() == [s.positions for s in schemes]
    assert t["status"].tolist() == [s.status for s in schemes]
    F = B.system_matrix_frame(model)
    assert list(F.index) == list(em.STATES) and list(F.columns) == list(em.STATES)
    assert all(F.iloc[i, j] == (f"{v:.4g}" if v else "0")
               for (i, j), v in np.ndenumerate(model.F))
    line = B.mode_periods_line(model)
    per = model.periods()
    assert f"{math.degrees(model.site.lat):.1f} deg" in line and f"{per[2] / 3600:.3f} h" in line


def test_linear_table6_is_the_analysis(linear, schemes):
    stats, table = linear
    assert set(stats) == {(s.name, c) for s in schemes for c in ("a", "b")}
    for s in schemes:
        for case in ("a", "b"):
            row = table.loc[(scheme_label(s, short=True), case)]
            expect = stats[s.name, case]["expected"]["max_rms"] * SC
            assert row.tolist() == [B.sig(v) for v in expect]
    assert list(table.columns) == list(INDICATOR_NAMES)


def test_indicator_estimates(linear, schemes):
    stats, _ = linear
    two = schemes[:2]
    est = B.indicator_estimates(two, stats, DEFAULT, linear_runs=20, mc_runs=3, hours=2.0,
                                imu_rate=20.0)
    assert est["zmax"].shape == (2, 7) and np.all(est["zmax"] >= 0)
    tab = est["table"]
    lab = scheme_label(two[0], short=True)
    assert tab.loc[(lab, "exact max_t RMS")].tolist() == \
        [B.sig(v) for v in stats[two[0].name, "a"]["expected"]["max_rms"] * SC]
    lin = em.sampled_indicators(stats[two[0].name, "a"]["responses"], P,
                                *em.noise_levels(DEFAULT), "a", runs=20, seed=1)
    m, e = lin["max_mean"][0] * SC[0], lin["max_std"][0] * SC[0] / math.sqrt(20)
    assert tab.loc[(lab, "linear, 20 runs"), "lat_m"] == f"{B.sig_text(m)} ± {B.sig_text(e, 2)}"
    assert (lab, "nonlinear, 3 runs") in tab.index
    assert est["summary"].startswith(f"linear vs nonlinear runs: median |difference| "
                                     f"{np.median(est['zmax']):.1f} standard errors")


def test_budget_frames_and_residuals(linear, schemes, model):
    stats, _ = linear
    bud = B.budgets(schemes, stats, DEFAULT)
    s = schemes[1]
    ref = em.budget(stats[s.name, "a"]["responses"], P, *em.noise_levels(DEFAULT))
    assert np.array_equal(bud[s.name]["share"], ref["share"])
    df = B.budget_frame(bud[s.name])
    assert list(df.index) == ref["terms"] + ["rms total"]
    assert np.allclose(df.iloc[:-1].sum(axis=0), 100.0, atol=0.1 * len(ref["terms"]))
    assert df.loc["rms total"].tolist() == [B.sig(v) for v in ref["rms_total"] * SC]
    res = B.residual_table(schemes, DEFAULT, model)
    c = cycle_residuals(schemes[0], model=model)
    mr = c["mean_residual"][:3] * P[None, :] / ARCSEC
    row = res.loc[scheme_label(schemes[0], short=True)]
    assert row["mean tilt E (arcsec)"] == B.sig(mr[0].sum())
    assert row["largest terms"].split(", ")[0] == em.PARAMS[int(np.argmax(np.abs(mr).max(axis=0)))]
    assert row["R * |mean tilt| (m)"] == B.sig(6.37e6 * math.hypot(mr[0].sum(), mr[1].sum()) * ARCSEC)


def test_cross_validation_frame(schemes):
    xval = B.cross_validations(schemes[:1], DEFAULT, hours=0.5, imu_rate=20.0)
    df = B.cross_validation_frame(schemes[:1], xval)
    assert df.iloc[0].tolist() == [B.sig(100 * v, 2) for v in xval["option1"]["rel"]]
    assert df.index.name == "max |linear - nonlinear| / envelope (%)"
    assert df.columns.tolist() == list(INDICATOR_NAMES)
    fig = B.cross_validation_figure(schemes[:1] * 2, {"option1": xval["option1"]})
    assert len(fig.get_axes()) == 8 and fig.get_figwidth() <= 7.0


@pytest.mark.slow
def test_sweeps_figures_and_verdicts(sens, schemes, linear):
    assert B.sweep_summary(sens, schemes, hours=2.0) == \
        "sweeps done: {'dwell': 3, 'cycle': 2, 'rate': 2} settings x 3 schemes, 2 h each"
    for mode in ("dwell", "cycle", "rate"):
        fig = B.sens_figure(sens, schemes, mode, "x", "log", "t")
        assert len(fig.get_axes()) == 8
    vt = B.verdict_table(sens)
    rk = ranking(sens["dwell"], "a_max_rms")
    n = int(rk["candidate_best_all"].sum())
    row = vt.loc[("dwell (s)", "a")]
    assert row["Option 5 lowest in all 7"] == f"{n}/3" and len(vt) == 6
    counts = {nm: int(np.sum(rk["best"][:, :4] == nm)) for nm in rk["names"]}
    assert row["lowest pos./vel. indicator (counts)"] == ", ".join(
        f"{k} {v}" for k, v in counts.items())
    assert ("rate (deg/s)", "b") in vt.index
    beats = B.beats_table(sens)
    assert len(beats) == 3 * (len(schemes) - 1)
    for other, hit in rk["beats_pv"].items():
        where = ", ".join(f"{v:.0f}" for v in sens["dwell"]["values"][hit]) or "none"
        assert beats.loc[("dwell (s)", other), "case a"] == where
    fig = B.mean_std_figure(schemes, linear[0])
    assert len(fig.get_axes()) == 4 * len(schemes) and fig.get_figwidth() <= 7.0
    assert fig.get_axes()[0].get_ylim() == fig.get_axes()[len(schemes) - 1].get_ylim()
    stats = linear[0]
    bud = B.budgets(schemes, stats, DEFAULT)
    bfig = B.budgets_figure(schemes, bud)
    assert [a.get_title(loc="left") for a in bfig.get_axes()[:len(schemes)]] == \
        [scheme_label(s) for s in schemes]
    tabs = B.budget_tables(schemes, bud)
    assert len(tabs) == 2 * len(schemes) and scheme_label(schemes[0]) in tabs[0].data
    assert B.sig_text(2883.2) == "2880" and B.sig_text(float("nan")) == "—"
