"""Tests of the studies built on the models (rinslib.studies): the linear model against the
nonlinear simulation, the cycle residuals that explain a scheme's errors, the timing sweeps
and rankings, the one-call analysis, the budgets and the noise-free breakdown by error source,
and the studies of the chapters (catalogue, residuals, velocity, simulation, design, census).
The report's tables of these results are tested for their presentation in test_report*.py."""
from __future__ import annotations

import numpy as np
import pytest

from rinslib import Turntable, get_scheme
from rinslib.errormodel import (ErrorModel, noise_levels, parameter_vector, statistics,
                                table6_expected, unit_forcing, unit_responses)
from rinslib.montecarlo import SimConfig, simulate_run
from rinslib.sensors import SensorErrors
from rinslib.studies import (ERROR_GROUPS, analyse, cross_validate, cycle_residuals,
                             equal_cycle_turntable, error_source_breakdown, ranking,
                             sensitivity, sweep)
from rinslib.turntable import Trajectory
from rinslib.units import INDICATOR_NAMES as INDICATORS
from rinslib.terms import N_TERMS, PARAMS

DEFAULT = SensorErrors.from_preset("default")
PERFECT = SensorErrors.from_preset("perfect")


@pytest.fixture(scope="module")
def model():
    return ErrorModel()


# -- cross-validation with the nonlinear simulation ----------------------------------------
@pytest.mark.parametrize("name", ["option1", "option2", "option3", "option4", "option5"])
def test_cross_validation_with_nonlinear_simulation(name):
    """Same constant errors, noise off, reduced size (1.5 h, 20 Hz): the linear model stays
    within 2 % of the nonlinear simulation's error envelope for every indicator. This is
    also the check of the model's signs (a sign slip in a C_b^n block would fail it)."""
    pytest.importorskip("rinslib.montecarlo")
    x = cross_validate(get_scheme(name), DEFAULT, hours=1.5, imu_rate=20.0)
    assert np.all(x["envelope"] > 0)
    assert np.all(x["rel"] < 0.02), dict(zip(INDICATORS, np.round(x["rel"], 4)))


# -- why a scheme wins, sensitivity helpers ---------------------------------------------------
def test_cycle_residuals_against_fine_quadrature(model):
    """Cycle means of the forcing and of its integral against a fine trapezoid rule."""
    s = get_scheme("option2")
    tt = Turntable.from_degrees(10, 10, 5)
    c = cycle_residuals(s, tt, model)
    T = c["period"]
    t = np.linspace(0.0, T, 200_001)
    U = unit_forcing(Trajectory(s, tt), model, t)
    mean_u = np.trapezoid(U, t, axis=0) / T
    mean_r = np.trapezoid((T - t)[:, None, None] * U, t, axis=0) / T
    assert np.allclose(c["mean_forcing"], mean_u, atol=1e-6 * np.abs(mean_u).max() + 1e-12)
    assert np.allclose(c["mean_residual"], mean_r, atol=1e-6 * np.abs(mean_r).max())
    # a closed, cancelling scheme: the bias forcing averages to zero over the cycle
    assert np.abs(c["mean_forcing"][:, [0, 1, 2, 12, 13, 14]]).max() < 1e-12


def test_cycle_mean_residual_acts_as_initial_error():
    """Long after the start, the response to the modulated forcing equals (up to the periodic
    part) the response to an initial error -r_mean: checked for the dominant installation
    term, every indicator, one-cycle running means."""
    m = ErrorModel()
    s = get_scheme("option1")
    tt = Turntable.from_degrees(10, 10, 10)
    k = PARAMS.index("gyro_mis_yz")
    c = cycle_residuals(s, tt, m)
    r_mean = c["mean_residual"][:3, k]
    step = 8.0                                  # the 464 s cycle is 58 steps
    t = np.arange(0.0, 6 * 3600.0, step)
    Y = unit_responses(s, tt, times=t, model=m).Y[:, :, k]
    # free response to phi(0) = -r_mean, x(t) = V exp(lam t) V^-1 x0
    lam, V, Vinv = m.modal
    x0 = np.zeros(7)
    x0[:3] = -r_mean
    free = ((m.H @ V) @ (np.exp(np.outer(t, lam)) * (Vinv @ x0)).T).real.T
    # one-cycle running means remove the periodic part (measured agreement: < 0.7 %)
    w = int(round(c["period"] / step))
    for i in range(7):
        ym = np.convolve(Y[:, i], np.ones(w) / w, mode="valid")
        fm = np.convolve(free[:, i], np.ones(w) / w, mode="valid")
        assert np.abs(ym - fm).max() < 0.02 * np.abs(fm).max(), INDICATORS[i]


