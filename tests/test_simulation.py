"""Nonlinear navigation simulation: physics (perfect IMU, Schuler, Earth rate), noise
statistics, determinism, executors, CLI and bad input."""
import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.earth import WGS84, Site
from rinslib.imu_truth import true_inputs, truth_table
from rinslib.montecarlo import (SimConfig, case_name, compute_metrics, run_keys,
                                run_monte_carlo, simulate_batch, simulate_run)
from rinslib.sensors import SensorErrors
from rinslib.units import DPH, DPSH, UG
from rinslib.strapdown import splitmix_normals
from rinslib.turntable import Trajectory, Turntable
from rinslib.units import ARCSEC, indicator_factors

PERFECT = SensorErrors.from_preset("perfect")
EQUATOR = Site.from_degrees(0.0, 113.6, 100.0)


def _indicators(out):
    return np.abs(out * indicator_factors()).max(axis=0)


# ---- truth ---------------------------------------------------------------------------------
def test_truth_increments_match_fine_quadrature():
    traj = Trajectory(get_scheme("option5"))
    tab = truth_table(traj, 0.01)
    assert tab.periodic and tab.n == round(traj.cycle_time / 0.01)
    for k in (0, 999, 1000, 6000, 7000, 200001):  # moves, corners, dwells
        ts = k * 0.01 + (np.arange(4000) + 0.5) / 4000 * 0.01
        w, f = true_inputs(traj, ts)
        assert np.allclose(w.mean(0) * 0.01, tab.dtheta[k], rtol=0, atol=1e-15)
        assert np.allclose(f.mean(0) * 0.01, tab.dv[k], rtol=0, atol=1e-13)
    # static: Earth rate and gravity magnitudes
    w, f = true_inputs(None, np.zeros(3))
    assert np.allclose(np.linalg.norm(w, axis=1), WGS84.omega_ie)
    assert np.allclose(f[:, 2], WGS84.gravity(Site().lat, Site().h))


# ---- physics ---------------------------------------------------------------------------------
@pytest.mark.slow
def test_perfect_imu_turning_24h():
    """Perfect IMU on the turning turntable, 24 h at 100 Hz (option 5, 90-degree moves).
    Measured: position 4.8 mm, velocity 1.7e-6 m/s, attitude 7.8e-5 arcsec."""
    cfg = SimConfig(get_scheme("option5"), hours=24, imu_rate=100)
    ind = _indicators(simulate_run(cfg, PERFECT))
    assert max(ind[0], ind[1]) < 0.05           # m      (issue: < 1 m)
    assert max(ind[2], ind[3]) < 2e-5           # m/s    (issue: < 1e-3)
    assert max(ind[4:]) < 1e-3                  # arcsec (issue: < 1)


def test_perfect_imu_option1_6h():
    """180-degree moves, 6 h at 100 Hz. Measured: 1.4 mm, 2.6e-6 m/s, 4e-5 arcsec."""
    cfg = SimConfig(get_scheme("option1"), hours=6, imu_rate=100)
    ind = _indicators(simulate_run(cfg, PERFECT))
    assert max(ind[0], ind[1]) < 0.02 and max(ind[2], ind[3]) < 2e-5 and max(ind[4:]) < 1e-3


def _schuler(site, hours, errors, rate=10.0):
    cfg = SimConfig(None, hours=hours, imu_rate=rate, site=site)
    rm, _ = WGS84.radii(site.lat)
    R = rm + site.h
    g = WGS84.gravity(site.lat, site.h)
    return cfg.times, simulate_run(cfg, errors), R, g, math.sqrt(g / R)


def _zero_crossing_period(t, x):
    s = np.sign(x)
    i = np.nonzero(s[1:] != s[:-1])[0]
    tz = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return 2 * np.mean(np.diff(tz))


