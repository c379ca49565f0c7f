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
    lines = B.system_matrix_lines(model)
    assert f"{math.degrees(model.site.lat):.1f} deg" in lines[0]
    assert all(name in lines[1] for name in em.STATES)
    per = model.periods()
    assert f"{per[2] / 3600:.3f} h" in lines[2]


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
    assert tab.loc[(lab, "linear, 20 runs"), "lat_m"] == f"{B.sig(m)} ± {B.sig(e, 2)}"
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
    assert len(fig.get_axes()) == 8


def test_sweeps_figures_and_verdicts(sens, schemes, linear):
    assert B.sweep_summary(sens, schemes, hours=2.0) == \
        "sweeps done: {'dwell': 3, 'cycle': 2, 'rate': 2} settings x 3 schemes, 2 h each"
    for mode in ("dwell", "cycle", "rate"):
        fig = B.sens_figure(sens, schemes, mode, "x", "log", "t")
        assert len(fig.get_axes()) == 8
    lines = B.verdicts(sens, "dwell", "{:.0f} s")
    rk = ranking(sens["dwell"], "a_max_rms")
    n = int(rk["candidate_best_all"].sum())
    assert len(lines) == 2 and lines[0].startswith(f"dwell, case a: Option 5 lowest in all 7 "
                                                   f"indicators at {n}/3 settings")
    counts = {nm: int(np.sum(rk["best"][:, :4] == nm)) for nm in rk["names"]}
    assert lines[0].endswith(", ".join(f"{k} {v}" for k, v in counts.items()))
    assert " case b: " in lines[1]
    beats = B.beats_lines(sens)
    assert beats[0] == "dwell (s):" and len(beats) == 3 * (1 + len(schemes) - 1)
    for other, hit in rk["beats_pv"].items():
        where = ", ".join(f"{v:.0f}" for v in sens["dwell"]["values"][hit]) or "none"
        assert any(b.startswith(f"  Option 5 below {other} in lat, lon, ve, vn at: {where}")
                   for b in beats[:3])
    fig = B.mean_std_figure(schemes, linear[0])
    assert len(fig.get_axes()) == 4
    stats = linear[0]
    bfig = B.budget_figure(schemes[0], B.budgets(schemes[:1], stats, DEFAULT)["option1"])
    assert scheme_label(schemes[0]) in bfig.get_axes()[0].get_title()
