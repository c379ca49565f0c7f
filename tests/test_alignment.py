"""Static alignment (rinslib.alignment): the physics of levelling and gyrocompassing, the
filter's design, determinism, noise consistency and bad input."""
import math

import numpy as np
import pytest

from rinslib.alignment import AlignmentTuning, align, predicted_error
from rinslib.alignment.coarse import coarse_alignment, coarse_error_map
from rinslib.alignment.tuning import FILTER_STATES, INDICATOR_FROM_PHI, level_design
from rinslib.attitude import Attitude
from rinslib.terms import BIAS_PARAMS
from rinslib.catalogue import get_scheme
from rinslib.earth import DEFAULT_SITE, WGS84
from rinslib.errormodel.system import van_loan
from rinslib.sensors import SensorErrors
from rinslib.turntable import Trajectory
from rinslib.units import ARCSEC, DPH, UG

G = float(WGS84.gravity(DEFAULT_SITE.lat, DEFAULT_SITE.h))
W_N = WGS84.omega_ie * math.cos(DEFAULT_SITE.lat)
TAN_L = math.tan(DEFAULT_SITE.lat)
SPEC = AlignmentTuning()  # a filter designed for the default-preset class of IMU
B = 50.0 * UG             # the paper's accelerometer bias


def _start_cpn(scheme):
    """C_p^n at the start of the scheme (C_b^n = I)."""
    return np.eye(3) if scheme is None else Trajectory(scheme).dcm(0.0)


def _schemes():
    # the IMU at rest, the catalogued start (p = b), and two starts with p turned against b
    return [None, get_scheme("option5"), get_scheme("option4").with_start(5),
            get_scheme("option5").with_inner_axis("x").with_start(12)]


IDS = ["fixed", "option5", "option4-start5", "option5-x-start12"]


@pytest.mark.parametrize("scheme", _schemes(), ids=IDS)
def test_east_gyro_bias_sets_the_heading_error(scheme):
    eps_e = 0.01 * DPH
    cpn = _start_cpn(scheme)
    errors = SensorErrors(gyro_bias=cpn.T @ np.array([eps_e, 0.0, 0.0]))
    a = align(scheme, errors, tuning=SPEC)
    expected = eps_e / W_N  # yaw = -phi_U = eps_E / (omega_ie cos L)
    assert a.attitude_error[2] == pytest.approx(expected, rel=0.05)
    assert np.all(np.abs(a.attitude_error[:2]) < 0.01 * expected)
    # the coarse phase already gyrocompasses to the same value (analytic double-vector method)
    assert a.coarse_error[2] == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize("scheme", _schemes(), ids=IDS)
def test_horizontal_accel_biases_set_the_tilts(scheme):
    nab = np.array([50.0, -30.0, 0.0]) * UG  # east, north (n frame)
    cpn = _start_cpn(scheme)
    errors = SensorErrors(accel_bias=cpn.T @ nab)
    a = align(scheme, errors, tuning=SPEC)
    # phi_N = nabla_E/g, phi_E = -nabla_N/g: roll = -nabla_E/g, pitch = +nabla_N/g, and the
    # gyrocompass heading picks up tan L phi_N: yaw = -tan L nabla_E/g
    roll, pitch, yaw = -nab[0] / G, nab[1] / G, -TAN_L * nab[0] / G
    assert a.attitude_error[0] == pytest.approx(roll, rel=0.05)
    assert a.attitude_error[1] == pytest.approx(pitch, rel=0.05)
    assert a.attitude_error[2] == pytest.approx(yaw, rel=0.05)


