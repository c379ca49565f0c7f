"""Strapdown navigation in ENU (numba kernel) with sensor-error injection.

One call of :func:`navigate` runs up to :data:`LANES` independent navigation solutions side
by side (the loop over runs is innermost, so LLVM vectorises it: SIMD over runs, one read
of the shared truth table for all of them) over ``n_steps`` double-samples of IMU
increments taken cyclically from a truth table (:mod:`rinslib.imu_truth`), injecting the
sensor errors of :mod:`rinslib.sensors` sample by sample, and writes decimated navigation
errors. Every run performs exactly the same floating-point operations whatever its lane
and batch (no fast-math, no FMA contraction), so results are bitwise independent of the
batching, the thread count and the run order.

Error injection (p frame, per sample of length dt; ``M = dK + dA``)::

    dtheta_meas = (I + M_g) dtheta + (b_g + m_g) dt + G dv + arw sqrt(dt) n1,   n1 ~ N(0, I)
    dv_meas     = (I + M_a) dv     + (b_a + m_a) dt        + vrw sqrt(dt) n2,   n2 ~ N(0, I)

with ``G`` the g-sensitive gyro bias (zero unless given) and ``m`` the first-order
Gauss-Markov bias instability of :mod:`rinslib.sensors` (zero
when absent), discretised exactly per sample (``m_{k+1} = e m_k + sigma sqrt(1 - e^2) w``,
``e = exp(-dt/tau)``, stationary start; the private kernel module ``rinslib._kernel``)
from its own stream keyed by :func:`markov_keys`. The turn-on biases are drawn per run from
the key by :func:`run_errors` before the call (``b_g`` is then the run's bias);
:func:`measured_increments` gives the injected increments of a run outside the navigation.

Navigation (Savage 1998, two-sample algorithms; PSINS ``cnscl.m``/``insupdate.m``), update
interval T = 2 dt, samples (a1, v1), (a2, v2)::

    phi      = a1 + a2 + 2/3 a1 x a2                                  (coning)
    dv_b     = v1 + v2 + 1/2 (a1 + a2) x (v1 + v2)                     (rotation)
               + 2/3 (a1 x v2 + v1 x a2)                               (sculling)
    w_in     = w_ie^n(L) + w_en^n,  w_en = (-v_N/(R_M+h), v_E/(R_N+h), v_E tan L/(R_N+h))
    v^n     += (I - T/2 [w_in x]) C_p^n dv_b + (g^n - (2 w_ie + w_en) x v^n) T
    q_p^n    = q(-w_in T) * q_p^n * q(phi)     (rotation-vector quaternions by their series,
                                                exact to 1e-17 for |phi| < 0.05 rad)
    L       += v_N T/(R_M+h),  lambda += v_E T/((R_N+h) cos L)   (mean velocity of the step)

The vertical channel is held: height fixed at the site height, vertical velocity fixed at
zero (a free-inertial vertical channel diverges; the conventions chapter,
book/conventions.md, "Models and references"). sin L, cos L are
advanced to first order every step and recomputed exactly, with 1/(R_M+h), 1/(R_N+h) and
1/cos L, at every output instant (every ``dec`` samples; 10 s by default): over 10 s the
latitude moves by < 1e-8 rad, so the Earth and transport rates are exact to < 1e-12 rad/s.
The quaternion is renormalised every update with 1/sqrt(n) ~ (3 - n)/2 (exact to
O((n-1)^2) ~ 1e-30). No division or square root remains in the per-sample loop.

Outputs every ``dec`` samples (times ``(j+1) dec dt``), 7 columns: latitude error (m, north),
longitude error (m, east), east and north velocity error (m/s), roll, pitch, yaw error
(rad). The carrier attitude is ``C_b^n = C_p^n C_b^p`` with ``C_b^p`` from the turntable
encoders (error free); the truth is ``C_b^n = I``. Euler angles (ENU / right-forward-up,
PSINS ``m2att``): pitch = asin(C[2,1]), roll = atan2(-C[2,0], C[2,2]),
yaw = atan2(-C[0,1], C[1,1]) (yaw positive anticlockwise seen from above).

Random numbers: the counter-based generator of the private kernel module
(``rinslib._kernel``; variate ``6 k + c`` of sample k, channel c, of run r depends only on
the run's key and the counter), so results do not depend on the thread count, the batching
or the run order. The numba kernel itself (:func:`navigate_lanes`) lives there too; this
module is the public, checked wrapper.
"""
from __future__ import annotations

