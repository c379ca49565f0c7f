"""The emulated laboratory experiment: exact sampling of runs, the rankings (null hypothesis,
determinism), the runner and the commands."""
from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.errormodel import ErrorModel, unit_responses
from rinslib.errormodel import markov_indicator_var, repeat_sigma
from rinslib.experiment import (Sampler, initial_response, linear_counterpart, rank_maxima,
                                rankings, run_alignment_map, run_experiment, run_model,
                                run_statistics)
from rinslib.sensors import lab_turntable
from rinslib.experiment import sampling
from rinslib.sensors import SensorErrors
from rinslib.units import INDICATOR_NAMES
from rinslib.terms import N_TERMS

HOURS = 2.0  # short runs keep the file fast; the physics does not need 24 h


@pytest.fixture(scope="module")
def option5():
    s = get_scheme("option5")
    return s, unit_responses(s, hours=HOURS)


def test_alignment_map_puts_the_east_gyro_bias_into_the_heading():
    """The run model's alignment (the filter's linear map): an east gyro bias alone gives a
    heading error eps_E / (w_ie cos L) within 1 %, an east accelerometer bias a roll error
    -nabla_E / g; the white-noise part shrinks with a longer alignment."""
    s, model = get_scheme("option1"), ErrorModel()
    m = run_alignment_map(s, "lab", 15.0, model=model)
    p = np.zeros(N_TERMS)
    p[0] = 1e-8                                        # x gyro = east at the first stop
    assert m.error(p)[2] == pytest.approx(1e-8 / model.omega_ie_n[1], rel=0.01)
    p = np.zeros(N_TERMS)
    p[12] = 1e-4
    assert m.error(p)[0] == pytest.approx(-1e-4 / model.gravity, rel=0.01)
    m30 = run_alignment_map(s, "lab", 30.0, model=model)
    assert m30.noise_cov[2, 2] < 0.75 * m.noise_cov[2, 2]


def test_initial_response_is_the_free_motion_of_the_error_model(option5):
    """An initial yaw error: the output at t = 0 is that error, and the state follows
    x_dot = F x (finite differences of the response)."""
    _, resp = option5
    model = resp.model
    t = np.array([0.0, 1000.0, 1000.5, 1001.0])
    R = initial_response(model, t)
    assert np.allclose(R[0, 4:7], np.eye(3)) and np.allclose(R[0, :4], 0)
    x = np.linalg.solve(model.H, R[:, :, 2].T).T       # states per unit yaw error
    deriv = (x[3] - x[1]) / 1.0
    assert np.allclose(deriv, model.F @ x[2], rtol=1e-6, atol=1e-14)


def test_sampled_runs_have_the_exact_mean_and_variance():
    """The exact recursion against the closed form: turn-on biases, a non-bias turn-on
    term, the alignment, the white noise and the lab turntable's encoder error; mean and
    variance within sampling error."""
    s = get_scheme("option5")
    resp = unit_responses(s, lab_turntable(), hours=HOURS)
    spread = repeat_sigma(SensorErrors.from_preset("lab"))
    spread[5] = 3e-6                                   # a z gyro scale-factor spread
    rm = run_model(SensorErrors.from_preset("lab").replace(gyro_gm_sigma=0.0,
                                                           accel_gm_sigma=0.0),
                   s, 15.0, lab_turntable(), spread=spread)
    n = 1500
    mx, paths = Sampler(resp, rm).run(1, [(i, 0) for i in range(n)], keep_paths=True)
    assert np.array_equal(mx, np.abs(paths).max(axis=1))
    st = run_statistics(resp, rm)
    for k in (1, 200, len(resp.times) - 1):
        sd = np.sqrt(st["var"][k])
        z = (paths[:, k].mean(axis=0) - st["mean"][k]) / (sd / np.sqrt(n))
        assert np.all(np.abs(z) < 4.5), (k, z)
        ratio = paths[:, k].var(axis=0) / st["var"][k]
        assert np.all(np.abs(ratio - 1) < 5 * np.sqrt(2 / n)), (k, ratio)


