"""The sensor-error presets and where each of their values comes from.

Every preset is a dict in the JSON format of :mod:`rinslib.sensors` (engineering units:
deg/h, ppm, arcsec, ug, deg/sqrt(h), ug/sqrt(Hz), s); :meth:`rinslib.sensors.SensorErrors.
from_preset` converts it to SI. Provenance strings say, per JSON key, whether a value is
the paper's or **assumed** (``book/conventions.md``, "Parameters and assumed values").

``default``
    Inertial-grade values (PSINS ``imuerrset.m`` "typical inertial grade"); only the 50 ug
    accelerometer bias is the paper's.
``calibrated``
    As ``default`` with scale factors (2 ppm) and misalignments (1.5 arcsec) at residual
    levels after a laboratory calibration (assumed).
``lab``
    The laboratory test of the paper's Section 7 (:data:`LAB_PROVENANCE`): a FOG IMU with
    quartz accelerometers of the 50 ug class (both stated by the paper), every other value
    assumed: a constant bias (the same every run), a turn-on bias drawn per run from a
    repeatability spread, a first-order Gauss-Markov bias instability, white noise, and
    scale factors and misalignments at calibrated residual levels. The paper holds the
    temperature at 20 deg C; there is no thermal model (:data:`LAB_TEMPERATURE_NOTE`). The
    turntable of the lab test (rate resolution, encoder accuracy) is a
    :class:`rinslib.turntable.Turntable`, not part of the sensor errors: :func:`lab_turntable`
    (:data:`LAB_TURNTABLE_PROVENANCE`).
``perfect``
    All zero.
"""
from __future__ import annotations

from .turntable import Turntable

__all__ = ["PRESETS", "DEFAULT_PROVENANCE", "CALIBRATED_PROVENANCE", "LAB_PROVENANCE",
           "PROVENANCE", "LAB_TEMPERATURE_NOTE", "LAB_TURNTABLE", "LAB_TURNTABLE_PROVENANCE",
           "lab_turntable"]

PRESETS = {
    "default": {
        "gyro_bias_dph": [0.01] * 3, "gyro_sf_ppm": [10.0] * 3,
        "gyro_misalignment_arcsec": [10.0] * 6,
        "accel_bias_ug": [50.0] * 3, "accel_sf_ppm": [10.0] * 3,
        "accel_misalignment_arcsec": [10.0] * 6,
        "arw_dpsh": 0.001, "vrw_ugpshz": 10.0,
    },
    "calibrated": {
        "gyro_bias_dph": [0.01] * 3, "gyro_sf_ppm": [2.0] * 3,
        "gyro_misalignment_arcsec": [1.5] * 6,
        "accel_bias_ug": [50.0] * 3, "accel_sf_ppm": [2.0] * 3,
        "accel_misalignment_arcsec": [1.5] * 6,
        "arw_dpsh": 0.001, "vrw_ugpshz": 10.0,
    },
    "lab": {
        "gyro_bias_dph": [0.01] * 3, "gyro_bias_repeat_dph": 0.005,
        "gyro_gm_sigma_dph": 0.003, "gyro_gm_tau_s": 1800.0,
        "gyro_sf_ppm": [2.0] * 3, "gyro_misalignment_arcsec": [1.5] * 6,
        "accel_bias_ug": [50.0] * 3, "accel_bias_repeat_ug": 20.0,
        "accel_gm_sigma_ug": 5.0, "accel_gm_tau_s": 1800.0,
        "accel_sf_ppm": [2.0] * 3, "accel_misalignment_arcsec": [1.5] * 6,
        "arw_dpsh": 0.001, "vrw_ugpshz": 10.0,
    },
    "perfect": {},
}
"""The presets, name -> JSON dict (engineering units; a missing key means zero)."""

DEFAULT_PROVENANCE = {
    "gyro_bias_dph": "assumed (PSINS imuerrset typical inertial grade)",
    "gyro_sf_ppm": "assumed (PSINS imuerrset)",
    "gyro_misalignment_arcsec": "assumed (PSINS imuerrset)",
    "accel_bias_ug": "paper (50 ug; same value on all three axes assumed)",
    "accel_sf_ppm": "assumed (PSINS imuerrset)",
    "accel_misalignment_arcsec": "assumed (PSINS imuerrset)",
    "arw_dpsh": "assumed (PSINS imuerrset)",
    "vrw_ugpshz": "assumed (PSINS imuerrset)",
}
"""Where each ``default`` value comes from (``book/conventions.md``,
"Parameters and assumed values")."""