def test_equal_cycle_and_sensitivity(model):
    s1, s5 = get_scheme("option1"), get_scheme("option5")
    assert equal_cycle_turntable(s5, 100.0) is None          # moves alone take longer
    tt = equal_cycle_turntable(s5, 2000.0)
    assert abs(Trajectory(s5, tt).cycle_time - 2000.0) < 1e-9
    sens = sensitivity([s1, s5], [100.0, 2000.0], "cycle", DEFAULT, hours=1.0, model=model)
    assert np.isnan(sens["results"]["option5"]["a_max_rms"][0]).all()
    assert abs(sens["results"]["option1"]["cycle_s"][1] - 2000.0) < 1e-9
    rk = ranking(sens)
    assert not rk["candidate_best_all"][0]                  # infeasible setting never wins
    assert rk["reduction_ref"].shape == (2, 7)
    with pytest.raises(ValueError):
        sensitivity([s1], [10.0], "speed")


def test_analyse_matches_statistics(model):
    """The one-call analysis is the model's statistics for both Monte Carlo cases."""
    s = get_scheme("option2")
    p = parameter_vector(DEFAULT)
    arw, vrw = noise_levels(DEFAULT)
    ra = analyse(s, DEFAULT, hours=1.0, case="a", model=model)
    st = statistics(ra["responses"], p, arw, vrw, "a")
    assert np.array_equal(ra["stats"].mean, st.mean) and np.array_equal(ra["stats"].var, st.var)
    rb = analyse(s, DEFAULT, hours=1.0, case="b", model=model, responses=ra["responses"])
    stb = statistics(ra["responses"], np.zeros(N_TERMS), arw, vrw, "b", sigma=np.abs(p))
    assert np.array_equal(rb["expected"]["max_rms"], table6_expected(stb)["max_rms"])
    with pytest.raises(ValueError, match="case"):
        analyse(s, DEFAULT, hours=1.0, case="c", model=model)


def test_sweep_noise_free_indicator_is_the_mean_path(model):
    """a_max_mean of a sweep is max_t |Y p| of the unit responses; None settings are NaN."""
    s = get_scheme("option1")
    tt = Turntable.from_degrees(10, 10, 20)
    sw = sweep(s, [tt, None], DEFAULT, hours=1.0, model=model)
    resp = unit_responses(s, tt, 1.0, model=model)
    assert np.allclose(sw["a_max_mean"][0], np.abs(resp.response(parameter_vector(DEFAULT))).max(axis=0))
    assert np.isnan(sw["a_max_rms"][1]).all() and np.isnan(sw["cycle_s"][1])


def test_error_source_breakdown():
    cfg = SimConfig(get_scheme("option1"), hours=0.5, imu_rate=20)
    b = error_source_breakdown(cfg, DEFAULT)
    assert set(b) == set(ERROR_GROUPS)
    perfect = simulate_run(cfg, PERFECT)
    # equal scale factors keep f vertical: only the algorithm error of the perfect IMU remains
    assert abs(b["accel scale factor"] - np.hypot(perfect[:, 0], perfect[:, 1]).max()) < 1e-4
    assert all(v > 0 for k, v in b.items() if k != "accel scale factor")


