"""Units and the navigation indicators, defined once for the whole library.

The library computes in SI (m, s, rad, m/s, m/s^2) everywhere inside; the factors below
convert at the edges (sensor-error JSON, command-line options, tables and figures). Multiply
a value in the named unit by the factor to get SI, divide an SI value by it to display it.

The seven indicators of the paper's Tables 6 and 7 (latitude, longitude, east and north
velocity, roll, pitch, yaw errors) are the rows of :data:`INDICATORS`: each carries its JSON
name, display unit, the SI factor of that unit and a plain-language label. Every module that
reports indicators (the Monte Carlo simulation, the linear error model, the command line and
the book) takes names, units and factors from here.

The Monte Carlo cases are named once too (:data:`MC_CASES`): case ``"a"`` keeps the
constant sensor errors fixed at their values and draws only the noise per run; case ``"b"``
also draws the constant errors per run (see :mod:`rinslib.montecarlo`).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

__all__ = ["DEG", "ARCSEC", "ARCMIN", "HOUR", "DAY", "MINUTE", "DPH", "DPS", "DPS2", "PPM", "G0",
           "UG", "DPSH", "UGPSHZ", "DPHPG", "Indicator", "INDICATORS", "INDICATOR_NAMES",
           "indicator_factors", "indicator", "MC_CASES", "MC_CASE_DESCRIPTIONS",
           "SCHULER_PERIOD_S"]

# -- angles and time ---------------------------------------------------------------------------
DEG = math.pi / 180.0            # degree -> rad
ARCMIN = DEG / 60.0              # arcminute -> rad
ARCSEC = DEG / 3600.0            # arcsecond -> rad
MINUTE = 60.0                    # minute -> s
HOUR = 3600.0                    # hour -> s
DAY = 24 * HOUR                  # day -> s

# -- rates -------------------------------------------------------------------------------------
DPH = DEG / HOUR                 # deg/h -> rad/s (gyro bias)
DPS = DEG                        # deg/s -> rad/s (turntable rate)
DPS2 = DEG                       # deg/s^2 -> rad/s^2 (turntable acceleration)
DPSH = DEG / 60.0                # deg/sqrt(h) -> rad/sqrt(s) (angle random walk)

# -- dimensionless and specific force ----------------------------------------------------------
PPM = 1e-6                       # part per million -> 1 (scale factor)
G0 = 9.80665                     # standard gravity (m/s^2): only for ug <-> m/s^2
UG = 1e-6 * G0                   # micro-g -> m/s^2 (accelerometer bias)
UGPSHZ = UG                      # ug/sqrt(Hz) -> (m/s^2)/sqrt(Hz) = m/s/sqrt(s) (VRW)
DPHPG = DPH / G0                 # deg/h per g -> rad/s per m/s^2 (gyro g-sensitivity)

# -- the Schuler period ------------------------------------------------------------------------
SCHULER_PERIOD_S = 84.4 * MINUTE
"""The Schuler period 2 pi sqrt(R/g) at the Earth's surface, rounded as the literature
quotes it (84.4 min); used to describe timings, never inside a model (the models derive
their own eigenvalues from :class:`rinslib.earth.Earth`)."""


class Indicator(NamedTuple):
    """One navigation indicator of the paper's Tables 6 and 7.

    Attributes
    ----------
    name : str
        JSON key, e.g. ``"lat_m"``; the suffix names the display unit.
    unit : str
        Display unit (``"m"``, ``"m/s"`` or ``"arcsec"``).
    si_factor : float
        SI value of one display unit (1 for m and m/s, :data:`ARCSEC` for arcsec).
    label : str
        Plain-language label with its unit, for tables and axes.
    """

    name: str
    unit: str
    si_factor: float
    label: str


INDICATORS: tuple[Indicator, ...] = (
    Indicator("lat_m", "m", 1.0, "latitude error (m)"),
    Indicator("lon_m", "m", 1.0, "longitude error (m)"),
    Indicator("ve_mps", "m/s", 1.0, "east velocity error (m/s)"),
    Indicator("vn_mps", "m/s", 1.0, "north velocity error (m/s)"),
    Indicator("roll_arcsec", "arcsec", ARCSEC, "roll error (arcsec)"),
    Indicator("pitch_arcsec", "arcsec", ARCSEC, "pitch error (arcsec)"),
    Indicator("yaw_arcsec", "arcsec", ARCSEC, "yaw error (arcsec)"),
)
"""The seven indicators in the order of the models' output columns: position (latitude and
longitude as north and east distances, m), velocity (east, north, m/s), attitude (roll,
pitch, yaw, rad inside, arcsec displayed)."""

INDICATOR_NAMES: tuple[str, ...] = tuple(i.name for i in INDICATORS)


def indicator_factors() -> np.ndarray:
    """Factors from the SI indicator columns to the display units, shape (7,).

    Returns
    -------
    numpy.ndarray
        ``1 / si_factor`` per indicator of :data:`INDICATORS` (1 for m and m/s,
        rad -> arcsec for the attitude): ``display = si * indicator_factors()``.
    """
    return np.array([1.0 / i.si_factor for i in INDICATORS])


def indicator(name: str) -> Indicator:
    """The :class:`Indicator` called ``name``."""
    for ind in INDICATORS:
        if ind.name == name:
            return ind
    raise ValueError(f"unknown indicator {name!r}; known: {', '.join(INDICATOR_NAMES)}")


MC_CASES = ("a", "b")
MC_CASE_DESCRIPTIONS = {
    "a": "(a) fixed constant errors, independent noise per run",
    "b": "(b) constant errors drawn per run",
}
