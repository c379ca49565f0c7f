"""Model-level guards: estimates, budgets, cancellation, type holes, refused overflow.

Every run here is tiny (0.01 h, a few runs); the guards are tested by their estimates, never
by running the huge job (the kernel or the enumeration is replaced by a function that fails
the test if it is reached).
"""
from __future__ import annotations

import math
import tracemalloc
from concurrent.futures import Executor, Future

import numpy as np
import pytest

from rinslib import errormodel as em
from rinslib import montecarlo as mc
from rinslib.catalogue import get_scheme
from rinslib.design import Constraints, estimate_search, search
from rinslib.design import blocks as design_blocks
from rinslib.design.blocks import EnumerationStats, _enumerate, path_counts
from rinslib.design.movetable import move_table
from rinslib.errormodel import propagation
from rinslib.imu_truth import truth_table, truth_table_samples
from rinslib.montecarlo import SimConfig, estimate_monte_carlo, run_monte_carlo
from rinslib.schemes import Scheme
from rinslib.sensors import SensorErrors
from rinslib.turntable import Trajectory, Turntable
from rinslib.validation import (MEMORY_BUDGET_BYTES, ResourceLimitError, check_budget)
from rinslib.terms import N_TERMS

TINY_H = 0.01  # 36 s: three 10 s outputs


@pytest.fixture(scope="module")
def o5():
    return get_scheme("option5")


@pytest.fixture(scope="module")
def o1():
    return get_scheme("option1")


def _no_kernel(*a, **k):
    raise AssertionError("the navigation kernel ran although the guard should refuse")


# -- check_budget / ResourceLimitError -------------------------------------------------------

def test_check_budget_refuses_by_estimate_one_line():
    with pytest.raises(ResourceLimitError) as exc:
        check_budget({"bytes": 20 * 2**30, "seconds": 1.0}, "the thing", "the size")
    msg = str(exc.value)
    assert "\n" not in msg and "20 GiB" in msg and "the size" in msg and "force=True" in msg
    assert exc.value.estimate["bytes"] == 20 * 2**30
    assert isinstance(exc.value, ValueError)
    with pytest.raises(ResourceLimitError, match="would take about 2 h"):
        check_budget({"bytes": 1.0, "seconds": 7200.0}, "the thing", "the size")
    with pytest.raises(ResourceLimitError, match="at least"):
        check_budget({"bytes": 1e12, "complete": False}, "the thing", "the size")
    check_budget({"bytes": 1e30, "seconds": 1e30}, "the thing", "the size", force=True)
    check_budget({"bytes": 1e6, "seconds": 1.0}, "the thing", "the size")


# -- Monte Carlo estimate against measured sizes ----------------------------------------------

def test_truth_table_sized_by_the_run(o5):
    cfg = SimConfig(o5, hours=TINY_H)
    traj = cfg.trajectory()
    period = round(traj.cycle_time / cfg.dt)
    assert cfg.n_samples < period
    assert truth_table_samples(traj, cfg.dt, cfg.n_samples) == cfg.n_samples
    short = truth_table(traj, cfg.dt, n_samples=cfg.n_samples)
    assert short.n == cfg.n_samples and not short.periodic
    # the same increments as the first rows of the period table (bitwise)
    full = truth_table(Trajectory(get_scheme("option3")), cfg.dt)
    part = truth_table(Trajectory(get_scheme("option3")), cfg.dt, n_samples=500)
    assert full.periodic and part.n == 500
    assert np.array_equal(full.dtheta[:500], part.dtheta)
    assert np.array_equal(full.dv[:500], part.dv)
    # a run longer than the period keeps the periodic table
    assert truth_table_samples(traj, cfg.dt, 10 * period) == period


