"""Tests of the envelope evaluation (rinslib.envelope): the sign extremes of case a against
brute-force enumeration of the sign patterns, the responses for every start phase against the
model run from that start, and the envelope's invariance to the worker count."""
from __future__ import annotations

import itertools

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.envelope import extremes, pattern_share, sign_extremes, vary_mask
from rinslib.errormodel import (ErrorModel, noise_indicator_var, noise_levels, parameter_vector,
                                unit_responses)
from rinslib.sensors import SensorErrors
from rinslib.terms import N_TERMS, PARAMS

MODEL = ErrorModel()
P_DEFAULT = parameter_vector(SensorErrors.from_preset("default"))
ARW, VRW = noise_levels(SensorErrors.from_preset("default"))
SMALL = ["gyro_mis_yz", "gyro_mis_zy", "gyro_bias_x", "accel_bias_y", "gyro_sf_z",
         "accel_mis_xz", "gyro_bias_z", "accel_sf_x", "gyro_mis_xy", "accel_bias_x"]


@pytest.fixture(scope="module")
def resp3():
    return unit_responses(get_scheme("option3"), hours=3.0, model=MODEL, keep_states=False)


@pytest.fixture(scope="module")
def resp5():
    return unit_responses(get_scheme("option5"), hours=3.0, model=MODEL, keep_states=False)


@pytest.fixture(scope="module")
def noise3(resp3):
    return noise_indicator_var(MODEL, resp3.times, ARW, VRW)


def _brute(resp, p, terms, vn):
    """Case-a indicator max_t sqrt(x^2 + v) of every sign pattern of ``terms``."""
    idx = [PARAMS.index(t) for t in terms]
    out = []
    for s in itertools.product([-1.0, 1.0], repeat=len(idx)):
        q = p.copy()
        q[idx] *= s
        out.append(np.sqrt((resp.Y @ q) ** 2 + vn).max(axis=0))
    return np.array(out)


def test_worst_and_best_match_brute_force_on_six_terms(resp3, noise3):
    """Six terms varied, the rest at their default signs: the worst pattern is exact, and
    with every varied term enumerated on every output time the best is exact too."""
    terms = SMALL[:6]
    J = _brute(resp3, P_DEFAULT, terms, noise3)
    e = sign_extremes(resp3, P_DEFAULT, terms=terms, noise_var=noise3, coarse=1)
    np.testing.assert_allclose(e["worst"], J.max(axis=0), rtol=1e-12)
    np.testing.assert_allclose(e["best"], J.min(axis=0), rtol=1e-12)
    np.testing.assert_allclose(e["best_lower"], J.min(axis=0), rtol=1e-12)
    # the all-positive default pattern is one of them
    np.testing.assert_allclose(e["default"], J[-1], rtol=1e-12)


def test_best_is_bracketed_when_terms_are_left_out_of_the_enumeration(resp5):
    """Ten terms varied, only five enumerated, a coarse lower bound: the brute-force best
    lies in [best_lower, best], and both reported patterns achieve their values."""
    vn = noise_indicator_var(MODEL, resp5.times, ARW, VRW)
    J = _brute(resp5, P_DEFAULT, SMALL, vn)
    e = sign_extremes(resp5, P_DEFAULT, terms=SMALL, noise_var=vn, best_terms=5, coarse=3)
    true_best = J.min(axis=0)
    assert np.all(e["best_lower"] <= true_best * (1 + 1e-12))
    assert np.all(true_best <= e["best"] * (1 + 1e-12))
    np.testing.assert_allclose(e["worst"], J.max(axis=0), rtol=1e-12)
    for key in ("worst", "best"):
        for i in range(7):
            x = resp5.Y[:, i, :] @ (P_DEFAULT * e[f"{key}_signs"][i])
            np.testing.assert_allclose(np.sqrt(x ** 2 + vn[:, i]).max(), e[key][i], rtol=1e-12)


def test_all_terms_noise_free_worst_is_the_sum_of_magnitudes(resp3):
    """All 24 terms, no noise: worst = max_t sum_k |Y_k p_k|; best <= default <= worst;
    the error bound of the best is a small fraction of it for the catalogued option 3."""
    e = sign_extremes(resp3, P_DEFAULT)
    np.testing.assert_allclose(e["worst"], (np.abs(resp3.Y) @ np.abs(P_DEFAULT)).max(axis=0),
                               rtol=1e-12)
    assert np.all(e["best_lower"] <= e["best"]) and np.all(e["best"] <= e["default"])
    assert np.all(e["default"] <= e["worst"])
    assert np.all((e["best"] - e["best_lower"]) < 0.1 * e["best"])


