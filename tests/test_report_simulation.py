"""Presentation of the chapter "Navigation simulation" (rinslib.report.simulation): the tables
and figures show the studies of Monte Carlo results (rinslib.studies.simulation, tested in
test_studies.py) with the chapter's words, digits and units."""
import math

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from rinslib import get_scheme  # noqa: E402
from rinslib.montecarlo import SimConfig, run_monte_carlo  # noqa: E402
from rinslib.report.plotting import scheme_label  # noqa: E402
from rinslib.report import simulation as rs  # noqa: E402
from rinslib.sensors import SensorErrors  # noqa: E402
from rinslib.studies import ERROR_GROUPS  # noqa: E402
from rinslib.studies.simulation import paired_reduction  # noqa: E402
from rinslib.units import INDICATOR_NAMES, MC_CASE_DESCRIPTIONS, indicator_factors  # noqa: E402

DEFAULT = SensorErrors.from_preset("default")


def test_claim6_table_verdicts(synthetic_monte_carlo):
    good = rs.claim6_table(synthetic_monte_carlo({1: 10.0, 2: 5.0, 3: 4.0, 4: 3.0, 5: 1.0}))
    assert (good["verdict"] == "holds").all() and len(good) == 17
    red = good.loc[good["sub-claim"] == "option5 > 60 % below option1", "reduction %"]
    assert np.allclose(red, 90.0, atol=0.5)
    bad = rs.claim6_table(synthetic_monte_carlo({1: 2.0, 2: 1.2, 3: 4.0, 4: 3.0, 5: 1.0}))
    assert (bad.loc[bad["sub-claim"] == "option5 > 60 % below option1", "verdict"]
            == "does not hold").all()
    assert (bad.loc[bad["sub-claim"] == "option5 lowest of all options", "verdict"] == "holds").all()
    tab = rs.indicator_table(synthetic_monte_carlo({1: 1.0, 5: 2.0}))
    assert tab.shape == (2, 7) and all("Option" in i for i in tab.index)
    with pytest.raises(ValueError, match="claim 6 needs"):
        rs.claim6_table(synthetic_monte_carlo({1: 1.0, 5: 2.0}))


def test_claim6_reductions_display_and_verdict(synthetic_monte_carlo):
    res = synthetic_monte_carlo({1: 2.0, 2: 1.2, 3: 4.0, 4: 3.0, 5: 1.0})
    claims = rs.claim6_table(res)
    red, se = paired_reduction(res["option5"], res["option1"])
    i = INDICATOR_NAMES.index("lat_m")
    row = claims[(claims["sub-claim"] == "option5 > 60 % below option1")
                 & (claims["indicator"] == "lat_m")].iloc[0]
    assert row["reduction %"] == round(float(red[i]), 1) and row["± s.e. %"] == round(float(se[i]), 1)
    assert row["threshold %"] == 60.0 and row["value"] == ""
    shown = rs.claim6_display(claims)
    assert (shown.loc[claims["reduction %"].isna(), "reduction %"] == "—").all()
    n, lines = rs.claim6_verdict(claims, "statuses")
    assert n == int((claims["verdict"] == "holds").sum()) and 0 < n < len(claims)
    assert lines[0] == f"claim 6 sub-checks that hold: {n} of {len(claims)}"
    assert lines[1] == "overall verdict in this simulation: not supported (statuses)"
    good = rs.claim6_table(synthetic_monte_carlo({1: 10.0, 2: 5.0, 3: 4.0, 4: 3.0, 5: 1.0}))
    assert "supported (" in rs.claim6_verdict(good)[1][1] and "not" not in rs.claim6_verdict(good)[1][1]


