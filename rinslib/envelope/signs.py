"""Best and worst sign patterns of the constant sensor errors (case a of the Monte Carlo).

The linear model is linear in the 24 constant error values (:data:`rinslib.errormodel.
PARAMS`): with the unit responses ``Y_k(t)`` (indicator per SI unit of parameter ``k``) and
the values ``p_k``, the noise-free indicator of case a is ``x(t) = sum_k s_k a_k(t)`` with
``a_k = Y_k p_k`` and the signs ``s_k = +-1`` of the pattern. The noise adds the variance
``v(t)`` of :func:`rinslib.errormodel.noise_indicator_var`, whatever the signs, and the
case-a indicator of the linear model (the ``a_max_rms`` of :func:`rinslib.studies.sweep`, the
``max_rms`` of :func:`rinslib.errormodel.table6_expected` and the CLI's ``rms_max``) is::

    J(s) = max_t sqrt(x_s(t)^2 + v(t))                     (per indicator)

Worst pattern (exact). ``sqrt(. + v)`` is increasing in ``|x|`` and
``max_s |sum_k s_k a_k(t)| = sum_k |a_k(t)|`` at every instant, so
``max_s J(s) = max_t sqrt((sum_k |a_k(t)|)^2 + v(t))``; the maximising pattern is
``s_k = sign a_k(t*)`` at the maximising time ``t*`` (terms whose sign is held, see
``terms``, enter as ``|fixed(t)|``).

Best pattern (bounded). ``min_s J(s)`` is a min-max over ``2^n`` patterns. Per indicator the
``m`` varied terms with the largest ``max_t |a_k|`` are enumerated exactly
(``2^(m-1)`` patterns when every nonzero term is varied: ``s`` and ``-s`` give the same
``|x|``); the others contribute at most ``R(t) = sum_rest |a_k(t)|``. Then

* lower bound: every pattern has ``J(s) >= max_t sqrt(max(|c(t)| - R(t), 0)^2 + v(t))``
  with ``c`` the enumerated part, and ``best_lower`` is the minimum of that over the
  enumerated patterns (taken on every ``coarse``-th output time, a subset, so it stays a
  lower bound);
* achieved value: for the ``candidates`` enumerated patterns with the lowest bound, the
  remaining signs are chosen greedily (largest term first, the sign that lowers the
  running maximum on the coarse times), and the pattern is evaluated exactly on every
  output time; ``best`` is the lowest of these and ``best_signs`` its pattern.

So ``best_lower <= min_s J(s) <= best`` and ``best - best_lower`` is the error bound of
``best`` (reported, not assumed small). With every varied term enumerated and
``coarse = 1`` the bound is zero and ``best`` is the exact minimum.

:func:`pattern_share` estimates the share of sign patterns in which one scheme's indicator is
below another's (uniformly sampled patterns, seeded).

Discrete choices (the maximising time, the order of the terms, the candidates, the greedy
signs, the best candidate, "below") go through :mod:`rinslib.ties`: values within the tie
tolerance are equal and the lowest index wins (a tie keeps the sign +1 and is not
"below"); a term smaller than the tie tolerance of the sum at ``t*`` keeps the sign +1.
Rounding differences between machines then cannot change a pattern.
"""
from __future__ import annotations

import math

import numpy as np

from .. import ties
from ..errormodel import noise_indicator_var
from ..terms import PARAMS

__all__ = ["BEST_TERMS", "COARSE", "CANDIDATES", "vary_mask", "extremes", "sign_extremes",
           "pattern_share"]

BEST_TERMS = 10
"""Terms enumerated exactly per indicator for the best pattern (``2^(m-1)`` patterns)."""
COARSE = 4
"""Every ``COARSE``-th output time is used for the enumeration and the lower bound."""
CANDIDATES = 4
"""Enumerated patterns completed greedily and evaluated exactly on every output time."""
_MAX_TERMS = 16