def test_several_parameter_vectors_at_once_equal_one_at_a_time(resp3, noise3):
    p2 = parameter_vector(SensorErrors.from_preset("calibrated"))
    both = extremes(resp3.Y, np.stack([P_DEFAULT, p2]), noise3)
    one = extremes(resp3.Y, p2, noise3)
    for k in ("default", "worst", "best", "best_lower"):
        np.testing.assert_allclose(both[k][1], one[k], rtol=1e-13)


def test_pattern_share_estimates_the_enumerated_share(resp3, resp5):
    """Over the 2^6 patterns of six terms, the share in which option 5 is below option 3
    (exact by enumeration) is within four standard errors of the sampled estimate; a scheme
    is never strictly below itself."""
    terms = SMALL[:6]
    va = noise_indicator_var(MODEL, resp5.times, ARW, VRW)
    vb = noise_indicator_var(MODEL, resp3.times, ARW, VRW)
    exact = (_brute(resp5, P_DEFAULT, terms, va) < _brute(resp3, P_DEFAULT, terms, vb)).mean(0)
    est = pattern_share(resp5, resp3, P_DEFAULT, ARW, VRW, terms=terms, samples=2000, seed=3)
    tol = 4 * np.sqrt(np.maximum(exact * (1 - exact), 1e-4) / 2000)
    assert np.all(np.abs(est["share"] - exact) <= tol), (est["share"], exact)
    same = pattern_share(resp3, resp3, P_DEFAULT, terms=terms, samples=64)
    assert np.all(same["share"] == 0)


def test_bad_terms_and_settings_are_refused(resp3):
    with pytest.raises(ValueError, match="unknown sensor-error term"):
        vary_mask(["gyro_bias_w"])
    with pytest.raises(ValueError, match="given twice"):
        vary_mask(["gyro_bias_x", 0])
    with pytest.raises(ValueError, match="best_terms"):
        sign_extremes(resp3, P_DEFAULT, best_terms=40)
    with pytest.raises(ValueError, match="arw"):
        sign_extremes(resp3, P_DEFAULT, arw=float("nan"))


# -- responses for every start phase ---------------------------------------------------------
@pytest.mark.slow
def test_every_start_matches_the_step_by_step_reference_from_that_start():
    """Start K: x_K(t) = x_1(t_K + t) - exp(F t) x_1(t_K), the step-by-step reference
    (expm steps of 1 s, Gauss nodes) of the catalogued start; a 61 s dwell makes the 1280 s
    cycle of option 1 a whole number of 10 s output steps and every t_K a whole second."""
    from scipy.linalg import expm

    from rinslib import Turntable
    from rinslib.errormodel import propagate_reference
    from rinslib.errormodel.propagation import unit_responses_all_starts
    from rinslib.turntable import Trajectory

    s, tt = get_scheme("option1"), Turntable(dwell=61.0)
    traj = Trajectory(s, tt)
    assert traj.cycle_time == 1280.0
    starts = [2, 7, 16]
    got = dict(unit_responses_all_starts(s, tt, hours=0.5, model=MODEL, starts=starts))
    t_ref, X = propagate_reference(s, tt, hours=0.5 + traj.cycle_time / 3600, model=MODEL)
    for k in starts:
        r = got[k]
        i0 = int(round(traj.move_start[k - 1]))
        assert t_ref[i0] == traj.move_start[k - 1]
        ref = np.stack([MODEL.H @ (X[i0 + int(round(t))] - expm(MODEL.F * t) @ X[i0])
                        for t in r.times])
        scale = np.abs(ref).max(axis=(0, 2))
        assert np.all(np.abs(r.Y - ref).max(axis=(0, 2)) < 1e-6 * scale), k