def test_indicator_table_is_the_summary(synthetic_monte_carlo):
    res = synthetic_monte_carlo({1: 1.0, 5: 2.0})
    tab = rs.indicator_table(res, "rms")
    for r in res.values():
        s = r.summary("rms")
        row = tab.loc[scheme_label(r.config.scheme)]
        for k in INDICATOR_NAMES:
            assert row[rs.INDICATOR_LABELS[k]] == "{:.3g} ± {:.2g}".format(s[k]["mean"], s[k]["std"])
    total = sum(r.samples for r in res.values())
    assert rs.samples_total_line(res) == f"total: {total:.3g} IMU samples"
    r1 = res["option1"]
    assert rs.samples_total_line(res, per_option=True) == (
        f"{total:.3g} IMU samples ({r1.runs} runs x {r1.config.hours:g} h x "
        f"{r1.config.imu_rate:g} Hz per option)")
    assert rs.run_line(r1) == (f"{scheme_label(r1.config.scheme)}: 5 runs x 0.01 h x 20 Hz = "
                               f"{r1.samples:.3g} samples")
    assert rs.scheme_statuses({n: r.config for n, r in res.items()}) == ", ".join(
        f"Option {r.config.scheme.option} {r.config.scheme.status}" for r in res.values())


def test_assumptions_provenance_and_cases():
    cfg = SimConfig(get_scheme("option1"), hours=0.5, imu_rate=20)
    rows = rs.simulation_assumptions(cfg, DEFAULT, 50, 0)
    prov = {r[0]: r[2] for r in rows}
    assert prov["Monte Carlo runs"] == "paper"
    assert prov["sensor: accel_bias_ug"].startswith("paper")
    assert prov["sensor: gyro_bias_dph"].startswith("assumed")
    assert all(p for p in prov.values())
    vals = {r[0]: r[1] for r in rows}
    assert vals["Monte Carlo case"] == MC_CASE_DESCRIPTIONS["a"]
    rows_b = rs.simulation_assumptions(cfg, DEFAULT, 50, 0, case="b")
    assert dict((r[0], r[1]) for r in rows_b)["Monte Carlo case"] == MC_CASE_DESCRIPTIONS["b"]
    assert rs.simulation_assumptions(cfg, DEFAULT, 50, 0, case="drawn") == rows_b
    tab = rs.assumptions_table(cfg, DEFAULT, 50, 0)
    assert list(tab.columns) == ["value", "provenance"] and tab.loc["IMU rate", "value"] == "20 Hz"
    other = rs.simulation_assumptions(cfg, DEFAULT.replace(gyro_sf=np.zeros(3)), 50, 0)
    assert all(r[2] == "user file" for r in other if r[0].startswith("sensor:"))


def test_cycle_perfect_imu_cross_validation_and_breakdown_tables(monkeypatch):
    configs = {n: SimConfig(get_scheme(n), hours=0.2, imu_rate=20) for n in ("option1", "option5")}
    cyc = rs.cycle_table(configs)
    assert cyc["positions"].tolist() == [16, 64]
    assert cyc["cycle (min)"].tolist() == [round(c.trajectory().cycle_time / 60, 2)
                                           for c in configs.values()]
    monkeypatch.setattr(rs, "perfect_imu_errors", lambda c: [
        {"horizontal": 0.00123, "velocity": 4.5e-7, "attitude": 0.0126}] * len(c))
    per = rs.perfect_imu_table(configs)
    assert per.loc[scheme_label(configs["option1"].scheme)].tolist() == ["1.2", "4.5e-07", "0.013"]
    monkeypatch.setattr(rs, "cross_validations", lambda schemes, *a, **k: {
        s.name: {"rel": np.array([0.0123, 0.5, 0.001, 0, 0, 0, 0])} for s in schemes})
    xv = rs.cross_validation_table(configs, DEFAULT, hours=0.2, imu_rate=20.0)
    assert list(xv.columns) == list(INDICATOR_NAMES)
    assert xv.loc[scheme_label(get_scheme("option5"))].tolist()[:3] == ["1 %", "5e+01 %", "0.1 %"]
    monkeypatch.setattr(rs, "breakdowns", lambda c, e: [dict.fromkeys(ERROR_GROUPS, 12.345)] * 2)
    tab = rs.breakdown_table(configs, DEFAULT)
    assert list(tab.columns) == list(ERROR_GROUPS) and (tab.to_numpy() == 12.3).all()