def test_sampled_gauss_markov_has_the_exact_variance(option5):
    """The bias instability alone (no alignment): the sampled variance against the exact
    covariance of the Gauss-Markov states appended to the error model."""
    s, resp = option5
    lab = SensorErrors.from_preset("lab")
    gm = SensorErrors(gyro_gm_sigma=lab.gyro_gm_sigma, gyro_gm_tau=lab.gyro_gm_tau,
                      accel_gm_sigma=lab.accel_gm_sigma, accel_gm_tau=300.0)
    n = 1500
    paths = Sampler(resp, run_model(gm, s, None)).run(3, [(i,) for i in range(n)],
                                                      keep_paths=True)[1]
    exact = markov_indicator_var(resp, gm)
    for k in (30, 200, len(resp.times) - 1):
        ratio = paths[:, k].var(axis=0) / exact[k]
        assert np.all(np.abs(ratio - 1) < 5 * np.sqrt(2 / n)), (k, ratio)


def test_gauss_markov_start_enters_the_alignment(option5):
    """The bias instability adds variance, and its start value is stationary: the
    Gauss-Markov part alone at t = 0 of the gyro channel enters only via the alignment."""
    s, resp = option5
    lab = SensorErrors.from_preset("lab")
    base = lab.replace(gyro_gm_sigma=0.0, accel_gm_sigma=0.0, gyro_bias_repeat=0.0,
                       accel_bias_repeat=0.0)
    ids = [(i, 0) for i in range(600)]
    v0 = Sampler(resp, run_model(base, s, 15.0)).run(2, ids, keep_paths=True)[1].var(axis=0)
    gm = base.replace(gyro_gm_sigma=lab.gyro_gm_sigma, gyro_gm_tau=lab.gyro_gm_tau)
    v1 = Sampler(resp, run_model(gm, s, 15.0)).run(2, ids, keep_paths=True)[1].var(axis=0)
    yaw = INDICATOR_NAMES.index("yaw_arcsec")
    # at t = 0 the yaw error is the alignment's: the Gauss-Markov start shifts the heading
    # by g_E / (w_ie cos L), sigma 0.003 deg/h -> about 50 arcsec
    wn = resp.model.omega_ie_n[1]
    extra = v1[0, yaw] - v0[0, yaw]
    assert extra == pytest.approx((lab.gyro_gm_sigma / wn) ** 2, rel=0.2)
    assert np.all(v1[-1] > v0[-1])


def test_null_hypothesis_probabilities_are_one_fifth():
    """The same scheme five times: every option is lowest with probability 1/5 in every
    indicator, and in all four claim indicators with equal probability, within sampling
    error (exchangeability)."""
    n = 600
    r = rankings("lab", experiments=n, seed=11, variants=("null",), hours=HOURS)
    p = r.lowest["null"]
    se = np.sqrt(0.2 * 0.8 / n)
    assert p.shape == (7, 5) and np.allclose(p.sum(axis=1), 1.0)
    assert np.all(np.abs(p - 0.2) < 4.5 * se), p
    j = r.joint["null"]
    assert np.all(np.abs(j - j.mean()) < 4.5 * np.sqrt(j.mean() * (1 - j.mean()) / n) + 1e-12)
    assert r.claim["null"] == pytest.approx(j[4])


@pytest.mark.slow
def test_rankings_are_deterministic_whatever_the_workers_and_blocks(monkeypatch):
    kw = dict(experiments=40, seed=5, hours=1.0)
    a = rankings("lab", **kw, executor=ThreadPoolExecutor(max_workers=1))
    b = rankings("lab", **kw, executor=ThreadPoolExecutor(max_workers=2))
    monkeypatch.setattr(sampling, "BLOCK_EXPERIMENTS", 7)
    c = rankings("lab", **kw)
    for v in ("reconstructed", "null"):
        assert np.array_equal(a.maxima[v], b.maxima[v])
        assert np.array_equal(a.maxima[v], c.maxima[v])
    d = rankings("lab", **dict(kw, seed=6))
    assert not np.array_equal(a.maxima["null"], d.maxima["null"])