def test_schuler_north_accel_bias():
    """North accelerometer bias, non-rotating IMU at the equator (no Foucault coupling):
    latitude error R b/g (1 - cos w_s t) within 1 % of its peak over 3 h (measured 0.04 %);
    Schuler period 84.4 min within 0.5 %."""
    bias = 50 * UG
    t, out, R, g, ws = _schuler(EQUATOR, 3.0, SensorErrors(accel_bias=[0, bias, 0]))
    ref = R * bias / g * (1 - np.cos(ws * t))
    assert np.abs(out[:, 0] - ref).max() < 0.01 * (2 * R * bias / g)
    period = _zero_crossing_period(t, out[:, 3])  # north velocity ~ sin(w_s t)
    assert abs(period / 60 / 84.4 - 1) < 0.005
    assert abs(period / (2 * math.pi / ws) - 1) < 0.002


def test_schuler_period_default_latitude():
    t, out, R, g, ws = _schuler(Site(), 5.0, SensorErrors(accel_bias=[0, 50 * UG, 0]))
    period = _zero_crossing_period(t, out[:, 3])
    assert abs(period / 60 / 84.4 - 1) < 0.005


def test_east_gyro_bias_closed_form_and_24h():
    """East gyro bias, non-rotating, equator: latitude error
    -R eps (sin(W t)/W - sin(w_s t)/w_s) within 1 % of the peak over 6 h (measured 0.35 %);
    over 24 h the Earth-rate (24 h) oscillation: the error returns near zero at 12 h and its
    daily Fourier amplitude matches R eps / W within 5 %."""
    eps = 0.01 * DPH
    W = WGS84.omega_ie
    t, out, R, g, ws = _schuler(EQUATOR, 24.0, SensorErrors(gyro_bias=[eps, 0, 0]))
    ref = -R * eps * (np.sin(W * t) / W - np.sin(ws * t) / ws)
    early = t <= 6 * 3600
    assert np.abs(out[early, 0] - ref[early]).max() < 0.01 * np.abs(ref[early]).max()
    peak = R * eps / W
    i12 = np.argmin(np.abs(t - 12 * 3600))
    assert abs(out[i12, 0]) < 0.05 * peak
    day = t <= 86400 - 1e-9
    amp = 2 * np.mean(out[day, 0] * np.sin(W * t[day]))
    assert abs(-amp / peak - 1) < 0.05


# ---- noise -----------------------------------------------------------------------------------
def test_normal_generator_moments():
    z = splitmix_normals(np.uint64(12345), 0, 400_000)
    assert abs(z.mean()) < 0.01 and abs(z.var() - 1) < 0.01
    kurt = np.mean(z ** 4) / z.var() ** 2
    assert abs(kurt - 2.7) < 0.05          # Irwin-Hall(4) of bytes: excess kurtosis -0.3
    assert np.abs(z).max() <= 510 / math.sqrt(4 * (256 ** 2 - 1) / 12) + 1e-12  # 3.45 sigma
    assert len(np.unique(z)) <= 1021  # sums of four bytes
    z2 = splitmix_normals(np.uint64(12346), 0, 400_000)
    assert abs(np.corrcoef(z, z2)[0, 1]) < 0.01
    assert abs(np.corrcoef(z[:-1], z[1:])[0, 1]) < 0.01


def test_noise_spread_matches_random_walk_theory_and_scales():
    """Noise only, 60 s (Schuler negligible): std over runs of the velocity error = VRW sqrt(t),
    of the yaw error = ARW sqrt(t); doubling the noise doubles the spread."""
    cfg = SimConfig(get_scheme("option1"), hours=60 / 3600, imu_rate=10, output_interval=10)
    t = cfg.times[-1]
    rv = run_monte_carlo(cfg, SensorErrors(vrw=100 * UG), runs=400, seed=3)
    sd_v = rv.outputs[:, -1, 2:4].std(axis=0)
    assert np.all(np.abs(sd_v / (100 * UG * math.sqrt(t)) - 1) < 0.12)
    base = SensorErrors(arw=0.01 * DPSH, vrw=100 * UG)
    r1 = run_monte_carlo(cfg, base, runs=400, seed=3)
    r2 = run_monte_carlo(cfg, base.scaled(2.0), runs=400, seed=3)
    ratio = r2.outputs[:, -1, :].std(axis=0) / r1.outputs[:, -1, :].std(axis=0)
    assert np.allclose(ratio, 2.0, rtol=1e-3)
    cfg0 = SimConfig(None, hours=60 / 3600, imu_rate=10)
    r0 = run_monte_carlo(cfg0, SensorErrors(arw=0.01 * DPSH), runs=400, seed=4)
    sd_yaw = r0.outputs[:, -1, 6].std()
    assert abs(sd_yaw / (0.01 * DPSH * math.sqrt(t)) - 1) < 0.12