# -- the filter is designed from a datasheet, never from the run's errors ---------------------
@pytest.mark.parametrize("axis", ["north", "east"])
def test_an_accelerometer_bias_alone_leaves_the_textbook_tilt(axis):
    """An IMU holding only a 50 ug horizontal accelerometer bias, aligned with the default
    filter: the bias is not separable from the tilt on a static base, so the tilt is b/g
    (10.3"), pitch = +nabla_N/g, roll = -nabla_E/g, although nothing says the gyros are
    imperfect."""
    k = {"east": 0, "north": 1}[axis]
    errors = SensorErrors(accel_bias=B * np.eye(3)[k])
    a = align(get_scheme("option5"), errors)
    assert B / G / ARCSEC == pytest.approx(10.3, abs=0.05)
    expected = np.array([-B / G, 0.0, -TAN_L * B / G]) if axis == "east" else \
        np.array([0.0, B / G, 0.0])
    # the tilt to 1 %; the filter's weak separation through the Earth rate moves the other
    # angles by less than 5 % of it
    np.testing.assert_allclose(a.attitude_error, expected, rtol=0.01, atol=0.05 * B / G)


def test_an_east_gyro_bias_alone_leaves_the_gyrocompass_heading():
    """eps_E = 0.01 deg/h alone: yaw = eps_E / (omega_ie cos L) = 167" at 34.8 deg N."""
    eps_e = 0.01 * DPH
    a = align(get_scheme("option5"), SensorErrors(gyro_bias=[eps_e, 0.0, 0.0]))
    assert eps_e / W_N / ARCSEC == pytest.approx(167.0, abs=0.5)
    np.testing.assert_allclose(a.attitude_error, [0.0, 0.0, eps_e / W_N], rtol=0.01,
                               atol=0.02 * ARCSEC)


def test_the_default_filter_is_the_default_datasheets_whatever_the_errors():
    s = get_scheme("option5")
    errors = SensorErrors(accel_bias=[0.0, B, 0.0])
    sheet = AlignmentTuning.from_datasheet("default")
    assert align(s, errors, minutes=2.0).tuning == sheet
    assert sheet.datasheet == "default" and sheet.to_dict()["datasheet"] == "default"
    assert sheet.gyro_bias > 10 * WGS84.omega_ie * math.cos(DEFAULT_SITE.lat) * B / G
    from_values = AlignmentTuning.from_datasheet(SensorErrors.from_preset("default"))
    assert from_values.gyro_bias == sheet.gyro_bias and from_values.datasheet == "given values"


def test_the_alignment_study_uses_the_named_datasheet_or_the_default():
    from rinslib.studies.runs import first_stop_alignment

    s, errors = get_scheme("option5"), SensorErrors(accel_bias=[0.0, B, 0.0])
    res, predicted, tuning = first_stop_alignment(s, errors, minutes=2.0)
    assert res.tuning == tuning == AlignmentTuning.from_datasheet("default")
    np.testing.assert_allclose(predicted, [0.0, B / G, 0.0], atol=1e-9 * B / G)
    lab = first_stop_alignment(s, errors, minutes=2.0, datasheet="lab")[0]
    assert lab.tuning == AlignmentTuning.from_datasheet("lab")


def test_a_filter_told_the_gyros_are_perfect_separates_the_tilt():
    """Why the tuning must not come from the run: with a gyro-bias prior below
    omega_ie cos L nabla_N / g (6.2e-4 deg/h for 50 ug) the filter claims to split the north
    accelerometer bias from the tilt, and the pitch falls far below b/g."""
    threshold = W_N * B / G
    assert threshold / DPH == pytest.approx(6.2e-4, rel=0.01)
    told = AlignmentTuning.from_datasheet("perfect", accel_bias=B)
    assert told.gyro_bias < 0.2 * threshold
    a = align(get_scheme("option5"), SensorErrors(accel_bias=[0.0, B, 0.0]), tuning=told)
    assert abs(a.attitude_error[1]) < 0.5 * B / G