@pytest.mark.slow
def test_candidate_rankings_reproduce_the_rankings_for_the_catalogue_scheme():
    """A candidate in Option 5's place shares the other slots' runs: the catalogue's own
    Option 5 as a candidate gives exactly the rankings' numbers; another candidate differs."""
    from rinslib.experiment import candidate_rankings

    kw = dict(experiments=60, seed=8, hours=1.0)
    r = rankings("lab", variants=("reconstructed",), **kw)
    c = candidate_rankings([get_scheme("option5"), get_scheme("option3")], "lab", **kw)
    assert c["joint"][0] == r.joint["reconstructed"][4]
    assert np.array_equal(c["lowest"][0], r.lowest["reconstructed"][:, 4])
    assert c["others"] == ["option1", "option2", "option3", "option4"]
    assert not np.array_equal(c["lowest"][1], c["lowest"][0])


def test_ties_share_the_credit():
    """A perfect IMU run five times: every run is identical, each option gets 1/5."""
    r = rankings("perfect", experiments=3, seed=0, variants=("null",), hours=0.5)
    assert np.allclose(r.lowest["null"], 0.2) and np.allclose(r.joint["null"], 0.2)
    m = np.zeros((1, 5, 7))
    m[0, 2] = -1.0
    out = rank_maxima(m)
    assert np.allclose(out["lowest"][:, 2], 1.0) and out["joint"][2] == 1.0


def test_rankings_refuse_bad_input():
    for kw, word in ((dict(experiments=0), "experiments"), (dict(experiments=-3), "experiments"),
                     (dict(seed=-1), "seed"), (dict(hours=float("nan")), "hours"),
                     (dict(align_minutes=0.0), "alignment"),
                     (dict(variants=("other",)), "variants")):
        with pytest.raises(ValueError, match=word):
            rankings("lab", **kw)


def test_runner_agrees_with_the_linear_model():
    """Alignment then navigation in the nonlinear simulation against the linear model: the
    alignment error is the filter's linear map of the run's realised errors (turn-on biases
    drawn from the key), and the navigation from it is the linear model with that initial
    attitude error, within 2 % of the error envelope (noise and bias instability off; the
    lab turntable's encoder error on)."""
    lab = SensorErrors.from_preset("lab")
    quiet = lab.replace(arw=0.0, vrw=0.0, gyro_gm_sigma=0.0, accel_gm_sigma=0.0)
    s = get_scheme("option4")
    res = run_experiment(s, quiet, align_minutes=15.0, hours=1.5, runs=2, seed=4,
                         turntable=lab_turntable())
    from rinslib.errormodel import parameter_vector
    m = run_alignment_map(s, quiet, 15.0)
    for al, e in zip(res.alignments, res.run_errors):
        assert not e.has_repeat and not np.allclose(e.gyro_bias, lab.gyro_bias)
        pred = m.error(parameter_vector(e))
        assert np.allclose(al.attitude_error, pred, rtol=0.01, atol=0.05 * 4.85e-6)
    assert not np.allclose(res.alignment_errors[0], res.alignment_errors[1])
    nl = res.navigation.outputs
    lin = linear_counterpart(res)
    env = np.abs(nl).max(axis=1)
    assert np.all(np.abs(lin - nl).max(axis=1) < 0.02 * env)
    again = run_experiment(s, quiet, align_minutes=15.0, hours=1.5, runs=2, seed=4,
                           turntable=lab_turntable(), executor=ThreadPoolExecutor(max_workers=1))
    assert np.array_equal(again.navigation.outputs, nl)


def test_runner_refuses_bad_input():
    s = get_scheme("option1")
    for kw, word in ((dict(align_minutes=0.0), "alignment"),
                     (dict(align_minutes=float("nan")), "alignment"),
                     (dict(align_minutes=120.0, hours=1.0), "longer than the run"),
                     (dict(runs=0), "runs"), (dict(seed=-2), "seed")):
        with pytest.raises(ValueError, match=word):
            run_experiment(s, "lab", **kw)


# -- commands ------------------------------------------------------------------------------------
def _registered(name):
    from rinslib.cli import COMMANDS

    return name in COMMANDS


needs_rankings = pytest.mark.skipif(not _registered("rankings"),
                                    reason="the rankings command is not in the command table")


def _main(argv, capsys):
    from rinslib.cli import main

    rc = main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


