"""rinslib.evaluate: one result object per scheme, against the models it gathers and known
results (the readings table, linearity of the error model, the nonlinear simulation)."""
import json
import math

import numpy as np
import pytest

import rinslib
from rinslib import Scheme, SensorErrors, Turntable, evaluate
from rinslib.units import INDICATOR_NAMES


@pytest.fixture(scope="module")
def option1():
    return evaluate(rinslib.get_scheme("option1"), hours=6.0)


def test_record_is_strict_json_with_every_section(option1):
    d = option1.to_dict()
    text = json.dumps(d, allow_nan=False)  # finite numbers only
    assert set(d) == {"scheme", "status", "settings", "properties", "residuals", "velocity",
                      "linear", "monte_carlo"}
    assert d["scheme"] == "option1" and d["status"] == "recovered" and d["monte_carlo"] is None
    assert set(d["linear"]) == {"a", "b"}
    assert set(d["linear"]["b"]["max_rms"]) == set(INDICATOR_NAMES)
    assert json.loads(text)["settings"]["rate_dps"] == pytest.approx(10.0)


def test_properties_and_residuals_match_the_known_readings_table(option1):
    # Option 1 read as base rotations: cumulative 720/720 deg, and the maximum scale-factor
    # residual (x, y, z) is (0, 4, 4) in units of pi (conventions chapter, readings table).
    assert option1.properties["max_cumulative_deg"] == {"z": 720.0, "y": 720.0}
    sf = option1.residuals["scale"]["max"]
    assert [sf[a] / math.pi for a in "xyz"] == pytest.approx([0.0, 4.0, 4.0], abs=1e-9)


def test_case_a_is_linear_in_the_constant_errors():
    s = rinslib.get_scheme("option2")
    base = SensorErrors.from_json({"gyro_bias_dph": [0.01] * 3, "accel_bias_ug": [50] * 3})
    double = SensorErrors.from_json({"gyro_bias_dph": [0.02] * 3, "accel_bias_ug": [100] * 3})
    e1 = evaluate(s, errors=base, hours=3.0).linear["a"]["max_abs_mean"]
    e2 = evaluate(s, errors=double, hours=3.0).linear["a"]["max_abs_mean"]
    for k in INDICATOR_NAMES:
        assert e2[k] == pytest.approx(2.0 * e1[k], rel=1e-9)
    assert e1["lat_m"] > 1.0  # the bias does produce an error


def test_perfect_imu_gives_zero_indicators():
    ev = evaluate(rinslib.get_scheme("option4"), errors=SensorErrors.from_preset("perfect"),
                  hours=2.0)
    for case in ("a", "b"):
        assert all(v == 0.0 for v in ev.linear[case]["max_rms"].values())


def test_case_b_rms_dominates_its_lower_bound(option1):
    b = option1.linear["b"]
    for k in INDICATOR_NAMES:
        assert b["max_rms"][k] >= b["max_lower_bound"][k] - 1e-12


def test_frame_holds_every_number(option1):
    df = option1.to_frame()
    assert list(df.columns) == ["section", "quantity", "component", "value", "unit"]
    n_res = 3 * 2 * 3                      # errors x (max, mean) x axes
    n_vel = 5 * 3 * 2                      # sources x (max, mean, final) x (east, north)
    n_lin = 2 * 5 * 7                      # cases x figures x indicators
    assert len(df) == n_res + n_vel + n_lin
    assert np.isfinite(df["value"]).all()


def test_user_scheme_and_type_errors():
    mine = Scheme.from_sequence("E E G G F F H H H H F F G G E E", name="mine")
    ev = evaluate(mine, Turntable.from_degrees(10, 10, 30), hours=1.0)
    assert ev.properties["positions"] == 16 and ev.settings["dwell_s"] == 30.0
    with pytest.raises(TypeError, match="get_scheme"):
        evaluate("option5")
    with pytest.raises(TypeError, match="Turntable"):
        evaluate(mine, turntable=(1, 2, 3))
    with pytest.raises(ValueError, match="hours"):
        evaluate(mine, hours=0)
    with pytest.raises(ValueError, match="case"):
        evaluate(mine, case="c")


def test_monte_carlo_on_request_agrees_with_the_linear_model():
    # Constant errors only (no noise): every Monte Carlo run is the same deterministic run,
    # and the nonlinear simulation must follow the linear model's mean closely over 1 h.
    errs = SensorErrors.from_json({"gyro_bias_dph": [0.01] * 3, "accel_bias_ug": [50] * 3,
                                   "gyro_misalignment_arcsec": [10] * 6})
    ev = evaluate(rinslib.get_scheme("option1"), errors=errs, hours=1.0, monte_carlo=True,
                  runs=2, seed=3)
    mc = ev.monte_carlo
    assert mc["runs"] == 2 and mc["case"] == "a" and mc["metric"] == "max"
    lin = ev.linear["a"]["max_abs_mean"]
    for k in ("lat_m", "lon_m", "ve_mps", "vn_mps"):
        assert mc["summary"][k]["mean"] == pytest.approx(lin[k], rel=0.02)


def test_a_huge_linear_grid_is_refused_by_its_estimate():
    from rinslib.validation import ResourceLimitError
    s = rinslib.get_scheme("option1")
    with pytest.raises(ResourceLimitError, match="force"):
        evaluate(s, hours=1e6)