def test_coarse_error_map_matches_the_coarse_alignment():
    """The linearised coarse error (the filter's initial covariance) against the analytic
    alignment on biased mean outputs."""
    rng = np.random.default_rng(3)
    cpn = Trajectory(get_scheme("option4")).dcm(3000.0)  # a stop where p is turned against b
    w_n, f_n = WGS84.omega_ie_n(DEFAULT_SITE.lat), np.array([0.0, 0.0, G])
    eps = rng.normal(0, 0.02 * DPH, 3)
    nab = np.r_[rng.normal(0, 80 * UG, 2), 0.0]
    c = coarse_alignment(cpn.T @ (f_n + nab), cpn.T @ (w_n + eps))
    skew = np.eye(3) - c @ cpn.T  # = [phi x]
    phi = np.array([skew[2, 1], skew[0, 2], skew[1, 0]])
    pred = coarse_error_map() @ np.r_[eps, nab[:2]]
    np.testing.assert_allclose(phi, pred, rtol=0.01, atol=1e-3 * np.abs(pred).max())


def test_perfect_imu_aligns_exactly():
    a = align(get_scheme("option5"), SensorErrors.from_preset("perfect"))
    assert np.all(np.abs(a.attitude_error[:2]) < 0.01 * ARCSEC)
    assert abs(a.attitude_error[2]) < 1.0 * ARCSEC
    b = align(get_scheme("option5"), SensorErrors.from_preset("perfect"), tuning=SPEC)
    assert np.all(np.abs(b.attitude_error[:2]) < 0.01 * ARCSEC)
    assert abs(b.attitude_error[2]) < 1.0 * ARCSEC


def _reduced_level_history(tuning, p0, n):
    """The covariance of the design's two-state level loop (dv_E, psi) step by step."""
    F = np.array([[0.0, -G], [0.0, 0.0]])
    Phi, Qd = van_loan(F, np.diag([tuning.vrw ** 2, tuning.arw ** 2]), tuning.step)
    P = np.diag([0.0, p0])
    R = tuning.velocity_noise ** 2
    out = np.empty(n)
    for k in range(n):
        P = Phi @ P @ Phi.T + Qd
        K = P[:, 0] / (P[0, 0] + R)
        IKH = np.eye(2)
        IKH[:, 0] -= K
        P = IKH @ P @ IKH.T + R * np.outer(K, K)
        out[k] = P[1, 1]
    return out


@pytest.mark.parametrize("velocity_noise", [1e-3, 1e-2])
def test_level_convergence_matches_the_design(velocity_noise):
    """The observable tilt psi = phi_N - nabla_E/g converges as the filter's design says: to
    the steady state of the level loop (level_design), with its time constant."""
    tuning = AlignmentTuning(velocity_noise=velocity_noise, gyro_bias=1e-6 * DPH,
                             coarse_fraction=1.0 / 900.0)
    design = level_design(tuning)
    a = align(None, SensorErrors.from_preset("perfect"), tuning=tuning)
    e = np.eye(len(FILTER_STATES))
    av = e[FILTER_STATES.index("phi_N")] - e[FILTER_STATES.index("nabla_E")] / G
    var = np.einsum("i,kij,j->k", av, a.history.covariance, av)
    assert math.sqrt(var[-1]) == pytest.approx(design["tilt_sigma"], rel=0.05)
    # the whole history follows the two-state design loop from the same start
    p0 = (tuning.vrw / G) ** 2 / a.coarse_seconds  # the coarse window's mean noise
    ref = _reduced_level_history(tuning, p0, len(var))
    np.testing.assert_allclose(var, ref, rtol=0.02)
    # converged (within 5 % of the steady variance) after five design time constants, not
    # yet after half of one
    t, tau, pss = a.history.times, design["time_constant_s"], design["tilt_sigma"] ** 2
    assert abs(var[np.searchsorted(t, 5 * tau)] - pss) < 0.05 * pss
    assert abs(var[np.searchsorted(t, 0.5 * tau)] - pss) > 0.1 * pss