def test_every_start_matches_the_model_run_from_that_start():
    """The responses of every start at once equal unit_responses of the scheme started
    there (the time-shifted trajectory), for both axis assignments."""
    from rinslib.errormodel.propagation import unit_responses_all_starts

    s = get_scheme("option3")
    for sch in (s, s.with_inner_axis("x")):
        for k, r in unit_responses_all_starts(sch, hours=3.0, model=MODEL, starts=[1, 5, 16]):
            ref = unit_responses(sch.with_start(k), hours=3.0, model=MODEL, keep_states=False)
            np.testing.assert_allclose(r.Y, ref.Y, rtol=0, atol=1e-9 * np.abs(ref.Y).max())
            assert r.scheme.start == k


def test_bad_starts_are_refused():
    from rinslib.errormodel.propagation import unit_responses_all_starts

    s = get_scheme("option1")
    for bad in ([0], [17], [True], []):
        with pytest.raises(ValueError, match="starts must be integers in 1..16"):
            unit_responses_all_starts(s, hours=1.0, starts=bad)


# -- the envelope ---------------------------------------------------------------------------
SMALL_TIMINGS = (("dwell", 60.0), ("cycle", 4480.0))


def _catalogue_families(names=("option1", "option5")):
    return {o: [("catalogue", 1.0, get_scheme(o))] for o in names}


@pytest.fixture(scope="module")
def small_env():
    from concurrent.futures import ThreadPoolExecutor

    from rinslib.envelope import evaluate_envelope

    with ThreadPoolExecutor(max_workers=2) as ex:
        return evaluate_envelope(options=("option1", "option5"),
                                 families=_catalogue_families(), timings=SMALL_TIMINGS,
                                 executor=ex, hours=1.0)


@pytest.mark.slow
def test_envelope_values_are_the_models_at_each_start(small_env):
    """One configuration recomputed directly: unit_responses of the started scheme on the
    equal-cycle turntable, the sign extremes, the case-b statistic; and start 1 equals the
    existing timing sweep (studies.sweep: a_max_rms, b_max_rms)."""
    from rinslib.envelope import timing_turntable
    from rinslib.errormodel import statistics
    from rinslib.studies import sweep

    env = small_env
    s = get_scheme("option1")
    tt = timing_turntable(s, "cycle", 4480.0)
    cfg = env.configs["option1"]
    for k in (1, 7):
        row = cfg.index(("catalogue", "option1", k))
        for q, preset in enumerate(env.presets):
            p = parameter_vector(SensorErrors.from_preset(preset))
            arw, vrw = noise_levels(SensorErrors.from_preset(preset))
            r = unit_responses(s.with_start(k), tt, hours=1.0, model=MODEL, keep_states=False)
            vn = noise_indicator_var(MODEL, r.times, arw, vrw)
            e = sign_extremes(r, p, noise_var=vn, best_terms=8, coarse=6)
            b = np.sqrt(statistics(r, np.zeros(N_TERMS), arw, vrw, "b", sigma=np.abs(p)).var)
            got = env.values["option1"][row, q, 1]                      # (4, 7)
            np.testing.assert_allclose(got[1], e["worst"], rtol=1e-4)
            np.testing.assert_allclose(got[3], b.max(axis=0), rtol=1e-4)
            assert np.all(got[2] <= got[0] * (1 + 1e-12)) and np.all(got[0] <= got[1])
            if k == 1:
                sw = sweep(s, [tt], SensorErrors.from_preset(preset), hours=1.0, model=MODEL)
                np.testing.assert_allclose(got[0], sw["a_max_rms"][0], rtol=1e-9)
                np.testing.assert_allclose(got[3], sw["b_max_rms"][0], rtol=1e-9)


@pytest.mark.slow
def test_envelope_is_the_same_for_any_worker_count(small_env):
    from concurrent.futures import ThreadPoolExecutor

    from rinslib.envelope import evaluate_envelope

    kw = dict(options=("option1", "option3"), timings=SMALL_TIMINGS, hours=0.25,
              families=_catalogue_families(("option1", "option3")))
    with ThreadPoolExecutor(max_workers=1) as ex:
        env1 = evaluate_envelope(executor=ex, **kw)
    with ThreadPoolExecutor(max_workers=3) as ex:
        env3 = evaluate_envelope(executor=ex, **kw)
    for o in env1.options:
        assert np.array_equal(env3.values[o], env1.values[o], equal_nan=True)
        assert np.array_equal(env3.best_signs[o], env1.best_signs[o])
    assert small_env.n_configs == (16 + 64) * 2 * 2 * 4


