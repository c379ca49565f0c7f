"""The stored heavy studies of chapters 4 and 5 and their live spot checks
(rinslib.studies.spotcheck): a spot check recomputes the same values through the same
library function, agrees with an unmodified study and reports a disagreement when a stored
value is perturbed; the stored form gives back the study bit for bit."""
import json
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.errormodel import ErrorModel
from rinslib.montecarlo import METRICS
from rinslib.montecarlo import run_monte_carlo
from rinslib.report.simulation import spot_check_line
from rinslib.sensors import SensorErrors
from rinslib import store as ST
from rinslib.store import decode, encode
from rinslib.studies import linear_table6
from rinslib.studies import crosscheck as X
from rinslib.studies import simulation as SIM
from rinslib.studies import spotcheck as SP
from rinslib.studies import sweeps as W

DEFAULT = SensorErrors.from_preset("default")
SWEEP = dict(dwells=[10.0, 300.0], cycles=[500.0, 6000.0], rates=np.radians([5.0, 20.0]),
             hours=1.0)


@pytest.fixture(scope="module")
def model():
    return ErrorModel()


@pytest.fixture(scope="module")
def schemes():
    return [get_scheme("option1"), get_scheme("option5")]


@pytest.fixture(scope="module")
def sens(schemes, model):
    return W.timing_sweeps(schemes, DEFAULT, model, **SWEEP)


def _roundtrip(obj):
    return decode(json.loads(json.dumps(encode(obj))))


def _copy(sens):
    return {m: {"mode": sw["mode"], "values": sw["values"].copy(),
                "results": {n: {k: v.copy() for k, v in r.items()}
                            for n, r in sw["results"].items()}}
            for m, sw in sens.items()}


def test_relative_difference():
    assert ST.relative_difference([1.0, 0.0, np.nan], [1.0, 0.0, np.nan]) == 0.0
    assert ST.relative_difference([2.0], [2.0 * (1 + 1e-6)]) == pytest.approx(1e-6, rel=1e-5)
    assert ST.relative_difference([-1.0], [1.0]) == 2.0
    assert ST.relative_difference([1.0, np.nan], [1.0, 1.0]) == np.inf
    assert ST.relative_difference([1.0], [1.0, 1.0]) == np.inf


def test_sweeps_stored_form_gives_the_sweeps_back_bit_for_bit(sens):
    # 500 s is shorter than option5's moves: a setting that is not computed (NaN row)
    assert np.isnan(sens["cycle"]["results"]["option5"]["cycle_s"][0])
    back = W.sweeps_from_record(_roundtrip(W.sweeps_record(sens)))
    for mode, sw in sens.items():
        assert np.array_equal(back[mode]["values"], sw["values"])
        for name, r in sw["results"].items():
            for key, v in r.items():
                assert np.array_equal(back[mode]["results"][name][key], v, equal_nan=True)


@pytest.mark.slow
def test_timing_sweeps_on_an_executor_give_the_same_numbers(sens, schemes, model):
    with ThreadPoolExecutor(2) as ex:
        other = W.timing_sweeps(schemes, DEFAULT, model, executor=ex, **SWEEP)
    for mode, sw in sens.items():
        for name, r in sw["results"].items():
            for key, v in r.items():
                assert np.array_equal(other[mode]["results"][name][key], v, equal_nan=True)


@pytest.mark.slow
def test_sweeps_spot_check_agrees_and_reports_a_perturbed_value(sens, schemes, model):
    ok = SP.check_timing_sweeps(sens, schemes, DEFAULT, model, hours=1.0, spot=4, seed=3)
    assert ok["agree"] and ok["largest"] <= ST.SPOT_RTOL
    assert ok["subject"].startswith("4 of the 12 stored sweep settings (")
    # every computed setting checked: one perturbed value is found
    n_points = sum(int(np.isfinite(r["cycle_s"]).sum()) for sw in sens.values()
                   for r in sw["results"].values())
    bad = _copy(sens)
    target = bad["cycle"]["results"]["option5"]["b_max_rms"]
    target[1, 3] = target[1, 3] * (1 + 1e-6)
    check = SP.check_timing_sweeps(bad, schemes, DEFAULT, model, hours=1.0, spot=n_points)
    assert not check["agree"] and check["largest"] == pytest.approx(1e-6, rel=1e-5)
    assert "DISAGREES" in spot_check_line(check)


def test_stored_sweeps_refuse_other_inputs(sens, schemes, model, monkeypatch):
    record = {"schemes": [s.name for s in schemes], "errors": DEFAULT.to_dict(), "hours": 1.0,
              "model": {"F": np.asarray(model.F, dtype=float), "lat": float(model.site.lat)},
              "sweeps": W.sweeps_record(sens)}
    monkeypatch.setattr(SP, "load_study", lambda name: (_roundtrip(record), "stored"))
    got, check = SP.stored_timing_sweeps(schemes, DEFAULT, model, hours=1.0, spot=2)
    assert check["agree"]
    assert np.array_equal(got["dwell"]["results"]["option5"]["a_max_rms"],
                          sens["dwell"]["results"]["option5"]["a_max_rms"])
    with pytest.raises(ValueError, match="other schemes, sensor errors"):
        SP.stored_timing_sweeps(schemes, DEFAULT.scaled(2.0), model, hours=1.0)
    with pytest.raises(ValueError, match="make results ONLY=timing_sweeps"):
        SP.stored_timing_sweeps(schemes[::-1], DEFAULT, model, hours=1.0)