def test_studies_take_scheme_objects_only():
    for call in (lambda: analyse("option1", DEFAULT, hours=1.0),
                 lambda: cycle_residuals("option1"),
                 lambda: equal_cycle_turntable("option5", 2000.0),
                 lambda: sweep("option1", [None], DEFAULT, hours=1.0),
                 lambda: sensitivity(["option1"], [10.0], "dwell", DEFAULT, hours=1.0)):
        with pytest.raises(TypeError, match="resolve_scheme"):
            call()


# -- linear model, budgets, sweep verdicts ------------------------------------------------------
def test_linear_table6_and_the_error_model_summary(model):
    from rinslib.studies.linear import error_model_summary, linear_table6

    s = get_scheme("option2")
    stats = linear_table6([s], DEFAULT, model, hours=1.0)
    assert list(stats) == [("option2", "a"), ("option2", "b")]
    # case b draws the constant errors with zero mean: its noise-free mean path is zero
    assert np.abs(stats["option2", "b"]["stats"].mean).max() == 0.0
    assert np.abs(stats["option2", "a"]["stats"].mean).max() > 0.0
    m = error_model_summary(model)
    assert m["F"].shape == (len(m["states"]),) * 2
    schuler = 2 / (1 / m["periods"][0] + 1 / m["periods"][1])
    assert abs(schuler / 60 - 84.4) < 0.5                         # the Schuler period, min


def test_budget_shares_and_mean_tilts_are_linear_in_the_errors(model):
    from rinslib.studies import budgets, linear_table6
    from rinslib.studies.budget import EARTH_RADIUS_M, mean_tilts

    s = get_scheme("option1")
    b = budgets([s], linear_table6([s], DEFAULT, model, hours=1.0), DEFAULT)["option1"]
    assert np.allclose(b["share"].sum(axis=0), 1.0)
    one, = mean_tilts([s], DEFAULT, model)
    two, = mean_tilts([s], DEFAULT.replace(gyro_misalignment=2 * DEFAULT.gyro_misalignment,
                                           gyro_sf=2 * DEFAULT.gyro_sf,
                                           gyro_bias=2 * DEFAULT.gyro_bias,
                                           accel_bias=2 * DEFAULT.accel_bias,
                                           accel_sf=2 * DEFAULT.accel_sf,
                                           accel_misalignment=2 * DEFAULT.accel_misalignment), model)
    assert np.allclose(two["tilt"], 2 * one["tilt"], rtol=1e-12)
    assert one["largest_terms"] == two["largest_terms"] and len(one["largest_terms"]) == 3
    assert np.isclose(one["schuler_amplitude"], EARTH_RADIUS_M * np.hypot(*one["tilt"][:2]))
    zero, = mean_tilts([s], PERFECT, model)
    assert np.all(zero["tilt"] == 0)


def test_sweep_verdicts_are_consistent_with_the_ranking(model):
    from rinslib.studies import sweep_verdicts, timing_sweeps
    from rinslib.studies.sweeps import near_schuler

    schemes = [get_scheme(n) for n in ("option1", "option2", "option5")]
    sens = timing_sweeps(schemes, DEFAULT, model, dwells=[10.0, 300.0], cycles=[1500.0, 6000.0],
                         rates=np.radians([5.0, 20.0]), hours=1.0)
    v = sweep_verdicts(sens)
    for mode, rec in v.items():
        assert np.array_equal(rec["values"], sens[mode]["values"])
        for case in ("a", "b"):
            c = rec[case]
            assert not np.any(c["claim60"] & ~c["best_all"])        # claim 60 % needs lowest
            assert c["best_setting"] == int(np.nanargmax(c["worst_pv_reduction"]))
            assert sum(c["lowest_pv_counts"].values()) == 4 * len(rec["values"])
            assert set(c["beats_pv"]) == {"option1", "option2"}
    assert near_schuler([5066.0, 7600.0, 2 * 5066.0, 4 * 5066.0]).tolist() == [True, False, True, True]