# ---- determinism and executors --------------------------------------------------------------
def _small_cfg():
    return SimConfig(get_scheme("option2"), hours=0.2, imu_rate=20)


def test_determinism_threads_chunks_and_order():
    cfg = _small_cfg()
    e = SensorErrors.from_preset("default")
    ref = run_monte_carlo(cfg, e, runs=9, seed=7, executor=ThreadPoolExecutor(1)).outputs
    for workers, rpt in ((2, None), (3, 1), (2, 4)):
        with ThreadPoolExecutor(workers) as ex:
            out = run_monte_carlo(cfg, e, runs=9, seed=7, executor=ex, runs_per_task=rpt).outputs
        assert np.array_equal(out, ref)
    keys, _ = run_keys(7, 9)
    # any batch composition and order: run 5 alone, runs reversed
    assert np.array_equal(simulate_batch(cfg, [e], keys[5:6])[0], ref[5])
    rev = simulate_batch(cfg, [e] * 9, keys[::-1])
    assert np.array_equal(rev[::-1], ref)
    # a different seed gives different noise
    other = run_monte_carlo(cfg, e, runs=2, seed=8).outputs
    assert not np.array_equal(other, ref[:2])


def test_case_b_is_deterministic_and_varies():
    cfg = _small_cfg()
    sd = SensorErrors.from_preset("default").deterministic()
    a = run_monte_carlo(cfg, sd, runs=4, seed=1, case="b")
    b = run_monte_carlo(cfg, sd, runs=4, seed=1, case="b", executor=ThreadPoolExecutor(1))
    assert np.array_equal(a.outputs, b.outputs)
    ind = a.indicators()
    assert np.all(ind.std(axis=0) > 0)
    # the former case names are deprecated aliases of a and b: the same runs
    old = run_monte_carlo(cfg, sd, runs=4, seed=1, case="drawn")
    assert np.array_equal(old.outputs, a.outputs) and old.case == "b"
    fixed = run_monte_carlo(cfg, sd, runs=2, seed=1, case="fixed")
    assert np.array_equal(fixed.outputs, run_monte_carlo(cfg, sd, runs=2, seed=1).outputs)
    assert [case_name(c) for c in ("a", "b", "fixed", "drawn")] == ["a", "b", "a", "b"]
    with pytest.raises(ValueError, match="known: a, b"):
        case_name("c")


@pytest.mark.slow
def test_dask_local_cluster_executor():
    """Worker processes (tasks pickled, truth rebuilt on the workers): identical results."""
    distributed = pytest.importorskip("distributed")
    cfg = _small_cfg()
    e = SensorErrors.from_preset("default")
    ref = run_monte_carlo(cfg, e, runs=5, seed=2).outputs
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        out = run_monte_carlo(cfg, e, runs=5, seed=2, executor=client.get_executor(),
                              runs_per_task=2).outputs
    assert np.array_equal(out, ref)


def test_metrics():
    out = np.zeros((2, 3, 7))
    out[0, :, 0] = [1.0, -3.0, 2.0]
    out[1, :, 6] = [ARCSEC, 0, -2 * ARCSEC]
    assert np.allclose(compute_metrics(out, "max")[:, [0, 6]], [[3, 0], [0, 2]])
    assert np.allclose(compute_metrics(out, "final")[:, [0, 6]], [[2, 0], [0, -2]])
    assert np.allclose(compute_metrics(out, "rms")[0, 0], math.sqrt(14 / 3))
    with pytest.raises(ValueError, match="metric"):
        compute_metrics(out, "mean")