CALIBRATED_PROVENANCE = dict(
    DEFAULT_PROVENANCE,
    gyro_sf_ppm="assumed (residual after a laboratory calibration)",
    gyro_misalignment_arcsec="assumed (residual after a laboratory calibration)",
    accel_sf_ppm="assumed (residual after a laboratory calibration)",
    accel_misalignment_arcsec="assumed (residual after a laboratory calibration)")
"""Where each ``calibrated`` value comes from."""

LAB_PROVENANCE = {
    "gyro_bias_dph": "assumed (FOG of navigation grade: the paper states a FOG IMU, not "
                     "its bias); the constant part, the same in every run",
    "gyro_bias_repeat_dph": "assumed (FOG turn-on bias repeatability, 1 sigma, drawn per run)",
    "gyro_gm_sigma_dph": "assumed (FOG bias instability, first-order Gauss-Markov, "
                         "steady-state 1 sigma)",
    "gyro_gm_tau_s": "assumed (correlation time of the FOG bias instability)",
    "gyro_sf_ppm": "assumed (residual after a laboratory calibration, as 'calibrated')",
    "gyro_misalignment_arcsec": "assumed (residual after a laboratory calibration, as "
                                "'calibrated')",
    "accel_bias_ug": "paper (quartz accelerometers of the 50 ug class; same value on all "
                     "three axes assumed)",
    "accel_bias_repeat_ug": "assumed (quartz accelerometer turn-on bias repeatability, "
                            "1 sigma, drawn per run)",
    "accel_gm_sigma_ug": "assumed (accelerometer bias instability, first-order "
                         "Gauss-Markov, steady-state 1 sigma)",
    "accel_gm_tau_s": "assumed (correlation time of the accelerometer bias instability)",
    "accel_sf_ppm": "assumed (residual after a laboratory calibration, as 'calibrated')",
    "accel_misalignment_arcsec": "assumed (residual after a laboratory calibration, as "
                                 "'calibrated')",
    "arw_dpsh": "assumed (FOG angle random walk, as 'default')",
    "vrw_ugpshz": "assumed (velocity random walk, as 'default')",
}
"""Where each ``lab`` value comes from: the paper states a FOG IMU and quartz
accelerometers of the 50 ug class; everything else is assumed."""

LAB_TEMPERATURE_NOTE = ("temperature held at 20 deg C (the paper's laboratory condition); "
                        "no thermal model: no temperature-dependent error is simulated")
"""The thermal condition of the ``lab`` preset (stated by the paper, not modelled)."""

PROVENANCE = {"default": DEFAULT_PROVENANCE, "calibrated": CALIBRATED_PROVENANCE,
              "lab": LAB_PROVENANCE, "perfect": {}}
"""Provenance per preset name (JSON key -> text); ``perfect`` has no values."""

LAB_TURNTABLE = {"rate_dps": 10.0, "accel_dps2": 10.0, "dwell_s": 60.0,
                 "rate_resolution_dps": 0.0001, "positioning_error_arcsec": 2.0,
                 "positioning_seed": 0}
"""The laboratory turntable in the arguments of :meth:`rinslib.turntable.Turntable.
from_degrees` (deg/s, deg/s^2, s, deg/s, arcsec)."""

LAB_TURNTABLE_PROVENANCE = {
    "rate_dps": "assumed (as the default turntable)",
    "accel_dps2": "assumed (as the default turntable)",
    "dwell_s": "assumed (as the default turntable)",
    "rate_resolution_dps": "paper (0.0001 deg/s)",
    "positioning_error_arcsec": "assumed (encoder accuracy of a precision turntable, 1 sigma "
                                "per stop angle)",
    "positioning_seed": "project decision (one fixed encoder pattern)",
}
"""Where each value of :data:`LAB_TURNTABLE` comes from: only the rate resolution is the
paper's."""


def lab_turntable(**overrides) -> Turntable:
    """The turntable of the laboratory test (:data:`LAB_TURNTABLE`).

    Parameters
    ----------
    **overrides
        Keys of :data:`LAB_TURNTABLE` to change (same units), e.g. ``positioning_seed``.

    Returns
    -------
    rinslib.turntable.Turntable
        Rate 10 deg/s, acceleration 10 deg/s^2, dwell 60 s (assumed), rate resolution
        0.0001 deg/s (the paper's), positioning error 2 arcsec (assumed), in SI.

    Raises
    ------
    TypeError
        For a key that is not in :data:`LAB_TURNTABLE`.
    ValueError
        For a value out of its range (:class:`rinslib.turntable.Turntable`).
    """
    unknown = set(overrides) - set(LAB_TURNTABLE)
    if unknown:
        raise TypeError(f"unknown lab turntable key(s) {sorted(unknown)}; known: "
                        f"{', '.join(LAB_TURNTABLE)}")
    return Turntable.from_degrees(**dict(LAB_TURNTABLE, **overrides))
