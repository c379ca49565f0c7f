"""Analytic coarse alignment on a static base (levelling and gyrocompassing).

The double-vector method (TRIAD) and its linearised error are described in
:mod:`rinslib.alignment`; SI units (rad, rad/s, m/s^2), frames p (IMU) and n (ENU).
"""
from __future__ import annotations

import math

import numpy as np

from ..earth import DEFAULT_SITE, WGS84, Earth, Site

__all__ = ["coarse_alignment", "coarse_error_map"]


def coarse_alignment(f_p, w_p, site: Site = DEFAULT_SITE, earth: Earth = WGS84) -> np.ndarray:
    """Estimated ``C_p^n`` (3, 3) by TRIAD from the mean specific force ``f_p`` (m/s^2) and angular
    rate ``w_p`` (rad/s) in p (the package docstring).
    """
    def triad(f, w):
        v1 = f / np.linalg.norm(f)
        v2 = np.cross(f, w)
        n2 = np.linalg.norm(v2)
        if not n2 > 0:
            raise ValueError("coarse alignment: the specific force and the angular rate are "
                             "parallel (no heading information)")
        v2 = v2 / n2
        return np.stack([v1, v2, np.cross(v1, v2)], axis=-1)

    f_n = np.array([0.0, 0.0, float(earth.gravity(site.lat, site.h))])
    w_n = np.asarray(earth.omega_ie_n(site.lat), dtype=float)
    return triad(f_n, w_n) @ triad(np.asarray(f_p, float), np.asarray(w_p, float)).T


def coarse_error_map(site: Site = DEFAULT_SITE, earth: Earth = WGS84) -> np.ndarray:
    """(3, 5) map from (eps_E, eps_N, eps_U (rad/s), nabla_E, nabla_N (m/s^2)) to (phi_E, phi_N,
    phi_U) (rad) of :func:`coarse_alignment`: ``phi_E = -nabla_N/g``, ``phi_N = nabla_E/g``,
    ``phi_U = -eps_E/(omega_ie cos L) + tan L phi_N``.
    """
    g = float(earth.gravity(site.lat, site.h))
    wn = earth.omega_ie * math.cos(site.lat)
    A = np.zeros((3, 5))
    A[0, 4] = -1.0 / g
    A[1, 3] = 1.0 / g
    A[2, 0] = -1.0 / wn
    A[2, 3] = math.tan(site.lat) / g
    return A