# ---- bad input ------------------------------------------------------------------------------
def test_api_bad_input():
    s = get_scheme("option1")
    for kw in ({"hours": -1}, {"imu_rate": 0}, {"imu_rate": float("nan")},
               {"output_interval": 0.15}, {"hours": 1e-4}):
        with pytest.raises(ValueError):
            SimConfig(s, **kw)
    with pytest.raises(ValueError, match="too high"):
        SimConfig(s, imu_rate=1.0, turntable=Turntable.from_degrees(10, 10, 60))
    cfg = SimConfig(s, hours=0.01, imu_rate=20)
    for kw in ({"runs": 0}, {"runs": -3}, {"runs": 2.5}, {"case": "x"}, {"metric": "x"}):
        with pytest.raises(ValueError):
            run_monte_carlo(cfg, PERFECT, **({"runs": 1} | kw))


# ---- laboratory terms (Gauss-Markov bias instability, turn-on biases) ----------------------
def _static_increments(e, keys, n, dt=0.01):
    from rinslib.strapdown import measured_increments
    tab = SimConfig(None, hours=60 / 3600, imu_rate=1 / dt).truth()
    err = []
    for k in keys:
        dth, dv = measured_increments(e, tab.dtheta, tab.dv, dt, n, k)
        err.append(np.hstack([dth - tab.dtheta[0], dv - tab.dv[0]]) / dt)
    return np.array(err)                                                    # (runs, n, 6)


def test_gauss_markov_process_statistics():
    """Gauss-Markov bias alone (no noise): over 3000 runs the stationary variance is sigma^2
    at every time and the correlation at lag dt_L is exp(-dt_L / tau), within the sampling
    error (3000 runs: 2.6 % on a variance; checked at 4 sigma)."""
    sg, sa, tau = 0.02 * DPH, 30 * UG, 2.0
    e = SensorErrors(gyro_gm_sigma=sg, gyro_gm_tau=tau, accel_gm_sigma=sa, accel_gm_tau=tau)
    keys, _ = run_keys(11, 3000)
    m = _static_increments(e, keys, 301)
    sig = np.repeat([sg, sa], 3)
    se = 4 * math.sqrt(2 / 3000)
    for j in (0, 150, 300):
        assert np.all(np.abs(m[:, j].var(axis=0) / sig ** 2 - 1) < se)
    for lag in (100, 300):                                   # 1 s and 3 s
        rho = (m[:, 0] * m[:, lag]).mean(axis=0) / sig ** 2
        assert np.all(np.abs(rho - math.exp(-lag * 0.01 / tau)) < 4 / math.sqrt(3000))
    assert abs(np.corrcoef(m[:, 0, 0], m[:, 0, 1])[0, 1]) < 4 / math.sqrt(3000)


def test_turn_on_biases_drawn_per_run_from_the_key():
    from rinslib.strapdown import run_errors
    e = SensorErrors(gyro_bias=[0.01 * DPH] * 3, gyro_bias_repeat=0.005 * DPH,
                     accel_bias_repeat=20 * UG)
    keys, _ = run_keys(5, 2000)
    b = np.array([np.r_[run_errors(e, k).gyro_bias, run_errors(e, k).accel_bias] for k in keys])
    assert np.all(np.abs(b[:, :3].mean(axis=0) / (0.01 * DPH) - 1) < 4 * 0.5 / math.sqrt(2000))
    sd = b.std(axis=0) / np.repeat([0.005 * DPH, 20 * UG], 3)
    assert np.all(np.abs(sd - 1) < 4 / math.sqrt(2 * 2000))
    assert run_errors(e, keys[3]) == run_errors(e, keys[3])
    assert not run_errors(e, keys[3]).has_repeat
    plain = SensorErrors.from_preset("default")
    assert run_errors(plain, keys[0]) is plain
    # the drawn bias is what the kernel navigates with: a turn-on spread alone (no noise)
    cfg = SimConfig(None, hours=60 / 3600, imu_rate=20)
    out = simulate_batch(cfg, [e.deterministic().replace(gyro_bias_repeat=0.5 * DPH)] * 2,
                         keys[:2])
    ref = simulate_batch(cfg, [run_errors(e.deterministic().replace(gyro_bias_repeat=0.5 * DPH),
                                          k) for k in keys[:2]], keys[:2])
    assert np.array_equal(out, ref) and not np.array_equal(out[0], out[1])


