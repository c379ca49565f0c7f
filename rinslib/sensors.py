"""IMU sensor errors as one value object, SI inside, engineering units at the edge.

Error model (both triads, in the IMU frame p)::

    omega_meas = (I + dK_g + dA_g) omega_true + b_g + G f_true + n_g,   n_g: ARW, white
    f_meas     = (I + dK_a + dA_a) f_true     + b_a + n_a,              n_a: VRW, white

``dK = diag(sf_x, sf_y, sf_z)`` (scale-factor errors) and ``dA`` is the off-diagonal
installation (misalignment) matrix; ``G`` is the g-sensitive gyro bias (a full 3x3 matrix,
zero unless given). Six misalignment values are given in the order

    (yz, zy, zx, xz, xy, yx)  ->  dA[1,2], dA[2,1], dA[2,0], dA[0,2], dA[0,1], dA[1,0]

meaning ``output_i += dA[i, j] * input_j`` (``yz``: the y sensor sees the z input).

Laboratory terms (the ``lab`` preset), one value each, the same on the three axes, zero
(absent) by default: a turn-on bias ``b_g(run) = b_g + gyro_bias_repeat n``, ``n ~ N(0, I)``
drawn once per run, and a first-order Gauss-Markov bias instability ``m_g(t)`` added to
``omega_meas`` (per axis ``dm = -m / tau dt + sigma sqrt(2 / tau) dW``, steady-state
standard deviation ``sigma``, autocorrelation ``sigma^2 exp(-|dt| / tau)``, stationary from
the start); the same for the accelerometers.

JSON keys (the only place engineering units appear; the key's suffix is its unit; one
key per attribute of :class:`SensorErrors`, from the term table :mod:`rinslib.terms`):
``gyro_bias_dph``, ``gyro_sf_ppm`` (3 values, x y z), ``gyro_misalignment_arcsec`` (6, the
order above), ``accel_bias_ug``, ``accel_sf_ppm``, ``accel_misalignment_arcsec``, ``gyro_gsens_dphpg``
(9 values, deg/h per g, row-major: ``G[i, j]`` the bias of gyro i per g of specific force
along j; listed only when nonzero); one value
each: ``arw_dpsh`` (deg/sqrt(h)), ``vrw_ugpshz`` (ug/sqrt(Hz)), ``gyro_gm_sigma_dph`` and
``gyro_gm_tau_s`` (bias instability sigma and its correlation time, > 0 when the sigma is),
``accel_gm_sigma_ug``, ``accel_gm_tau_s``, ``gyro_bias_repeat_dph`` and
``accel_bias_repeat_ug`` (turn-on bias spread, 1 sigma).
A missing key means zero; an unknown key is an error. 1 ug = 1e-6 * 9.80665 m/s^2.
Presets (:data:`PRESETS`, their provenance in :data:`PROVENANCE`): ``default`` -- the
**assumed** values of the conventions chapter (``book/conventions.md``, "Parameters and
assumed values"; PSINS ``imuerrset.m`` "typical inertial grade"; only the 50 ug
accelerometer bias is the paper's), ``calibrated``, ``lab`` (the laboratory test: FOG IMU,
quartz accelerometers of the 50 ug class, the rest assumed; no thermal model) and
``perfect`` (all zero). SI inside: rad/s, rad, m/s^2, rad/sqrt(s), m/s/sqrt(s), s.
The turntable of the lab test (rate resolution, encoder accuracy) is not part of the sensor
errors: :func:`lab_turntable` (:data:`LAB_TURNTABLE_PROVENANCE`).
"""
from __future__ import annotations

import json
import math
import numbers
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .terms import (JSON_FIELDS, MISALIGNMENT_INDEX, MISALIGNMENT_ORDER, N_TERMS, RANDOM_TERMS,
                    TERMS)
from .turntable import Turntable
from .validation import loads_json, read_text

__all__ = [
    "SensorErrors", "PRESETS", "DEFAULT_PROVENANCE", "CALIBRATED_PROVENANCE", "LAB_PROVENANCE",
    "PROVENANCE", "LAB_TEMPERATURE_NOTE", "LAB_KEYS", "misalignment_matrix", "provenance",
    "require_errors", "LAB_TURNTABLE", "LAB_TURNTABLE_PROVENANCE", "lab_turntable",
]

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
    """The turntable of the laboratory test (:data:`LAB_TURNTABLE`)."""
    unknown = set(overrides) - set(LAB_TURNTABLE)
    if unknown:
        raise TypeError(f"unknown lab turntable key(s) {sorted(unknown)}; known: "
                        f"{', '.join(LAB_TURNTABLE)}")
    return Turntable.from_degrees(**dict(LAB_TURNTABLE, **overrides))