def vary_mask(terms=None) -> np.ndarray:
    """The terms whose sign is varied, as a mask over :data:`rinslib.errormodel.PARAMS`.

    Parameters
    ----------
    terms : sequence of str or int, or None
        Parameter names of :data:`rinslib.errormodel.PARAMS` or indices 0..23; ``None``:
        all 24 constant terms.

    Returns
    -------
    numpy.ndarray
        (24,) bool.

    Raises
    ------
    ValueError
        For an unknown name, an index out of range or a repeated term.
    """
    mask = np.zeros(len(PARAMS), bool)
    if terms is None:
        mask[:] = True
        return mask
    if isinstance(terms, (str, int, np.integer)):
        terms = [terms]
    for t in terms:
        if isinstance(t, str):
            if t not in PARAMS:
                raise ValueError(f"unknown sensor-error term {t!r}; known: {', '.join(PARAMS)}")
            k = PARAMS.index(t)
        elif isinstance(t, (int, np.integer)) and not isinstance(t, bool) and 0 <= t < len(PARAMS):
            k = int(t)
        else:
            raise ValueError(f"a term must be a name of PARAMS or an index 0..23, got {t!r}")
        if mask[k]:
            raise ValueError(f"term {PARAMS[k]} given twice")
        mask[k] = True
    return mask


def _patterns(m: int, symmetric: bool) -> np.ndarray:
    """All sign patterns of ``m`` terms (the first sign fixed to +1 when symmetric)."""
    free = m - 1 if symmetric and m > 0 else m
    idx = np.arange(2 ** free)[:, None]
    bits = (idx >> np.arange(free)[None, :]) & 1
    s = 1.0 - 2.0 * bits
    if symmetric and m > 0:
        s = np.hstack([np.ones((len(s), 1)), s])
    return s


def _check_inputs(Y, pvecs, noise_var):
    Y = np.asarray(Y, dtype=float)
    if Y.ndim != 3 or Y.shape[1] != 7 or Y.shape[2] != len(PARAMS):
        raise ValueError(f"unit responses must be (T, 7, 24), got {Y.shape}")
    P = np.asarray(pvecs, dtype=float)
    single = P.ndim == 1
    P = np.atleast_2d(P)
    if P.shape[1] != len(PARAMS) or not np.all(np.isfinite(P)):
        raise ValueError("parameter vectors must be finite, 24 values each")
    if noise_var is None:
        V = np.zeros((Y.shape[0], 7))
    else:
        V = np.asarray(noise_var, dtype=float)
        if V.shape != (Y.shape[0], 7) or np.any(V < 0) or not np.all(np.isfinite(V)):
            raise ValueError("noise_var must be (T, 7), finite and >= 0")
    return Y, P, V, single


