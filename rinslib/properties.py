"""Properties of a scheme computed from its physical gimbal motion.

* :func:`compensation_period` - the smallest block length N (dividing the number of
  positions) such that every aligned block of N positions cancels, over its stops and over
  its moves separately, the constant gyro drift (``sum C_stop = 0``, ``sum int C dtheta = 0``)
  and the scale-factor and installation terms (``sum int C_ij omega_l dt = 0`` for all
  i, j, l). ``None`` if even the whole cycle does not cancel.
* :func:`dwell_balance_period` - the same for the dwell orientations alone
  (``sum over the block's stops of C_p^b = 0``).
* :func:`cyclic_compensation_period` - the smallest compensation period when the repeated
  cycle of a closed scheme may be cut anywhere (blocks aligned after some position).
* :func:`odd_symmetries` - the odd-symmetric relations of the cumulative-angle profiles
  (definition in its docstring), and :func:`odd_symmetry_count`.
* :func:`scale_factor_residual` - the attitude residual of a unit scale-factor error on all
  three gyros after each position (Earth rate ignored), the check of the conventions
  chapter (``book/conventions.md``, "Frames, letters and readings").

Start and axis assignment. The periods and the scale-factor residual follow the scheme's
cycle from its ``start`` (:meth:`rinslib.schemes.Scheme.gimbal_path`: blocks aligned from
the start, so the compensation period of ``scheme.with_start(K)`` is the period of the
catalogued cycle cut after position K-1), and its ``inner_axis``
(``C_p^b,x = T C_p^b,y T^T``). Invariant: every period under the axis assignment (a block
sum vanishes iff its conjugate does), the cyclic compensation period and closure under the
start, and the listed cumulative angles and odd symmetries (properties of the catalogued
listing) under both; the scale-factor residual of the x assignment is ``T`` times the y
one.

Tolerances are absolute, 1e-9 in the matrices (entries are O(1) to O(pi)).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .quadrature import move_integrals
from .schemes import AXES, Scheme

__all__ = ["compensation_period", "cyclic_compensation_period", "dwell_balance_period", "odd_symmetries", "ODD_SYMMETRY_KINDS",
           "odd_symmetry_count", "scale_factor_residual", "scheme_properties", "OddSymmetry"]

_TOL = 1e-9


def _block_sums(x: np.ndarray, n: int) -> np.ndarray:
    return x.reshape((x.shape[0] // n, n) + x.shape[1:]).sum(axis=1)


def _smallest_period(scheme: Scheme, terms, cut: int = 0) -> int | None:
    length = scheme.positions
    if not isinstance(cut, (int, np.integer)) or not 0 <= cut < length:
        raise ValueError(f"cut must be an integer position 0..{length - 1}, got {cut!r}")
    if cut and not scheme.closed():
        raise ValueError(f"a cut of the cycle needs a closed scheme; {scheme.name!r} is not closed")
    terms = [np.roll(t, -cut, axis=0) for t in terms]
    for n in range(1, length + 1):
        if length % n:
            continue
        if all(np.abs(_block_sums(t, n)).max() < _TOL for t in terms):
            return n
    return None


def _terms(scheme: Scheme, stops_only: bool):
    path = scheme.gimbal_path()
    if stops_only:
        return [path.stop_dcm()]
    J, K = move_integrals(path)  # in the path's axis assignment
    return [path.stop_dcm(), J, K]


def dwell_balance_period(scheme: Scheme, cut: int = 0) -> int | None:
    """The dwell balance period: the smallest block length whose stops cancel in attitude.

    The smallest n dividing the number of positions N such that every aligned block of n
    positions has ``sum over its stops of C_p^b = 0`` (to 1e-9, absolute).
    """
    return _smallest_period(scheme, _terms(scheme, True), cut)


def compensation_period(scheme: Scheme, cut: int = 0) -> int | None:
    """The compensation period: the smallest block length that cancels every constant term.

    The smallest n dividing the number of positions N such that every aligned block of n
    positions cancels, to 1e-9 (absolute), the drift over its stops (``sum C_p^b = 0``) and
    over its moves (``sum J_k = 0``) and the scale-factor and installation terms
    (``sum K_k = 0``), with ``J``, ``K`` of :func:`rinslib.quadrature.move_integrals`.

    Parameters
    ----------
    scheme : Scheme
        The scheme (any reading; its physical gimbal path is used).
    cut : int
        The blocks are aligned after position ``cut`` of the repeated cycle (a closed
        scheme repeats identically, so the cycle may be cut anywhere); 0 = from the
        scheme's start (position 1 for start 1), counted in the cycle from the start.
        An integer 0..N-1; a non-zero cut needs a closed scheme.

    Returns
    -------
    int or None
        The period n (positions), or ``None`` if even the whole cycle does not cancel.

    Raises
    ------
    ValueError
        If ``cut`` is not an integer 0..N-1, or is non-zero for a scheme that is not closed
        (:meth:`rinslib.schemes.Scheme.closed`).
    """
    return _smallest_period(scheme, _terms(scheme, False), cut)


def cyclic_compensation_period(scheme: Scheme) -> tuple[int | None, int]:
    """The smallest compensation period over all cuts of a closed scheme's repeated cycle.

    Parameters
    ----------
    scheme : Scheme
        The scheme (any reading).

    Returns
    -------
    period : int or None
        The smallest :func:`compensation_period` over the cuts 0..N-1 (``None`` if no cut
        cancels); for a scheme that is not closed, the period without a cut.
    cut : int
        The first cut (position after which the blocks start, counted from the scheme's
        start) that achieves it; 0 if the scheme is not closed or no cut cancels.
    """
    if not scheme.closed():
        return compensation_period(scheme), 0
    length = scheme.positions
    # Block k of length n after cut c sums terms[c + k n : c + (k + 1) n] (cyclically): with
    # the prefix sums S of the cycle taken twice, that is S[c + (k+1) n] - S[c + k n]. For each
    # divisor n (ascending) the cuts c and c + n give the same blocks, so the first n with a
    # cut whose N/n windows all vanish is the smallest period; its smallest such c is the cut.
    # O(N) per divisor, instead of a search per cut.
    windows_ok = []
    for t in _terms(scheme, False):
        flat = t.reshape(length, -1)
        prefix = np.vstack([np.zeros((1, flat.shape[1])), np.cumsum(np.vstack([flat, flat]), axis=0)])
        windows_ok.append(lambda n, prefix=prefix: np.abs(prefix[n:n + length] - prefix[:length]).max(axis=1) < _TOL)
    for n in range(1, length + 1):
        if length % n:
            continue
        ok = np.logical_and.reduce([w(n) for w in windows_ok])       # (N,): window at j vanishes
        cuts = np.flatnonzero(ok.reshape(length // n, n).all(axis=0))  # cuts 0..n-1
        if cuts.size:
            return n, int(cuts[0])
    return None, 0


def scale_factor_residual(scheme: Scheme) -> np.ndarray:
    """Attitude residual of a unit gyro scale-factor error after each position.

    Unit scale-factor error on all three gyros, Earth rate ignored: the residual is
    ``int C_p^b omega_bp^p dt`` over the moves (the sign of ``-int`` dropped; only
    magnitudes are compared), the stops adding nothing.
    """
    _, K = move_integrals(scheme.gimbal_path())
    per_move = np.einsum("nijj->ni", K)
    return np.vstack([np.zeros(3), np.cumsum(per_move, axis=0)])


ODD_SYMMETRY_KINDS = ("point", "mirror", "negated-copy")


@dataclass(frozen=True)
class OddSymmetry:
    """A symmetric relation between the profile of ``axis_in`` over the ``half_width``
    moves before position ``center`` and the profile of ``axis_out`` over the moves after it.

    Parameters
    ----------
    axis_in, axis_out : {"z", "y"}
        Axis of the cumulative-angle profile before and after the center.
    center : int
        Position c at which the two windows meet.
    half_width : int
        Number of moves h in each window.
    kind : {"point", "mirror", "negated-copy"}
        The relation, as in :func:`odd_symmetries`.
    """

    axis_in: str
    axis_out: str
    center: int
    half_width: int
    kind: str = "point"

    def windows(self) -> tuple[tuple[int, int], tuple[int, int]]:
        """The two position windows of the relation."""
        c, h = self.center, self.half_width
        return (c - h, c), (c, c + h)


def odd_symmetries(scheme: Scheme, half_width: int | None = None,
                   kind: str = "point") -> list[OddSymmetry]:
    """All odd-symmetric relations of a scheme's cumulative-angle profiles.

    **Definition (the project's; the paper gives none).** Let theta_z(k), theta_y(k) be the
    running sums of the listed angles after k moves (the paper's Figures 2-5) and
    d(k) = theta(k) - theta(k-1) the listed angle of move k on that axis. The paper's example
    "z positions 10-18 are odd-symmetric to y positions 18-26" is read (``kind="point"``,
    the default) as: the y curve leaving position c = 18 is the point reflection, through
    the point at c, of the z curve arriving at c, over h = 8 moves:
    ``theta_y(c+j) - theta_y(c) = -(theta_z(c-j) - theta_z(c))`` for j = 1..h,
    i.e. ``d_y(c+j) = d_z(c+1-j)``.
    Relations are counted for the ordered axis pairs (z, y) and (y, z) (across axes) and
    (z, z), (y, y) (on each axis), at every center c with h <= c <= N - h (the cycle is not
    wrapped), and only when both windows contain motion on their axis (a relation between
    two flat segments says nothing). ``half_width`` defaults to N / 8, the paper's ratio
    (h = 8 for 64 positions).

    Two other readings of the prose are offered for comparison: ``kind="mirror"``, the out
    curve retraces the in curve (``d_out(c+j) = -d_in(c+1-j)``, a reciprocating motion), and
    ``kind="negated-copy"``, the out window repeats the in window with reversed senses
    (``d_out(c+j) = -d_in(c-h+j)``).

    Parameters
    ----------
    scheme : Scheme
        The scheme; its listed angles (in its own reading) are used.
    half_width : int or None
        The window length h (moves), >= 1; default ``max(1, N // 8)``.
    kind : {"point", "mirror", "negated-copy"}
        Which relation to look for (:data:`ODD_SYMMETRY_KINDS`).

    Returns
    -------
    list of OddSymmetry
        Every relation found (windows compared with ``numpy.allclose``, ``atol=1e-9``),
        ordered by axis pair (z, z), (z, y), (y, z), (y, y), then by center.

    Raises
    ------
    ValueError
        If ``kind`` is unknown or ``half_width`` < 1.
    """
    if kind not in ODD_SYMMETRY_KINDS:
        raise ValueError(f"unknown odd-symmetry kind {kind!r}; known: {', '.join(ODD_SYMMETRY_KINDS)}")
    n = scheme.positions
    h = max(1, n // 8) if half_width is None else int(half_width)
    if h < 1:
        raise ValueError(f"half_width must be >= 1, got {half_width}")
    d = np.diff(scheme.listed_cumulative(), axis=0)  # (N, 2): d[k-1] is move k
    out = []
    for ia, a in enumerate(AXES):
        for ib, b in enumerate(AXES):
            for c in range(h, n - h + 1):
                before = d[c - h:c, ia]   # moves c-h+1 .. c
                after = d[c:c + h, ib]    # moves c+1 .. c+h
                if not (np.any(np.abs(before) > _TOL) and np.any(np.abs(after) > _TOL)):
                    continue
                target = {"point": before[::-1], "mirror": -before[::-1],
                          "negated-copy": -before}[kind]
                if np.allclose(after, target, atol=_TOL):
                    out.append(OddSymmetry(a, b, c, h, kind))
    return out


def odd_symmetry_count(scheme: Scheme, half_width: int | None = None,
                       cross_axis_only: bool = False, kind: str = "point") -> int:
    """Number of relations found by :func:`odd_symmetries`.

    Parameters
    ----------
    scheme : Scheme
        The scheme.
    half_width : int or None
        Window length (moves), as in :func:`odd_symmetries`.
    cross_axis_only : bool
        Count only the relations between different axes (z, y) and (y, z).
    kind : {"point", "mirror", "negated-copy"}
        The relation, as in :func:`odd_symmetries`.

    Returns
    -------
    int
        The number of relations.

    Raises
    ------
    ValueError
        As :func:`odd_symmetries`.
    """
    rel = odd_symmetries(scheme, half_width, kind)
    if cross_axis_only:
        rel = [r for r in rel if r.axis_in != r.axis_out]
    return len(rel)


def scheme_properties(scheme: Scheme) -> dict:
    """The catalogue's property record of a scheme (degrees at this edge)."""
    path = scheme.catalogued_path()
    mc = scheme.max_cumulative()
    return {
        "name": scheme.name,
        "aliases": list(scheme.aliases),
        "option": scheme.option,
        "positions": scheme.positions,
        "reading": scheme.reading,
        "sequence": scheme.sequence,
        "max_cumulative_deg": {k: round(float(np.degrees(v)), 9) for k, v in mc.items()},
        "max_gimbal_deg": {"alpha": round(float(np.degrees(np.abs(path.alpha).max())), 9),
                           "beta": round(float(np.degrees(np.abs(path.beta).max())), 9)},
        "closed": scheme.closed(),
        "compensation_period": compensation_period(scheme),
        "cyclic_compensation_period": dict(zip(("period", "cut"), cyclic_compensation_period(scheme))),
        "dwell_balance_period": dwell_balance_period(scheme),
        "odd_symmetry": odd_symmetry_count(scheme),
        "status": scheme.status,
        "source": scheme.source,
        "inner_axis": scheme.inner_axis,
        "start": scheme.start,
    }
