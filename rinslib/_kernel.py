"""The numba kernel of the strapdown navigation and its counter-based noise generator
(private: use :mod:`rinslib.strapdown`, which checks the arguments and compiles the
kernel with its vector width).

The kernel (:func:`navigate_lanes`) implements the error injection and the two-sample
navigation algorithms described in :mod:`rinslib.strapdown`, for up to :data:`LANES`
runs side by side. Every lane performs exactly the same IEEE operations (no fast-math,
no FMA contraction), so a run's result is bitwise independent of its lane and batch.

Random numbers: a counter-based generator, the SplitMix64 output function (Steele, Lea &
Flood 2014; passes BigCrush) of the Weyl value ``key + word * golden``, so variate
``6 k + c`` (sample k, channel c) of run r is the same whatever the thread count, the
batching or the run order. Each 64-bit word gives two variates: its eight bytes summed
four by four (an Irwin-Hall(4) sum of uniform bytes), standardised to mean 0 and variance
1 exactly. The variate is discrete (1021 levels, step 0.0068 sigma), bounded at 3.45 sigma,
with excess kurtosis -0.3. The navigation errors are linear functionals of 10^4..10^7
such variates, so by the central limit theorem only the (exact) second moments matter;
the excess kurtosis of a sum of m variates is -0.3/m. Cost: about 1 ns per variate per
lane instead of about 25 ns for numpy's normal generator.

Gauss-Markov bias instability (when a lane's sigma is > 0): per axis and IMU sample k, in
increment units ``g = m dt``, the exact discretisation of ``dm = -m/tau dt + sigma
sqrt(2/tau) dW``::

    g_0 = sigma dt w_0,     g_{k+1} = e g_k + sigma dt sqrt(1 - e^2) w_{k+1},   e = exp(-dt/tau)

(stationary from the start; the value is held over each sample, an error of order dt/tau
in the sample's increment), drawn from a second stream of the same generator keyed by
``gm_keys``: words 0-2 give ``w_0`` (gyro x y z, accelerometer x y z), words
``3 + 6 s .. 8 + 6 s`` the twelve innovations of update s (sample 1 gyro, sample 1
accelerometer, sample 2 gyro, sample 2 accelerometer). Without it the kernel performs
exactly the operations it performs without the laboratory terms.

g-sensitive gyro bias (when a lane's ``G`` is nonzero): ``G dv`` of each sample, ``dv`` the
true velocity increment in p, added to that sample's gyro bias increment (``G f dt``, the
specific force held over the sample); without it the kernel performs exactly the
operations it performs without the term.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .terms import KERNEL_BLOCKS

# A private module: its names are exported by rinslib.strapdown (one import path each).

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_M1 = np.uint64(0xBF58476D1CE4E5B9)
_M2 = np.uint64(0x94D049BB133111EB)
_G = [np.uint64((k * 0x9E3779B97F4A7C15) % 2**64) for k in range(12)]
_G1, _G2, _G3, _G4, _G5, _G6, _G7, _G8, _G9, _G10, _G11 = _G[1:]
_S30 = np.uint64(30)
_S27 = np.uint64(27)
_S31 = np.uint64(31)
_S16 = np.uint64(16)
_S32 = np.uint64(32)
_S48 = np.uint64(48)
_MASK16 = np.uint64(0xFFFF)
_MASK32 = np.uint64(0xFFFFFFFF)
_B8 = np.uint64(0x00FF00FF00FF00FF)
_B16 = np.uint64(0x0000FFFF0000FFFF)
_S8 = np.uint64(8)
_BSCALE = 1.0 / math.sqrt(4.0 * (256.0 ** 2 - 1.0) / 12.0)  # 1 / sd of a sum of 4 bytes
# The per-lane parameter block ``par`` (rows per block, in order): the layout of
# rinslib.terms.KERNEL_BLOCKS, written out here so that a change of the table fails at
# import until this module (and so numba's cache of it) follows.
_BLOCKS = (("gyro_matrix", 9), ("gyro_bias", 3), ("accel_matrix", 9), ("accel_bias", 3),
           ("arw", 1), ("vrw", 1), ("gyro_gm", 3), ("accel_gm", 3), ("gyro_gsens", 9))
if _BLOCKS != tuple((name, n) for name, n, _ in KERNEL_BLOCKS):
    raise ImportError("rinslib._kernel: the parameter rows differ from rinslib.terms."
                      "KERNEL_BLOCKS; update the kernel's injection for the new layout")
_P_GM, _P_GB, _P_AM, _P_AB, _P_ARW, _P_VRW, _P_GGM, _P_AGM, _P_GS = np.cumsum(
    [0] + [n for _, n in _BLOCKS[:-1]]).tolist()
N_PAR = _P_GS + 9
"""Rows of the per-lane parameter block of :func:`navigate_lanes`."""
# rows of the per-lane state block ST of navigate_lanes (its comment): 0-11 the navigation
# state, then par rows up to the Gauss-Markov block, 1/cos L, the Gauss-Markov rows, the
# second sample's bias increments and the Gauss-Markov states
_S_GM, _S_GB1, _S_AM, _S_AB1, _S_ARW, _S_VRW = (12 + r for r in (_P_GM, _P_GB, _P_AM, _P_AB,
                                                                 _P_ARW, _P_VRW))
_S_ICOS = 12 + _P_GGM
_S_GMP = _S_ICOS + 1
_S_GB2 = _S_GMP + 6
_S_AB2 = _S_GB2 + 3
_S_GMS = _S_AB2 + 3
_NST = _S_GMS + 6
LANES = 16
"""Largest number of runs (lanes) of one :func:`navigate_lanes` call (SIMD over runs)."""


@njit(inline="always", nogil=True, cache=True)
def _mix(z):
    z = (z ^ (z >> _S30)) * _M1
    z = (z ^ (z >> _S27)) * _M2
    return z ^ (z >> _S31)


@njit(inline="always", nogil=True, cache=True)
def _normal_pair(z0):
    """Two normal variates from the Weyl value ``z0 = key + word * golden``: the eight bytes
    of the mixed word, summed four by four (Irwin-Hall(4) of uniform bytes, by SWAR adds),
    standardised to mean 0 and variance 1 exactly."""
    z = _mix(z0)
    t = (z & _B8) + ((z >> _S8) & _B8)          # four 16-bit sums of two bytes
    t = (t & _B16) + ((t >> _S16) & _B16)       # two 32-bit sums of four bytes (0..1020)
    return ((float(t & _MASK32) - 510.0) * _BSCALE, (float(t >> _S32) - 510.0) * _BSCALE)


@njit(nogil=True, cache=True)
def splitmix_normals(key, start, n):
    """Standard normal variates of one noise stream, exactly as the kernel draws them.

    Variates ``2 w`` and ``2 w + 1`` come from word ``w``; sample k of a run uses variates
    ``6 k .. 6 k + 5`` (gyro x y z, accelerometer x y z).
    """
    out = np.empty(n)
    k = np.uint64(key)
    w0 = start // 2
    for i in range(0, n, 2):
        a, b = _normal_pair(k + np.uint64(w0 + i // 2) * _GOLDEN)
        out[i] = a
        if i + 1 < n:
            out[i + 1] = b
    return out


@njit(inline="always", nogil=True, cache=True)
def _gm_sensor(ST, l, par, prow, srow, brow1, brow2, bpar, w1, w2):
    """Two samples of one sensor's three Gauss-Markov states (rows ``srow..srow+2``):
    ``g1 = e g + q w1``, ``g2 = e g1 + q w2`` (``e, q`` in rows ``prow, prow+1``); the bias
    increments ``par[bpar + ax] + g`` of both samples go to rows ``brow1`` and ``brow2``."""
    e, q = ST[prow * LANES + l], ST[(prow + 1) * LANES + l]
    for ax in range(3):
        g1 = e * ST[(srow + ax) * LANES + l] + q * w1[ax]
        g2 = e * g1 + q * w2[ax]
        ST[(srow + ax) * LANES + l] = g2
        ST[(brow1 + ax) * LANES + l] = par[bpar + ax, l] + g1
        ST[(brow2 + ax) * LANES + l] = par[bpar + ax, l] + g2


@njit(inline="always", nogil=True, cache=True)
def _gm_update(ST, l, par, kz):
    """Advance the Gauss-Markov states of lane ``l`` by the two samples of one update and
    write the bias increments of both samples (rows ``_S_GB1``, ``_S_AB1``, ``_S_GB2``,
    ``_S_AB2``); a sensor without a Gauss-Markov term keeps its rows untouched."""
    g0, g1 = _normal_pair(kz)
    g2, a0 = _normal_pair(kz + _G1)
    a1, a2 = _normal_pair(kz + _G2)
    h0, h1 = _normal_pair(kz + _G3)
    h2, b0 = _normal_pair(kz + _G4)
    b1, b2 = _normal_pair(kz + _G5)
    if par[_P_GGM + 2, l] != 0.0:
        _gm_sensor(ST, l, par, _S_GMP, _S_GMS, _S_GB1, _S_GB2, _P_GB, (g0, g1, g2), (h0, h1, h2))
    if par[_P_AGM + 2, l] != 0.0:
        _gm_sensor(ST, l, par, _S_GMP + 3, _S_GMS + 3, _S_AB1, _S_AB2, _P_AB, (a0, a1, a2),
                   (b0, b1, b2))


@njit(inline="always", nogil=True, cache=True)
def _gs_update(ST, l, par, u1x, u1y, u1z, u2x, u2y, u2z):
    """The g-sensitive gyro bias ``G dv`` of both samples of an update (``G`` row-major in
    ``par`` rows ``_P_GS..``, ``dv`` the true increments) added to the bias increments (the
    constant ones, or this update's Gauss-Markov values) in rows ``_S_GB1`` and ``_S_GB2``."""
    gm = par[_P_GGM + 2, l] != 0.0
    for ax in range(3):
        g0, g1, g2 = par[_P_GS + 3 * ax, l], par[_P_GS + 3 * ax + 1, l], par[_P_GS + 3 * ax + 2, l]
        b1 = ST[(_S_GB1 + ax) * LANES + l] if gm else par[_P_GB + ax, l]
        b2 = ST[(_S_GB2 + ax) * LANES + l] if gm else par[_P_GB + ax, l]
        ST[(_S_GB1 + ax) * LANES + l] = b1 + (g0 * u1x + g1 * u1y + g2 * u1z)
        ST[(_S_GB2 + ax) * LANES + l] = b2 + (g0 * u2x + g1 * u2y + g2 * u2z)


@njit(nogil=True, cache=True, error_model="numpy")
def navigate_lanes(dth_tab, dv_tab, n_steps, dt, par, keys, gm_keys, lat0, lon0, h, q0, v0,
                   earth, dec, cbp_out, out):
    """The navigation of W runs at once (lanes), sharing the truth table reads.

    :func:`rinslib.strapdown.navigate` checks the arguments and calls it. Every lane performs
    exactly the same operations on its own data (same random numbers, same rounding), so a
    run's result does not depend on its lane or on the other runs of the batch.

    Units: ``dth_tab, dv_tab`` (rad), ``dt`` (s), ``lat0, lon0, h`` (rad; m), ``v0`` (m/s),
    ``earth`` (m; rad/s), ``out`` (m; m/s; rad).
    """
    a_e, e2, wie = earth[0], earth[1], earth[2]
    n_tab = dth_tab.shape[0]
    n_out = out.shape[1]
    steps_per_out = dec // 2
    T = 2.0 * dt
    hT = 0.5 * T
    c23 = 2.0 / 3.0
    W = keys.shape[0]
    if W > LANES:
        raise ValueError("too many lanes")
    # per-lane state and parameters in one flat array, row k of lane l at ST[k * LANES + l]
    # (a compile-time row stride lets LLVM prove the rows independent and vectorise):
    # 0-3 q_p^n, 4-5 v_E v_N, 6-7 L lambda, 8-9 sin L cos L, 10-11 1/(R_M+h) 1/(R_N+h),
    # 12.. the parameters ``par`` before the Gauss-Markov block (_S_GM .. _S_VRW), _S_ICOS
    # 1/cos L, _S_GMP the Gauss-Markov rows of ``par``, _S_GB2 and _S_AB2 the gyro and
    # accelerometer bias increments of the second sample of an update (copies of _S_GB1
    # and _S_AB1 without a Gauss-Markov term), _S_GMS the Gauss-Markov states (gyro x y z,
    # accelerometer x y z; increment units).
    ST = np.empty(_NST * LANES)
    gm_on = False
    gs_on = False
    for l in range(W):
        ST[0 * LANES + l] = q0[0]
        ST[1 * LANES + l] = q0[1]
        ST[2 * LANES + l] = q0[2]
        ST[3 * LANES + l] = q0[3]
        ST[4 * LANES + l] = v0[0]
        ST[5 * LANES + l] = v0[1]
        ST[6 * LANES + l] = lat0
        ST[7 * LANES + l] = lon0
        ST[8 * LANES + l] = math.sin(lat0)
        ST[9 * LANES + l] = math.cos(lat0)
        w0_ = 1.0 - e2 * math.sin(lat0) ** 2
        ST[10 * LANES + l] = 1.0 / (a_e / math.sqrt(w0_) * (1.0 - e2) / w0_ + h)
        ST[11 * LANES + l] = 1.0 / (a_e / math.sqrt(w0_) + h)
        ST[_S_ICOS * LANES + l] = 1.0 / math.cos(lat0)
        for r in range(_P_GGM):
            ST[(12 + r) * LANES + l] = par[r, l]
        for r in range(6):
            ST[(_S_GMP + r) * LANES + l] = par[_P_GGM + r, l]
        for r in range(3):
            ST[(_S_GB2 + r) * LANES + l] = par[_P_GB + r, l]
            ST[(_S_AB2 + r) * LANES + l] = par[_P_AB + r, l]
        if par[_P_GGM + 2, l] != 0.0 or par[_P_AGM + 2, l] != 0.0:
            gm_on = True
        for r in range(9):
            if par[_P_GS + r, l] != 0.0:
                gs_on = True
    if gm_on:  # stationary initial states
        for l in range(W):
            kz = gm_keys[l]
            w0, w1 = _normal_pair(kz)
            w2, w3 = _normal_pair(kz + _G1)
            w4, w5 = _normal_pair(kz + _G2)
            sg0, sa0 = par[_P_GGM + 2, l], par[_P_AGM + 2, l]
            ST[_S_GMS * LANES + l] = sg0 * w0
            ST[(_S_GMS + 1) * LANES + l] = sg0 * w1
            ST[(_S_GMS + 2) * LANES + l] = sg0 * w2
            ST[(_S_GMS + 3) * LANES + l] = sa0 * w3
            ST[(_S_GMS + 4) * LANES + l] = sa0 * w4
            ST[(_S_GMS + 5) * LANES + l] = sa0 * w5
    sl0 = math.sin(lat0)
    w0 = 1.0 - e2 * sl0 * sl0
    rm_true = a_e * (1.0 - e2) / w0 ** 1.5
    rn_true = a_e / math.sqrt(w0)
    idx = 0
    ctr = np.uint64(0)
    j = 0
    count = steps_per_out
    for step in range(n_steps):
        i2 = idx + 1
        if i2 == n_tab:
            i2 = 0
        t1x, t1y, t1z = dth_tab[idx, 0], dth_tab[idx, 1], dth_tab[idx, 2]
        u1x, u1y, u1z = dv_tab[idx, 0], dv_tab[idx, 1], dv_tab[idx, 2]
        t2x, t2y, t2z = dth_tab[i2, 0], dth_tab[i2, 1], dth_tab[i2, 2]
        u2x, u2y, u2z = dv_tab[i2, 0], dv_tab[i2, 1], dv_tab[i2, 2]
        idx = i2 + 1
        if idx == n_tab:
            idx = 0
        c0 = ctr
        ctr += np.uint64(6)  # six 64-bit words = twelve variates per update
        if gm_on:
            for l in range(W):
                _gm_update(ST, l, par, gm_keys[l] + (c0 + np.uint64(3)) * _GOLDEN)
        if gs_on:
            for l in range(W):
                _gs_update(ST, l, par, u1x, u1y, u1z, u2x, u2y, u2z)
        for l in range(W):
            kz = keys[l] + c0 * _GOLDEN
            n0, n1 = _normal_pair(kz)
            n2, n3 = _normal_pair(kz + _G1)
            n4, n5 = _normal_pair(kz + _G2)
            n6, n7 = _normal_pair(kz + _G3)
            n8, n9 = _normal_pair(kz + _G4)
            n10, n11 = _normal_pair(kz + _G5)
            sg = ST[_S_ARW * LANES + l]
            sa = ST[_S_VRW * LANES + l]
            a1x = (t1x + ST[_S_GM * LANES + l] * t1x + ST[(_S_GM + 1) * LANES + l] * t1y + ST[(_S_GM + 2) * LANES + l] * t1z + ST[_S_GB1 * LANES + l]
                   + sg * n0)
            a1y = (t1y + ST[(_S_GM + 3) * LANES + l] * t1x + ST[(_S_GM + 4) * LANES + l] * t1y + ST[(_S_GM + 5) * LANES + l] * t1z + ST[(_S_GB1 + 1) * LANES + l]
                   + sg * n1)
            a1z = (t1z + ST[(_S_GM + 6) * LANES + l] * t1x + ST[(_S_GM + 7) * LANES + l] * t1y + ST[(_S_GM + 8) * LANES + l] * t1z + ST[(_S_GB1 + 2) * LANES + l]
                   + sg * n2)
            v1x = (u1x + ST[_S_AM * LANES + l] * u1x + ST[(_S_AM + 1) * LANES + l] * u1y + ST[(_S_AM + 2) * LANES + l] * u1z + ST[_S_AB1 * LANES + l]
                   + sa * n3)
            v1y = (u1y + ST[(_S_AM + 3) * LANES + l] * u1x + ST[(_S_AM + 4) * LANES + l] * u1y + ST[(_S_AM + 5) * LANES + l] * u1z + ST[(_S_AB1 + 1) * LANES + l]
                   + sa * n4)
            v1z = (u1z + ST[(_S_AM + 6) * LANES + l] * u1x + ST[(_S_AM + 7) * LANES + l] * u1y + ST[(_S_AM + 8) * LANES + l] * u1z + ST[(_S_AB1 + 2) * LANES + l]
                   + sa * n5)
            a2x = (t2x + ST[_S_GM * LANES + l] * t2x + ST[(_S_GM + 1) * LANES + l] * t2y + ST[(_S_GM + 2) * LANES + l] * t2z + ST[_S_GB2 * LANES + l]
                   + sg * n6)
            a2y = (t2y + ST[(_S_GM + 3) * LANES + l] * t2x + ST[(_S_GM + 4) * LANES + l] * t2y + ST[(_S_GM + 5) * LANES + l] * t2z + ST[(_S_GB2 + 1) * LANES + l]
                   + sg * n7)
            a2z = (t2z + ST[(_S_GM + 6) * LANES + l] * t2x + ST[(_S_GM + 7) * LANES + l] * t2y + ST[(_S_GM + 8) * LANES + l] * t2z + ST[(_S_GB2 + 2) * LANES + l]
                   + sg * n8)
            v2x = (u2x + ST[_S_AM * LANES + l] * u2x + ST[(_S_AM + 1) * LANES + l] * u2y + ST[(_S_AM + 2) * LANES + l] * u2z + ST[_S_AB2 * LANES + l]
                   + sa * n9)
            v2y = (u2y + ST[(_S_AM + 3) * LANES + l] * u2x + ST[(_S_AM + 4) * LANES + l] * u2y + ST[(_S_AM + 5) * LANES + l] * u2z + ST[(_S_AB2 + 1) * LANES + l]
                   + sa * n10)
            v2z = (u2z + ST[(_S_AM + 6) * LANES + l] * u2x + ST[(_S_AM + 7) * LANES + l] * u2y + ST[(_S_AM + 8) * LANES + l] * u2z + ST[(_S_AB2 + 2) * LANES + l]
                   + sa * n11)
            # coning, rotation, sculling
            px = a1x + a2x + c23 * (a1y * a2z - a1z * a2y)
            py = a1y + a2y + c23 * (a1z * a2x - a1x * a2z)
            pz = a1z + a2z + c23 * (a1x * a2y - a1y * a2x)
            ax, ay, az = a1x + a2x, a1y + a2y, a1z + a2z
            vx, vy, vz = v1x + v2x, v1y + v2y, v1z + v2z
            dbx = vx + 0.5 * (ay * vz - az * vy) + c23 * (a1y * v2z - a1z * v2y + v1y * a2z - v1z * a2y)
            dby = vy + 0.5 * (az * vx - ax * vz) + c23 * (a1z * v2x - a1x * v2z + v1z * a2x - v1x * a2z)
            dbz = vz + 0.5 * (ax * vy - ay * vx) + c23 * (a1x * v2y - a1y * v2x + v1x * a2y - v1y * a2x)
            # Earth and transport rate
            vel_e = ST[4 * LANES + l]
            vel_n = ST[5 * LANES + l]
            s_l = ST[8 * LANES + l]
            c_l = ST[9 * LANES + l]
            i_m = ST[10 * LANES + l]  # 1 / (R_M + h)
            i_n = ST[11 * LANES + l]  # 1 / (R_N + h)
            i_c = ST[_S_ICOS * LANES + l]  # 1 / cos L (at the last output instant)
            wiey, wiez = wie * c_l, wie * s_l
            wenx = -vel_n * i_m
            weny = vel_e * i_n
            wenz = weny * s_l * i_c
            winx, winy, winz = wenx, wiey + weny, wiez + wenz
            # velocity
            Qw, Qx, Qy, Qz = ST[0 * LANES + l], ST[1 * LANES + l], ST[2 * LANES + l], ST[3 * LANES + l]
            ww, xx, yy, zz = Qw * Qw, Qx * Qx, Qy * Qy, Qz * Qz
            m00 = ww + xx - yy - zz
            m11 = ww - xx + yy - zz
            m01 = 2.0 * (Qx * Qy - Qw * Qz)
            m10 = 2.0 * (Qx * Qy + Qw * Qz)
            m02 = 2.0 * (Qx * Qz + Qw * Qy)
            m20 = 2.0 * (Qx * Qz - Qw * Qy)
            m12 = 2.0 * (Qy * Qz - Qw * Qx)
            m21 = 2.0 * (Qy * Qz + Qw * Qx)
            m22 = ww - xx - yy + zz
            dnx = m00 * dbx + m01 * dby + m02 * dbz
            dny = m10 * dbx + m11 * dby + m12 * dbz
            dnz = m20 * dbx + m21 * dby + m22 * dbz
            dnx2 = dnx - hT * (winy * dnz - winz * dny)
            dny2 = dny - hT * (winz * dnx - winx * dnz)
            cz = 2.0 * wiez + wenz
            ve_new = vel_e + dnx2 + cz * vel_n * T
            vn_new = vel_n + dny2 - cz * vel_e * T
            # position
            dlat = 0.5 * (vel_n + vn_new) * T * i_m
            ST[7 * LANES + l] += 0.5 * (vel_e + ve_new) * T * i_n * i_c
            ST[6 * LANES + l] += dlat
            ST[8 * LANES + l] = s_l + c_l * dlat
            ST[9 * LANES + l] = c_l - s_l * dlat
            ST[4 * LANES + l] = ve_new
            ST[5 * LANES + l] = vn_new
            # attitude q = q(-w_in T) * q * q(phi), rotation-vector quaternions by series
            n2 = px * px + py * py + pz * pz
            bw = 1.0 - n2 * (0.125 - n2 * (1.0 / 384.0 - n2 * (1.0 / 46080.0)))
            bs = 0.5 - n2 * (1.0 / 48.0 - n2 * (1.0 / 3840.0 - n2 * (1.0 / 645120.0)))
            bx, by, bz = bs * px, bs * py, bs * pz
            rw = Qw * bw - Qx * bx - Qy * by - Qz * bz
            rx = Qw * bx + Qx * bw + Qy * bz - Qz * by
            ry = Qw * by - Qx * bz + Qy * bw + Qz * bx
            rz = Qw * bz + Qx * by - Qy * bx + Qz * bw
            ex, ey, ez = -winx * T, -winy * T, -winz * T
            e2n = ex * ex + ey * ey + ez * ez
            nw = 1.0 - e2n * 0.125
            ns = 0.5 - e2n * (1.0 / 48.0)
            nx, ny, nz = ns * ex, ns * ey, ns * ez
            Qw = nw * rw - nx * rx - ny * ry - nz * rz
            Qx = nw * rx + nx * rw + ny * rz - nz * ry
            Qy = nw * ry - nx * rz + ny * rw + nz * rx
            Qz = nw * rz + nx * ry - ny * rx + nz * rw
            # renormalise: 1/sqrt(n) = (3 - n)/2 + O((n - 1)^2), |n - 1| < 1e-15 here
            qn = 1.5 - 0.5 * (Qw * Qw + Qx * Qx + Qy * Qy + Qz * Qz)
            ST[0 * LANES + l] = Qw * qn
            ST[1 * LANES + l] = Qx * qn
            ST[2 * LANES + l] = Qy * qn
            ST[3 * LANES + l] = Qz * qn
        count -= 1
        if count == 0:
            count = steps_per_out
            if j < n_out:
                for l in range(W):
                    s_l, c_l = math.sin(ST[6 * LANES + l]), math.cos(ST[6 * LANES + l])
                    ST[8 * LANES + l] = s_l
                    ST[9 * LANES + l] = c_l
                    w_ = 1.0 - e2 * s_l * s_l
                    rn_ = a_e / math.sqrt(w_)
                    ST[10 * LANES + l] = 1.0 / (rn_ * (1.0 - e2) / w_ + h)
                    ST[11 * LANES + l] = 1.0 / (rn_ + h)
                    ST[_S_ICOS * LANES + l] = 1.0 / c_l
                    out[l, j, 0] = (ST[6 * LANES + l] - lat0) * (rm_true + h)
                    out[l, j, 1] = (ST[7 * LANES + l] - lon0) * (rn_true + h) * math.cos(lat0)
                    out[l, j, 2] = ST[4 * LANES + l]
                    out[l, j, 3] = ST[5 * LANES + l]
                    Qw, Qx, Qy, Qz = ST[0 * LANES + l], ST[1 * LANES + l], ST[2 * LANES + l], ST[3 * LANES + l]
                    ww, xx, yy, zz = Qw * Qw, Qx * Qx, Qy * Qy, Qz * Qz
                    cpn = np.empty((3, 3))
                    cpn[0, 0] = ww + xx - yy - zz
                    cpn[1, 1] = ww - xx + yy - zz
                    cpn[2, 2] = ww - xx - yy + zz
                    cpn[0, 1] = 2.0 * (Qx * Qy - Qw * Qz)
                    cpn[1, 0] = 2.0 * (Qx * Qy + Qw * Qz)
                    cpn[0, 2] = 2.0 * (Qx * Qz + Qw * Qy)
                    cpn[2, 0] = 2.0 * (Qx * Qz - Qw * Qy)
                    cpn[1, 2] = 2.0 * (Qy * Qz - Qw * Qx)
                    cpn[2, 1] = 2.0 * (Qy * Qz + Qw * Qx)
                    cbn = cpn @ cbp_out[j]
                    out[l, j, 4] = math.atan2(-cbn[2, 0], cbn[2, 2])
                    out[l, j, 5] = math.asin(min(1.0, max(-1.0, cbn[2, 1])))
                    out[l, j, 6] = math.atan2(-cbn[0, 1], cbn[1, 1])
                j += 1
    return 2 * n_steps


@njit(nogil=True, cache=True)
def measured_lane(dth_tab, dv_tab, n, par, key, gm_key, dth_out, dv_out):
    """The erroneous IMU increments of one run, exactly as :func:`navigate_lanes` forms them.

    Sample j reads row ``j mod n_tab`` of the tables and the variates and Gauss-Markov
    innovations of sample j of the run's two streams (module docstring), with the same
    floating-point operations in the same order as the kernel (bitwise the same values).

    Units: ``dth_tab, dv_tab`` (rad), ``dth_out, dv_out`` (rad).
    """
    n_tab = dth_tab.shape[0]
    k = np.uint64(key)
    kg = np.uint64(gm_key)
    sg, sa = par[_P_ARW], par[_P_VRW]
    gm = np.zeros(6)
    on_g, on_a = par[_P_GGM + 2] != 0.0, par[_P_AGM + 2] != 0.0
    on_s = False
    for r9 in range(9):
        if par[_P_GS + r9] != 0.0:
            on_s = True
    w = np.empty(6)
    w[0], w[1] = _normal_pair(kg)
    w[2], w[3] = _normal_pair(kg + _G1)
    w[4], w[5] = _normal_pair(kg + _G2)
    for ax in range(3):
        gm[ax] = par[_P_GGM + 2] * w[ax]
        gm[3 + ax] = par[_P_AGM + 2] * w[3 + ax]
    bias = np.empty(6)
    nz = np.empty(6)
    for j in range(n):
        r = j % n_tab
        c = np.uint64(3 * j)
        nz[0], nz[1] = _normal_pair(k + c * _GOLDEN)
        nz[2], nz[3] = _normal_pair(k + (c + np.uint64(1)) * _GOLDEN)
        nz[4], nz[5] = _normal_pair(k + (c + np.uint64(2)) * _GOLDEN)
        for ax in range(3):
            bias[ax] = par[_P_GB + ax]
            bias[3 + ax] = par[_P_AB + ax]
        if on_g or on_a:
            cg = c + np.uint64(3)
            w[0], w[1] = _normal_pair(kg + cg * _GOLDEN)
            w[2], w[3] = _normal_pair(kg + (cg + np.uint64(1)) * _GOLDEN)
            w[4], w[5] = _normal_pair(kg + (cg + np.uint64(2)) * _GOLDEN)
            for ax in range(3):
                if on_g:
                    gm[ax] = par[_P_GGM] * gm[ax] + par[_P_GGM + 1] * w[ax]
                    bias[ax] = par[_P_GB + ax] + gm[ax]
                if on_a:
                    gm[3 + ax] = par[_P_AGM] * gm[3 + ax] + par[_P_AGM + 1] * w[3 + ax]
                    bias[3 + ax] = par[_P_AB + ax] + gm[3 + ax]
        tx, ty, tz = dth_tab[r, 0], dth_tab[r, 1], dth_tab[r, 2]
        ux, uy, uz = dv_tab[r, 0], dv_tab[r, 1], dv_tab[r, 2]
        if on_s:
            for ax in range(3):
                bias[ax] = bias[ax] + (par[_P_GS + 3 * ax] * ux + par[_P_GS + 3 * ax + 1] * uy
                                       + par[_P_GS + 3 * ax + 2] * uz)
        for ax in range(3):
            dth_out[j, ax] = (dth_tab[r, ax] + par[_P_GM + 3 * ax] * tx
                              + par[_P_GM + 3 * ax + 1] * ty + par[_P_GM + 3 * ax + 2] * tz
                              + bias[ax] + sg * nz[ax])
            dv_out[j, ax] = (dv_tab[r, ax] + par[_P_AM + 3 * ax] * ux
                             + par[_P_AM + 3 * ax + 1] * uy + par[_P_AM + 3 * ax + 2] * uz
                             + bias[3 + ax] + sa * nz[3 + ax])
    return n