def extremes(Y, pvecs, noise_var=None, vary=None, best_terms: int = BEST_TERMS,
             coarse: int = COARSE, candidates: int = CANDIDATES, best: bool = True,
             noise_var_stack=None) -> dict:
    """Default, worst and best sign pattern of case a from unit responses (array level).

    The method (exact worst, bounded best) is given in the module docstring.

    Parameters
    ----------
    Y : array_like
        (T, 7, 24) unit responses (m, m/s, rad per SI unit of each parameter).
    pvecs : array_like
        (24,) or (Q, 24) constant error values, SI, with their default signs (several
        presets at once).
    noise_var : array_like, optional
        (T, 7) variance of the indicators from the white noise (m^2, m^2/s^2, rad^2);
        default none.
    vary : array_like of bool, optional
        (24,) the terms whose sign is varied (:func:`vary_mask`); default all.
    best_terms : int
        Terms enumerated exactly per indicator (1..16).
    coarse : int
        Output-time stride of the enumeration and lower bound (>= 1).
    candidates : int
        Enumerated patterns completed and evaluated exactly (>= 1).
    best : bool
        ``False`` skips the best pattern (its keys are then absent).
    noise_var_stack : array_like, optional
        (Q, T, 7): a noise variance per parameter vector instead of ``noise_var``.

    Returns
    -------
    dict
        Arrays (Q, 7) (or (7,) for one parameter vector), SI: ``default`` (the given signs),
        ``worst`` (exact), ``best`` (achieved by ``best_signs``) and ``best_lower`` (a lower
        bound of the true best); ``worst_signs`` and ``best_signs`` (Q, 7, 24) of +-1 (the
        sign applied to each given value, per indicator; +1 for terms not varied).

    Raises
    ------
    ValueError
        For arrays of the wrong shape, non-finite values or bad settings.
    """
    Y, P, V, single = _check_inputs(Y, pvecs, noise_var)
    Vs = [V] * len(P) if noise_var_stack is None else [
        _check_inputs(Y, P, v)[2] for v in np.asarray(noise_var_stack, dtype=float)]
    if len(Vs) != len(P):
        raise ValueError("noise_var_stack must hold one (T, 7) variance per parameter vector")
    for name, val, lo, hi in (("best_terms", best_terms, 1, _MAX_TERMS), ("coarse", coarse, 1, None),
                              ("candidates", candidates, 1, None)):
        if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or val < lo or \
                (hi is not None and val > hi):
            raise ValueError(f"{name} must be an integer in [{lo}, {hi or 'inf'}], got {val!r}")
    vary = np.ones(len(PARAMS), bool) if vary is None else np.asarray(vary, bool)
    if vary.shape != (len(PARAMS),):
        raise ValueError("vary must be 24 booleans")
    out = {k: [] for k in ("default", "worst", "worst_signs")}
    if best:
        out.update(best=[], best_lower=[], best_signs=[])
    absY = np.abs(Y)
    for p, V in zip(P, Vs):
        v = vary & (p != 0)
        if v.all():  # the usual case: no copies of Y
            fixed, mean, A = np.zeros((Y.shape[0], 7)), Y @ p, absY @ np.abs(p)
        else:
            fixed = Y[:, :, ~v] @ p[~v]                                 # (T, 7)
            mean = fixed + Y[:, :, v] @ p[v]
            A = np.abs(fixed) + absY[:, :, v] @ np.abs(p[v])
        out["default"].append(np.sqrt(mean ** 2 + V).max(axis=0))
        J = A ** 2 + V
        tstar = ties.argmax(J, axis=0)                      # the earliest of tied maxima
        out["worst"].append(np.sqrt(J.max(axis=0)))
        W_at = Y[tstar, np.arange(7), :] * p                            # (7, 24) at t*
        f_at = fixed[tstar, np.arange(7)]
        # a term below the tie tolerance of the sum at t* is rounding: its sign is +1
        small = ties.TIE_RTOL * (np.abs(W_at).sum(axis=1) + np.abs(f_at))[:, None]
        sg = np.where(f_at < -small[:, 0], -1.0, 1.0)[:, None] * np.where(W_at < -small, -1.0,
                                                                          1.0)
        out["worst_signs"].append(np.where(v[None, :], sg, 1.0))
        if best:
            b, lo, sgn = _best(Y, p, V, v, fixed, best_terms, coarse, candidates)
            out["best"].append(b)
            out["best_lower"].append(lo)
            out["best_signs"].append(sgn)
    res = {k: np.array(x) for k, x in out.items()}
    return {k: x[0] for k, x in res.items()} if single else res