# key -> (attribute, length, factor to SI), from the term table
_KEYS = {key: (attr, n, factor) for key, (attr, n, factor, _) in JSON_FIELDS.items()}
_OPTIONAL_KEYS = tuple(key for key, f in JSON_FIELDS.items() if f[3])
_VECTORS = tuple(dict.fromkeys(t.attr for t in TERMS))
_SCALARS = tuple(a for a, _, _ in _KEYS.values() if a not in _VECTORS)
_LAB = tuple(t for t in RANDOM_TERMS if t.kind == "per-run random" or t.time_attr)
LAB_KEYS = tuple(k for t in _LAB for k in (t.key, t.time_key) if k)
"""The JSON keys of the laboratory terms (Gauss-Markov bias instability, turn-on
repeatability); :meth:`SensorErrors.to_dict` lists them only when one is nonzero."""
_LAB_ATTRS = tuple(_KEYS[k][0] for k in LAB_KEYS)
_GM_PAIRS = tuple((t.attr, t.time_attr) for t in RANDOM_TERMS if t.time_attr)
_ATTR_KEY = {attr: key for key, (attr, _, _) in _KEYS.items()}
_SIZE = {attr: n for attr, n, _ in _KEYS.values()}


def require_errors(errors, where: str, names: bool = False) -> "SensorErrors":
    """``errors`` if it is a :class:`SensorErrors` (or, with ``names``, a preset's name), else a
    TypeError naming the function ``where``."""
    if names and isinstance(errors, str):
        return SensorErrors.from_preset(errors)
    if not isinstance(errors, SensorErrors):
        raise TypeError(f"{where}: errors must be a rinslib.sensors.SensorErrors"
                        f"{' or a preset name' if names else ''}, got {type(errors).__name__} "
                        "(convert JSON and files with rinslib.SensorErrors.coerce)")
    return errors


def misalignment_matrix(values) -> np.ndarray:
    """The 3x3 installation matrix ``dA`` (frame p) from six values in ``MISALIGNMENT_ORDER``."""
    v = np.asarray(values, dtype=float)
    if v.shape != (6,):
        raise ValueError(f"misalignment values must be 6 numbers (yz, zy, zx, xz, xy, yx), "
                         f"got shape {v.shape}")
    if not np.all(np.isfinite(v)):
        raise ValueError("misalignment values must be finite")
    m = np.zeros((3, 3))
    for (i, j), x in zip(MISALIGNMENT_INDEX, v):
        m[i, j] = x
    return m


def _is_number(x) -> bool:
    """A real number (Python or numpy scalar), not a bool."""
    return isinstance(x, numbers.Real) and not isinstance(x, (bool, np.bool_))


def _as_float(x, key) -> float:
    try:
        return float(x)
    except OverflowError:
        raise ValueError(f"error key {key!r}: a number too large for a float") from None


def _vector(value, n, key):
    if n == 1:
        if isinstance(value, (list, tuple)):
            if len(value) != 1:
                raise ValueError(f"error key {key!r} takes one value, got {len(value)}")
            value = value[0]
        if not _is_number(value):
            raise ValueError(f"error key {key!r} must be a number, got {value!r}")
        arr = np.array([_as_float(value, key)])
    else:
        if not isinstance(value, (list, tuple, np.ndarray)) or len(value) != n:
            raise ValueError(f"error key {key!r} must be a list of {n} numbers, got {value!r}")
        if not all(_is_number(x) for x in value):
            raise ValueError(f"error key {key!r} must be a list of {n} numbers, got {value!r}")
        arr = np.array([_as_float(x, key) for x in value])
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"error key {key!r} has a non-finite value: {value!r}")
    return arr