def test_estimate_monte_carlo_against_measured(o5):
    cfg = SimConfig(o5, hours=TINY_H)
    # The estimate is of the job's data. The first call in a process also loads (or, on a
    # fresh clone, compiles) the numba kernel, tens of MB that a second call never allocates:
    # run once untraced, then measure a cold-cache run of the data.
    run_monte_carlo(cfg, runs=1, seed=0)
    mc.clear_caches()
    est = estimate_monte_carlo(cfg, 3)
    tracemalloc.start()
    res = run_monte_carlo(cfg, runs=3, seed=1)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    truth = cfg.truth()
    assert est["truth_samples"] == truth.n
    assert est["output_bytes"] == res.outputs.nbytes
    assert est["samples"] == res.samples
    assert est["bytes"] >= truth.dtheta.nbytes + truth.dv.nbytes + res.outputs.nbytes
    assert 0.2 * peak <= est["bytes"] <= 50 * peak + 64 * 2**20
    assert est["seconds"] > 0


def test_estimate_scales_with_runs_and_hours(o5):
    a = estimate_monte_carlo(SimConfig(o5, hours=1.0), 10)
    b = estimate_monte_carlo(SimConfig(o5, hours=1.0), 20)
    assert b["output_bytes"] == 2 * a["output_bytes"] and b["seconds"] > a["seconds"]


@pytest.mark.parametrize("kw, runs", [
    ({"hours": 1e6}, 4),
    ({"hours": 0.1, "imu_rate": 1e6, "output_interval": 10.0}, 4),
    ({"hours": TINY_H}, 10**9),
    ({"hours": 1e4}, 1000),
])
def test_monte_carlo_refuses_huge_case_by_estimate(o5, monkeypatch, kw, runs):
    monkeypatch.setattr(mc, "navigate", _no_kernel)
    monkeypatch.setattr(mc, "_prepared", _no_kernel)
    with pytest.raises(ResourceLimitError) as exc:
        run_monte_carlo(SimConfig(o5, **kw), runs=runs)
    msg = str(exc.value)
    assert "Monte Carlo" in msg and "force=True" in msg and "\n" not in msg
    assert exc.value.estimate["bytes"] > 0


def test_simulate_run_refuses_huge_case(o5, monkeypatch):
    monkeypatch.setattr(mc, "navigate", _no_kernel)
    monkeypatch.setattr(mc, "_prepared", _no_kernel)
    with pytest.raises(ResourceLimitError, match="simulation"):
        mc.simulate_run(SimConfig(o5, hours=1e6), SensorErrors.from_preset("default"))


def test_long_dwell_uses_a_run_sized_truth(o5):
    cfg = SimConfig(o5, hours=TINY_H, turntable=Turntable(dwell=1e9))
    est = estimate_monte_carlo(cfg, 2)
    assert est["truth_samples"] == cfg.n_samples and est["bytes"] < 2**30
    res = run_monte_carlo(cfg, runs=2)
    assert np.all(np.isfinite(res.outputs))


@pytest.mark.parametrize("dwell", [1e12, 1e300, 1.7e308])
def test_dwell_beyond_double_precision_refused(o5, dwell):
    with pytest.raises(ValueError, match="dwell too long"):
        Trajectory(o5, Turntable(dwell=dwell))


# -- cancellation -------------------------------------------------------------------------

class _InterruptingExecutor(Executor):
    """First task ends in KeyboardInterrupt; the others stay pending (never run)."""

    def __init__(self):
        self.futures = []
        self.shutdowns = []

    def submit(self, fn, *args, **kwargs):
        f = Future()
        if not self.futures:
            f.set_exception(KeyboardInterrupt())
        self.futures.append(f)
        return f

    def shutdown(self, wait=True, *, cancel_futures=False):
        self.shutdowns.append((wait, cancel_futures))


def test_keyboard_interrupt_cancels_pending_futures(o5):
    ex = _InterruptingExecutor()
    with pytest.raises(KeyboardInterrupt):
        run_monte_carlo(SimConfig(o5, hours=TINY_H), runs=3, runs_per_task=1, executor=ex)
    assert len(ex.futures) == 3
    assert all(f.cancelled() for f in ex.futures[1:])
    assert ex.shutdowns == []  # a given executor is not shut down