import contextlib
import math
import os
import threading

import numpy as np

from ._kernel import LANES, N_PAR, measured_lane, navigate_lanes, splitmix_normals
from .sensors import SensorErrors, require_errors
from .terms import KERNEL_BLOCKS, RANDOM_TERMS, TERMS

__all__ = ["navigate", "navigate_lanes", "lane_parameters", "ensure_compiled", "OUTPUT_COLUMNS",
           "markov_keys", "run_errors", "turn_on_generator", "measured_increments",
           "check_outputs",
           "LANES", "SIMD_LANES", "N_PAR", "splitmix_normals", "dcm_to_quat",
           "MAX_UPDATE_ANGLE"]

OUTPUT_COLUMNS = ("lat_m", "lon_m", "ve_mps", "vn_mps", "roll", "pitch", "yaw")
"""The seven output columns of the kernel, SI (m, m, m/s, m/s, rad, rad, rad)."""
SIMD_LANES = 8
"""Doubles per vector of the compiled kernel (AVX-512); batches are padded to it."""
MAX_UPDATE_ANGLE = 0.05
"""Largest rotation per two-sample update (rad): the rotation-vector series of the
kernel is exact to 1e-17 below it."""


def dcm_to_quat(c):
    """Unit quaternion of a direction cosine matrix (Shepperd's method)."""
    c = np.asarray(c, dtype=float)
    tr = np.trace(c)
    if tr > 0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = [0.25 * s, (c[2, 1] - c[1, 2]) / s, (c[0, 2] - c[2, 0]) / s, (c[1, 0] - c[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(c)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + c[i, i] - c[j, j] - c[k, k])
        q = [0.0] * 4
        q[0] = (c[k, j] - c[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (c[j, i] + c[i, j]) / s
        q[1 + k] = (c[k, i] + c[i, k]) / s
    q = np.array(q)
    return q / np.linalg.norm(q) * (1 if q[0] >= 0 else -1)


def _c(x, dtype=float):
    """C-contiguous, writeable array (one numba signature for every call)."""
    a = np.ascontiguousarray(x, dtype=dtype)
    return a if a.flags.writeable else a.copy()


_COMPILE_LOCK = threading.Lock()
_COMPILED = False


@contextlib.contextmanager
def _quiet_fd2():
    """Silence the C-level stderr (LLVM prints optimisation remarks for the loops that a
    forced vector width cannot vectorise, e.g. those calling sin)."""
    try:
        saved = os.dup(2)
    except OSError:  # no fd 2
        yield
        return
    try:
        with open(os.devnull, "w") as devnull:
            os.dup2(devnull.fileno(), 2)
            yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def ensure_compiled():
    """Compile (or load from numba's cache) the kernel once per process.

    LLVM's vector width is forced to :data:`SIMD_LANES` doubles: the loop over runs then
    uses 512-bit registers where available (about 1.7 times faster than LLVM's default
    256-bit choice, timed by hand once during development on this project's machine and not
    re-measured by ``benchmarks/bench_simulation.py``; results are bitwise the same, IEEE
    operations only). The option is process-global in LLVM, so it is set only around this
    compilation, under a lock.
    """
    global _COMPILED
    if _COMPILED:
        return
    with _COMPILE_LOCK:
        if _COMPILED:
            return
        import llvmlite.binding as llvm

        w = SIMD_LANES
        with _quiet_fd2():
            llvm.set_option("rinslib", f"--force-vector-width={w}")
            try:
                navigate_lanes(np.zeros((1, 3)), np.zeros((1, 3)), 0, 0.01, np.zeros((N_PAR, 1)),
                               np.zeros(1, dtype=np.uint64), np.zeros(1, dtype=np.uint64),
                               0.5, 0.5, 0.0,
                               np.array([1.0, 0.0, 0.0, 0.0]), np.zeros(2),
                               np.array([6.4e6, 0.0067, 7e-5]),
                               2, np.zeros((1, 3, 3)), np.zeros((1, 1, 7)))
            finally:
                llvm.set_option("rinslib", "--force-vector-width=0")
        _COMPILED = True


def navigate(dth_tab, dv_tab, n_steps, dt, par, keys, lat0, lon0, h, q0, earth, dec, cbp_out,
             out, v0=None):
    """Run ``len(keys)`` navigation solutions side by side (checked wrapper of the kernel).

    Checks the shapes and types, compiles the kernel (:func:`ensure_compiled`) and calls
    :func:`navigate_lanes` (the numba kernel of ``rinslib._kernel``), with the
    Gauss-Markov stream keys :func:`markov_keys` of ``keys``.

    Parameters
    ----------
    dth_tab, dv_tab : numpy.ndarray
        (n_tab, 3) error-free IMU increments in p (rad, m/s), read cyclically
        (:class:`rinslib.imu_truth.TruthTable`).
    n_steps : int
        Two-sample updates per run.
    dt : float
        IMU sample interval (s).
    par : numpy.ndarray
        (N_PAR, W) per-lane parameters (:func:`lane_parameters`).
    keys : numpy.ndarray
        (W,) uint64 noise keys.
    lat0, lon0, h : float
        Site latitude, longitude (rad) and height (m).
    q0 : numpy.ndarray
        Initial quaternion (w, x, y, z) of ``C_p^n``.
    earth : numpy.ndarray
        ``(a (m), e^2, omega_ie (rad/s))``.
    dec : int
        IMU samples per output (even).
    cbp_out : numpy.ndarray
        (>= n_out, 3, 3) encoder ``C_b^p`` at the output times.
    out : numpy.ndarray
        (W, n_out, 7) float64, C-contiguous, written in place: latitude, longitude error (m),
        east, north velocity error (m/s), roll, pitch, yaw error (rad).
    v0 : array_like, optional
        Initial ``(v_E, v_N)`` (m/s) of every lane; default zero.

    Returns
    -------
    int
        The number of IMU samples per run (``2 n_steps``).
    """
    v0 = np.zeros(2) if v0 is None else _c(v0).reshape(-1)
    if v0.shape != (2,) or not np.all(np.isfinite(v0)):
        raise ValueError("v0 must be two finite numbers (v_E, v_N in m/s)")
    keys = _c(keys, np.uint64).reshape(-1)
    w = keys.shape[0]
    if not 1 <= w <= LANES:
        raise ValueError(f"between 1 and {LANES} runs per call, got {w}")
    if par.shape != (N_PAR, w) or out.shape[0] != w or out.shape[2] != 7:
        raise ValueError("inconsistent parameter / output shapes")
    if dec < 2 or dec % 2:
        raise ValueError("dec must be an even number of samples >= 2")
    if cbp_out.shape[0] < out.shape[1]:
        raise ValueError("cbp_out must cover every output time")
    if out.dtype != np.float64 or not out.flags.c_contiguous or not out.flags.writeable:
        raise ValueError("out must be a writeable C-contiguous float64 array")
    ensure_compiled()
    return navigate_lanes(_c(dth_tab), _c(dv_tab), int(n_steps), float(dt), _c(par), keys,
                          markov_keys(keys), float(lat0), float(lon0), float(h), _c(q0), v0,
                          _c(earth), int(dec), _c(cbp_out), out)


def markov_keys(keys) -> np.ndarray:
    """The keys of the Gauss-Markov streams of runs with given noise keys."""
    keys = np.asarray(keys, dtype=np.uint64).reshape(-1)
    return np.array([np.random.SeedSequence([int(k), 0x474D]).generate_state(1, np.uint64)[0]
                     for k in keys], dtype=np.uint64)


def turn_on_generator(key) -> np.random.Generator:
    """The generator of a run's turn-on biases."""
    return np.random.default_rng(np.random.SeedSequence([int(np.uint64(key)), 0x544F]))


def run_errors(errors: SensorErrors, key) -> SensorErrors:
    """The sensor errors of the run with noise key ``key``: its turn-on biases drawn.

    What :func:`rinslib.montecarlo.simulate_batch` navigates with (and what an alignment before the same run
    must see): :meth:`rinslib.sensors.SensorErrors.turn_on` with :func:`turn_on_generator`.

    Units: ``errors`` (SI).
    """
    if not require_errors(errors, "run_errors").has_repeat:
        return errors
    return errors.turn_on(turn_on_generator(key))


def measured_increments(errors, dtheta, dv, dt, n, key, block: int = 1):
    """The erroneous IMU increments of one run, as the kernel injects them.

    The run's turn-on biases are drawn from its key (:func:`run_errors`), then every error
    term of :func:`lane_parameters` (scale factors, misalignments, biases, the Gauss-Markov
    bias instability of the key's second stream, white noise of the key's stream) is applied
    to the error-free increments with the same operations as :func:`navigate` (bitwise the
    same per-sample values; the private kernel module ``rinslib._kernel``).

    Units: ``errors`` (SI), ``dtheta, dv`` (rad), ``dt`` (s); returns ``dth_meas`` (rad),
    ``dv_meas`` (m/s).
    """
    n, block = int(n), int(block)
    if n < 1 or block < 1 or n % block:
        raise ValueError(f"n ({n}) must be a positive multiple of block ({block})")
    dth_tab, dv_tab = _c(dtheta).reshape(-1, 3), _c(dv).reshape(-1, 3)
    if dth_tab.shape != dv_tab.shape or not len(dth_tab):
        raise ValueError("dtheta and dv must be (n_tab, 3) tables of the same length")
    key = np.uint64(key)
    par = lane_parameters([run_errors(errors, key)], dt)[:, 0].copy()
    dth, dvm = np.empty((n, 3)), np.empty((n, 3))
    measured_lane(dth_tab, dv_tab, n, par, key, markov_keys([key])[0], dth, dvm)
    if block > 1:
        dth, dvm = (x.reshape(-1, block, 3).sum(axis=1) for x in (dth, dvm))
    return dth, dvm


def lane_parameters(errors_list, dt):
    """The per-lane parameter block of the kernel for a list of sensor errors.

    Units: ``dt`` (s); returns (rad; m/s).
    """
    par = np.zeros((N_PAR, len(errors_list)))
    with np.errstate(over="ignore", invalid="ignore"):  # overflow is refused below
        for i, e in enumerate(errors_list):
            _lane(par, i, require_errors(e, "lane_parameters"), dt)
    return par


_SCALING = {name: scaling for name, _, scaling in KERNEL_BLOCKS}
_KERNEL_TERMS = tuple((t, _SCALING[t.kernel[0]], t.kernel_row) for t in TERMS + RANDOM_TERMS
                      if t.kernel is not None)


def _lane(par, i, e, dt):
    """Fill lane ``i`` of the parameter block from the term table (refusing overflow)."""
    for t, scaling, row in _KERNEL_TERMS:
        v = getattr(e, t.attr)
        v = v[t.index] if t.kind == "constant" else v
        if scaling == "1":
            par[row, i] = v
        elif scaling == "dt":
            par[row, i] = v * dt
        elif scaling == "sqrt(dt)":
            par[row, i] = v * math.sqrt(dt)
        elif v > 0:  # Gauss-Markov: e, the innovation's sigma and the stationary sigma
            tau = getattr(e, t.time_attr)
            par[row, i] = math.exp(-dt / tau)
            par[row + 1, i] = v * dt * math.sqrt(-math.expm1(-2.0 * dt / tau))
            par[row + 2, i] = v * dt
    if not np.all(np.isfinite(par[:, i])):
        raise ValueError("sensor errors too large: their per-sample values overflow a "
                         f"float (largest: {e.largest()})")


def check_outputs(outputs: np.ndarray, errors) -> None:
    """Refuse navigation outputs that are not finite (or overflow in the display units)."""
    from .units import indicator_factors
    with np.errstate(over="ignore", invalid="ignore"):
        if not (np.isfinite(outputs).all() and np.isfinite(
                np.abs(outputs).max(axis=(0, 1)) * indicator_factors()).all()):
            raise ValueError("the navigation overflowed (non-finite position, velocity or "
                             "attitude errors): the sensor errors are too large for the "
                             f"simulation (largest relative to the default: {errors.largest()})")
