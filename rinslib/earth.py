"""Earth model as a value object: WGS-84 (default) and the PSINS-truncated variant.

:class:`Earth` holds the ellipsoid, the Earth rate and the normal-gravity constants; its
methods give the radii of curvature, normal gravity and the Earth rate in the ENU
navigation frame n. SI units: m, rad, rad/s, m/s^2.

References: NIMA TR8350.2 (WGS-84), chapter 4 (Somigliana normal gravity, eq. 4-1) and
the free-air series of eq. 4-3; PSINS ``glvs.m`` / ``earth.m`` for the truncated constants
(f = 1/298.257, omega_ie = 7.2921151467e-5 rad/s) and its gravity series
``g = g0 (1 + 5.27094e-3 sin^2 L + 2.32718e-5 sin^4 L) - 3.086e-6 h``.

As the conventions chapter says (``book/conventions.md``, "Models and references"), the
Earth model is a parameter; the simulation and the linear error model use the same
:class:`Earth` instance, so that a perfect IMU sees no model mismatch.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .units import G0  # standard gravity (m/s^2), used only for ug <-> m/s^2 conversions
from .validation import finite_number, positive_number

__all__ = ["Earth", "WGS84", "PSINS", "Site", "DEFAULT_SITE"]


@dataclass(frozen=True)
class Earth:
    """An Earth model (defaults: WGS-84, NIMA TR8350.2).

    Parameters
    ----------
    a : float
        Semi-major axis (m), > 0.
    f : float
        Flattening, in [0, 1).
    omega_ie : float
        Earth rotation rate (rad/s), > 0.
    ge, gp : float
        Normal gravity at the equator and at the poles (m/s^2), > 0 (Somigliana).
    gm : float
        Gravitational constant GM (m^3/s^2), > 0, for the free-air height correction.
    gravity_model : {"somigliana", "psins"}
        ``"somigliana"`` (closed form + second-order free-air series) or ``"psins"`` (the
        PSINS series of the module docstring).
    name : str
        A label.

    Raises
    ------
    ValueError
        If ``a``, ``omega_ie``, ``ge``, ``gp`` or ``gm`` is not a positive finite number,
        ``f`` is outside [0, 1), or ``gravity_model`` is unknown.
    """

    a: float = 6378137.0
    f: float = 1.0 / 298.257223563
    omega_ie: float = 7.292115e-5
    ge: float = 9.7803253359
    gp: float = 9.8321849378
    gm: float = 3.986004418e14
    gravity_model: str = "somigliana"
    name: str = "WGS-84"

    def __post_init__(self):
        for key in ("a", "omega_ie", "ge", "gp", "gm"):
            object.__setattr__(self, key, positive_number(getattr(self, key),
                                                          f"Earth parameter {key}"))
        f = finite_number(self.f, "Earth flattening")
        if not (0.0 <= f < 1.0):
            raise ValueError(f"Earth flattening must be in [0, 1), got {f!r}")
        object.__setattr__(self, "f", f)
        if self.gravity_model not in ("somigliana", "psins"):
            raise ValueError(f"unknown gravity model {self.gravity_model!r}; "
                             "known: somigliana, psins")

    # -- derived constants ----------------------------------------------------------------
    @property
    def b(self) -> float:
        """Semi-minor axis.

        Returns
        -------
        float
            ``b = a (1 - f)`` (m).
        """
        return self.a * (1.0 - self.f)

    @property
    def e2(self) -> float:
        """First eccentricity squared.

        Returns
        -------
        float
            ``e^2 = f (2 - f)`` (dimensionless).
        """
        return self.f * (2.0 - self.f)

    # -- geometry -------------------------------------------------------------------------
    def radii(self, lat):
        """Meridian and prime-vertical radii of curvature.

        ``R_N = a / sqrt(1 - e^2 sin^2 L)``, ``R_M = R_N (1 - e^2) / (1 - e^2 sin^2 L)``.

        Parameters
        ----------
        lat : float or array_like
            Geodetic latitude L (rad).

        Returns
        -------
        R_M, R_N : float or numpy.ndarray
            Meridian and prime-vertical radii (m), shaped like ``lat``.
        """
        s2 = np.sin(lat) ** 2
        w = 1.0 - self.e2 * s2
        rn = self.a / np.sqrt(w)
        rm = rn * (1.0 - self.e2) / w
        return rm, rn

    def gravity(self, lat, h=0.0):
        """Magnitude of normal (plumb-bob) gravity at latitude ``lat`` and height ``h``.

        It includes the centrifugal part, so a static IMU's specific force in ENU is
        ``(0, 0, +g)``. ``"somigliana"``: ``g0 = ge (1 + k sin^2 L) / sqrt(1 - e^2 sin^2 L)``
        with ``k = b gp / (a ge) - 1`` (NIMA TR8350.2 eq. 4-1) and the free-air series
        ``g = g0 (1 - 2 (1 + f + m - 2 f sin^2 L) h / a + 3 h^2 / a^2)``,
        ``m = omega_ie^2 a^2 b / GM`` (eq. 4-3). ``"psins"``:
        ``g = ge (1 + 5.27094e-3 sin^2 L + 2.32718e-5 sin^4 L) - 3.086e-6 h``.

        Parameters
        ----------
        lat : float or array_like
            Geodetic latitude L (rad).
        h : float or array_like
            Ellipsoidal height (m).

        Returns
        -------
        float or numpy.ndarray
            Normal gravity g (m/s^2), shape ``broadcast(lat, h).shape``.
        """
        s2 = np.sin(lat) ** 2
        if self.gravity_model == "psins":
            g0 = self.ge * (1.0 + 5.27094e-3 * s2 + 2.32718e-5 * s2 * s2)
            return g0 - 3.086e-6 * h
        k = self.b * self.gp / (self.a * self.ge) - 1.0
        g0 = self.ge * (1.0 + k * s2) / np.sqrt(1.0 - self.e2 * s2)
        m = self.omega_ie ** 2 * self.a ** 2 * self.b / self.gm
        return g0 * (1.0 - 2.0 / self.a * (1.0 + self.f + m - 2.0 * self.f * s2) * h
                     + 3.0 / self.a ** 2 * h * h)

    def omega_ie_n(self, lat):
        """Earth rate in the navigation frame n (ENU).

        Parameters
        ----------
        lat : float or array_like
            Geodetic latitude L (rad).

        Returns
        -------
        numpy.ndarray
            ``omega_ie^n = (0, omega_ie cos L, omega_ie sin L)`` (rad/s, frame n), shape
            ``numpy.shape(lat) + (3,)``.
        """
        lat = np.asarray(lat, dtype=float)
        w = self.omega_ie
        return np.stack([np.zeros_like(lat), w * np.cos(lat), w * np.sin(lat)], axis=-1)

    def schuler_period(self, lat, h=0.0) -> float:
        """Schuler period ``2 pi sqrt(R / g)`` with ``R = sqrt(R_M R_N) + h``.

        Parameters
        ----------
        lat : float
            Geodetic latitude (rad).
        h : float
            Ellipsoidal height (m).

        Returns
        -------
        float
            The Schuler period (s), with ``g = gravity(lat, h)``.
        """
        rm, rn = self.radii(lat)
        return float(2 * math.pi * math.sqrt((math.sqrt(rm * rn) + h) / self.gravity(lat, h)))

    def to_dict(self) -> dict:
        """The model's constants as a plain dict.

        Returns
        -------
        dict
            ``name``, ``a`` (m), ``f``, ``omega_ie`` (rad/s), ``ge``, ``gp`` (m/s^2), ``gm``
            (m^3/s^2) and ``gravity_model``.
        """
        return {k: getattr(self, k) for k in
                ("name", "a", "f", "omega_ie", "ge", "gp", "gm", "gravity_model")}


WGS84 = Earth()
"""WGS-84 (NIMA TR8350.2): a, 1/f = 298.257223563, omega_ie = 7.292115e-5 rad/s,
Somigliana gravity."""

PSINS = Earth(f=1.0 / 298.257, omega_ie=7.2921151467e-5, ge=9.7803267714,
              gravity_model="psins", name="PSINS (truncated WGS-84)")
"""The truncated constants and gravity series of the PSINS toolbox (``glvs.m``)."""


@dataclass(frozen=True)
class Site:
    """A static site: geodetic latitude, longitude and ellipsoidal height.

    The default is **assumed**: Zhengzhou (34.8 N, 113.6 E, 100 m), the authors' laboratory
    city; the paper's coordinates were lost (``book/conventions.md``, "Parameters and
    assumed values").

    Parameters
    ----------
    lat : float
        Geodetic latitude (rad), within +-89 deg.
    lon : float
        Longitude (rad), east positive.
    h : float
        Ellipsoidal height (m).

    Raises
    ------
    ValueError
        If a value is not finite, or ``|lat|`` >= 89 deg (the ENU mechanisation is
        singular at the poles).
    """

    lat: float = math.radians(34.8)
    lon: float = math.radians(113.6)
    h: float = 100.0

    def __post_init__(self):
        for key in ("lat", "lon", "h"):
            object.__setattr__(self, key, finite_number(getattr(self, key), f"site {key}"))
        if abs(self.lat) >= math.radians(89.0):
            raise ValueError("site latitude must be within +-89 deg (the ENU mechanisation "
                             "is singular at the poles)")

    @classmethod
    def from_degrees(cls, lat_deg: float = 34.8, lon_deg: float = 113.6, h: float = 100.0):
        """Build a site from degrees.

        Parameters
        ----------
        lat_deg, lon_deg : float
            Geodetic latitude and longitude (deg).
        h : float
            Ellipsoidal height (m).

        Returns
        -------
        Site
            The site, angles in rad.

        Raises
        ------
        ValueError
            As :class:`Site`.
        """
        return cls(math.radians(finite_number(lat_deg, "site latitude (deg)")),
                   math.radians(finite_number(lon_deg, "site longitude (deg)")), h)


DEFAULT_SITE = Site()