@pytest.mark.slow
def test_envelope_through_a_dask_executor():
    """A dask.distributed client's executor (worker processes, tasks pickled): identical."""
    distributed = pytest.importorskip("distributed")
    from rinslib.envelope import evaluate_envelope

    fams = _catalogue_families(("option1",))
    kw = dict(options=("option1",), families=fams, timings=(("dwell", 60.0),),
              presets=("calibrated",), hours=0.5)
    ref = evaluate_envelope(**kw)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        got = evaluate_envelope(executor=client.get_executor(), **kw)
    assert np.array_equal(got.values["option1"], ref.values["option1"])


def test_summary_and_shares_by_brute_force():
    """Shares of the sub-claims against enumeration of every tuple of configurations
    (one per option) with their weights, on random indicator values."""
    from rinslib.envelope import setting_probability

    rng = np.random.default_rng(5)
    xs = [rng.lognormal(size=(n, 7)) for n in (4, 3, 5)]
    ws = [rng.random(n) for n in (4, 3, 5)]
    ws = [w / w.sum() for w in ws]
    x5 = rng.lognormal(size=(6, 7)) * 0.15
    w5 = np.full(6, 1 / 6)
    brute = 0.0
    for a in range(6):
        for b in range(4):
            for c in range(3):
                for d in range(5):
                    ok = all(np.all(x5[a] < x[i]) for x, i in zip(xs, (b, c, d)))
                    brute += w5[a] * ws[0][b] * ws[1][c] * ws[2][d] * ok
    got = setting_probability(x5, w5, list(zip(xs, ws)), range(7))
    assert got == pytest.approx(brute, abs=1e-12) and 0 < got < 1
    pair = setting_probability(x5, w5, [(xs[0], ws[0])], (1, 2, 6), 0.7)
    brute = sum(w5[a] * ws[0][b] * np.all(x5[a, [1, 2, 6]] < 0.7 * xs[0][b, [1, 2, 6]])
                for a in range(6) for b in range(4))
    assert pair == pytest.approx(brute, abs=1e-12)


@pytest.mark.slow
def test_claim_shares_and_summary_of_an_envelope(small_env):
    from rinslib.envelope import claim_shares

    sh = claim_shares(small_env)
    assert set(sh) == {"pv_60_below_option1"}          # options 2 and 4 are not in it
    grid = sh["pv_60_below_option1"]["by_setting"]
    assert grid.shape == (2, 2, 4) and np.all((grid >= 0) & (grid <= 1))
    sm = small_env.summary()["option5"]
    v = small_env.values["option5"]
    assert np.array_equal(sm["min"], v.min(axis=0)) and np.array_equal(sm["max"], v.max(axis=0))
    assert np.all((sm["min"] <= sm["median"]) & (sm["median"] <= sm["max"]))


# -- nonlinear spot checks ------------------------------------------------------------------
def test_spot_check_of_a_short_case():
    """The worst case-a point of option 1 (0.5 h) in the nonlinear simulation (3 runs,
    20 Hz): the run-mean path within the cross-validation tolerance of the linear model
    (beyond three standard errors of the noise), whose indicator is the envelope's value;
    the signed errors carry the pattern."""
    pytest.importorskip("rinslib.montecarlo")
    from rinslib.envelope import evaluate_envelope
    from rinslib.envelope.spot import TOLERANCE, envelope_extremes, signed_errors, spot_check

    env = evaluate_envelope(options=("option1",), families=_catalogue_families(("option1",)),
                            timings=(("dwell", 60.0),), presets=("default",), hours=0.5)
    points = envelope_extremes(env)
    assert [p["which"] for p in points] == ["best", "worst"]
    worst = points[1]
    assert worst["case"] == "a-worst" and worst["value"] == np.nanmax(env.values["option1"][..., 0])
    e = signed_errors(worst["preset"], worst["signs"])
    np.testing.assert_array_equal(parameter_vector(e), P_DEFAULT * worst["signs"])
    r = spot_check(env, worst, runs=3, hours=0.5, imu_rate=20.0)
    assert r["confirmed"] and np.all(r["rel_beyond_noise"] < TOLERANCE), r["rel_beyond_noise"]
    assert r["linear"][0] == pytest.approx(worst["value"], rel=0.01)
    with pytest.raises(ValueError, match="signs"):
        signed_errors("default", np.zeros(N_TERMS))


