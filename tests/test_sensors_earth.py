"""SensorErrors (units, JSON, presets, matrices) and the Earth model (WGS-84, PSINS)."""
import json
import math

import numpy as np
import pytest

from rinslib.earth import PSINS, WGS84, Earth, Site
from rinslib.sensors import SensorErrors, misalignment_matrix
from rinslib.terms import MISALIGNMENT_INDEX
from rinslib.units import ARCSEC, DPH, UG


def test_default_preset_units():
    e = SensorErrors.from_preset("default")
    assert np.allclose(e.gyro_bias, 0.01 * math.pi / 180 / 3600)
    assert np.allclose(e.accel_bias, 50e-6 * 9.80665)
    assert np.allclose(e.gyro_sf, 10e-6) and np.allclose(e.accel_sf, 10e-6)
    assert np.allclose(e.gyro_misalignment, 10 / 3600 * math.pi / 180)
    assert math.isclose(e.arw, 0.001 * math.pi / 180 / 60)
    assert math.isclose(e.vrw, 10e-6 * 9.80665)
    assert SensorErrors.from_preset("perfect").is_zero()


def test_json_roundtrip_and_missing_keys(tmp_path):
    e = SensorErrors.from_preset("default")
    path = tmp_path / "e.json"
    e.to_json(path)
    assert SensorErrors.from_json(str(path)) == e
    assert SensorErrors.from_json(e.to_json()) == e
    only = SensorErrors.from_json({"accel_bias_ug": [0, 50, 0]})
    assert np.allclose(only.accel_bias, [0, 50 * UG, 0])
    assert not np.any(only.gyro_bias) and only.arw == 0


@pytest.mark.parametrize("bad, msg", [
    ({"gyro_bias": [1, 2, 3]}, "unknown"),
    ({"gyro_bias_dph": [1, 2]}, "3 numbers"),
    ({"gyro_misalignment_arcsec": [1] * 5}, "6 numbers"),
    ({"arw_dpsh": "x"}, "number"),
    ({"arw_dpsh": -1}, ">= 0"),
    ({"accel_bias_ug": [1, float("nan"), 0]}, "non-finite"),
    ("{not json", "malformed"),
    ("no_such_preset_or_file", "neither a preset"),
    ("[1, 2]", "JSON object"),
])
def test_bad_error_input(bad, msg):
    with pytest.raises(ValueError, match=msg):
        if isinstance(bad, str) and bad.startswith("["):
            SensorErrors.from_dict(json.loads(bad))
        else:
            SensorErrors.from_json(bad)


def test_misalignment_order():
    vals = np.arange(1.0, 7.0)
    m = misalignment_matrix(vals)
    assert m[1, 2] == 1 and m[2, 1] == 2 and m[2, 0] == 3
    assert m[0, 2] == 4 and m[0, 1] == 5 and m[1, 0] == 6
    assert np.all(np.diag(m) == 0)
    e = SensorErrors(gyro_sf=[1e-5, 2e-5, 3e-5], gyro_misalignment=vals * ARCSEC)
    M = e.gyro_matrix()
    assert np.allclose(np.diag(M), [1e-5, 2e-5, 3e-5])
    # y gyro sees a z input through dA[1, 2] ("yz")
    assert math.isclose((M @ [0, 0, 1.0])[1], 1 * ARCSEC)
    assert len(MISALIGNMENT_INDEX) == 6


def test_draw_statistics():
    sd = SensorErrors.from_preset("default")
    rng = np.random.default_rng(1)
    draws = np.array([sd.draw(rng).gyro_bias for _ in range(4000)])
    assert abs(draws.std() / (0.01 * DPH) - 1) < 0.03
    assert abs(draws.mean()) < 0.05 * 0.01 * DPH


def test_earth_wgs84_values():
    # equator and pole normal gravity are the Somigliana constants
    assert math.isclose(WGS84.gravity(0.0), 9.7803253359, rel_tol=1e-12)
    assert math.isclose(WGS84.gravity(math.pi / 2), 9.8321849378, rel_tol=1e-9)
    rm, rn = WGS84.radii(0.0)
    assert math.isclose(rn, 6378137.0) and math.isclose(rm, 6378137.0 * (1 - WGS84.e2))
    # free-air gradient about -3.086e-6 s^-2
    dg = (WGS84.gravity(0.6, 1000.0) - WGS84.gravity(0.6, 0.0)) / 1000.0
    assert abs(dg + 3.086e-6) < 0.01e-6
    # the PSINS series (an older normal-gravity formula) agrees with Somigliana to < 10 ug
    lat = np.radians(np.linspace(-80, 80, 17))
    assert np.max(np.abs(PSINS.gravity(lat, 100) - WGS84.gravity(lat, 100))) < 1e-4
    assert abs(WGS84.schuler_period(math.radians(34.8)) / 60 - 84.4) < 0.1
    w = WGS84.omega_ie_n(0.5)
    assert math.isclose(np.linalg.norm(w), 7.292115e-5)


def test_earth_and_site_bad_input():
    with pytest.raises(ValueError):
        Earth(a=-1)
    with pytest.raises(ValueError):
        Earth(gravity_model="x")
    with pytest.raises(ValueError):
        Site.from_degrees(90.0, 0.0)