# -- chapter 1: the catalogue ---------------------------------------------------------------------
READINGS_OF_CONVENTIONS = {  # the conventions chapter: max |SF residual| / pi (x, y, z)
    ("A D A D D A D A B C B C C B C B", "imu"): (0, 1, 1),
    ("A D A D D A D A B C B C C B C B", "base"): (0, 4, 4),
    ("A D A D D A D A B C B C C B C B", "gimbal"): (0, 1, 4),
    ("A C B D D B C A B D A C C A D B", "imu"): (0, 4, 4),
    ("A C B D D B C A B D A C C A D B", "base"): (0, 1, 1),
    ("A C B D D B C A B D A C C A D B", "gimbal"): (0, 4, 1),
}


def test_both_readings_studies_give_the_readings_of_the_conventions_chapter():
    """Quadrature (properties) and closed forms (modulation) agree with the chapter's values."""
    from rinslib.studies.catalogue import reading_sums
    from rinslib.studies.residuals import reading_maxima

    seqs = list(dict.fromkeys(seq for seq, _ in READINGS_OF_CONVENTIONS))
    quad = {r["letters"]: r for r in reading_sums(seqs)}
    closed = {r["string"]: r["max"] for r in reading_maxima(seqs)}
    for (seq, rd), want in READINGS_OF_CONVENTIONS.items():
        assert np.allclose(quad[seq][rd] / np.pi, want, atol=1e-9), (seq, rd)
        assert np.allclose(closed[seq][rd] / np.pi, want, atol=1e-9), (seq, rd)


def test_orientations_turn_with_the_moves_and_close_the_cycle():
    from rinslib.studies.catalogue import sequence_orientations

    o = sequence_orientations(get_scheme("option1"))   # A D A D ...: Z+180, then a Y turn
    assert (o["up"][0], o["north"][0]) == ("+z", "-y")  # a half turn about up flips north
    assert o["up"][1] == "-z"                           # a half turn about y flips up
    for name in ("option1", "option2", "option3", "option4", "option5"):
        o = sequence_orientations(get_scheme(name))
        assert (o["up"][-1], o["north"][-1]) == ("+z", "+y"), name   # back at the start
        assert o["cum"].shape == (get_scheme(name).positions, 2)


def test_scheme_claims_follow_the_stated_facts():
    from rinslib.studies.catalogue import odd_symmetry_counts, paper_facts, scheme_claims

    rows = scheme_claims()
    facts = paper_facts()["schemes"]
    assert {(r["scheme"], r["claim"]) for r in rows} == {
        (n, c) for n, f in facts.items() for c, k in ((1, "max_cumulative_deg"),
                                                       (2, "compensation_every_positions"),
                                                       (3, "odd_symmetry")) if k in f}
    o1 = next(r for r in rows if r["scheme"] == "option1" and r["claim"] == 1)
    assert o1["agrees"] and np.isclose(np.degrees(o1["found"]), 720.0)   # Option 1: 720 deg
    for r in rows:
        if r["claim"] == 2:
            assert not (r["agrees"] and r["agrees_with_cut"])
        if r["claim"] == 3:
            assert r["cross"] <= r["count"] and r["half_width"] == get_scheme(r["scheme"]).positions // 8
    for r in odd_symmetry_counts():
        assert all(cross <= every for every, cross in r["counts"].values())


# -- chapters 2 and 3: residuals and velocity errors --------------------------------------------
def test_residual_horizon_areas_and_the_scale_factor_closed_form():
    from rinslib import paper_options
    from rinslib.studies.residuals import common_horizon, residual_metrics

    schemes = paper_options()
    assert np.isclose(common_horizon(schemes), 32 * np.pi)      # 64 moves of 90 deg
    m = residual_metrics(schemes, "scale")
    # the 16 x 180 deg and 32 x 90 deg cycles are repeated twice to the 64 x 90 deg horizon
    assert [r["repeats"] for r in m["metrics"]] == [2.0, 2.0, 2.0, 2.0, 1.0]
    # unit scale factor, base reading: |phi_z| reaches the listed z sum, 720 deg = 4 pi
    assert np.isclose(m["metrics"][0]["max"][2], 4 * np.pi)