def test_cancel_path_shuts_own_pool_without_waiting():
    ex = _InterruptingExecutor()
    pending = [Future(), Future()]
    mc._cancel(pending, ex)
    assert all(f.cancelled() for f in pending)
    assert ex.shutdowns == [(False, True)]


def test_keyboard_interrupt_in_progress_shuts_own_pool(o5, monkeypatch):
    calls = []

    class Pool(mc.ThreadPoolExecutor):
        def shutdown(self, wait=True, *, cancel_futures=False):
            calls.append((wait, cancel_futures))
            super().shutdown(wait=wait, cancel_futures=cancel_futures)

    monkeypatch.setattr(mc, "ThreadPoolExecutor", Pool)

    def progress(n):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_monte_carlo(SimConfig(o5, hours=TINY_H), runs=2, runs_per_task=1,
                        progress=progress)
    assert calls == [(False, True)]


# -- type holes and refused overflow ---------------------------------------------------------

@pytest.mark.parametrize("seed", [None, 1.7, -1, True, "3", np.float64(2.0)])
def test_bad_seed_named(o5, seed):
    with pytest.raises(ValueError, match="seed must be a non-negative integer"):
        run_monte_carlo(SimConfig(o5, hours=TINY_H), runs=1, seed=seed)


def test_numpy_seed_and_runs_accepted(o5):
    cfg = SimConfig(o5, hours=TINY_H)
    a = run_monte_carlo(cfg, runs=np.int64(2), seed=np.int64(5))
    b = run_monte_carlo(cfg, runs=2, seed=5)
    assert np.array_equal(a.outputs, b.outputs) and isinstance(a.seed, int)


@pytest.mark.parametrize("runs", [0, -1, 1.5, None, True, "2"])
def test_bad_runs_named(o5, runs):
    with pytest.raises(ValueError, match="runs must be a positive integer"):
        run_monte_carlo(SimConfig(o5, hours=TINY_H), runs=runs)


@pytest.mark.parametrize("rpt", [0, 1.5, True, "1"])
def test_bad_runs_per_task_named(o5, rpt):
    with pytest.raises(ValueError, match="runs_per_task"):
        run_monte_carlo(SimConfig(o5, hours=TINY_H), runs=2, runs_per_task=rpt)


def test_simconfig_turntable_none_is_default(o5):
    assert SimConfig(o5, hours=TINY_H, turntable=None) == SimConfig(o5, hours=TINY_H)


@pytest.mark.parametrize("kw, name", [
    ({"turntable": "fast"}, "turntable"), ({"site": None}, "site"), ({"earth": 1}, "earth"),
    ({"hours": None}, "hours"), ({"hours": float("nan")}, "hours"),
    ({"imu_rate": "x"}, "IMU rate"), ({"output_interval": -1}, "output interval"),
    ({"hours": 1e-6}, "shorter than one output interval"),
])
def test_simconfig_bad_inputs_named(o5, kw, name):
    with pytest.raises(ValueError, match=name):
        SimConfig(o5, **kw)


def test_simconfig_numpy_scalars(o5):
    cfg = SimConfig(o5, hours=np.float32(0.01), imu_rate=np.int64(100))
    assert cfg.hours == pytest.approx(0.01) and cfg.imu_rate == 100.0
    with pytest.raises(ValueError, match="cfg must be a SimConfig"):
        run_monte_carlo("option5", runs=1)


@pytest.mark.parametrize("kw, ok", [
    ({"arw": None}, 0.0), ({"vrw": None}, 0.0), ({"arw": np.float32(0.5)}, 0.5),
    ({"arw": np.array([2.0])}, 2.0),
])
def test_sensor_errors_none_and_numpy(kw, ok):
    e = SensorErrors(**kw)
    assert getattr(e, next(iter(kw))) == ok


@pytest.mark.parametrize("kw", [{"arw": "1"}, {"arw": True}, {"vrw": -1.0}, {"arw": [1, 2]},
                                {"gyro_bias": "abc"}, {"accel_bias": [1, 2]},
                                {"vrw": 10 ** 400}, {"gyro_sf": [1, 2, float("inf")]}])