def test_sensor_json_accepts_numpy_scalars_and_refuses_huge_integers():
    import numpy as np
    from rinslib.sensors import SensorErrors
    a = SensorErrors.from_json({"gyro_bias_dph": [np.float32(0.01), np.int64(0), 0.0]})
    b = SensorErrors.from_json({"gyro_bias_dph": [0.01, 0, 0]})
    assert np.allclose(a.gyro_bias, b.gyro_bias, rtol=1e-7)
    with pytest.raises(ValueError, match="gyro_bias_dph.*too large"):
        SensorErrors.from_json({"gyro_bias_dph": [10 ** 400, 0, 0]})
    with pytest.raises(ValueError, match="gyro_bias_dph.*list of 3 numbers"):
        SensorErrors.from_json({"gyro_bias_dph": [True, 0, 0]})


# ---- laboratory terms ------------------------------------------------------------------------
def test_lab_preset_units_provenance_and_json():
    from rinslib.sensors import LAB_KEYS, LAB_PROVENANCE, PROVENANCE, provenance
    e = SensorErrors.from_preset("lab")
    assert math.isclose(e.gyro_gm_sigma, 0.003 * DPH) and e.gyro_gm_tau == 1800.0
    assert math.isclose(e.accel_bias_repeat, 20 * UG) and np.allclose(e.accel_bias, 50 * UG)
    assert np.allclose(e.gyro_sf, 2e-6) and np.allclose(e.gyro_misalignment, 1.5 * ARCSEC)
    assert e.has_markov and e.has_repeat and not e.is_zero()
    # every value has a provenance; only the accelerometer class is the paper's
    assert set(LAB_PROVENANCE) == set(e.to_dict())
    assert [k for k, v in LAB_PROVENANCE.items() if v.startswith("paper")] == ["accel_bias_ug"]
    assert provenance(e) == LAB_PROVENANCE and provenance(e.scaled(2)) is None
    assert provenance(SensorErrors.from_preset("default")) == PROVENANCE["default"]
    assert SensorErrors.from_json(e.to_json()) == e
    # absent lab terms leave the JSON record as it was
    assert not set(LAB_KEYS) & set(SensorErrors.from_preset("default").to_dict())
    sig, tau = e.markov()
    assert np.allclose(sig, np.repeat([0.003 * DPH, 5 * UG], 3)) and np.all(tau == 1800.0)
    # variants: noise-free keeps no random term, scaling keeps the correlation times
    det = e.deterministic()
    assert not det.has_markov and not det.has_repeat and det.arw == 0
    s2 = e.scaled(2.0)
    assert s2.gyro_gm_tau == 1800.0 and math.isclose(s2.gyro_bias_repeat, 2 * e.gyro_bias_repeat)
    assert e.noise_only().gyro_gm_sigma == e.gyro_gm_sigma and not np.any(e.noise_only().gyro_bias)
    drawn = SensorErrors.from_preset("default").draw(np.random.default_rng(0), mean=e.noise_only())
    assert drawn.accel_gm_sigma == e.accel_gm_sigma


def test_turn_on_draw():
    e = SensorErrors(gyro_bias=[1e-7] * 3, gyro_bias_repeat=1e-8, accel_bias_repeat=1e-4)
    rng = np.random.default_rng(3)
    draws = [e.turn_on(rng) for _ in range(3000)]
    g = np.array([d.gyro_bias for d in draws])
    a = np.array([d.accel_bias for d in draws])
    assert abs(g.std() / 1e-8 - 1) < 0.04 and abs(g.mean() / 1e-7 - 1) < 0.01
    assert abs(a.std() / 1e-4 - 1) < 0.04
    assert not draws[0].has_repeat
    plain = SensorErrors(gyro_bias=[1e-7] * 3)
    assert plain.turn_on(rng) is plain


@pytest.mark.parametrize("bad, msg", [
    ({"gyro_gm_sigma_dph": -0.01, "gyro_gm_tau_s": 100}, "'gyro_gm_sigma_dph' must be >= 0"),
    ({"accel_gm_sigma_ug": 5, "accel_gm_tau_s": -1}, "'accel_gm_tau_s' must be >= 0"),
    ({"accel_gm_sigma_ug": 5}, "'accel_gm_tau_s' must be > 0 when 'accel_gm_sigma_ug'"),
    ({"gyro_gm_sigma_dph": 0.01, "gyro_gm_tau_s": 0}, "'gyro_gm_tau_s' must be > 0"),
    ({"gyro_gm_sigma_dph": float("nan"), "gyro_gm_tau_s": 1}, "gyro_gm_sigma_dph.*non-finite"),
    ({"gyro_bias_repeat_dph": -1}, "'gyro_bias_repeat_dph' must be >= 0"),
    ({"accel_bias_repeat_ug": float("inf")}, "accel_bias_repeat_ug.*non-finite"),
    ({"gyro_gm_tau_s": [1, 2]}, "gyro_gm_tau_s.*one value"),
    ('{"gyro_gm_sigma_dph": NaN, "gyro_gm_tau_s": 1}', "non-finite"),
])
def test_bad_lab_terms(bad, msg):
    with pytest.raises(ValueError, match=msg):
        SensorErrors.from_json(bad)


def test_bad_lab_attributes():
    with pytest.raises(ValueError, match="gyro_gm_tau must be > 0 when gyro_gm_sigma > 0"):
        SensorErrors(gyro_gm_sigma=1e-8)
    with pytest.raises(ValueError, match="accel_bias_repeat must be a finite number >= 0"):
        SensorErrors(accel_bias_repeat=-1.0)
    assert SensorErrors(gyro_gm_tau=10.0).is_zero()