def test_error_curves_show_the_run_means_in_display_units():
    cfg = SimConfig(get_scheme("option2"), hours=0.2, imu_rate=20)
    res = {"option2": run_monte_carlo(cfg, DEFAULT, runs=2, seed=0)}
    fig = rs.plot_error_curves(res, band="std")
    axes = fig.get_axes()
    assert len(axes) == 7 and axes[0].get_ylabel() == "latitude (m)"
    assert axes[0].get_title().startswith("Option 2")
    line = axes[6].get_lines()[0]
    mean = (res["option2"].outputs * indicator_factors()).mean(axis=0)[:, 6]
    assert np.allclose(line.get_ydata(), mean)
    assert np.allclose(line.get_xdata(), res["option2"].times / 3600.0)
    assert math.isclose(float(np.max(line.get_xdata())), 0.2, rel_tol=1e-9)


def test_small_multiples_summary_and_display_tables(synthetic_monte_carlo):
    res = synthetic_monte_carlo({1: 2.0, 2: 1.2, 3: 4.0, 4: 3.0, 5: 1.0})
    fig = rs.plot_error_curves(res, ("lat_m", "yaw_arcsec"))
    axes = fig.get_axes()
    assert len(axes) == 2 * 5 and fig.get_figwidth() <= 7.0
    # one column per option, shared y scale along a row
    assert [a.get_title().split("\n")[0] for a in axes[:5]] == [f"Option {k}" for k in range(1, 6)]
    assert axes[0].get_ylim() == axes[4].get_ylim()
    out5 = (res["option5"].outputs * indicator_factors()).mean(axis=0)[:, 6]
    assert np.allclose(axes[9].get_lines()[0].get_ydata(), out5)
    sfig = rs.plot_indicator_summary(res)
    ax = sfig.get_axes()[0]
    lines = [ln for ln in ax.get_lines() if ln.get_marker() not in ("None", "", None)]
    ratio = res["option5"].indicators().mean(0) / res["option1"].indicators().mean(0)
    assert any(np.allclose(ln.get_ydata(), ratio) for ln in lines)
    tab = rs.table6_frame(res)
    assert tab.shape == (7, 5) and list(tab.index) == list(rs.INDICATOR_LABELS.values())
    s = res["option3"].summary()["lat_m"]
    assert tab.loc[rs.INDICATOR_LABELS["lat_m"], scheme_label(res["option3"].config.scheme)] \
        == f"{rs._num(s['mean'], 3)} ± {rs._num(s['std'], 2)}"
    assert rs._num(2883.2, 3) == "2880" and rs._num(0.304, 2) == "0.3" and rs._num(1.5e6, 3) == "1.5e+06"
    html = rs.claim6_html(rs.claim6_table(res)).data
    assert "<tbody>" in html and "option5 lowest of all options" in html
    assert "<th>0</th>" not in html  # no 0-based index
    import pandas as pd
    from rinslib.report.plotting import book_table
    h = book_table(pd.DataFrame({"a": [2883.2, 4.0], "t": ["x", "y"]}), digits=3,
                   left=("t",)).data
    assert "<td>2880</td>" in h and "<td>4</td>" in h and 'class="rl-left">x<' in h
    mi = pd.DataFrame({"k": ["a", "a"], "j": [1, 2], "t": ["p", "q"]}).set_index(["k", "j"])
    assert book_table(mi, digits=None, left=("t",)).data.count('class="rl-left">') == 4
    assert "white-space: normal" in h
    ind = book_table(pd.DataFrame({"lat_m": [1.5, float("nan")]}), digits=None).data
    assert "<th>latitude (m)</th>" in ind and "<td>—</td>" in ind and "lat_m" not in ind
    text = rs.wrap(["x " * 80, "short"], width=40)
    assert all(len(ln) <= 40 for ln in text.splitlines()) and text.endswith("short")