def test_sensor_errors_bad_named(kw):
    with pytest.raises(ValueError, match=next(iter(kw))[:3]):
        SensorErrors(**kw)


@pytest.mark.parametrize("errors, key", [
    ({"accel_bias_ug": [1e15] * 3}, "accel_bias_ug"),
    ({"gyro_bias_dph": [1e12] * 3}, "gyro_bias_dph"),
    ({"gyro_misalignment_arcsec": [1e300] * 6}, "gyro_misalignment_arcsec"),
    ({"arw_dpsh": 1e200}, "arw_dpsh"),
])
def test_overflowing_errors_refused_naming_the_input(o5, errors, key):
    with pytest.raises(ValueError, match=key):
        run_monte_carlo(SimConfig(o5, hours=TINY_H), errors=SensorErrors.from_dict(errors), runs=1)


def test_finite_outputs_for_large_but_sane_errors(o5):
    res = run_monte_carlo(SimConfig(o5, hours=TINY_H), errors=SensorErrors.from_dict({"accel_bias_ug": [1e4] * 3}),
                          runs=1)
    assert all(math.isfinite(v["mean"]) for v in res.summary().values())


# -- linear model: output step, short runs, estimate -----------------------------------------

def test_default_step_kept(o1, o5):
    r1 = em.unit_responses(o1, hours=1.0, keep_states=False)
    assert r1.times[1] == 1264.0 / 126  # the old rule: the divisor of the cycle nearest 10 s
    r5 = em.unit_responses(o5, hours=1.0, keep_states=False)
    assert r5.times[1] == 10.0


def test_default_step_adapts_to_any_cycle():
    # a 158 s cycle: 10 s is 1.25 % from its nearest divisor, beyond the tolerance of a given
    # step; the default is the divisor itself (16 steps of 9.875 s), a given 10 s is refused
    short = Scheme.from_sequence("Z+180 Z-180", name="short")
    r = em.unit_responses(short, hours=0.5, keep_states=False)
    assert r.times[1] == pytest.approx(158.0 / 16, rel=1e-12)
    with pytest.raises(ValueError, match="does not divide the 158 s cycle"):
        em.unit_responses(short, hours=0.5, dt=10.0)


@pytest.mark.parametrize("dt", [300.0, 1e9, 50.0])
def test_non_dividing_step_refused_naming_the_divisors(o1, dt):
    with pytest.raises(ValueError, match=r"does not divide the 1264 s cycle.*e\.g\."):
        em.unit_responses(o1, hours=1.0, dt=dt)


def test_dividing_step_used(o1):
    r = em.unit_responses(o1, hours=1.0, dt=316.0, keep_states=False)
    assert r.times[1] == 316.0 and r.times[-1] <= 3600.0


@pytest.mark.parametrize("hours", [0.001, 1e-9])
def test_run_shorter_than_one_step_refused(o1, hours):
    with pytest.raises(ValueError, match="shorter than one output step"):
        em.unit_responses(o1, hours=hours)


@pytest.mark.parametrize("kw", [{"dt": float("nan")}, {"dt": -1.0}, {"dt": "ten"},
                                {"dt": True}, {"hours": True}, {"hours": "24"},
                                {"hours": float("inf")}])
def test_bad_step_or_hours_named(o1, kw):
    with pytest.raises(ValueError, match="dt|hours"):
        em.unit_responses(o1, **kw)


@pytest.mark.parametrize("kw", [{"dt": 1e-6}, {"hours": 1e6}, {"hours": 1e300}])
def test_linear_model_refuses_huge_grid_by_estimate(o1, monkeypatch, kw):
    monkeypatch.setattr(propagation, "_build_cycles", _no_kernel)
    with pytest.raises(ResourceLimitError, match="linear model.*force=True"):
        em.unit_responses(o1, **kw)