@needs_rankings
def test_rankings_command_json_is_clean_and_complete(capsys, tmp_path):
    import json

    out_file = tmp_path / "r.json"
    rc, out, err = _main(["rankings", "--experiments", "20", "--hours", "1", "--seed", "3",
                          "--json", "--out", str(out_file)], capsys)
    assert rc == 0 and err == ""
    rec = json.loads(out)
    assert rec == json.loads(out_file.read_text())
    assert rec["experiments"] == 20 and rec["settings"]["errors"] == "lab"
    for v in ("reconstructed", "null"):
        low = rec[v]["lowest"]
        assert set(low) == set(INDICATOR_NAMES)
        assert all(abs(sum(row.values()) - 1) < 1e-9 for row in low.values())
        assert 0 <= rec[v]["claim"] <= 1
    assert rec["null"]["schemes"] == ["option1"] * 5


@needs_rankings
@pytest.mark.parametrize("argv, option", [
    (["--experiments", "0"], "--experiments"), (["--experiments", "-5"], "--experiments"),
    (["--align-min", "0"], "--align-min"), (["--align-min", "nan"], "--align-min"),
    (["--hours", "0.1"], "--align-min"), (["--hours", "nan"], "--hours"),
    (["--seed", "-1"], "--seed"), (["--null-scheme", "nope"], "--null-scheme"),
    (["--preset", "nope"], "--preset"), (["--experiments", "10000000"], "--experiments")])
def test_rankings_command_refuses_bad_input_in_one_line(argv, option, capsys):
    rc, out, err = _main(["rankings"] + argv, capsys)
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("error: ") and option in err


needs_experiment = pytest.mark.skipif(not _registered("experiment"),
                                      reason="the experiment command is not in the command table")


@needs_experiment
def test_experiment_command_has_the_simulate_shape_plus_alignment(capsys):
    import json

    rc, out, err = _main(["experiment", "--scheme", "option1", "--hours", "0.5", "--seed",
                          "2", "--json"], capsys)
    assert rc == 0 and err == ""
    rec = json.loads(out)
    assert {"scheme", "hours", "runs", "metric", "samples_per_s", "errors",
            "alignment"} <= set(rec)
    assert set(rec["errors"]) == set(INDICATOR_NAMES) and rec["runs"] == 1
    al = rec["alignment"]
    assert al["minutes"] == 15.0 and len(al["runs"]) == 1
    # the navigation starts from the alignment's attitude: max |yaw| >= |yaw after alignment|
    assert rec["errors"]["yaw_arcsec"]["mean"] >= abs(al["yaw_arcsec"]["mean"]) - 1e-6


@needs_experiment
@pytest.mark.parametrize("argv, option", [
    (["--align-min", "0"], "--align-min"), (["--align-min", "-3"], "--align-min"),
    (["--align-min", "nan"], "--align-min"), (["--hours", "0.2"], "--align-min"),
    (["--hours", "nan"], "--hours"), (["--runs", "0"], "--runs"), (["--runs", "-1"], "--runs"),
    (["--seed", "-4"], "--seed"), (["--metric", "mean"], "--metric"),
    (["--runs", "100000"], "--runs")])
def test_experiment_command_refuses_bad_input_in_one_line(argv, option, capsys):
    rc, out, err = _main(["experiment", "--scheme", "option1"] + argv, capsys)
    assert rc == 2 and out == ""
    assert err.count("\n") == 1 and err.startswith("error: ") and option in err


def test_claim7_verdict_compares_with_the_null_hypothesis():
    """The verdict says the data cannot be checked and places the emulated chance against
    the null of the same dwell, pooled over its five slots (two-proportion z-test)."""
    from rinslib.experiment import Rankings
    from rinslib.report.experiment import claim7_verdict

    def fake(p5, p0, n=2000):
        j = np.array([0.05, 0.05, 0.05, 0.05, p5])
        return Rankings(n, 0, {}, {}, {"reconstructed": j, "null": np.full(5, p0)}, {}, {})

    text = claim7_verdict({60.0: fake(0.0, 0.04)})
    assert "cannot be checked" in text and "less often than under the null" in text
    assert "as often as under the null" in claim7_verdict({60.0: fake(0.045, 0.04)})
    both = claim7_verdict({60.0: fake(0.08, 0.04), 10.0: fake(0.04, 0.04)})
    assert "more often than under the null" in both and "10 s: 4.0 %" in both