def _best(Y, p, V, v, fixed, m_max, q, n_cand):
    """Best pattern per indicator: (value (7,), lower bound (7,), signs (7, 24)); the
    enumeration, the greedy completion and the exact evaluation vectorised over the seven
    indicators."""
    idx_v = np.flatnonzero(v)
    n = len(idx_v)
    signs = np.ones((7, len(PARAMS)))
    if n == 0:
        val = np.sqrt((fixed ** 2 + V).max(axis=0))
        return val, val.copy(), signs
    allv = n == len(PARAMS)
    Wc = np.ascontiguousarray(((Y[::q] * p) if allv else (Y[::q][:, :, idx_v] * p[idx_v]))
                              .transpose(1, 2, 0))                      # (7, n, Tc)
    Vc = V[::q].T[:, None, :]                                           # (7, 1, Tc)
    fc = fixed[::q].T[:, None, :] if np.any(fixed) else 0.0
    order = ties.order(np.abs(Wc).max(axis=2), descending=True, axis=1)  # (7, n)
    m = min(m_max, n)
    top, rest = order[:, :m], order[:, m:]
    S = _patterns(m, symmetric=not np.any(fixed))                       # (NP, m)
    A_top = np.take_along_axis(Wc, top[:, :, None], axis=1)             # (7, m, Tc)
    A_rest = np.take_along_axis(Wc, rest[:, :, None], axis=1)           # (7, n - m, Tc)
    R = np.abs(A_rest).sum(axis=1)[:, None, :]
    C = S[None] @ A_top                                                 # (7, NP, Tc)
    C += fc
    np.abs(C, out=C)                                 # in place: max(|c| - R, 0)^2 + v
    C -= R
    np.maximum(C, 0.0, out=C)
    C *= C
    C += Vc
    low = C.max(axis=2)                                                 # (7, NP)
    lower = np.sqrt(low.min(axis=1))
    cand = ties.order(low, axis=1)[:, :n_cand]                          # (7, c)
    cur = S[cand] @ A_top + fc                                          # (7, c, Tc)
    sk = np.ones((7, cand.shape[1], n - m))
    for j in range(n - m):  # greedy completion, largest remaining term first
        a = A_rest[:, j:j + 1, :]                                       # (7, 1, Tc)
        j_minus, j_plus = ((cur - a) ** 2 + Vc).max(axis=2), ((cur + a) ** 2 + Vc).max(axis=2)
        minus = (j_minus < j_plus) & ~ties.tied(j_minus, j_plus)          # a tie keeps +1
        sk[:, :, j][minus] = -1.0
        cur += sk[:, :, j:j + 1] * a
    full = np.zeros((7, cand.shape[1], n))                              # signs, varied terms
    np.put_along_axis(full, np.broadcast_to(top[:, None, :], (7, cand.shape[1], m)),
                      S[cand], axis=2)
    np.put_along_axis(full, np.broadcast_to(rest[:, None, :], sk.shape), sk, axis=2)
    # exact evaluation on every output time: x (7, T, c)
    x = np.einsum("tik,ick->itc", Y if allv else Y[:, :, idx_v], full * p[idx_v],
                  optimize=True) + fixed.T[:, :, None]
    J = np.sqrt((x ** 2 + V.T[:, :, None]).max(axis=1))                # (7, c)
    j = ties.argmin(J, axis=1)
    best = J[np.arange(7), j]
    signs[:, idx_v] = full[np.arange(7), j]
    return best, np.minimum(lower, best), signs


def _noise(resp, arw, vrw):
    for name, val in (("arw", arw), ("vrw", vrw)):
        if isinstance(val, bool) or not isinstance(val, (int, float, np.integer, np.floating)) \
                or not math.isfinite(val) or val < 0:
            raise ValueError(f"{name} must be a finite number >= 0, got {val!r}")
    if arw == 0 and vrw == 0:
        return None
    return noise_indicator_var(resp.model, resp.times, float(arw), float(vrw))


