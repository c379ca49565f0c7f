"""Dual-axis turntable motion: trapezoidal rate profiles and the gimbal trajectory.

Each move of a scheme is executed with a trapezoidal rate profile (constant angular
acceleration ``accel`` up to the maximum ``rate``, cruise, symmetric deceleration), or a
triangular one when the move is too short to reach ``rate`` (|angle| < rate**2 / accel);
then the turntable dwells (:func:`move_corners`, :func:`move_duration`,
:func:`profile_distance`). One cycle is ``move 1, dwell 1, ..., move N, dwell N``; the
schedule repeats, the gimbal angles continuing from where the cycle left them.

Vectorised functions of time give the gimbal angles ``alpha(t)`` (outer, about base z) and
``beta(t)`` (inner), their rates and accelerations, ``C_p^b(t) = Rz(alpha) Ry(beta)``, and
the turntable rate seen in p (``book/conventions.md``, "Frames, letters and readings")::

    omega_bp^p = alpha_dot * (-sin beta, 0, cos beta) + beta_dot * (0, 1, 0)

for the default axis assignment, and ``T C_p^b T^T``, ``T omega_bp^p`` (``T = Rz(-90 deg)``)
for a scheme whose inner axis lies along base x (:func:`rinslib.rotations.gimbal_dcm`,
:func:`rinslib.rotations.gimbal_rate`, the one rule). A scheme's ``start`` K is honoured
as the same physical trajectory shifted in time by ``t_K`` (:attr:`Trajectory.start_time`):
the trajectory's cycle is the scheme's phased gimbal path
(:meth:`rinslib.schemes.Scheme.gimbal_path`).

Turntable errors (defaults 0: absent, every result bit for bit unchanged):
``rate_resolution`` quantises the commanded rate to the nearest multiple (the turntable
reports the effective rate, :attr:`Turntable.rate`, and the one asked for); and
``positioning_error`` is the 1-sigma error of each stop angle, a fixed, seeded pattern per
absolute commanded stop angle (:meth:`Turntable.stop_error`: the same stop angle gets the
same error in every cycle, as an encoder's systematic error does; zero at the encoder zero,
which defines the IMU frame p). The IMU then stops at the commanded angle plus its error and
moves between true stops along the commanded profile scaled to the true increment (same
timeline); :meth:`Trajectory.state` is the true path, :meth:`Trajectory.commanded_state`
the commanded (encoder) angles.

SI units throughout: rad, rad/s, rad/s^2, s.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np

from .rotations import gimbal_dcm, gimbal_rate
from .schemes import Scheme
from .units import ARCSEC
from .validation import InputError, nonnegative_integer, nonnegative_number, positive_number

__all__ = [
    "Turntable", "Trajectory", "move_duration", "move_corners", "profile_distance",
]


def move_corners(angle, rate, accel):
    """The corners of the rate profile of a move through ``|angle|`` rad.

    Trapezoid (``|angle| >= rate**2 / accel``): ``peak = rate``, ``t_accel = rate / accel``,
    ``duration = |angle| / rate + rate / accel``. Triangle (shorter moves):
    ``peak = sqrt(|angle| accel)``, ``t_accel = peak / accel``, ``duration = 2 t_accel``.

    Units: ``angle`` (rad), ``rate`` (rad/s), ``accel`` (rad/s^2); returns ``peak`` (rad/s),
    ``t_accel`` (s), ``duration`` (s).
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

    Units: ``angle`` (rad), ``rate`` (rad/s), ``accel`` (rad/s^2); returns (s).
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

    Units: ``tau`` (s), ``angle`` (rad), ``rate`` (rad/s), ``accel`` (rad/s^2); returns ``s``
    (rad), ``w`` (rad/s), ``acc`` (rad/s^2).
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

_TIME_RESOLUTION = 1e-5
"""Finest relative time resolution of a move required within a cycle: a cycle is refused
when the float spacing of its times exceeds ``1e-5`` of the shortest move (a dwell so
long that the moves would be lost in rounding, e.g. 1e300 s)."""