# -- the laboratory terms in the studies ----------------------------------------------------
def test_sweep_and_analyse_include_the_laboratory_terms():
    """With the 'lab' preset (Gauss-Markov biases, turn-on spread) the timing sweep's
    indicators equal analyse()'s exact statistics (the sweep interpolates the white noise
    only) and differ from those of the same errors without the laboratory terms."""
    import dataclasses

    from rinslib.sensors import SensorErrors
    from rinslib.studies import analyse, sweep
    from rinslib.turntable import Turntable

    s = get_scheme("option1")
    lab = SensorErrors.from_preset("lab")
    plain = dataclasses.replace(lab, gyro_gm_sigma=0.0, gyro_gm_tau=0.0, accel_gm_sigma=0.0,
                                accel_gm_tau=0.0, gyro_bias_repeat=0.0, accel_bias_repeat=0.0)
    w = sweep(s, [Turntable()], lab, hours=1.0, model=MODEL)
    a = analyse(s, lab, hours=1.0, model=MODEL)["expected"]["max_rms"]
    b = analyse(s, lab, hours=1.0, case="b", model=MODEL)["expected"]["max_rms"]
    np.testing.assert_allclose(w["a_max_rms"][0], a, rtol=1e-4)
    np.testing.assert_allclose(w["b_max_rms"][0], b, rtol=1e-4)
    w0 = sweep(s, [Turntable()], plain, hours=1.0, model=MODEL)
    assert np.all(w["b_max_rms"][0] > w0["b_max_rms"][0])


# -- the stored results ---------------------------------------------------------------------
def test_stale_names_what_changed_in_a_records_catalogue():
    """``catalogue_differences`` lists each option whose sequence, axis assignment or status differs from the
    current catalogue (whether the stored files are fresh: tests/test_freshness.py)."""
    from rinslib.catalogue import OPTIONS, get_scheme
    from rinslib.envelope.results import catalogue_differences

    now = {o: {"sequence": get_scheme(o).sequence, "inner_axis": get_scheme(o).inner_axis,
               "status": get_scheme(o).status} for o in OPTIONS}
    assert catalogue_differences({"catalogue": now}) == []
    changed = {"catalogue": {**now, "option3": {**now["option3"], "inner_axis": "z"}}}
    assert catalogue_differences(changed) == ["option3: inner_axis changed"]
    assert catalogue_differences({}) == ["the record names no catalogue"]


# -- the command line -----------------------------------------------------------------------
def test_envelope_command_json_and_bad_input(capsys):
    """``envelope --json``: one row per preset x timing x case with min <= median <= max in
    display units; bad input: one line naming the option, exit 2."""
    import json

    from rinslib.cli import main

    code = main(["envelope", "--option", "option1", "--timing", "cycle", "--preset",
                 "calibrated", "--hours", "0.5", "--quiet", "--json"])
    rec = json.loads(capsys.readouterr().out)
    assert code == 0 and rec["option"] == "option1" and rec["configs"] == 16 * 3 * 4
    assert len(rec["rows"]) == 3 * 4
    for row in rec["rows"]:
        assert all(row["min"][k] <= row["median"][k] <= row["max"][k] for k in row["min"])
    for argv, word in ((["--option", "option9"], "--option"), (["--option", "option1",
                                                               "--sample", "0"], "--sample"),
                       (["--option", "option1", "--preset", "lab"], "--preset")):
        code = main(["envelope", *argv, "--quiet"])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1 and word in err[0], err


def test_family_labels_say_recovered_only_for_option_1():
    """Options 2-5 are reconstructions: no family of theirs is labelled as recovered."""
    from rinslib.envelope.evaluate import option_members

    for option in ("option1", "option2", "option3", "option4", "option5"):
        members = option_members(option, sample=1)
        labels = {label for label, _, _ in members}
        assert all(s.status == ("recovered" if option == "option1" else "reconstructed")
                   for _, _, s in members), option
        assert all(lab.startswith("recovered-") == (option == "option1") for lab in labels), labels
        assert sum(w for _, w, _ in members) == pytest.approx(1.0)