def test_estimate_linear_model_against_measured(o1):
    est = em.estimate_linear_model(o1, hours=2.0)
    tracemalloc.start()
    r = em.unit_responses(o1, hours=2.0)
    st = em.statistics(r, np.zeros(N_TERMS), 1e-6, 1e-5)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert est["outputs"] == len(r.times)
    assert est["pieces"] == len(propagation.cycle_segments(Trajectory(o1), 1)[0])
    assert est["bytes"] >= r.X.nbytes + r.Y.nbytes + st.var.nbytes
    assert 0.2 * peak <= est["bytes"] <= 20 * peak


def test_chunked_cycle_integration_matches(o1, monkeypatch):
    a = em.unit_responses(o1, hours=0.5, keep_states=False).Y
    monkeypatch.setattr(propagation, "_PIECE_CHUNK", 50)
    b = em.unit_responses(o1, hours=0.5, keep_states=False).Y
    np.testing.assert_allclose(b, a, rtol=1e-12, atol=1e-14 * np.abs(a).max())


# -- long schemes: no quadratic step ---------------------------------------------------------

def test_gimbal_path_walked_once_and_copied(o5, monkeypatch):
    s = Scheme.from_sequence(o5.sequence * 4, name="long")
    calls = []
    orig = Scheme._walk_gimbal
    monkeypatch.setattr(Scheme, "_walk_gimbal", lambda self: calls.append(1) or orig(self))
    s2 = Scheme.from_sequence(o5.sequence * 4, name="long2")  # walks once (validation)
    for _ in range(5):
        s2.closed()
        p = s2.gimbal_path()
    assert len(calls) == 1
    p.alpha[:] = 99.0  # a caller's copy: the scheme is unchanged
    assert s2.gimbal_path().alpha[-1] == s.gimbal_path().alpha[-1]


def test_long_scheme_error_message_short():
    with pytest.raises(ValueError) as exc:
        Scheme.from_sequence("EG" * 3000)
    assert len(str(exc.value)) < 300


def test_long_scheme_properties_bounded(o5):
    from rinslib.properties import cyclic_compensation_period
    import time
    s = Scheme.from_sequence(o5.sequence * 16, name="long")  # 1024 moves
    t0 = time.perf_counter()
    cyclic_compensation_period(s)
    assert time.perf_counter() - t0 < 60.0  # generous: was quadratic in the gimbal walk


# -- design search: estimate, guard, max_candidates, progress ---------------------------------

def test_path_counts_exact_without_local_rules():
    cons = Constraints(6, "90", "base", 180.0, closed=False, cycle_cancels=False)
    table = move_table("90", "base")
    for length in (1, 3, 6):
        stats = EnumerationStats()
        paths = _enumerate(table, np.zeros((1, 4), np.int64), length, cons, "full", stats)
        counts, _ = path_counts(table, np.zeros((1, 4), np.int64), length, cons.bound)
        assert counts[-1] == len(paths)


def test_estimate_search_bounds_the_measured_work():
    cons = Constraints(16, "180", block=16)
    est = estimate_search(cons)
    res = search(cons, limit=50, force=False)
    assert est["complete"] and res.generated <= est["generated"] <= 50 * res.generated
    assert est["bytes"] < MEMORY_BUDGET_BYTES


@pytest.mark.parametrize("positions, kw", [(32, {}), (64, {}), (1000, {}),
                                           (32, {"max_angle_deg": None})])
def test_design_search_refused_by_estimate(monkeypatch, positions, kw):
    monkeypatch.setattr(design_blocks, "_enumerate", _no_kernel)
    cons = Constraints(positions, "90", "base", kw.get("max_angle_deg", 180.0))
    assert estimate_search(cons)["bytes"] > MEMORY_BUDGET_BYTES
    with pytest.raises(ResourceLimitError) as exc:
        search(cons, limit=5)
    msg = str(exc.value)
    assert "design search" in msg and "GiB" in msg and "force=True" in msg and "\n" not in msg