def test_the_trapezoidal_profile_matters_less_as_the_acceleration_grows():
    from rinslib.studies.residuals import profile_effects
    from rinslib.units import DPS, DPS2

    for e in profile_effects([get_scheme("option1"), get_scheme("option5")],
                             [a * DPS2 for a in (1, 10, 100)], 10 * DPS):
        p = e["percent"]
        assert p[0] > p[1] > p[2] > 0 and np.allclose(p[1:] / p[:-1], 0.1, rtol=0.3)  # ~ 1/accel
        assert e["scale_install"] < 1e-10      # SF and installation: the angles alone matter


def test_claims_4_and_5_verdicts_follow_their_numbers():
    from rinslib import paper_options
    from rinslib.studies.residuals import claim4
    from rinslib.studies.velocity import claim5, position_velocities

    schemes = paper_options()
    c4 = claim4(schemes)
    for err in ("drift", "scale", "install"):
        r = c4[err]
        assert r["equal_32_64"] == bool(np.allclose(r["max"][4], r["max"][5], atol=1e-9))
        assert set(r["vs"].values()) <= {"smaller", "equal", "larger", "mixed"}
        for key in ("mean", "area"):
            alone = all(w == [5] for w in r["smallest"][key])
            assert (r["option5"][key] == "alone") == alone
    c5 = claim5(schemes)
    for o, s in zip(c5["options"], schemes):
        v = position_velocities(s, "scale")
        assert c5["complete"][o] == bool(np.abs(v[-1]).max() <= 1e-9 * max(1.0, np.abs(v).max()))
        assert np.isclose(c5["mean"][o][0], np.abs(position_velocities(s, "all")[1:, 0]).mean())
    with pytest.raises(ValueError, match="claim 4 needs"):
        claim4(schemes[:2])


# -- chapter 4: studies on Monte Carlo results ----------------------------------------------------
def test_claim6_and_paired_reductions_on_synthetic_runs(synthetic_monte_carlo):
    from rinslib.studies.simulation import claim6, indicator_ratios, paired_reduction

    good = claim6(synthetic_monte_carlo({1: 10.0, 2: 5.0, 3: 4.0, 4: 3.0, 5: 1.0}))
    assert len(good) == 17 and all(r["holds"] for r in good)
    assert all(r["lowest"] == "option5" for r in good[:7])
    bad = claim6(synthetic_monte_carlo({1: 2.0, 2: 1.2, 3: 4.0, 4: 3.0, 5: 1.0}))
    assert not any(r["holds"] for r in bad if r.get("other") == "option1")   # 50 % < 60 %
    res = synthetic_monte_carlo({1: 2.0, 5: 1.0})
    red, se = paired_reduction(res["option5"], res["option1"])
    assert np.allclose(red, 50.0, atol=1.0) and np.all(se > 0) and np.all(se < 1.0)
    (m1, s1), (m5, _) = indicator_ratios(res)
    assert np.allclose(m1, 1.0) and np.allclose(m5, 0.5, atol=0.01) and np.all(s1 > 0)
    with pytest.raises(ValueError, match="claim 6 needs"):
        claim6(res)


def test_perfect_imu_and_error_bands(synthetic_monte_carlo):
    from rinslib.studies.simulation import cycle_times, error_bands, perfect_imu_errors

    cfg = SimConfig(get_scheme("option1"), hours=0.1, imu_rate=100)
    slow, fast = perfect_imu_errors({"20 Hz": SimConfig(get_scheme("option1"), hours=0.1,
                                                       imu_rate=20), "100 Hz": cfg})
    # a perfect IMU leaves the algorithm error only, which falls steeply with the IMU rate
    assert fast["horizontal"] < 1e-3 and fast["velocity"] < 1e-5 and fast["attitude"] < 1e-3
    assert all(slow[k] > 25 * fast[k] for k in fast)
    assert cycle_times({"option1": cfg}) == [Trajectory(get_scheme("option1"), cfg.turntable).cycle_time]
    res = synthetic_monte_carlo({1: 2.0})
    mm, = error_bands(res)
    sd, = error_bands(res, "std")
    runs = res["option1"].outputs
    assert mm["curves"].shape == runs.shape == (5,) + sd["curves"].shape[1:]
    assert len(sd["curves"]) == 2 and np.all(sd["curves"][0] <= sd["curves"][1])
    # the std band is centred on the mean over the runs, as wide as their spread
    assert np.allclose(sd["curves"].mean(axis=0), mm["curves"].mean(axis=0))
    assert np.allclose(np.diff(sd["curves"], axis=0)[0], 2 * mm["curves"].std(axis=0))
    assert np.isclose(mm["t"][-1], res["option1"].times[-1] / 3600)