@dataclass(frozen=True, eq=False)
class SensorErrors:
    """IMU errors in SI units (see the module docstring for the model and the JSON keys).

    All vectors are in the IMU frame p (x, y, z); ``None`` means zeros. The arrays are
    stored read-only.

    Parameters
    ----------
    gyro_bias : array_like, shape (3,)
        Gyro bias ``b_g`` (rad/s).
    gyro_sf : array_like, shape (3,)
        Gyro scale-factor errors, the diagonal of ``dK_g`` (dimensionless).
    gyro_misalignment : array_like, shape (6,)
        Gyro installation terms of ``dA_g`` (rad), order :data:`MISALIGNMENT_ORDER`.
    accel_bias : array_like, shape (3,)
        Accelerometer bias ``b_a`` (m/s^2).
    accel_sf : array_like, shape (3,)
        Accelerometer scale-factor errors (dimensionless).
    accel_misalignment : array_like, shape (6,)
        Accelerometer installation terms (rad), order :data:`MISALIGNMENT_ORDER`.
    gyro_gsens : array_like, shape (9,)
        Gyro g-sensitivity ``G`` (rad/s per m/s^2), row-major: ``omega_meas += G f``, ``f``
        the specific force in p; zero in every preset (an optional term, listed only when
        nonzero).
    arw : float or None
        Angle random walk (rad/sqrt(s)), >= 0: per-sample angle noise sigma
        ``arw sqrt(dt)`` (``None`` means zero).
    vrw : float or None
        Velocity random walk (m/s/sqrt(s)), >= 0: per-sample velocity noise sigma
        ``vrw sqrt(dt)`` (``None`` means zero).
    gyro_gm_sigma, accel_gm_sigma : float
        Steady-state standard deviation of the first-order Gauss-Markov bias instability
        on each gyro (rad/s) and accelerometer (m/s^2), >= 0 (0 = absent).
    gyro_gm_tau, accel_gm_tau : float
        Their correlation times (s), >= 0; > 0 when the matching sigma is > 0.
    gyro_bias_repeat, accel_bias_repeat : float
        Turn-on bias repeatability, 1 sigma per axis (rad/s, m/s^2), >= 0: each run's
        bias is ``gyro_bias + gyro_bias_repeat N(0, I)`` (:meth:`turn_on`).

    Raises
    ------
    ValueError
        If a vector has the wrong number of values or a non-finite value, a scalar
        (``arw``, ``vrw`` or a laboratory term) is not a finite number >= 0, or a
        correlation time is 0 while its sigma is > 0 (the message names the attribute).
    """

    gyro_bias: np.ndarray = None
    gyro_sf: np.ndarray = None
    gyro_misalignment: np.ndarray = None
    accel_bias: np.ndarray = None
    accel_sf: np.ndarray = None
    accel_misalignment: np.ndarray = None
    gyro_gsens: np.ndarray = None
    arw: float = 0.0
    vrw: float = 0.0
    gyro_gm_sigma: float = 0.0
    gyro_gm_tau: float = 0.0
    accel_gm_sigma: float = 0.0
    accel_gm_tau: float = 0.0
    gyro_bias_repeat: float = 0.0
    accel_bias_repeat: float = 0.0

    def __post_init__(self):
        for attr in _VECTORS:
            v, n = getattr(self, attr), _SIZE[attr]
            try:
                arr = np.zeros(n) if v is None else np.array(v, dtype=float)
            except (TypeError, ValueError, OverflowError):
                raise ValueError(f"{attr} must be {n} finite numbers, got {v!r}") from None
            if arr.ndim > 1:
                raise ValueError(f"{attr} must be a flat sequence of {n} values, got {arr.shape}")
            arr = arr.reshape(-1)
            if arr.shape != (n,):
                raise ValueError(f"{attr} must have {n} values, got shape {arr.shape}")
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"{attr} must be finite")
            arr.setflags(write=False)
            object.__setattr__(self, attr, arr)
        for attr in _SCALARS:
            v = getattr(self, attr)
            if v is None:  # None means zero, as for the vectors
                v = 0.0
            if isinstance(v, np.ndarray) and v.size == 1:
                v = v.reshape(-1)[0]
            if not _is_number(v):
                raise ValueError(f"{attr} must be a finite number >= 0, got {v!r}")
            v = _as_float(v, attr)
            if not math.isfinite(v) or v < 0:
                raise ValueError(f"{attr} must be a finite number >= 0, got {v!r}")
            object.__setattr__(self, attr, v)
        for sig, tau in _GM_PAIRS:
            if getattr(self, sig) > 0 and not getattr(self, tau) > 0:
                raise ValueError(f"{tau} must be > 0 when {sig} > 0 (a Gauss-Markov process "
                                 f"needs a correlation time), got {getattr(self, tau)!r}")

    @property
    def has_markov(self) -> bool:
        """Whether a Gauss-Markov bias instability is present.

        Returns
        -------
        bool
            True if ``gyro_gm_sigma`` or ``accel_gm_sigma`` is > 0.
        """
        return self.gyro_gm_sigma > 0 or self.accel_gm_sigma > 0

    @property
    def has_repeat(self) -> bool:
        """Whether a turn-on bias spread is present.

        Returns
        -------
        bool
            True if a repeatability is > 0.
        """
        return self.gyro_bias_repeat > 0 or self.accel_bias_repeat > 0

    def markov(self):
        """The Gauss-Markov terms as arrays per sensor channel.

        Returns
        -------
        sigma, tau : numpy.ndarray
            (6,) each: steady-state standard deviations (gyro x y z in rad/s, accelerometer
            x y z in m/s^2) and correlation times (s; 0 where the sigma is 0), frame p.
        """
        sig = np.repeat([self.gyro_gm_sigma, self.accel_gm_sigma], 3)
        tau = np.repeat([self.gyro_gm_tau if self.gyro_gm_sigma > 0 else 0.0,
                         self.accel_gm_tau if self.accel_gm_sigma > 0 else 0.0], 3)
        return sig, tau

    def turn_on(self, rng: np.random.Generator) -> "SensorErrors":
        """The errors of one run: the turn-on biases drawn from the repeatability.

        Parameters
        ----------
        rng : numpy.random.Generator
            Source of six standard normal draws (gyro x y z, then accelerometer x y z),
            taken only when a repeatability is > 0.

        Returns
        -------
        SensorErrors
            ``self`` when there is no turn-on spread; else a copy with
            ``gyro_bias + gyro_bias_repeat n_g`` and ``accel_bias + accel_bias_repeat n_a``
            (SI) and both repeatabilities set to 0 (the run's biases are drawn).
        """
        if not self.has_repeat:
            return self
        n = rng.standard_normal(6)
        return self.replace(gyro_bias=np.asarray(self.gyro_bias) + self.gyro_bias_repeat * n[:3],
                            accel_bias=np.asarray(self.accel_bias) + self.accel_bias_repeat * n[3:],
                            gyro_bias_repeat=0.0, accel_bias_repeat=0.0)

    def largest(self, n: int = 3) -> str:
        """The JSON keys with the largest values relative to the ``default`` preset.

        For error messages (e.g. a simulation that overflowed).

        Parameters
        ----------
        n : int
            How many keys.

        Returns
        -------
        str
            ``"key = value, ..."`` in engineering units, largest ratio first (``"none"``
            when every value is zero).
        """
        ref = dict(PRESETS["lab"], **PRESETS["default"])
        with np.errstate(all="ignore"):
            values = self.to_dict()
        ratios = []
        for key, v in values.items():
            if key.endswith("_tau_s"):  # time constants are not magnitudes
                continue
            x = max(abs(float(u)) for u in np.atleast_1d(v))
            r = max(abs(float(u)) for u in np.atleast_1d(ref.get(key, 0.0)))
            if x > 0:
                ratios.append((x / r if r > 0 else math.inf, key, x))
        ratios.sort(reverse=True)
        return ", ".join(f"{k} = {x:.3g}" for _, k, x in ratios[:n]) or "none"

    # -- construction ---------------------------------------------------------------------
    @classmethod
    def from_dict(cls, data: dict) -> "SensorErrors":
        """From a dict with the JSON keys (engineering units).

        Parameters
        ----------
        data : dict
            JSON keys of the module docstring (deg/h, ppm, arcsec, ug, deg/sqrt(h),
            ug/sqrt(Hz)); a missing key means zero.

        Returns
        -------
        SensorErrors
            The errors converted to SI.

        Raises
        ------
        ValueError
            If ``data`` is not a dict, has an unknown key, a value of the wrong length or
            type or a non-finite one, a negative random walk, sigma, correlation time or
            repeatability, or a zero correlation time with a sigma > 0 (the message names
            the key).
        """
        if not isinstance(data, dict):
            raise ValueError(f"sensor errors must be a JSON object, got {type(data).__name__}")
        unknown = sorted(set(data) - set(_KEYS))
        if unknown:
            raise ValueError(f"unknown sensor-error key(s) {', '.join(map(repr, unknown))}; "
                             f"known keys: {', '.join(_KEYS)}")
        kw = {}
        for key, (attr, n, factor) in _KEYS.items():
            if key in data:
                arr = _vector(data[key], n, key) * factor
                kw[attr] = float(arr[0]) if n == 1 else arr
        if kw.get("arw", 0.0) < 0 or kw.get("vrw", 0.0) < 0:
            raise ValueError("arw_dpsh and vrw_ugpshz must be >= 0")
        for attr in _LAB_ATTRS:
            if kw.get(attr, 0.0) < 0:
                raise ValueError(f"error key {_ATTR_KEY[attr]!r} must be >= 0, got "
                                 f"{data[_ATTR_KEY[attr]]!r}")
        for sig, tau in _GM_PAIRS:
            if kw.get(sig, 0.0) > 0 and not kw.get(tau, 0.0) > 0:
                raise ValueError(f"error key {_ATTR_KEY[tau]!r} must be > 0 when "
                                 f"{_ATTR_KEY[sig]!r} is > 0 (the Gauss-Markov correlation "
                                 f"time), got {data.get(_ATTR_KEY[tau], 0)!r}")
        return cls(**kw)

    @classmethod
    def from_preset(cls, name: str) -> "SensorErrors":
        """A preset of :data:`PRESETS`.

        Parameters
        ----------
        name : {"default", "calibrated", "lab", "perfect"}
            A name of :data:`PRESETS` (:mod:`rinslib.sensors`; where each value
            comes from: :data:`PROVENANCE`).

        Returns
        -------
        SensorErrors
            The preset in SI.

        Raises
        ------
        ValueError
            If ``name`` is not a preset.
        """
        if name not in PRESETS:
            raise ValueError(f"unknown sensor-error preset {name!r}; known: {', '.join(PRESETS)}")
        return cls.from_dict(PRESETS[name])

    @classmethod
    def from_json(cls, source) -> "SensorErrors":
        """From a JSON text, the path of a JSON file, or a parsed JSON object (a dict).

        Parameters
        ----------
        source : str, pathlib.Path or dict
            A JSON text (starting with ``{``), a file path or a dict (:meth:`from_dict`).

        Returns
        -------
        SensorErrors
            The errors in SI.

        Raises
        ------
        ValueError
            If ``source`` is of another type, a path is not an existing file, the JSON is
            malformed, or its content is invalid (:meth:`from_dict`).
        """
        if isinstance(source, dict):
            return cls.from_dict(source)
        if not isinstance(source, (str, Path)):
            raise ValueError(f"sensor errors: expected a JSON text, file or dict, "
                             f"got {type(source).__name__}")
        text = str(source)
        if not text.lstrip().startswith("{"):
            if not os.path.lexists(text):
                raise ValueError(f"sensor errors: {text!r} is neither a preset "
                                 f"({', '.join(PRESETS)}) nor an existing JSON file")
            text = read_text(text, "sensor-error file")  # a regular file of at most 1 MiB
        return cls.from_dict(loads_json(text, f"sensor-error JSON ({source})"))

    @classmethod
    def coerce(cls, source) -> "SensorErrors":
        """Sensor errors from what a user gives: the one conversion at the edges.

        The command line and :func:`rinslib.evaluate` convert with it; the library's
        functions take a :class:`SensorErrors` only (:func:`require_errors`).

        Parameters
        ----------
        source : SensorErrors, str, pathlib.Path or dict
            A :class:`SensorErrors` (returned as it is), a preset name (:meth:`from_preset`),
            a JSON text, the path of a JSON file or a dict (:meth:`from_json`).

        Returns
        -------
        SensorErrors
            The errors in SI.

        Raises
        ------
        ValueError
            If ``source`` is of another type, a string is neither a preset nor an existing
            file nor JSON text, the JSON is malformed, or its content is invalid.
        """
        if isinstance(source, SensorErrors):
            return source
        if isinstance(source, str) and source in PRESETS:
            return cls.from_preset(source)
        if not isinstance(source, (str, Path, dict)):
            raise ValueError(f"sensor errors: expected a preset, path, JSON text or dict, "
                             f"got {type(source).__name__}")
        return cls.from_json(source)

    def to_dict(self) -> dict:
        """The JSON dict (engineering units, every key present).

        The laboratory keys (:data:`LAB_KEYS`) are listed only when one of them is nonzero,
        an optional term's key (:mod:`rinslib.terms`) only when it is nonzero, so that the
        records of errors without them stay as they were.

        Returns
        -------
        dict
            The JSON keys of the module docstring; lists for the vectors, a float for
            ``arw_dpsh``, ``vrw_ugpshz`` and the laboratory terms; each value rounded to 12
            decimals.
        """
        out = {}
        lab = any(getattr(self, a) for a in _LAB_ATTRS)
        for key, (attr, n, factor) in _KEYS.items():
            if key in LAB_KEYS and not lab or key in _OPTIONAL_KEYS and not np.any(
                    getattr(self, attr)):
                continue
            v = np.atleast_1d(getattr(self, attr)) / factor
            vals = [float(round(x, 12)) for x in v]
            out[key] = vals[0] if n == 1 else vals
        return out

    def to_json(self, path=None, indent: int = 2) -> str:
        """The JSON text of :meth:`to_dict`, also written to ``path`` if given.

        Parameters
        ----------
        path : str or pathlib.Path or None
            File to write; ``None`` writes nothing.
        indent : int
            JSON indentation.

        Returns
        -------
        str
            The JSON text, with a trailing newline.
        """
        text = json.dumps(self.to_dict(), indent=indent) + "\n"
        if path is not None:
            Path(path).write_text(text)
        return text

    # -- matrices and variants ------------------------------------------------------------
    def gyro_matrix(self) -> np.ndarray:
        """The gyro error matrix ``M = dK_g + dA_g``: ``omega_meas = (I + M) omega + b``.

        Returns
        -------
        numpy.ndarray
            Shape (3, 3), dimensionless (rad for the installation terms), frame p.
        """
        return self._matrix("gyro", "rate")

    def accel_matrix(self) -> np.ndarray:
        """The accelerometer error matrix ``M = dK_a + dA_a``: ``f_meas = (I + M) f + b``.

        Returns
        -------
        numpy.ndarray
            Shape (3, 3), dimensionless (rad for the installation terms), frame p.
        """
        return self._matrix("accel", "specific force")

    def _matrix(self, sensor: str, quantity: str) -> np.ndarray:
        """The 3x3 matrix of the terms of ``sensor`` on the input ``quantity`` (table rows)."""
        m = np.zeros((3, 3))
        for t in TERMS:
            if t.sensor == sensor and t.input == quantity:
                m[t.axis, t.input_axis] = getattr(self, t.attr)[t.index]
        return m

    def vector(self) -> np.ndarray:
        """The constant terms as one parameter vector (:data:`rinslib.terms.TERMS`).

        Returns
        -------
        numpy.ndarray
            (N_TERMS,) SI, in the order of :data:`rinslib.terms.PARAMS`.
        """
        return np.array([getattr(self, t.attr)[t.index] for t in TERMS], dtype=float)

    @classmethod
    def from_vector(cls, p, like: "SensorErrors | None" = None) -> "SensorErrors":
        """Sensor errors with the constant terms of a parameter vector (inverse of :meth:`vector`).

        Parameters
        ----------
        p : array_like
            (N_TERMS,) SI, in the order of :data:`rinslib.terms.PARAMS`.
        like : SensorErrors, optional
            Where the random terms come from (default none).

        Returns
        -------
        SensorErrors
            ``like`` (or zero random terms) with the constant terms of ``p``; ValueError if
            ``p`` is not N_TERMS finite values.
        """
        v = np.asarray(p, dtype=float)
        if v.shape != (N_TERMS,) or not np.all(np.isfinite(v)):
            raise ValueError(f"a parameter vector must be {N_TERMS} finite values, got shape "
                             f"{v.shape}")
        vec = {a: np.zeros(_SIZE[a]) for a in _VECTORS}
        for t, x in zip(TERMS, v):
            vec[t.attr][t.index] = x
        rand = {} if like is None else {a: getattr(like, a) for a in _SCALARS}
        return cls(**vec, **rand)

    def replace(self, **kw) -> "SensorErrors":
        """A copy with some SI attributes replaced.

        Parameters
        ----------
        **kw
            New values of attributes (``gyro_bias``, ..., ``arw``, ``vrw``, the laboratory
            terms ``gyro_gm_sigma`` ... ``accel_bias_repeat``), SI.

        Returns
        -------
        SensorErrors
            The copy (TypeError for a name that is not an attribute, ValueError for an
            invalid value).
        """
        d = {a: getattr(self, a) for a in _VECTORS + _SCALARS}
        d.update(kw)
        return SensorErrors(**d)

    def deterministic(self) -> "SensorErrors":
        """The same constant errors without noise.

        Returns
        -------
        SensorErrors
            A copy with ``arw = vrw = 0`` and no random laboratory term (Gauss-Markov
            sigmas and turn-on repeatabilities 0; the correlation times kept).
        """
        return self.replace(arw=0.0, vrw=0.0, gyro_gm_sigma=0.0, accel_gm_sigma=0.0,
                            gyro_bias_repeat=0.0, accel_bias_repeat=0.0)

    def noise_only(self) -> "SensorErrors":
        """Only the random terms of this object.

        Returns
        -------
        SensorErrors
            Zero constant errors; this object's ``arw``, ``vrw``, Gauss-Markov terms and
            turn-on repeatabilities.
        """
        return SensorErrors(**{a: getattr(self, a) for a in _SCALARS})

    def scaled(self, factor: float) -> "SensorErrors":
        """Every magnitude multiplied by ``factor`` (correlation times kept).

        Parameters
        ----------
        factor : float
            The factor, >= 0.

        Returns
        -------
        SensorErrors
            The scaled copy: constant errors, random walks, Gauss-Markov sigmas and
            turn-on repeatabilities times ``factor``; ``gyro_gm_tau`` and
            ``accel_gm_tau`` unchanged.

        Raises
        ------
        ValueError
            If ``factor`` < 0.
        """
        if factor < 0:
            raise ValueError("scale factor must be >= 0")
        return SensorErrors(**{a: np.asarray(getattr(self, a)) * factor for a in _VECTORS},
                            **{a: getattr(self, a) * (1.0 if a.endswith("_tau") else factor)
                               for a in _SCALARS})

    def draw(self, rng: np.random.Generator, mean: "SensorErrors | None" = None) -> "SensorErrors":
        """Constant errors drawn as ``mean + self * N(0, 1)``; used by Monte Carlo case (b).

        Parameters
        ----------
        rng : numpy.random.Generator
            Source of the standard normal draws (one per constant value, in attribute order
            ``gyro_bias``, ``gyro_sf``, ``gyro_misalignment``, ``accel_bias``, ``accel_sf``,
            ``accel_misalignment``, then the optional terms with a nonzero spread).
        mean : SensorErrors or None
            Mean values; ``None`` means zero. ``self`` holds the standard deviations.

        Returns
        -------
        SensorErrors
            The drawn constant errors (SI), each value independent; the random terms
            (random walks, Gauss-Markov terms, turn-on repeatabilities) are those of
            ``mean`` if given, else of ``self``.
        """
        out = {}
        for a in _VECTORS:
            sd = np.asarray(getattr(self, a))
            mu = np.zeros_like(sd) if mean is None else np.asarray(getattr(mean, a))
            if _ATTR_KEY[a] in _OPTIONAL_KEYS and not np.any(sd):
                out[a] = mu  # an optional term without spread draws nothing
                continue
            out[a] = mu + sd * rng.standard_normal(sd.shape)
        src = self if mean is None else mean
        return SensorErrors(**out, **{a: getattr(src, a) for a in _SCALARS})

    def is_zero(self) -> bool:
        """Whether every error is zero (a perfect IMU).

        Returns
        -------
        bool
            True if all constant errors, both random walks, the Gauss-Markov sigmas and
            the turn-on repeatabilities are zero.
        """
        return all(not np.any(getattr(self, a)) for a in _VECTORS) and all(
            getattr(self, a) == 0 for a in _SCALARS if not a.endswith("_tau"))

    def __eq__(self, other):
        if not isinstance(other, SensorErrors):
            return NotImplemented
        return all(np.array_equal(np.atleast_1d(getattr(self, a)), np.atleast_1d(getattr(other, a)))
                   for a in _VECTORS + _SCALARS)

    def __hash__(self):
        return hash(self.to_json())

    def __repr__(self):
        return f"SensorErrors({self.to_dict()})"


def provenance(errors) -> dict | None:
    """JSON key -> provenance (:data:`PROVENANCE`) of the first preset equal to ``errors``, or None."""
    for name in PRESETS:
        if SensorErrors.from_preset(name) == errors:
            return dict(PROVENANCE[name])
    return None