def test_design_max_candidates_and_progress():
    cons = Constraints(16, "180", block=16, max_run=3)
    with pytest.raises(ResourceLimitError, match="max_candidates = 1"):
        search(cons, max_candidates=1)
    seen = []
    res = search(Constraints(16, "180", block=16, max_run=2), progress=seen.append,
                 max_candidates=10**6)
    assert seen and seen[-1]["stage"] == "chaining blocks"
    assert seen[-1]["done"] == seen[-1]["total"] == 1 and res.found >= 0


@pytest.mark.parametrize("kw, name", [({"limit": 0}, "limit"), ({"limit": True}, "limit"),
                                      ({"limit": 2.5}, "limit"),
                                      ({"max_candidates": 0}, "max_candidates"),
                                      ({"max_candidates": 1.5}, "max_candidates")])
def test_design_bad_bounds_named(kw, name):
    with pytest.raises(ValueError, match=name):
        search(Constraints(16, "180", block=16), **kw)


def test_design_bad_constraints_object():
    with pytest.raises(ValueError, match="Constraints"):
        search("16 positions")
    with pytest.raises(ValueError, match="Constraints"):
        estimate_search(None)


# -- overflow in the linear model, long closed schemes, studies ------------------------------

@pytest.mark.parametrize("errors", [{"accel_bias_ug": [1e300] * 3}, {"arw_dpsh": 1e200},
                                    {"gyro_bias_dph": [1e160] * 3}])
def test_linear_model_overflow_refused(o5, errors):
    r = em.unit_responses(o5, hours=0.5, keep_states=False)
    errors = SensorErrors.from_dict(errors)
    with pytest.raises(ValueError, match="too large"):
        em.statistics(r, em.parameter_vector(errors), *em.noise_levels(errors))
    with pytest.raises(ValueError, match="too large"):
        em.budget(r, em.parameter_vector(errors), *em.noise_levels(errors))


def test_linear_model_accepts_presets(o5):
    r = em.unit_responses(o5, hours=0.5, keep_states=False)
    st = em.statistics(r, em.parameter_vector(SensorErrors.from_preset("default")), *em.noise_levels(SensorErrors.from_preset("default")))
    assert np.all(np.isfinite(st.mean)) and np.all(np.isfinite(st.var))


def test_long_closed_scheme_is_closed_and_periodic(o5, monkeypatch):
    s = Scheme.from_sequence(o5.sequence * 1563, name="long")  # 100 032 moves
    assert s.closed() and s.closure_tolerance() < 1e-5
    assert Trajectory(s).period_cycles(4) is not None
    assert get_scheme("option5").closure_tolerance() < 1.01e-9
    monkeypatch.setattr(propagation, "_build_cycles", _no_kernel)
    with pytest.raises(ResourceLimitError, match="linear model"):
        em.unit_responses(s, hours=0.1, keep_states=False)
    est = em.estimate_linear_model(s, hours=0.1, keep_states=False)
    assert est["pieces"] > 100_000


def test_studies_guards(o1, monkeypatch):
    from rinslib import studies
    with pytest.raises(ResourceLimitError, match="noise grid"):
        studies.sweep(o1, [Turntable()], SensorErrors.from_preset("default"), hours=1e6)
    with pytest.raises(ValueError, match="hours"):
        studies.sweep(o1, [Turntable()], SensorErrors.from_preset("default"), hours=float("nan"))
    monkeypatch.setattr(propagation, "_build_cycles", _no_kernel)
    with pytest.raises(ResourceLimitError):
        studies.analyse(o1, SensorErrors.from_preset("default"), hours=1e6)


def test_design_limit_only_cuts_what_is_returned():
    cons = Constraints(16, "180", block=16)
    full = search(cons, limit=10**6)
    top = search(cons, limit=5)
    assert top.found == full.found == len(full.codes) > 5 and top.found_exact
    assert len(top.codes) == 5 and np.array_equal(top.codes, full.codes[:5])
    assert all(len(v) == 5 for v in top.metrics.values())
    assert search(cons, limit=5) is top  # cached: the same object