def test_kernel_injects_the_measured_increments():
    """Static, non-rotating, 10 s: the yaw error is the integral of the z-gyro error
    (Earth-rate coupling below 1 % here); the kernel's and measured_increments' processes are
    the same realisation."""
    e = SensorErrors(gyro_gm_sigma=0.5 * DPH, gyro_gm_tau=100.0, gyro_bias_repeat=0.3 * DPH)
    cfg = SimConfig(None, hours=10 / 3600, imu_rate=100)
    keys, _ = run_keys(0, 4)
    out = simulate_batch(cfg, [e] * 4, keys)
    dz = _static_increments(e, keys, 1000)[:, :, 2].sum(axis=1) * 0.01
    assert np.all(np.abs(out[:, 0, 6] - dz) < 0.01 * np.abs(dz).max())
    assert np.std(dz) > 0


def test_lab_terms_deterministic_and_lane_independent():
    cfg = _small_cfg()
    e = SensorErrors.from_preset("lab")
    ref = run_monte_carlo(cfg, e, runs=9, seed=7, executor=ThreadPoolExecutor(1)).outputs
    with ThreadPoolExecutor(2) as ex:
        out = run_monte_carlo(cfg, e, runs=9, seed=7, executor=ex, runs_per_task=2).outputs
    assert np.array_equal(out, ref)
    keys, _ = run_keys(7, 9)
    assert np.array_equal(simulate_batch(cfg, [e], keys[4:5])[0], ref[4])
    # a run without the lab terms is the same alone and in a batch with lab runs; a correlation
    # time without a sigma changes nothing
    plain = SensorErrors.from_preset("default")
    mixed = simulate_batch(cfg, [e, plain, e], keys[:3])
    alone = simulate_batch(cfg, [plain.replace(gyro_gm_tau=50.0)], keys[1:2])
    assert np.array_equal(mixed[1], alone[0])
    assert np.array_equal(mixed[0], ref[0])
    # case b keeps the lab terms of the mean
    b = run_monte_carlo(cfg, e, runs=3, seed=7, case="b")
    assert np.all(b.indicators().std(axis=0) > 0)


def test_initial_attitude_and_velocity_errors():
    err = (20 * ARCSEC, -30 * ARCSEC, 100 * ARCSEC)
    cfg = SimConfig(get_scheme("option1"), hours=20 / 3600, imu_rate=100,
                    initial_attitude_error=err)
    out = simulate_run(cfg, PERFECT)
    assert np.allclose(out[0, 4:], err, rtol=2e-3)
    vel = SimConfig(get_scheme("option1"), hours=20 / 3600, imu_rate=100,
                    initial_velocity_error=(0.01, -0.02))
    out = simulate_run(vel, PERFECT)                    # Coriolis: 2 W_U v t ~ 1e-3 relative
    assert np.allclose(out[0, 2:4], (0.01, -0.02), rtol=3e-3)
    assert np.allclose(out[0, 0:2], (-0.02 * 10, 0.01 * 10), rtol=3e-3)  # N, E distance
    assert cfg.initial_attitude_error == tuple(err) and hash(cfg)
    base = SimConfig(get_scheme("option1"), hours=20 / 3600, imu_rate=100)
    assert np.array_equal(SimConfig(get_scheme("option1"), hours=20 / 3600, imu_rate=100,
                                    initial_attitude_error=(0, 0, 0)).initial_quaternion(),
                          base.initial_quaternion())
    for bad in ((1.0, 2.0), (0, float("nan"), 0), "x"):
        with pytest.raises(ValueError, match="initial_attitude_error"):
            SimConfig(get_scheme("option1"), initial_attitude_error=bad)