@dataclass(frozen=True)
class Turntable:
    """Turntable limits, the default dwell, and the turntable's own errors.

    The defaults (10 deg/s, 10 deg/s^2, 60 s) are **assumed** typical FOG RINS values, not
    the paper's (its values were lost; ``book/conventions.md``, "Parameters and assumed
    values"). The errors default to 0 (absent).

    Parameters
    ----------
    rate : float
        Commanded maximum angular rate (rad/s), > 0. With a ``rate_resolution`` the
        turntable runs at the nearest multiple of it: the attribute ``rate`` is then that
        effective rate and ``requested_rate`` the value given.
    accel : float
        Angular acceleration and deceleration (rad/s^2), > 0.
    dwell : float
        Default dwell after each move (s), >= 0; a move's own dwell overrides it.
    rate_resolution : float
        Rate resolution (rad/s), >= 0; 0 = continuous (the paper's turntable: 0.0001 deg/s).
    positioning_error : float
        1-sigma error of each stop angle (rad), >= 0 (an encoder's systematic error:
        :meth:`stop_error`).
    positioning_seed : int
        Seed of the positioning-error pattern, >= 0.

    Attributes
    ----------
    requested_rate : float
        The rate given (rad/s), before quantisation (not compared: two turntables with the
        same effective rate are equal).

    Raises
    ------
    ValueError
        If ``rate`` or ``accel`` is not a finite number > 0, ``dwell``,
        ``rate_resolution`` or ``positioning_error`` not one >= 0, ``positioning_seed`` not
        an integer >= 0, or the rate quantises to 0 (smaller than half the resolution).
    """

    rate: float = math.radians(10.0)
    accel: float = math.radians(10.0)
    dwell: float = 60.0
    rate_resolution: float = 0.0
    positioning_error: float = 0.0
    positioning_seed: int = 0
    requested_rate: float = field(init=False, compare=False, default=0.0)

    def __post_init__(self):
        rate = positive_number(self.rate, "turntable rate")
        object.__setattr__(self, "accel", positive_number(self.accel, "turntable angular acceleration"))
        object.__setattr__(self, "dwell", nonnegative_number(self.dwell, "turntable dwell (s)"))
        res = nonnegative_number(self.rate_resolution, "turntable rate resolution")
        object.__setattr__(self, "rate_resolution", res)
        object.__setattr__(self, "positioning_error",
                           nonnegative_number(self.positioning_error, "turntable positioning error"))
        object.__setattr__(self, "positioning_seed",
                           nonnegative_integer(self.positioning_seed, "turntable positioning seed"))
        object.__setattr__(self, "requested_rate", rate)
        if res > 0:
            q = round(rate / res) * res
            if q <= 0:
                raise InputError("turntable rate", f"{math.degrees(rate):.6g} deg/s quantises to "
                                 f"0 with a rate resolution of {math.degrees(res):.6g} deg/s")
            rate = q
        object.__setattr__(self, "rate", rate)

    @property
    def rate_quantised(self) -> bool:
        """Whether the rate resolution changed the commanded rate.

        Returns
        -------
        bool
            ``rate != requested_rate``.
        """
        return self.rate != self.requested_rate

    def with_dwell(self, dwell: float) -> "Turntable":
        """The same turntable (rate as requested, errors kept) with another default dwell.

        Parameters
        ----------
        dwell : float
            Default dwell after each move (s), >= 0.

        Returns
        -------
        Turntable
            A copy; rate resolution, positioning error and seed unchanged.

        Raises
        ------
        ValueError
            If ``dwell`` is not a finite number >= 0.
        """
        return replace(self, rate=self.requested_rate, dwell=dwell)

    def with_rate(self, rate: float) -> "Turntable":
        """The same turntable (errors kept) with another commanded rate.

        Parameters
        ----------
        rate : float
            Commanded maximum rate (rad/s), > 0 (quantised by ``rate_resolution``).

        Returns
        -------
        Turntable
            A copy; acceleration, dwell and errors unchanged.

        Raises
        ------
        ValueError
            If ``rate`` is not a finite number > 0 or quantises to 0.
        """
        return replace(self, rate=rate)

    @classmethod
    def from_degrees(cls, rate_dps: float = 10.0, accel_dps2: float = 10.0,
                     dwell_s: float = 60.0, rate_resolution_dps: float = 0.0,
                     positioning_error_arcsec: float = 0.0,
                     positioning_seed: int = 0) -> "Turntable":
        """Build from degrees per second, degrees per second squared and arcseconds.

        Parameters
        ----------
        rate_dps : float
            Maximum angular rate (deg/s), > 0.
        accel_dps2 : float
            Angular acceleration (deg/s^2), > 0.
        dwell_s : float
            Default dwell after each move (s), >= 0.
        rate_resolution_dps : float
            Rate resolution (deg/s), >= 0.
        positioning_error_arcsec : float
            1-sigma stop-angle error (arcsec), >= 0.
        positioning_seed : int
            Seed of the positioning-error pattern.

        Returns
        -------
        Turntable
            The limits converted to rad/s, rad/s^2 and rad.

        Raises
        ------
        ValueError
            If a value is not a finite number in its range.
        """
        return cls(math.radians(positive_number(rate_dps, "turntable rate (deg/s)")),
                   math.radians(positive_number(accel_dps2, "turntable acceleration (deg/s^2)")),
                   dwell_s,
                   math.radians(nonnegative_number(rate_resolution_dps,
                                                   "turntable rate resolution (deg/s)")),
                   nonnegative_number(positioning_error_arcsec,
                                      "turntable positioning error (arcsec)") * ARCSEC,
                   positioning_seed)

    def stop_error(self, gimbal: int, angles) -> np.ndarray:
        """The positioning error of stops at given commanded angles of one gimbal.

        A fixed pattern: ``positioning_error * z`` with ``z`` a standard normal drawn from
        ``numpy.random.SeedSequence((positioning_seed, gimbal, key))``, ``key`` the
        commanded angle modulo 360 deg in whole micro-degrees; 0 at the encoder zero
        (angle 0 mod 360 deg), which defines the IMU frame. The same angle always gets the
        same error, whatever the cycle, the start or the order of the calls.

        Parameters
        ----------
        gimbal : int
            0 = outer (alpha), 1 = inner (beta).
        angles : array_like
            Commanded stop angles (rad), any shape, unwrapped.

        Returns
        -------
        numpy.ndarray
            The errors (rad), true minus commanded, shaped like ``angles`` (zeros when
            ``positioning_error`` is 0).

        Raises
        ------
        ValueError
            If ``gimbal`` is not 0 or 1 or an angle is not finite.
        """
        if gimbal not in (0, 1):
            raise ValueError(f"gimbal must be 0 (outer) or 1 (inner), got {gimbal!r}")
        a = np.asarray(angles, dtype=float)
        if not np.all(np.isfinite(a)):
            raise ValueError("stop angles must be finite")
        out = np.zeros(a.shape)
        if self.positioning_error == 0.0:
            return out
        keys = np.round(np.degrees(a) * 1e6).astype(np.int64) % 360_000_000
        for key in np.unique(keys):
            if key == 0:
                continue
            seq = np.random.SeedSequence((self.positioning_seed, gimbal, int(key)))
            out[keys == key] = self.positioning_error * np.random.default_rng(seq).standard_normal()
        return out

    def move_duration(self, angle) -> np.ndarray | float:
        """Duration of a move with this turntable's rate and acceleration.

        Parameters
        ----------
        angle : float or array_like
            Signed move angle (rad); only its magnitude matters.

        Returns
        -------
        float or numpy.ndarray
            The duration (s), :func:`move_duration`; a float for a scalar ``angle``.
        """
        return move_duration(angle, self.rate, self.accel)