def test_heading_sigma_shrinks_and_history_is_consistent():
    a = align(get_scheme("option5"), SensorErrors.from_preset("default"))
    h = a.history
    assert h.times[-1] == pytest.approx(a.minutes * 60.0)
    np.testing.assert_allclose(h.sigma[-1], a.sigma)
    np.testing.assert_allclose(h.error[-1], a.attitude_error)
    P0 = INDICATOR_FROM_PHI @ h.covariance[0][:3, :3] @ INDICATOR_FROM_PHI.T
    assert a.sigma[2] < math.sqrt(P0[2, 2])
    # the initial state is the attitude whose errors are reported
    cpb = Trajectory(get_scheme("option5")).dcm(0.0)
    np.testing.assert_allclose(Attitude(a.initial_state.dcm @ cpb.T).euler, a.attitude_error,
                               atol=1e-12)
    q = a.initial_state.quaternion
    assert np.linalg.norm(q) == pytest.approx(1.0)
    assert a.covariance.shape == (3, 3) and np.allclose(a.covariance, a.covariance.T)


def test_same_seed_same_result():
    s = get_scheme("option5")
    a, b = align(s, SensorErrors.from_preset("lab"), seed=7), align(s, SensorErrors.from_preset("lab"), seed=7)
    np.testing.assert_array_equal(a.attitude_error, b.attitude_error)
    np.testing.assert_array_equal(a.initial_state.quaternion, b.initial_state.quaternion)
    assert a.errors == b.errors
    c = align(s, SensorErrors.from_preset("lab"), seed=8)
    assert not np.array_equal(a.attitude_error, c.attitude_error)


def test_noise_scatter_matches_the_filter_covariance():
    """Noise only, filter told the biases are negligible: the scatter of the errors over 20
    seeds against the filter's sigma, within the 99.9 % chi-square range of 20 samples
    (0.54 .. 1.5)."""
    tuning = AlignmentTuning(gyro_bias=1e-5 * DPH, accel_bias=0.1 * UG)
    errors = SensorErrors.from_preset("default").noise_only()
    res = [align(None, errors, seed=s, tuning=tuning, history=False) for s in range(20)]
    rms = np.sqrt(np.mean([r.attitude_error ** 2 for r in res], axis=0))
    ratio = rms / res[0].sigma
    assert np.all((ratio > 0.54) & (ratio < 1.5)), ratio


@pytest.mark.parametrize("kw", [dict(minutes=0), dict(minutes=-1.0), dict(minutes=float("nan")),
                                dict(minutes=float("inf")), dict(minutes=0.01),
                                dict(minutes=15.001), dict(imu_rate=0.0),
                                dict(imu_rate=3.0), dict(seed=-1), dict(seed=1.5),
                                dict(disturbance=-1.0), dict(disturbance=float("nan"))])
def test_bad_input_is_refused(kw):
    with pytest.raises(ValueError):
        align(get_scheme("option5"), SensorErrors.from_preset("default"), **kw)


@pytest.mark.parametrize("kw", [dict(velocity_noise=0.0), dict(arw=-1.0),
                                dict(gyro_bias=float("nan")), dict(coarse_fraction=1.0)])
def test_bad_tuning_is_refused(kw):
    with pytest.raises(ValueError):
        AlignmentTuning(**kw)


@pytest.mark.parametrize("preset", ["default", "calibrated"])
def test_deterministic_errors_leave_the_predicted_attitude(preset):
    """Every constant error of a preset (biases, scale factors, misalignments) acts through
    the equivalent biases at the first stop: the alignment leaves the analytic errors."""
    s = get_scheme("option5")
    errors = SensorErrors.from_preset(preset).deterministic()
    a = align(s, errors, tuning=AlignmentTuning.from_datasheet(SensorErrors.from_preset(preset)))
    pred = predicted_error(s, errors)
    np.testing.assert_allclose(a.attitude_error, pred, rtol=0.05)
    np.testing.assert_allclose(a.coarse_error, pred, rtol=0.01)


