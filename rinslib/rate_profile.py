"""Trapezoidal rate profiles of a turntable move: corners, duration, angle along the move.

Each move is executed with a trapezoidal rate profile (constant angular acceleration
``accel`` up to the maximum ``rate``, cruise, symmetric deceleration), or a triangular one
when the move is too short to reach ``rate`` (|angle| < rate**2 / accel). Used by
:mod:`rinslib.turntable` (which re-exports every name here). SI units: rad, rad/s, rad/s^2, s.
"""
from __future__ import annotations

import numpy as np

__all__ = ["move_corners", "move_duration", "profile_distance"]


def move_corners(angle, rate, accel):
    """The corners of the rate profile of a move through ``|angle|`` rad.

    Trapezoid (``|angle| >= rate**2 / accel``): ``peak = rate``, ``t_accel = rate / accel``,
    ``duration = |angle| / rate + rate / accel``. Triangle (shorter moves):
    ``peak = sqrt(|angle| accel)``, ``t_accel = peak / accel``, ``duration = 2 t_accel``.

    Parameters
    ----------
    angle : float or array
        Signed move angle (rad); only its magnitude matters.
    rate, accel : float
        Maximum rate (rad/s) and angular acceleration (rad/s^2) of the turntable.

    Returns
    -------
    peak, t_accel, duration : float or array
        The highest rate reached (rad/s; ``rate`` for a trapezoid, ``sqrt(|angle| accel)``
        for a triangle), the end of the acceleration phase (s; the deceleration starts at
        ``duration - t_accel``) and the move's duration (s). Floats for a scalar
        ``angle``, arrays of its shape otherwise.
    """
    th = np.abs(np.asarray(angle, dtype=float))
    peak = np.minimum(rate, np.sqrt(th * accel))
    t_accel = peak / accel
    duration = np.where(th >= rate * rate / accel, th / rate + rate / accel, 2.0 * t_accel)
    if duration.ndim == 0:
        return float(peak), float(t_accel), float(duration)
    return peak, t_accel, duration


def move_duration(angle, rate, accel):
    """Duration of a trapezoidal (or triangular) move through ``|angle|`` rad.

    Trapezoid: ``|angle|/rate + rate/accel``; triangle (``|angle| < rate**2/accel``):
    ``2 sqrt(|angle|/accel)``.

    Parameters
    ----------
    angle : float or array_like
        Signed move angle (rad); only its magnitude matters.
    rate, accel : float
        Maximum rate (rad/s) and angular acceleration (rad/s^2) of the turntable.

    Returns
    -------
    float or numpy.ndarray
        The duration (s); a float for a scalar ``angle``, an array of its shape otherwise.
    """
    th = np.abs(np.asarray(angle, dtype=float))
    trap = th >= rate * rate / accel
    out = np.where(trap, th / rate + rate / accel, 2.0 * np.sqrt(th / accel))
    return float(out) if out.ndim == 0 else out


def profile_distance(tau, angle, rate, accel):
    """Angle travelled, rate and acceleration at time ``tau`` into a move.

    With ``peak``, ``t1 = t_accel`` and ``T = duration`` of :func:`move_corners`:
    acceleration phase (``tau < t1``) ``s = accel tau**2 / 2``, ``w = accel tau``; cruise
    ``s = peak t1 / 2 + peak (tau - t1)``, ``w = peak``; deceleration (``tau > T - t1``)
    ``s = |angle| - accel (T - tau)**2 / 2``, ``w = accel (T - tau)``.

    Parameters
    ----------
    tau : float or array_like
        Time since the start of the move (s); clipped to ``[0, T]``.
    angle : float or array_like
        Signed move angle (rad); only its magnitude matters. Broadcast against ``tau``.
    rate, accel : float
        Maximum rate (rad/s) and angular acceleration (rad/s^2) of the turntable.

    Returns
    -------
    s, w, acc : numpy.ndarray
        Angle travelled (rad, >= 0), rate (rad/s, >= 0) and acceleration (rad/s^2:
        ``accel``, 0 or ``-accel``; 0 at and outside the ends of the move), all unsigned
        (in the sense of the move), shape ``broadcast(tau, angle).shape``.
    """
    th = np.abs(np.asarray(angle, dtype=float))
    tau = np.asarray(tau, dtype=float)
    peak, t1, T = (np.asarray(x) for x in move_corners(th, rate, accel))
    tau = np.clip(tau, 0.0, T)
    up = tau < t1
    down = tau > T - t1
    s = np.where(up, 0.5 * accel * tau**2,
                 np.where(down, th - 0.5 * accel * (T - tau) ** 2, 0.5 * peak * t1 + peak * (tau - t1)))
    w = np.where(up, accel * tau, np.where(down, accel * (T - tau), peak))
    acc = np.where(up, accel, np.where(down, -accel, 0.0))
    acc = np.where((tau <= 0) | (tau >= T), 0.0, acc)
    return s, w, acc