# -- chapter 6: the scheme-search studies and the families census -------------------------------
def test_dominance_is_strict_pareto_and_beyond_paper_counts_it():
    from rinslib.design import Constraints, candidate_metrics
    from rinslib.studies.design import beyond_paper, dominates

    m = candidate_metrics(get_scheme("option2"))
    assert not dominates(m, m)
    better = dict(m, mean_drift_x=m["mean_drift_x"] - 0.5)
    assert dominates(better, m) and not dominates(m, better)
    (row,) = beyond_paper(get_scheme("option1"), spaces={"16 x E-H": Constraints(16, "90")}, top=2)
    assert row["admissible"] == 8 and row["positions"] == 16
    ref = candidate_metrics(get_scheme("option1"))
    assert len(row["best"]) == min(2, row["dominate the reference"])
    assert all(dominates(b["metrics"], ref) for b in row["best"])


def test_search_studies_of_the_design_chapter():
    from rinslib.design import Constraints, search
    from rinslib.studies.design import (candidates_beating, max_drift_counts, metric_spreads,
                                        strict_option3)

    (kw, msg), = strict_option3(({"max_run": 1},))
    assert kw == {"max_run": 1} and "infeasible" in msg and "max_run" in msg
    res = search(Constraints(32, "90", block=16))
    sp = metric_spreads({"A": res})["A"]
    assert sp["found"] == res.found == 64
    assert all(v[0] <= v[1] <= v[2] for k, v in sp.items() if k != "found") and len(sp) == 7
    d = max_drift_counts("option4", {"A": res})
    assert d["option"] == 4 and d["counts"]["A"][0] == 64 and 0 <= d["counts"]["A"][1] <= 64
    s4, s5 = get_scheme("option4"), get_scheme("option5")
    ind = {"catalogue": np.array([[2.0] * 7, [3.0] * 7]),
           "x": np.array([[1.0] * 7, [2.5] * 7, [1.0, 1.0, 1.0, 4.0, 0, 0, 0]])}
    assert candidates_beating([s4, s5], ind, ["x"]) == {"x": (3, 1, 2)}


def test_candidate_indicators_are_the_linear_model_in_si():
    from rinslib.studies.design import candidate_indicators

    from rinslib import Scheme

    letters = get_scheme("option2").letters      # the letters alone: inner axis y
    ind = candidate_indicators([get_scheme("option1")], {"x": [letters]})
    a = analyse(Scheme.from_sequence(letters), DEFAULT, case="b")["expected"]["max_rms"]
    assert ind["catalogue"].shape == (1, 7) and np.array_equal(ind["x"][0], a)
    # the catalogue's option2 is x-assigned: latitude and longitude (roll and pitch) swap
    b = analyse(get_scheme("option2"), DEFAULT, case="b")["expected"]["max_rms"]
    assert np.allclose(b[[1, 0, 3, 2, 5, 4, 6]], a, rtol=0.1)


@pytest.mark.slow
def test_family_census_and_decisions():
    from rinslib.studies.census import family_census, reconstruction_decisions

    rows = family_census()
    assert {r["option"] for r in rows} == {1, 2, 3, 4, 5} and all(r["size"] >= 1 for r in rows)
    for d in reconstruction_decisions():
        adopted = [r for r in rows if r["option"] == d["option"] and r["adopted"]]
        assert all(r["reading"] == d["adopted"] for r in adopted) and adopted
        assert d["inner_axis"] in ("x", "y") and d["reason"]