# -- the command line ---------------------------------------------------------------------------
def _cli(argv, capsys, monkeypatch):
    import rinslib.cli as cli

    if "align" not in cli.COMMANDS:  # until the command table lists it
        from rinslib.cli import align as module
        real = cli._module
        monkeypatch.setitem(cli.COMMANDS, "align", ("align", "static alignment"))
        monkeypatch.setattr(cli, "_module", lambda path: module if path == "align" else real(path))
    rc = cli.main(["align", *argv])
    out, err = capsys.readouterr()
    return rc, out, err


def test_cli_align_json_is_the_library(capsys, monkeypatch):
    import json

    rc, out, err = _cli(["--minutes", "5", "--preset", "lab", "--seed", "3", "--json"], capsys,
                        monkeypatch)
    assert rc == 0 and err == ""
    rec = json.loads(out)
    a = align(get_scheme("option5"), SensorErrors.from_preset("lab"), minutes=5.0, seed=3,
              tuning=AlignmentTuning.from_datasheet("lab"))
    for i, name in enumerate(("roll", "pitch", "yaw")):
        assert rec[f"{name}_arcsec"] == pytest.approx(a.attitude_error[i] / ARCSEC, abs=1e-9)
        assert rec["sigma_arcsec"][name] == pytest.approx(a.sigma[i] / ARCSEC, rel=1e-9)
    assert rec["minutes"] == 5.0 and rec["scheme"] == "option5" and rec["seed"] == 3
    pred = predicted_error(get_scheme("option5"), a.errors) / ARCSEC
    assert rec["predicted_arcsec"]["yaw"] == pytest.approx(pred[2], rel=1e-9)


def test_cli_align_file_with_a_north_accelerometer_bias(tmp_path, capsys, monkeypatch):
    """The file names no sensor class: the filter is the default datasheet's, and the pitch
    is the textbook b/g; a named preset is its own datasheet."""
    import json

    path = tmp_path / "imu.json"
    path.write_text(json.dumps({"accel_bias_ug": [0.0, 50.0, 0.0]}))
    rc, out, err = _cli(["--imu", str(path), "--json"], capsys, monkeypatch)
    rec = json.loads(out)
    assert rc == 0 and rec["tuning"]["datasheet"] == "default"
    assert rec["pitch_arcsec"] == pytest.approx(B / G / ARCSEC, rel=0.01)
    rc, out, _ = _cli(["--preset", "lab", "--minutes", "2", "--json"], capsys, monkeypatch)
    assert rc == 0 and json.loads(out)["tuning"]["datasheet"] == "lab"


def test_cli_align_table(capsys, monkeypatch):
    rc, out, err = _cli(["--minutes", "2", "--scheme", "option1"], capsys, monkeypatch)
    assert rc == 0
    assert out.splitlines()[0].startswith("option1 (recovered): alignment 2 min")
    assert [line.split()[0] for line in out.splitlines()[2:5]] == ["roll", "pitch", "yaw"]


@pytest.mark.parametrize("argv, option", [
    (["--minutes", "0"], "--minutes"), (["--minutes", "-3"], "--minutes"),
    (["--minutes", "nan"], "--minutes"), (["--minutes", "inf"], "--minutes"),
    (["--minutes", "0.001"], "--minutes"), (["--minutes", "0.0101"], "--minutes"),
    (["--minutes", "1e9"], "--minutes"), (["--preset", "nope"], "--preset"),
    (["--imu", "/no/such/file.json"], "--imu"), (["--seed", "-1"], "--seed"),
    (["--imu-rate", "0"], "--imu-rate"), (["--imu-rate", "nan"], "--imu-rate"),
    (["--imu-rate", "3"], "--imu-rate"), (["--scheme", "option9"], "--scheme"),
    (["--imu", '{"arw_dpsh": -1}'], "--imu")])
def test_cli_align_bad_input_is_one_line(argv, option, capsys, monkeypatch):
    rc, out, err = _cli(argv, capsys, monkeypatch)
    assert rc == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and option in lines[0], err