class Trajectory:
    """The turntable's gimbal trajectory for a scheme, repeated cyclically.

    Parameters
    ----------
    scheme : Scheme
        The :class:`~rinslib.schemes.Scheme` (any reading; it is converted to gimbal
        increments, which validates it).
    turntable : Turntable or None
        The :class:`Turntable` limits and default dwell; default ``Turntable()``.

    Attributes
    ----------
    scheme : Scheme
        The scheme.
    turntable : Turntable
        The turntable used.
    path : GimbalPath
        The scheme's physical gimbal path from its start
        (:meth:`~rinslib.schemes.Scheme.gimbal_path`; ``path.order`` maps its moves to the
        catalogued ones).
    inner_axis : str
        The scheme's axis assignment, ``"y"`` or ``"x"``.
    start_time : float
        ``t_K``: the time (s) at which move K = ``scheme.start`` begins in the catalogued
        timeline (0 for start 1); the trajectory at t is the catalogued one at ``t + t_K``.
    move_start : numpy.ndarray, shape (N,)
        Start time of each move within the cycle (s), in the order of ``path``.
    move_time : numpy.ndarray, shape (N,)
        Duration of each move (s).
    dwell : numpy.ndarray, shape (N,)
        Dwell after each move (s), in the order of ``path``: the move's own, else the
        turntable's default.
    stop_start : numpy.ndarray, shape (N,)
        Start time of each stop within the cycle (s).
    cycle_time : float
        Duration of one cycle (s).

    Raises
    ------
    ValueError
        If the cycle has zero duration, or is so long (huge dwells) that its times cannot
        resolve the moves in double precision (1e-5 of the shortest move).
    """

    def __init__(self, scheme: Scheme, turntable: Turntable | None = None):
        if not isinstance(scheme, Scheme):
            raise TypeError(f"a Trajectory needs a rinslib Scheme, got {type(scheme).__name__}")
        if turntable is not None and not isinstance(turntable, Turntable):
            raise TypeError(f"turntable must be a rinslib Turntable, got {type(turntable).__name__}")
        self.scheme = scheme
        self.turntable = turntable or Turntable()
        self.path = scheme.gimbal_path()
        self.inner_axis = scheme.inner_axis
        tt = self.turntable
        self.move_time = np.atleast_1d(tt.move_duration(self.path.delta))
        self.dwell = np.array([tt.dwell if scheme.moves[i].dwell is None else
                               scheme.moves[i].dwell for i in self.path.order])
        seg = self.move_time + self.dwell
        with np.errstate(over="ignore"):  # an overflowing cycle is refused below
            self.move_start = np.concatenate([[0.0], np.cumsum(seg)[:-1]])
            # t_K: the catalogued segments before move K (seg in catalogued order)
            cat = np.empty_like(seg)
            cat[self.path.order] = seg
            self.start_time = float(cat[:scheme.start - 1].sum())
        self.stop_start = self.move_start + self.move_time
        with np.errstate(over="ignore"):
            self.cycle_time = float(seg.sum())
        if self.cycle_time <= 0:
            raise ValueError("the scheme's cycle has zero duration")
        moving = self.move_time[self.move_time > 0]
        shortest = float(moving.min()) if len(moving) else self.cycle_time
        longest_cycle = shortest * _TIME_RESOLUTION / np.finfo(float).eps
        if not math.isfinite(self.cycle_time) or self.cycle_time > longest_cycle:
            raise ValueError(
                f"dwell too long: a cycle of {self.cycle_time:.3g} s cannot resolve the "
                f"{shortest:.3g} s moves in double precision (keep the cycle below "
                f"{longest_cycle:.3g} s)")

    def __repr__(self):
        return (f"Trajectory({self.scheme.name!r}, {self.path.positions} moves, "
                f"cycle {self.cycle_time:.6g} s)")

    @cached_property
    def cycle_increment(self) -> tuple[float, float]:
        """The gimbal angles gained over one cycle.

        Returns
        -------
        tuple of float
            ``(delta_alpha, delta_beta)`` (rad), unwrapped.
        """
        p = self.path
        return float(p.alpha[-1] - p.alpha[0]), float(p.beta[-1] - p.beta[0])

    def period_cycles(self, max_cycles: int = 360) -> int | None:
        """The number of cycles after which the motion repeats exactly.

        Parameters
        ----------
        max_cycles : int
            Largest number of cycles tried.

        Returns
        -------
        int or None
            The smallest ``k >= 1`` for which ``k`` cycles bring both gimbal angles back to
            their start values modulo 2 pi, to ``k`` times
            :meth:`rinslib.schemes.Scheme.closure_tolerance` (so that every quantity driven by ``C_p^b``
            repeats with period ``k * cycle_time``), or ``None`` if there is none up to
            ``max_cycles`` (a scheme that does not close).
        """
        tol = self.scheme.closure_tolerance()
        for k in range(1, int(max_cycles) + 1):
            if all(abs(math.remainder(k * x, 2 * math.pi)) < k * tol for x in self.cycle_increment):
                return k
        return None

    def _locate(self, t):
        t = np.asarray(t, dtype=float)
        if not np.all(np.isfinite(t)):
            raise ValueError("times must be finite")
        if np.any(t < 0):
            raise ValueError("times must be >= 0 s")
        cycle, tc = np.divmod(t, self.cycle_time)
        k = np.searchsorted(self.move_start, tc, side="right") - 1
        return cycle, k, tc - self.move_start[k]

    def _commanded(self, t):
        """Commanded state at ``t`` and the move's index, cycle and unsigned profile."""
        cycle, k, tau = self._locate(t)
        p, tt = self.path, self.turntable
        d = p.delta[k]
        s, w, acc = profile_distance(tau, d, tt.rate, tt.accel)
        sgn = np.sign(d)
        outer = p.axis[k] == 0
        da0, db0 = self.cycle_increment
        alpha = p.alpha[k] + cycle * da0 + np.where(outer, sgn * s, 0.0)
        beta = p.beta[k] + cycle * db0 + np.where(outer, 0.0, sgn * s)
        ad = np.where(outer, sgn * w, 0.0)
        bd = np.where(outer, 0.0, sgn * w)
        add = np.where(outer, sgn * acc, 0.0)
        bdd = np.where(outer, 0.0, sgn * acc)
        return (alpha, beta, ad, bd, add, bdd), (cycle, k, np.abs(d), s, w, acc)

    def commanded_state(self, t):
        """Commanded (encoder) gimbal angles, rates and accelerations at times ``t``.

        The turntable's command, which the navigation uses for its attitude output
        ``C_b^n = C_p^n C_b^p``; without a positioning error it is :meth:`state`.

        Parameters
        ----------
        t : float or array_like
            Times since the start of the schedule (s), finite and >= 0.

        Returns
        -------
        alpha, beta, alpha_dot, beta_dot, alpha_ddot, beta_ddot : numpy.ndarray
            As :meth:`state` (rad, rad/s, rad/s^2), for the commanded angles.

        Raises
        ------
        ValueError
            If a time is not finite or is negative.
        """
        return self._commanded(t)[0]

    @cached_property
    def stop_errors(self) -> tuple[np.ndarray, np.ndarray]:
        """The positioning errors of the stops over one period of the motion.

        Returns
        -------
        ea, eb : numpy.ndarray
            Shape (k, N+1): :meth:`Turntable.stop_error` of the outer and inner commanded
            angles at the cycle's start (column 0) and after each move j (column j), in
            cycle c = 0..k-1 of the period (``k = period_cycles()``, 1 if the motion has no
            period; rad, true minus commanded). Zeros without a positioning error.
        """
        k = self.period_cycles() or 1
        c = np.arange(k)[:, None]
        da, db = self.cycle_increment
        tt = self.turntable
        return (tt.stop_error(0, self.path.alpha[None, :] + c * da),
                tt.stop_error(1, self.path.beta[None, :] + c * db))

    def state(self, t):
        """True gimbal angles, rates and accelerations at times ``t`` (the IMU's motion).

        The commanded path (:meth:`commanded_state`) plus the positioning error: during
        move j of cycle c the angle error goes from ``e_{j-1}`` to ``e_j`` in proportion to
        the angle travelled (``e + (s / |delta|) (e_j - e_{j-1})``, the commanded profile
        scaled to the true increment, same timeline), and is ``e_j`` at the stop
        (:attr:`stop_errors`). Without a positioning error, exactly the commanded path.

        Parameters
        ----------
        t : float or array_like
            Times since the start of the schedule (s), finite and >= 0.

        Returns
        -------
        alpha, beta, alpha_dot, beta_dot, alpha_ddot, beta_ddot : numpy.ndarray
            Outer and inner gimbal angles (rad), rates (rad/s) and accelerations (rad/s^2),
            each shaped like ``t`` (numpy scalars for a scalar ``t``). Angles are unwrapped
            (they accumulate across cycles).

        Raises
        ------
        ValueError
            If a time is not finite or is negative.
        """
        cmd, (cycle, k, th, s, w, acc) = self._commanded(t)
        if self.turntable.positioning_error == 0.0:
            return cmd
        ea, eb = self.stop_errors
        c = np.mod(cycle, len(ea)).astype(np.int64)
        frac, wf, af = s / th, w / th, acc / th          # th = |delta| > 0
        out = list(cmd)
        for i, e in ((0, ea), (1, eb)):
            e0, de = e[c, k], e[c, k + 1] - e[c, k]      # de = 0 for the gimbal at rest
            out[i] = cmd[i] + e0 + frac * de
            out[2 + i] = cmd[2 + i] + wf * de
            out[4 + i] = cmd[4 + i] + af * de
        return tuple(out)

    def angles(self, t):
        """The gimbal angles at times ``t``.

        Parameters
        ----------
        t : float or array_like
            Times since the start of the schedule (s), finite and >= 0.

        Returns
        -------
        alpha, beta : numpy.ndarray
            Outer and inner gimbal angles (rad, unwrapped), shaped like ``t`` (numpy
            scalars for a scalar ``t``).

        Raises
        ------
        ValueError
            If a time is not finite or is negative.
        """
        return self.state(t)[:2]

    def dcm(self, t):
        """The true attitude ``C_p^b(t)`` of the IMU frame p in b (:meth:`state`).

        ``Rz(alpha(t)) Ry(beta(t))``, conjugated by ``T`` for an x-assigned scheme
        (:func:`rinslib.rotations.gimbal_dcm`).

        Parameters
        ----------
        t : float or array_like
            Times since the start of the schedule (s), finite and >= 0.

        Returns
        -------
        numpy.ndarray
            ``C_p^b``, shape ``t.shape + (3, 3)``.

        Raises
        ------
        ValueError
            If a time is not finite or is negative.
        """
        a, b = self.angles(t)
        return gimbal_dcm(a, b, self.inner_axis)

    def encoder_dcm(self, t):
        """The commanded (encoder) attitude ``C_p^b`` at times ``t``.

        What the navigation uses for its attitude output ``C_b^n = C_p^n C_b^p``; equal to
        :meth:`dcm` without a positioning error.

        Parameters
        ----------
        t : float or array_like
            Times since the start of the schedule (s), finite and >= 0.

        Returns
        -------
        numpy.ndarray
            ``C_p^b`` of the commanded angles (:func:`rinslib.rotations.gimbal_dcm`),
            shape ``t.shape + (3, 3)``.

        Raises
        ------
        ValueError
            If a time is not finite or is negative.
        """
        a, b = self.commanded_state(t)[:2]
        return gimbal_dcm(a, b, self.inner_axis)

    def omega_p(self, t):
        """Turntable rate of p relative to b, in p.

        ``omega_bp^p = alpha_dot (-sin beta, 0, cos beta) + beta_dot (0, 1, 0)``, times ``T``
        for an x-assigned scheme (:func:`rinslib.rotations.gimbal_rate`).

        Parameters
        ----------
        t : float or array_like
            Times since the start of the schedule (s), finite and >= 0.

        Returns
        -------
        numpy.ndarray
            ``omega_bp^p`` (rad/s, frame p), shape ``t.shape + (3,)``.

        Raises
        ------
        ValueError
            If a time is not finite or is negative.
        """
        _, b, ad, bd, _, _ = self.state(t)
        return gimbal_rate(ad, b, bd, self.inner_axis)

    def stop_times(self, cycles: int = 1):
        """Times at which each stop starts, for consecutive cycles from t = 0.

        Parameters
        ----------
        cycles : int
            Number of cycles.

        Returns
        -------
        numpy.ndarray
            Shape (cycles * N,), the stop start times (s), in order.
        """
        k = np.arange(cycles)[:, None] * self.cycle_time
        return (k + self.stop_start[None, :]).ravel()