@pytest.fixture(scope="module")
def small_mc():
    configs = SIM.book_configs(hours=0.5, imu_rate=20.0)
    configs = {n: configs[n] for n in ("option1", "option2")}
    full = SIM.monte_carlo_indicators(configs, DEFAULT, runs=10, seed=0)
    results = {n: SIM.RunIndicators(c, DEFAULT, "a", 0, None, None, "max",
                                    per_run={m: full[n][m] for m in METRICS})
               for n, c in configs.items()}
    return configs, full, results


def test_a_subset_of_runs_is_the_same_runs_as_in_the_full_monte_carlo(small_mc):
    configs, full, _ = small_mc
    sub = SIM.monte_carlo_indicators(configs, DEFAULT, runs=10, seed=0,
                                     subset={"option2": [7, 3]})
    assert list(sub) == ["option2"] and sub["option2"]["runs"].tolist() == [7, 3]
    for m in METRICS:
        assert np.array_equal(sub["option2"][m], full["option2"][m][[7, 3]])
    with pytest.raises(ValueError, match="run indices in 0..9"):
        SIM.monte_carlo_indicators(configs, DEFAULT, runs=10, seed=0, subset={"option1": [10]})


def test_run_indicators_summarise_as_the_monte_carlo_result(small_mc):
    configs, full, results = small_mc
    mc = run_monte_carlo(configs["option1"], DEFAULT, runs=10, seed=0)
    r = results["option1"]
    assert r.runs == mc.runs == 10 and r.samples == mc.samples
    for m in METRICS:
        assert r.summary(m) == mc.summary(m)
    assert np.array_equal(r.indicators(), mc.indicators("max"))


def test_monte_carlo_spot_check_agrees_and_reports_a_perturbed_run(small_mc):
    configs, full, results = small_mc
    ok = SP.check_monte_carlo(results, configs, DEFAULT, runs=10, seed=0, spot=3)
    assert ok["agree"] and ok["subject"].startswith("3 of the 20 stored runs (runs ")
    for metric in METRICS:  # every run of every option checked by some seed: perturb one
        for name in configs:
            bad = {n: SIM.RunIndicators(r.config, DEFAULT, "a", 0, None, None, "max",
                                        per_run={m: v.copy() for m, v in r.per_run.items()})
                   for n, r in results.items()}
            bad[name].per_run[metric][:, 4] *= 1 + 1e-6       # roll of every run
            checks = [SP.check_monte_carlo(bad, configs, DEFAULT, 10, 0, spot=1, spot_seed=s)
                      for s in range(6)]
            picked = [c for c in checks if f"of {name})" in c["subject"]]
            assert picked and not any(c["agree"] for c in picked)
            assert all(c["agree"] for c in checks if c not in picked)


@pytest.mark.slow
def test_estimates_spot_check_agrees_and_reports_a_perturbed_value(model):
    schemes = [get_scheme("option1"), get_scheme("option2")]
    stats = linear_table6(schemes, DEFAULT, model, hours=1.0)
    kw = dict(linear_runs=20, linear_seed=1, mc_runs=4, mc_seed=0, hours=1.0, imu_rate=20.0)
    est = _roundtrip(X.indicator_estimates(schemes, stats, DEFAULT, **kw))
    args = (schemes, stats, DEFAULT, 1, 0, 1.0, 20.0)
    ok = SP.check_indicator_estimates(est, *args, spot=2)
    assert ok["agree"], ok
    assert "20-run linear sample of" in ok["subject"] and "2 of the 8 stored nonlinear" in ok["subject"]
    for part in ("linear", "nonlinear"):
        bad = json.loads(json.dumps(encode(est)))
        bad = decode(bad)
        if part == "linear":
            for n in bad["estimates"]:
                bad["estimates"][n]["linear"][0][0] *= 1 + 1e-6
        else:
            for n in bad["nonlinear_runs"]:
                bad["nonlinear_runs"][n][:, 0] *= 1 + 1e-6
        check = SP.check_indicator_estimates(bad, *args, spot=2)
        assert not check["agree"] and check["largest"] == pytest.approx(1e-6, rel=1e-3)


def test_spot_check_line():
    ok = ST.compare([([1.0, 2.0], [1.0, 2.0])], "2 of the 9 stored things (a, b)")
    assert spot_check_line(ok) == ("spot check: 2 of the 9 stored things (a, b) recomputed live: "
                                   "largest relative difference < 1e-12 (tolerance 1e-9), agrees")
    bad = ST.compare([([1.0], [1.0 + 3e-6])], "1 of the 9 stored things (a)")
    assert "largest relative difference 3e-6 (tolerance 1e-9)" in spot_check_line(bad)
    assert "DISAGREES" in spot_check_line(bad) and not bad["agree"]