def sign_extremes(resp, pvec, arw: float = 0.0, vrw: float = 0.0, terms=None, *,
                  noise_var=None, best_terms: int = BEST_TERMS, coarse: int = COARSE,
                  candidates: int = CANDIDATES) -> dict:
    """The 24 h case-a indicators of the worst and the best sign pattern of the errors.

    Per indicator, over all sign patterns of the varied constant terms:
    ``worst = max_s max_t sqrt(x_s(t)^2 + v(t)) = max_t sqrt((sum_k |Y_k p_k|)^2 + v(t))``
    (exact) and ``best`` = the lowest value found for ``min_s max_t sqrt(x_s^2 + v)`` by
    exact enumeration of the ``best_terms`` largest terms, the rest bounded (module
    docstring), with the lower bound ``best_lower``: the true best lies in
    ``[best_lower, best]``. ``x_s = sum_k s_k Y_k p_k`` and ``v`` is the variance of the
    white noise, as in the case-a statistic (:func:`rinslib.errormodel.statistics`, mean
    ``Y p`` and noise variance; the indicator is the maximum over the run of its RMS, the
    ``max_rms`` of :func:`rinslib.errormodel.table6_expected`). The worst and the best
    pattern are chosen per indicator (they differ between indicators).

    Parameters
    ----------
    resp : rinslib.errormodel.Responses
        Unit responses of one scheme (24 parameter columns), ``Y`` (T, 7, 24).
    pvec : array_like
        (24,) the constant error values, SI (:func:`rinslib.errormodel.parameter_vector`);
        their magnitudes matter for the varied terms, their signs for the others.
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)); 0 gives the noise-free indicators.
    terms : sequence of str or int, optional
        The terms whose sign is varied (:func:`vary_mask`); default all 24.
    noise_var : array_like, optional
        (T, 7) noise variance already computed for ``resp.times`` (then ``arw`` and
        ``vrw`` are not used).
    best_terms, coarse, candidates : int
        Settings of the best-pattern search (:data:`BEST_TERMS`, :data:`COARSE`,
        :data:`CANDIDATES`).

    Returns
    -------
    dict
        ``worst``, ``best``, ``best_lower``, ``default`` (the given signs): (7,) SI
        (m, m, m/s, m/s, rad, rad, rad; :data:`rinslib.units.INDICATORS`);
        ``worst_signs``, ``best_signs``: (7, 24) signs applied to ``pvec`` per indicator.

    Raises
    ------
    ValueError
        For bad noise densities, terms or arrays.
    """
    Y = resp.Y
    vn = noise_var if noise_var is not None else _noise(resp, arw, vrw)
    return extremes(Y, pvec, vn, vary_mask(terms), best_terms, coarse, candidates)


def pattern_share(resp_a, resp_b, pvec, arw: float = 0.0, vrw: float = 0.0, terms=None,
                  samples: int = 1024, seed: int = 0, chunk: int = 128) -> dict:
    """The share of sign patterns in which scheme A's case-a indicator is below scheme B's.

    The same pattern ``s`` (the same IMU) is applied to both schemes; patterns are drawn
    uniformly from ``{-1, +1}^n`` over the varied terms (``numpy.random.default_rng(seed)``),
    so the share is an unbiased estimate of the fraction of all ``2^n`` patterns, with
    standard error ``sqrt(share (1 - share) / samples)``. Indicator: ``max_t sqrt(x_s^2 +
    v)`` as in :func:`sign_extremes`.

    Parameters
    ----------
    resp_a, resp_b : rinslib.errormodel.Responses
        Unit responses of the two schemes (any output grids).
    pvec : array_like
        (24,) constant error values, SI.
    arw, vrw : float
        Noise densities (rad/sqrt(s), m/s/sqrt(s)).
    terms : sequence of str or int, optional
        Varied terms (:func:`vary_mask`); default all.
    samples : int
        Number of sampled patterns (>= 1).
    seed : int
        Seed (>= 0).
    chunk : int
        Patterns per batch (memory: T x chunk per indicator).

    Returns
    -------
    dict
        ``share`` (7,) fraction in [0, 1] with ``A < B``, ``stderr`` (7,), ``samples``.

    Raises
    ------
    ValueError
        For bad settings.
    """
    for name, val in (("samples", samples), ("chunk", chunk)):
        if isinstance(val, bool) or not isinstance(val, (int, np.integer)) or val < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {val!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be an integer >= 0, got {seed!r}")
    p = np.asarray(pvec, dtype=float)
    v = vary_mask(terms)
    rng = np.random.default_rng(seed)
    S = np.where(v[None, :], rng.choice([-1.0, 1.0], size=(samples, len(PARAMS))), 1.0)
    vals = []
    for resp in (resp_a, resp_b):
        vn = _noise(resp, arw, vrw)
        vn = np.zeros((len(resp.times), 7)) if vn is None else vn
        W = resp.Y * p                                                   # (T, 7, 24)
        J = np.empty((samples, 7))
        for c in range(0, samples, chunk):
            x = np.einsum("tik,sk->sti", W, S[c:c + chunk], optimize=True)
            J[c:c + chunk] = (x ** 2 + vn[None]).max(axis=1)
        vals.append(J)
    below = ((vals[0] < vals[1]) & ~ties.tied(vals[0], vals[1])).mean(axis=0)  # ties: not below
    return {"share": below, "stderr": np.sqrt(below * (1 - below) / samples),
            "samples": int(samples)}