# -- the linear map (for the linear-model experiments) -----------------------------------------
@pytest.mark.parametrize("preset", ["default", "calibrated"])
def test_alignment_map_is_the_nonlinear_alignment(preset):
    from rinslib.alignment import alignment_map
    from rinslib.errormodel import parameter_vector

    s = get_scheme("option5")
    spec = SensorErrors.from_preset(preset)
    tuning = AlignmentTuning.from_datasheet(preset)
    m = alignment_map(s, spec, tuning=tuning)
    errors = spec.deterministic()
    a = align(s, errors, tuning=tuning)
    np.testing.assert_allclose(m.error(parameter_vector(errors)), a.attitude_error, rtol=0.01,
                               atol=0.05 * ARCSEC)
    np.testing.assert_allclose(m.A_gm, m.A[:, list(BIAS_PARAMS)])


def test_alignment_map_noise_is_the_scatter_of_the_alignment():
    """The map's noise covariance (the filter's gains driven by the true noise) against the
    scatter of the nonlinear alignment over 20 seeds (99.9 % chi-square range 0.54 .. 1.5)."""
    from rinslib.alignment import alignment_map

    spec = SensorErrors.from_preset("default")
    tuning = AlignmentTuning.from_datasheet("default")
    m = alignment_map(get_scheme("option1"), spec, tuning=tuning)
    res = [align(None, spec.noise_only(), seed=s, tuning=tuning, history=False)
           for s in range(20)]
    rms = np.sqrt(np.mean([r.attitude_error ** 2 for r in res], axis=0))
    ratio = rms / np.sqrt(np.diag(m.noise_cov))
    assert np.all((ratio > 0.54) & (ratio < 1.5)), ratio


def test_cli_align_start_and_axis_are_the_started_scheme(capsys, monkeypatch):
    import json

    rc, out, _ = _cli(["--minutes", "3", "--scheme", "option4", "--start", "5", "--inner-axis",
                       "x", "--json"], capsys, monkeypatch)
    rec = json.loads(out)
    a = align(get_scheme("option4").with_inner_axis("x").with_start(5), SensorErrors.from_preset("default"), minutes=3.0)
    assert rc == 0 and rec["start"] == 5 and rec["inner_axis"] == "x"
    assert rec["yaw_arcsec"] == pytest.approx(a.attitude_error[2] / ARCSEC, abs=1e-9)
    rc, _, err = _cli(["--scheme", "option4", "--start", "33"], capsys, monkeypatch)
    assert rc == 2 and "--start" in err and len(err.strip().splitlines()) == 1


def test_cli_align_runaway_is_refused_before_the_work(capsys, monkeypatch):
    rc, out, err = _cli(["--minutes", "1440", "--imu-rate", "100000"], capsys, monkeypatch)
    assert rc == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "alignment" in err and "memory" in err


def test_turntable_positioning_error_enters_through_the_encoder():
    """A perfect IMU at a stop with a positioning error: the alignment finds the true IMU
    attitude, and the carrier attitude through the encoder carries the stop's encoder error."""
    from rinslib.turntable import Turntable

    tt = Turntable(positioning_error=5.0 * ARCSEC, positioning_seed=2)
    s = get_scheme("option5").with_start(7)
    traj = Trajectory(s, tt)
    expected = Attitude(traj.dcm(0.0) @ traj.encoder_dcm(0.0).T).euler
    assert np.abs(expected).max() > 1.0 * ARCSEC
    a = align(s, SensorErrors.from_preset("perfect"), turntable=tt)
    np.testing.assert_allclose(a.attitude_error, expected, atol=0.01 * ARCSEC)
    np.testing.assert_allclose(a.initial_state.dcm, traj.dcm(0.0), atol=0.01 * ARCSEC)
    # at stop 1 (the encoder zero) nothing changes
    b = align(get_scheme("option5"), SensorErrors.from_preset("perfect"), turntable=tt)
    assert np.all(np.abs(b.attitude_error) < 0.01 * ARCSEC)
