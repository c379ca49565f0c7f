"""The compiled recursion of :class:`rinslib.experiment.sampling.Sampler` (private).

One loop per run over the output grid (the recursion of :mod:`rinslib.experiment.sampling`);
the per-step white-noise and Gauss-Markov innovations come from the counter-based generator
of the navigation kernel (:func:`rinslib.strapdown.splitmix_normals`), keyed per run:
variates ``13 (k - 1) .. 13 (k - 1) + 12`` of run key ``key`` are step k's seven white-noise
and six Gauss-Markov innovations, so a run's path does not depend on the runs beside it, the
blocking or the thread. Those variates are discrete and bounded (3.45 sigma); the paths are
sums of thousands of them (central limit theorem: only the exact second moments matter, as
in the navigation kernel). The draws made once per run (turn-on errors, Gauss-Markov start,
alignment noise) are normal variates of numpy's generator, made by the caller.
"""
from __future__ import annotations

import numpy as np
from numba import njit

from ..strapdown import splitmix_normals

__all__ = ["run_steps", "CHUNK_STEPS"]

CHUNK_STEPS = 512
"""Steps whose innovations are generated at once per run."""


@njit(nogil=True, cache=True)
def run_steps(keys, AT, LT, BT, D, YoT, ga, gb, s0, g0, bias, do, noisy, gm, mx, paths):
    """The recursion for every run; writes the running maxima and, if asked, the paths."""
    n = keys.shape[0]
    T = D.shape[0]
    q = do.shape[1]
    keep = paths.shape[0] > 0
    s = np.empty(7)
    sn = np.empty(7)
    g = np.empty(6)
    f = np.empty(6)
    for r in range(n):
        for i in range(7):
            s[i] = s0[r, i]
        for j in range(6):
            g[j] = g0[r, j]
        for i in range(7):
            y = D[0, i] + s[i]
            for c in range(q):
                y += do[r, c] * YoT[0, c, i]
            mx[r, i] = abs(y)
            if keep:
                paths[r, 0, i] = y
        xi = np.empty(0)
        for k in range(1, T):
            o = (k - 1) % CHUNK_STEPS
            if o == 0:
                m = min(CHUNK_STEPS, T - k)
                xi = splitmix_normals(keys[r], 13 * (k - 1), 13 * m)
            base = 13 * o
            for j in range(6):
                if gm:
                    gnew = ga[j] * g[j] + gb[j] * xi[base + 7 + j]
                    f[j] = bias[r, j] + 0.5 * (g[j] + gnew)
                    g[j] = gnew
                else:
                    f[j] = bias[r, j]
            for i in range(7):
                acc = 0.0
                for j in range(7):
                    acc += s[j] * AT[j, i]
                for j in range(6):
                    acc += f[j] * BT[k - 1, j, i]
                if noisy:
                    for j in range(7):
                        acc += xi[base + j] * LT[j, i]
                sn[i] = acc
            for i in range(7):
                s[i] = sn[i]
                y = D[k, i] + s[i]
                for c in range(q):
                    y += do[r, c] * YoT[k, c, i]
                a = abs(y)
                if a > mx[r, i]:
                    mx[r, i] = a
                if keep:
                    paths[r, k, i] = y
