"""Scheme design: a constrained, exhaustive search over dual-axis rotation schemes.

The paper's 64-position sequence (its Table 2) and the 16-position sequence of its ref [25]
(Option 3) are not public. Instead of guessing one, this module enumerates **every** letter
sequence that meets a stated set of constraints, says how many there are, evaluates them on
the modulation metrics and ranks them by a stated objective.

Search space
------------
Sequences of ``positions`` moves taken from a move set (``"90"``: E/F/G/H, ``"180"``:
A/B/C/D, ``"both"``), in a reading (default ``base``: a y move is only possible at
alpha = 0 or 180 deg, ``schemes.md`` section 1), starting from alpha = beta = 0 with zero
listed sums. Every move is a multiple of a quarter turn, so the gimbal state is
``(a, b)`` = (alpha, beta) in quarter turns mod 4, and the paper's cumulative angle is the
pair of listed running sums ``(cz, cy)`` in quarter turns. The search state is
``(a, b, cz, cy)``.

Constraints (:class:`Constraints`, each optional)
-------------------------------------------------
* ``max_angle_deg``: |listed running sum| <= bound on both axes at every position (the
  paper's "maximum cumulative rotation angle").
* ``closed``: the cycle returns the IMU to its start orientation **and** the listed sums
  return to zero (so that the repeated cycle keeps the bound).
* ``block`` with ``block_cancels``: every aligned block of ``block`` positions cancels
  ``"full"`` (drift over stops and moves, scale-factor and installation terms, exactly
  :func:`rinslib.properties.compensation_period`) or ``"dwell"`` (the stop orientations
  only, :func:`rinslib.properties.dwell_balance_period`).
* ``cycle_cancels``: the whole cycle cancels the full set of terms.
* ``distinct_stops``: every block stops once at each of the 16 gimbal orientations.
* alternation rules: ``max_run`` (at most this many consecutive moves about one axis),
  ``reciprocating`` (consecutive moves about the same axis have opposite senses),
  ``no_reversal`` (a move never undoes the move just before it).
* ``odd_min`` / ``odd_max``: bounds on :func:`rinslib.properties.odd_symmetry_count`
  (``odd_cross_axis_only`` selects the cross-axis count).
* ``exclude_blocks_of``: reference schemes whose ``block``-blocks, and their mirror images
  (z sense reversed, y sense reversed, both, time reversed), compared as physical gimbal
  increments, may not appear as a block of the result (the paper's "not merely a
  permutation of the 16- or 32-position sequences").

Method
------
Each move's contribution depends only on the gimbal state and the move, so it is
tabulated once per ``(a, b, letter)`` (:class:`MoveTable`): the stop orientation, the drift
integral ``J``, the scale-factor/installation tensor ``K`` (from
:func:`rinslib.quadrature.move_integrals`, or from :mod:`rinslib.modulation` when
``source="modulation"``) and the residual increments used by the metrics. For quarter-turn
moves every entry is exactly ``p + q pi/2`` with small integers ``p, q``; the tables store
these integers and reduce each term vector to a random 64-bit *linear* hash, so the hash of
a sequence is the (wrapping) sum of its moves' hashes and "the block cancels" is
"the block's hash is 0". Blocks are enumerated by **meet in the middle**: all half-blocks
from the block's start state, all half-blocks from every middle state, joined on
``h_first + h_second = 0`` (exactness is then re-checked on the integers). Blocks are chained
with a backward reachability pruning (a block is only tried if a closed cycle can still be
completed from its end state). The space is symmetric under z-sense reversal (E<->F, A<->B)
and y-sense reversal (G<->H, C<->D): the search keeps only sequences whose first z move has
the positive sense and whose first y move has the positive sense (a quarter of the space)
and expands the orbits at the end, since the odd-symmetry count and the metrics are not
invariant under a single-axis flip. :class:`SearchResult` reports the size of the raw space
(number of sequences of the move set with the bound, from a dynamic programme), the number
of partial sequences generated, the number admitted and the time.

Metrics (:func:`scheme_metrics`)
--------------------------------
Per error type and IMU axis, the cumulative attitude residual of the rotation phases
(sign dropped, Earth rate ignored; unit errors on all three gyros):
``drift``: ``sum int C_p^b dtheta (1,1,1)`` (unit: eps / omega, rad per rad/s of rate);
``scale``: ``sum int C_p^b diag(omega) dt`` (unit: rad per unit scale factor);
``install``: ``sum int C_p^b A omega dt`` with all six misalignments 1
(``A = ones - I``; unit: rad per rad); ``dwell``: ``sum C_stop (1,1,1)`` over the stops
(unit: eps * T_dwell). ``max`` is over the whole curve (each move sampled
at the stop exactly and at 7 interior points in single precision: a quarter-turn
sinusoid is resolved to < 0.5 %), ``mean`` the average of |residual|
over the stops (positions), as in the paper's position-indexed figures.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path

import numpy as np

from .quadrature import move_integrals
from .schemes import LETTERS, GimbalPath, Move, Scheme, scheme_to_csv

__all__ = [
    "MOVE_SETS", "ERROR_TYPES", "OBJECTIVES", "VELOCITY_OBJECTIVES", "velocity_array", "Constraints", "MoveTable", "move_table",
    "SearchResult", "search", "scheme_metrics", "metrics_array", "objective_value",
    "check_constraints", "forbidden_blocks", "orbit", "save_to_catalogue", "catalogue_csv",
    "space_size", "codes_to_sequences", "sequences_to_codes", "offset_block_sequences",
    "Infeasible", "cancelling_offsets", "OPTION3", "OPTION5", "OPTION5_DWELL", "reconstruct",
    "reconstructed_scheme", "RECONSTRUCTION_OBJECTIVE", "FIG5_RELATIONS",
    "option5_interpretations", "dominates", "beyond_paper", "BEYOND_SPACES",
    "linear_indicators",
]

QUARTER = math.pi / 2
MOVE_SETS = {"90": "EFGH", "180": "ABCD", "both": "ABCDEFGH"}
ERROR_TYPES = ("drift", "scale", "install", "dwell")
AXES3 = ("x", "y", "z")
_SAMPLES = 8           # samples per move for the "max" metrics
_MASK64 = (1 << 64) - 1


# ------------------------------------------------------------------------------------------
# Per-move tables
# ------------------------------------------------------------------------------------------
def _letters_of(moves: str) -> str:
    if moves in MOVE_SETS:
        return MOVE_SETS[moves]
    letters = "".join(moves.split()).upper()
    if not letters or any(c not in LETTERS for c in letters) or len(set(letters)) != len(letters):
        raise ValueError(f"move set must be one of {', '.join(MOVE_SETS)} or distinct letters "
                         f"A-H, got {moves!r}")
    return letters


def _int_decompose(x: np.ndarray, what: str) -> np.ndarray:
    """Write every entry as p + q*pi/2 with integers |p|, |q| <= 8; returns (..., 2) ints."""
    flat = np.asarray(x, dtype=float).ravel()
    out = np.zeros((flat.size, 2), dtype=np.int64)
    for k, v in enumerate(flat):
        for q in range(-8, 9):
            p = v - q * QUARTER
            if abs(p - round(p)) < 1e-8:
                out[k] = (round(p), q)
                break
        else:
            raise ValueError(f"{what}: entry {v!r} is not of the form p + q pi/2 (moves must be "
                             "multiples of 90 deg)")
    return out.reshape(np.shape(x) + (2,))


def _install_matrix() -> np.ndarray:
    return np.ones((3, 3)) - np.eye(3)


@dataclass(frozen=True)
class MoveTable:
    """Precomputed per-``(a, b, letter)`` data (``a, b`` gimbal quarter turns mod 4).

    Arrays indexed ``[a, b, m]`` (m = index of the letter in ``letters``): ``valid``,
    ``next_a``, ``next_b``, ``gdelta`` (gimbal increment, quarter turns, signed),
    ``stop`` (3, 3), ``J`` (3, 3), ``K`` (3, 3, 3), ``ints_full`` / ``ints_dwell``
    (exact integer form of the term vectors), ``h_full`` / ``h_dwell`` (uint64 linear
    hashes), ``resid`` (``_SAMPLES``, 4, 3) residual increments within the move at
    fractions 1/16..1 for the error types of :data:`ERROR_TYPES` (``dwell`` only at the
    end). Per letter: ``laxis`` (0 = z, 1 = y), ``lq`` (listed quarter turns), ``gaxis``.
    """

    letters: str
    reading: str
    source: str
    valid: np.ndarray
    next_a: np.ndarray
    next_b: np.ndarray
    gdelta: np.ndarray
    laxis: np.ndarray
    lq: np.ndarray
    stop: np.ndarray
    J: np.ndarray
    K: np.ndarray
    ints_full: np.ndarray
    ints_dwell: np.ndarray
    h_full: np.ndarray
    h_dwell: np.ndarray
    resid: np.ndarray

    def index(self, letter: str) -> int:
        return self.letters.index(letter)


def _move_terms(a: int, b: int, gaxis: int, gq: int, source: str, fraction: float = 1.0):
    """stop DCM, J, K of one gimbal move from (a, b) quarter turns by gq quarters (a fraction)."""
    a0, b0 = a * QUARTER, b * QUARTER
    d = gq * QUARTER * fraction
    a1, b1 = (a0 + d, b0) if gaxis == 0 else (a0, b0 + d)
    path = GimbalPath(axis=np.array([gaxis]), delta=np.array([d]), alpha=np.array([a0, a1]),
                      beta=np.array([b0, b1]))
    if source == "quadrature":
        J, K = move_integrals(path)
    elif source == "modulation":  # pragma: no cover - depends on rinslib.modulation
        from . import modulation
        J, K = modulation.move_integrals(path)
    else:
        raise ValueError(f"unknown contribution source {source!r}; use 'quadrature' or "
                         "'modulation'")
    return path.stop_dcm()[0], J[0], K[0]


@lru_cache(maxsize=None)
def move_table(moves: str = "90", reading: str = "base", source: str = "quadrature",
               seed: int = 20260613) -> MoveTable:
    """The per-move contribution table of a move set in a reading (cached)."""
    letters = _letters_of(moves)
    if reading not in ("base", "imu", "gimbal"):
        raise ValueError(f"unknown reading {reading!r}; known: base, imu, gimbal")
    nm = len(letters)
    laxis = np.array([0 if LETTERS[c][0] == "z" else 1 for c in letters], dtype=np.int64)
    lq = np.array([round(LETTERS[c][1] / 90.0) for c in letters], dtype=np.int64)
    valid = np.zeros((4, 4, nm), bool)
    na = np.zeros((4, 4, nm), np.int64)
    nb = np.zeros((4, 4, nm), np.int64)
    gd = np.zeros((4, 4, nm), np.int64)
    stop = np.zeros((4, 4, nm, 3, 3))
    J = np.zeros((4, 4, nm, 3, 3))
    K = np.zeros((4, 4, nm, 3, 3, 3))
    resid = np.zeros((4, 4, nm, _SAMPLES, 4, 3))
    ones, A = np.ones(3), _install_matrix()
    for a in range(4):
        for b in range(4):
            for m in range(nm):
                ax, q = laxis[m], lq[m]
                if ax == 0:
                    if reading == "imu":
                        if b % 2:
                            continue
                        q = q if b == 0 else -q
                else:
                    if reading == "base":
                        if a % 2:
                            continue
                        q = q if a == 0 else -q
                valid[a, b, m] = True
                gd[a, b, m] = q
                na[a, b, m] = (a + q) % 4 if ax == 0 else a
                nb[a, b, m] = (b + q) % 4 if ax == 1 else b
                stop[a, b, m], J[a, b, m], K[a, b, m] = _move_terms(a, b, ax, q, source)
                for s in range(_SAMPLES):
                    f = (s + 1) / _SAMPLES
                    st, j, k = _move_terms(a, b, ax, q, source, f)
                    resid[a, b, m, s, 0] = j @ ones
                    resid[a, b, m, s, 1] = np.einsum("ijj->i", k)
                    resid[a, b, m, s, 2] = np.einsum("ijl,jl->i", k, A)
                resid[a, b, m, -1, 3] = stop[a, b, m] @ ones
    full = np.concatenate([stop.reshape(4, 4, nm, 9), J.reshape(4, 4, nm, 9),
                           K.reshape(4, 4, nm, 27)], axis=-1)
    ints_full = np.zeros((4, 4, nm, 45, 2), np.int64)
    ints_full[valid] = _int_decompose(full[valid], "move contribution")
    ints_full = ints_full.reshape(4, 4, nm, 90)
    ints_dwell = ints_full[..., :18]
    rng = np.random.default_rng(seed)
    w = rng.integers(0, 2**63, size=90, dtype=np.uint64) * np.uint64(2) + np.uint64(1)

    def _hash(ints):
        h = np.zeros(ints.shape[:-1], np.uint64)
        for i in range(ints.shape[-1]):
            h += ints[..., i].astype(np.uint64) * w[i]  # wraps mod 2**64 (exact)
        return h

    with np.errstate(over="ignore"):
        h_full, h_dwell = _hash(ints_full), _hash(ints_dwell)
    return MoveTable(letters, reading, source, valid, na, nb, gd, laxis, lq, stop, J, K,
                     ints_full, ints_dwell, h_full, h_dwell, resid)


# ------------------------------------------------------------------------------------------
# Constraints
# ------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Constraints:
    """A constraint set for :func:`search` (see the module docstring for the meaning)."""

    positions: int
    moves: str = "90"
    reading: str = "base"
    max_angle_deg: float | None = 180.0
    closed: bool = True
    block: int | None = None
    block_cancels: str = "full"
    block_offset: int | str = 0
    dwell_block: int | None = None
    cycle_cancels: bool = True
    distinct_stops: bool = False
    max_run: int | None = None
    reciprocating: bool = False
    no_reversal: bool = False
    odd_min: int | None = None
    odd_max: int | None = None
    odd_cross_axis_only: bool = False
    odd_relations: tuple[tuple[str, str, int], ...] = ()
    exclude_blocks_of: tuple[str, ...] = ()

    def __post_init__(self):
        n = self.positions
        if not isinstance(n, (int, np.integer)) or n < 1:
            raise ValueError(f"positions must be a positive integer, got {n!r}")
        _letters_of(self.moves)
        if self.reading not in ("base", "imu", "gimbal"):
            raise ValueError(f"unknown reading {self.reading!r}; known: base, imu, gimbal")
        if self.max_angle_deg is not None:
            m = float(self.max_angle_deg)
            if not math.isfinite(m) or m < 90 or abs(m / 90 - round(m / 90)) > 1e-9:
                raise ValueError(f"max_angle_deg must be a positive multiple of 90 deg, got "
                                 f"{self.max_angle_deg!r}")
        if self.block is not None:
            if not isinstance(self.block, (int, np.integer)) or self.block < 1:
                raise ValueError(f"block must be a positive integer, got {self.block!r}")
            if n % self.block:
                raise ValueError(f"block length {self.block} does not divide the number of "
                                 f"positions {n}")
        if self.block_cancels not in ("full", "dwell"):
            raise ValueError(f"block_cancels must be 'full' or 'dwell', got {self.block_cancels!r}")
        if self.block_offset not in (0, "any"):
            raise ValueError(f"block_offset must be 0 (blocks aligned with position 1) or "
                             f"'any' (some cut of the cycle), got {self.block_offset!r}")
        if self.block_offset == "any" and (self.block is None or self.block_cancels != "full"
                                           or self.distinct_stops):
            raise ValueError("block_offset='any' needs a block with block_cancels='full' "
                             "(and no distinct_stops)")
        if self.dwell_block is not None and (not isinstance(self.dwell_block, (int, np.integer))
                                             or self.dwell_block < 1 or n % self.dwell_block):
            raise ValueError(f"dwell_block must divide the positions, got {self.dwell_block!r}")
        if self.distinct_stops and self.block is None:
            raise ValueError("distinct_stops needs a block length")
        if self.max_run is not None and self.max_run < 1:
            raise ValueError(f"max_run must be >= 1, got {self.max_run}")
        for nm in ("odd_min", "odd_max"):
            v = getattr(self, nm)
            if v is not None and (not isinstance(v, (int, np.integer)) or v < 0):
                raise ValueError(f"{nm} must be a non-negative integer, got {v!r}")
        if (self.odd_min is not None and self.odd_max is not None
                and self.odd_min > self.odd_max):
            raise ValueError(f"contradictory constraints: odd_min = {self.odd_min} > odd_max = "
                             f"{self.odd_max}")
        object.__setattr__(self, "exclude_blocks_of", tuple(self.exclude_blocks_of))
        rel = tuple((str(a), str(b), int(c)) for a, b, c in self.odd_relations)
        h = max(1, n // 8)
        for a, b, c in rel:
            if a not in ("z", "y") or b not in ("z", "y") or not h <= c <= n - h:
                raise ValueError(f"odd relation {(a, b, c)}: axes must be 'z'/'y' and the "
                                 f"center within [{h}, {n - h}]")
        object.__setattr__(self, "odd_relations", rel)
        if self.exclude_blocks_of and self.block is None:
            raise ValueError("exclude_blocks_of needs a block length")

    @property
    def bound(self) -> int:
        """The listed-sum bound in quarter turns (a large value when unbounded)."""
        if self.max_angle_deg is None:
            return 2 * self.positions
        return round(float(self.max_angle_deg) / 90.0)

    @property
    def block_length(self) -> int:
        return self.block or self.positions

    def describe(self) -> str:
        """One line naming every active constraint (used in catalogue sources)."""
        p = [f"{self.positions} positions", f"moves {_letters_of(self.moves)}",
             f"{self.reading} reading"]
        if self.max_angle_deg is not None:
            p.append(f"|listed cumulative| <= {self.max_angle_deg:g} deg per axis")
        if self.closed:
            p.append("closed (orientation and listed sums return to 0)")
        if self.cycle_cancels:
            p.append("drift/scale-factor/installation terms cancel over the cycle")
        if self.block:
            what = ("drift (stops and moves), scale-factor and installation terms"
                    if self.block_cancels == "full" else "dwell orientations")
            where = ("aligned" if self.block_offset == 0 else
                     "cyclic (for some cut of the repeated cycle)")
            p.append(f"every {where} {self.block}-block cancels the {what}")
        if self.dwell_block:
            p.append(f"every aligned {self.dwell_block}-block balances the dwell orientations")
        if self.distinct_stops:
            p.append("each block stops once at each of the 16 orientations")
        if self.max_run is not None:
            p.append(f"at most {self.max_run} consecutive moves about one axis")
        if self.reciprocating:
            p.append("consecutive moves about one axis alternate in sense")
        if self.no_reversal:
            p.append("no move undoes the previous one")
        which = "cross-axis odd symmetries" if self.odd_cross_axis_only else "odd symmetries"
        if self.odd_min is not None and self.odd_min == self.odd_max:
            p.append(f"{which} = {self.odd_min}")
        else:
            if self.odd_min is not None:
                p.append(f"{which} >= {self.odd_min}")
            if self.odd_max is not None:
                p.append(f"{which} <= {self.odd_max}")
        if self.odd_relations:
            p.append("odd-symmetric relations present (axis in, axis out, center): " + ", ".join(
                f"{a}->{b}@{c}" for a, b, c in self.odd_relations))
        if self.exclude_blocks_of:
            p.append(f"no {self.block}-block (aligned, or at a cancelling cut) is a block of "
                     f"{', '.join(self.exclude_blocks_of)} or of a mirror image or z<->y "
                     "relabelling of it")
        return "; ".join(p)


# ------------------------------------------------------------------------------------------
# Codes <-> sequences, gimbal walk
# ------------------------------------------------------------------------------------------
def sequences_to_codes(seqs, letters: str) -> np.ndarray:
    """Letter strings (``"E G F ..."``) to a uint8 code array (n, N)."""
    rows = []
    for s in seqs:
        t = "".join(s.split())
        try:
            rows.append([letters.index(c) for c in t])
        except ValueError:
            raise ValueError(f"sequence {s!r} uses a letter outside the move set {letters}") from None
    if len({len(r) for r in rows}) > 1:
        raise ValueError("sequences of different lengths")
    return np.asarray(rows, dtype=np.uint8).reshape(len(rows), -1)


def codes_to_sequences(codes: np.ndarray, letters: str) -> list[str]:
    lut = np.array(list(letters))
    return [" ".join(r) for r in lut[np.asarray(codes, dtype=np.int64)]]


def _walk(table: MoveTable, codes: np.ndarray, a0=0, b0=0):
    """Gimbal states before every move: (a, b) arrays (n, N); raises on an invalid move."""
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    A = np.empty((n, N), np.int64)
    B = np.empty((n, N), np.int64)
    a = np.full(n, a0, np.int64)
    b = np.full(n, b0, np.int64)
    for k in range(N):
        A[:, k], B[:, k] = a, b
        m = codes[:, k]
        if not table.valid[a, b, m].all():
            raise ValueError(f"move {k + 1} cannot be performed in the {table.reading} reading")
        a, b = table.next_a[a, b, m], table.next_b[a, b, m]
    return A, B, a, b


def _listed(table: MoveTable, codes: np.ndarray) -> np.ndarray:
    """Listed running sums in quarter turns, (n, N+1, 2)."""
    codes = np.asarray(codes, dtype=np.int64)
    inc = np.zeros(codes.shape + (2,), np.int64)
    ax, q = table.laxis[codes], table.lq[codes]
    inc[..., 0] = np.where(ax == 0, q, 0)
    inc[..., 1] = np.where(ax == 1, q, 0)
    out = np.zeros((codes.shape[0], codes.shape[1] + 1, 2), np.int64)
    out[:, 1:] = np.cumsum(inc, axis=1)
    return out


def _gimbal_codes(table: MoveTable, codes: np.ndarray) -> np.ndarray:
    """Physical gimbal increment of every move, encoded (gaxis*16 + gdelta+8), (n, N)."""
    A, B, _, _ = _walk(table, codes)
    codes = np.asarray(codes, dtype=np.int64)
    return table.laxis[codes] * 16 + table.gdelta[A, B, codes] + 8


# ------------------------------------------------------------------------------------------
# Vectorised property checks (cross-checked against rinslib.properties in the tests)
# ------------------------------------------------------------------------------------------
def _odd_counts(theta: np.ndarray, h: int, cross_only: bool) -> np.ndarray:
    """Vectorised :func:`rinslib.properties.odd_symmetry_count` on listed sums (n, N+1, 2)."""
    n, N1, _ = theta.shape
    N = N1 - 1
    count = np.zeros(n, np.int64)
    j = np.arange(1, h + 1)
    for ia in range(2):
        for ib in range(2):
            if cross_only and ia == ib:
                continue
            for c in range(h, N - h + 1):
                before = theta[:, c - j, ia] - theta[:, c, ia][:, None]
                after = theta[:, c + j, ib] - theta[:, c, ib][:, None]
                win_a = theta[:, c - h:c + 1, ia]
                win_b = theta[:, c:c + h + 1, ib]
                moving = (np.ptp(win_a, axis=1) > 0) & (np.ptp(win_b, axis=1) > 0)
                count += moving & np.all(after == -before, axis=1)
    return count


def _relation_ok(theta: np.ndarray, h: int, ia: int, ib: int, c: int) -> np.ndarray:
    """Vectorised test of one relation of :func:`rinslib.properties.odd_symmetries`."""
    j = np.arange(1, h + 1)
    before = theta[:, c - j, ia] - theta[:, c, ia][:, None]
    after = theta[:, c + j, ib] - theta[:, c, ib][:, None]
    moving = (np.ptp(theta[:, c - h:c + 1, ia], axis=1) > 0) & (
        np.ptp(theta[:, c:c + h + 1, ib], axis=1) > 0)
    return moving & np.all(after == -before, axis=1)


def _local_ok(table: MoveTable, codes: np.ndarray, cons: Constraints) -> np.ndarray:
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    ok = np.ones(n, bool)
    ax, q = table.laxis[codes], table.lq[codes]
    if cons.no_reversal:
        ok &= ~np.any((ax[:, 1:] == ax[:, :-1]) & (q[:, 1:] == -q[:, :-1]), axis=1)
    if cons.max_run is not None:
        run = np.ones(n, np.int64)
        for k in range(1, N):
            run = np.where(ax[:, k] == ax[:, k - 1], run + 1, 1)
            ok &= run <= cons.max_run
    if cons.reciprocating:
        last = np.zeros((n, 2), np.int64)
        for k in range(N):
            s = np.sign(q[:, k])
            prev = last[np.arange(n), ax[:, k]]
            ok &= prev != s
            last[np.arange(n), ax[:, k]] = s
    return ok


def _block_sums_zero(table: MoveTable, codes: np.ndarray, L: int, which: str,
                     chunk: int = 4096) -> np.ndarray:
    """Exact test (integers) that every aligned L-block cancels ``which`` terms (chunked)."""
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    out = np.zeros(n, bool)
    src = table.ints_full if which == "full" else table.ints_dwell
    hx = table.h_full if which == "full" else table.h_dwell
    for s in range(0, n, chunk):
        c = codes[s:s + chunk]
        A, B, _, _ = _walk(table, c)
        with np.errstate(over="ignore"):
            h = hx[A, B, c].reshape(len(c), N // L, L).sum(axis=2, dtype=np.uint64)
        cand = np.all(h == 0, axis=1)          # hash test, then exact integers
        idx = np.nonzero(cand)[0]
        if len(idx):
            ints = src[A[idx], B[idx], c[idx]]
            sums = ints.reshape(len(idx), N // L, L, -1).sum(axis=2)
            cand[idx] = np.all(sums == 0, axis=(1, 2))
        out[s:s + chunk] = cand
    return out


def _distinct_ok(table: MoveTable, codes: np.ndarray, L: int) -> np.ndarray:
    codes = np.asarray(codes, dtype=np.int64)
    A, B, _, _ = _walk(table, codes)
    na = table.next_a[A, B, codes]
    nb = table.next_b[A, B, codes]
    o = na * 4 + nb
    n, N = o.shape
    o = np.sort(o.reshape(n, N // L, L), axis=2)
    return np.all(np.diff(o, axis=2) > 0, axis=(1, 2)) & (L == 16)


def forbidden_blocks(refs, L: int, table: MoveTable, axis_swap: bool = True) -> set[bytes]:
    """Gimbal-increment codes of every L-block of the reference schemes and their variants.

    Variants: z sense reversed, y sense reversed, both; each also time-reversed (moves in
    reverse order with reversed senses); with ``axis_swap`` also the letter relabelling
    z <-> y (E<->G, F<->H, A<->C, B<->D) of the reference. ``refs``: catalogue names, CSV
    paths or sequences (read as ``base``).
    """
    from .catalogue import resolve_scheme

    out: set[bytes] = set()
    swap = str.maketrans("EFGHABCD", "GHEFCDAB")
    expanded = []
    for ref in refs:
        s = resolve_scheme(ref) if not isinstance(ref, Scheme) else ref
        expanded.append(s)
        if axis_swap and s.letters:
            try:
                expanded.append(Scheme.from_sequence(s.letters.translate(swap),
                                                     reading=s.reading, name=s.name + " (z<->y)"))
            except ValueError:
                pass  # the relabelled sequence is not realisable in this reading
    for s in expanded:
        p = s.gimbal_path()
        q = np.round(p.delta / QUARTER).astype(np.int64)
        if np.any(np.abs(p.delta / QUARTER - q) > 1e-9):
            raise ValueError(f"reference scheme {s.name!r} has moves that are not multiples of "
                             "90 deg")
        if s.positions % L:
            raise ValueError(f"reference scheme {s.name!r} ({s.positions} positions) is not a "
                             f"whole number of {L}-blocks")
        # 180-deg moves of a reference are compared as such (they never match 90-deg blocks)
        for k in range(s.positions // L):
            ax = p.axis[k * L:(k + 1) * L]
            d = q[k * L:(k + 1) * L]
            for fz in (1, -1):
                for fy in (1, -1):
                    dd = d * np.where(ax == 0, fz, fy)
                    for rev in (False, True):
                        a2, d2 = (ax[::-1], -dd[::-1]) if rev else (ax, dd)
                        out.add((a2 * 16 + d2 + 8).astype(np.uint8).tobytes())
    return out


def _block_weights(L: int) -> np.ndarray:
    return np.random.default_rng(7).integers(1, 2**63, size=L, dtype=np.uint64) | np.uint64(1)


def _block_key(blocks: np.ndarray, w: np.ndarray) -> np.ndarray:
    """A 64-bit linear hash of gimbal-code blocks (n, L) (collisions ~ 2**-64)."""
    with np.errstate(over="ignore"):
        return (np.asarray(blocks, dtype=np.uint64) * w).sum(axis=1, dtype=np.uint64)


def check_constraints(scheme_or_codes, cons: Constraints, table: MoveTable | None = None,
                      forbidden: set | None = None) -> np.ndarray:
    """Boolean array: which sequences meet every constraint of ``cons`` (vectorised).

    Accepts a :class:`Scheme`, a list of letter strings or a code array. This is the
    search's own fast check; the tests confirm its verdicts with :mod:`rinslib.properties`.
    """
    table = table or move_table(cons.moves, cons.reading)
    if isinstance(scheme_or_codes, Scheme):
        if scheme_or_codes.letters is None:
            return np.array([False])
        codes = sequences_to_codes([scheme_or_codes.letters], table.letters)
    elif isinstance(scheme_or_codes, (list, tuple)):
        codes = sequences_to_codes(scheme_or_codes, table.letters)
    else:
        codes = np.asarray(scheme_or_codes, dtype=np.int64)
    n, N = codes.shape
    if N != cons.positions:
        return np.zeros(n, bool)
    codes = codes.astype(np.int64)
    A, B, aN, bN = _walk(table, codes)
    theta = _listed(table, codes)
    ok = np.abs(theta).max(axis=(1, 2)) <= cons.bound
    if cons.closed:
        ok &= (aN == 0) & (bN == 0) & np.all(theta[:, -1] == 0, axis=1)
    if cons.cycle_cancels:
        ok &= _block_sums_zero(table, codes, N, "full")
    offs = None
    if cons.block and cons.block_offset == 0:
        ok &= _block_sums_zero(table, codes, cons.block, cons.block_cancels)
    elif cons.block:
        offs = np.zeros((n, cons.block), bool)
        ci = np.nonzero(ok & (aN == 0) & (bN == 0))[0]
        if len(ci):
            offs[ci] = cancelling_offsets(codes[ci], cons.block, table, "full")
        ok &= offs.any(axis=1)
    if cons.dwell_block:
        ok &= _block_sums_zero(table, codes, cons.dwell_block, "dwell")
    if cons.distinct_stops:
        ok &= _distinct_ok(table, codes, cons.block)
    ok &= _local_ok(table, codes, cons)
    if cons.odd_min is not None or cons.odd_max is not None:
        cnt = _odd_counts(theta, max(1, N // 8), cons.odd_cross_axis_only)
        if cons.odd_min is not None:
            ok &= cnt >= cons.odd_min
        if cons.odd_max is not None:
            ok &= cnt <= cons.odd_max
    for a_, b_, c_ in cons.odd_relations:
        ok &= _relation_ok(theta, max(1, N // 8), "zy".index(a_), "zy".index(b_), c_)
    if cons.exclude_blocks_of:
        fb = forbidden if forbidden is not None else forbidden_blocks(
            cons.exclude_blocks_of, cons.block, table)
        L = cons.block
        idx = np.nonzero(ok)[0]
        if len(idx):
            g = _gimbal_codes(table, codes[idx]).astype(np.uint64)
            w = _block_weights(L)
            fkeys = np.array(sorted(_block_key(np.frombuffer(b, np.uint8)[None], w)[0]
                                    for b in fb), dtype=np.uint64)
            bad = np.zeros(len(idx), bool)
            cuts = [0] if offs is None else range(L)
            for o in cuts:
                use = np.ones(len(idx), bool) if o == 0 or offs is None else offs[idx, o]
                if not use.any():
                    continue
                r = np.roll(g[use], -o, axis=1).reshape(-1, L)
                hit = np.isin(_block_key(r, w), fkeys).reshape(-1, N // L).any(axis=1)
                bad[np.nonzero(use)[0]] |= hit
            # the aligned blocks and those of every cut at which the blocks cancel must all
            # lie outside the family
            ok[idx[bad]] = False
    return ok


# ------------------------------------------------------------------------------------------
# Path enumeration (breadth first with pruning) and meet in the middle
# ------------------------------------------------------------------------------------------
@dataclass
class _Paths:
    a: np.ndarray
    b: np.ndarray
    cz: np.ndarray
    cy: np.ndarray
    codes: np.ndarray        # (n, l) uint8
    h: np.ndarray            # uint64, hash of the cancelled terms
    mask: np.ndarray         # uint16 visited stop orientations (distinct_stops)
    start: np.ndarray        # index of the start state in the start list

    def __len__(self):
        return len(self.a)


class _Stats:
    def __init__(self):
        self.generated = 0


def _enumerate(table: MoveTable, starts, length: int, cons: Constraints, which: str,
               stats: _Stats, canonical: bool = False) -> _Paths:
    """All admissible paths of ``length`` moves from each start state (a, b, cz, cy).

    Prunes on validity, the listed bound, the local alternation rules, distinct stops,
    and (``canonical``) the sign-symmetry reduction: the first z move and the first y move
    have positive listed sense.
    """
    st = np.asarray(starts, dtype=np.int64).reshape(-1, 4)
    n0 = len(st)
    a, b, cz, cy = (st[:, i].copy() for i in range(4))
    codes = np.zeros((n0, 0), np.uint8)
    h = np.zeros(n0, np.uint64)
    mask = np.zeros(n0, np.int64)
    start = np.arange(n0)
    last = np.full(n0, -1, np.int64)         # last letter
    run = np.zeros(n0, np.int64)
    lastsign = np.zeros((n0, 2), np.int64)
    seen = np.zeros((n0, 2), bool)
    hx = table.h_full if which == "full" else table.h_dwell
    B = cons.bound
    nm = len(table.letters)
    for _ in range(length):
        parts = []
        for m in range(nm):
            ax, q = int(table.laxis[m]), int(table.lq[m])
            ok = table.valid[a, b, m].copy()
            if ax == 0:
                ncz, ncy = cz + q, cy
                ok &= np.abs(ncz) <= B
            else:
                ncz, ncy = cz, cy + q
                ok &= np.abs(ncy) <= B
            if cons.no_reversal:
                lm = np.maximum(last, 0)
                ok &= ~((last >= 0) & (table.laxis[lm] == ax) & (table.lq[lm] == -q))
            nrun = np.where((last >= 0) & (table.laxis[np.maximum(last, 0)] == ax), run + 1, 1)
            if cons.max_run is not None:
                ok &= nrun <= cons.max_run
            sgn = 1 if q > 0 else -1
            if cons.reciprocating:
                ok &= lastsign[:, ax] != sgn
            if canonical:
                ok &= seen[:, ax] | (sgn > 0)
            nxa, nxb = table.next_a[a, b, m], table.next_b[a, b, m]
            bit = np.left_shift(1, nxa * 4 + nxb)
            if cons.distinct_stops:
                ok &= (mask & bit) == 0
            idx = np.nonzero(ok)[0]
            if not len(idx):
                continue
            ls = lastsign[idx].copy()
            ls[:, ax] = sgn
            se = seen[idx].copy()
            se[:, ax] = True
            with np.errstate(over="ignore"):
                hh = h[idx] + hx[a[idx], b[idx], m]
            parts.append((nxa[idx], nxb[idx], ncz[idx], ncy[idx],
                          np.hstack([codes[idx], np.full((len(idx), 1), m, np.uint8)]),
                          hh, mask[idx] | bit[idx], start[idx], np.full(len(idx), m),
                          nrun[idx], ls, se))
        if not parts:
            return _Paths(*(np.zeros(0, np.int64),) * 4, np.zeros((0, codes.shape[1] + 1),
                          np.uint8), np.zeros(0, np.uint64), np.zeros(0, np.int64),
                          np.zeros(0, np.int64))
        (a, b, cz, cy, codes, h, mask, start, last, run, lastsign,
         seen) = (np.concatenate(x) for x in zip(*parts))
        stats.generated += len(a)
    return _Paths(a, b, cz, cy, codes, h, mask, start)


def _state_key(a, b, cz, cy, B):
    W = 2 * B + 1
    return ((np.asarray(a) * 4 + np.asarray(b)) * W + (np.asarray(cz) + B)) * W + (
        np.asarray(cy) + B)


def _join(left: _Paths, right: _Paths, B: int, cancel: bool):
    """Pairs (i, j) with left[i] ending where right[j] starts (and hashes summing to 0)."""
    lk = _state_key(left.a, left.b, left.cz, left.cy, B).astype(np.uint64)
    rk = right.start.astype(np.uint64)  # right paths start at state index = key of its start
    P = np.uint64(0x9E3779B97F4A7C15)
    with np.errstate(over="ignore"):
        if cancel:
            lkey = lk * P + left.h
            rkey = rk * P - right.h
        else:
            lkey, rkey = lk, rk
    order = np.argsort(rkey, kind="stable")
    rs = rkey[order]
    lo = np.searchsorted(rs, lkey, "left")
    hi = np.searchsorted(rs, lkey, "right")
    cnt = hi - lo
    li = np.repeat(np.arange(len(left)), cnt)
    offs = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    ri = order[np.repeat(lo, cnt) + offs]
    return li, ri


def _blocks_from(table, start_states, L, cons, which, stats, canonical, cancel=True,
                 distinct=False):
    """All admissible L-blocks from the given start states (rows a, b, cz, cy).

    Returns (start index, end a, b, cz, cy, codes (n, L)). Meet in the middle on the
    cancellation hash when ``cancel``.
    """
    B = cons.bound
    l1 = L // 2
    l2 = L - l1
    first = _enumerate(table, start_states, l1, cons, which, stats, canonical)
    # middle states -> enumerate second halves from each distinct middle state
    mk = _state_key(first.a, first.b, first.cz, first.cy, B)
    umk, inv = np.unique(mk, return_inverse=True)
    mids = np.stack([first.a, first.b, first.cz, first.cy], axis=1)[
        np.unique(inv, return_index=True)[1]]
    # canonical pruning in the second half only where the first half has not seen an axis
    second = _enumerate(table, mids, l2, replace(cons, distinct_stops=False), which, stats)
    second.start = umk[second.start]
    li, ri = _join(first, second, B, cancel)
    codes = np.hstack([first.codes[li], second.codes[ri]])
    # local rules across the junction, canonical form, distinct stops, exact cancellation
    keep = _local_ok(table, codes, cons)
    if canonical:
        keep &= _canonical(table, codes)
    st = first.start[li]
    out_codes = codes[keep]
    st = st[keep]
    starts = np.asarray(start_states, dtype=np.int64).reshape(-1, 4)
    if len(out_codes):
        ok = np.ones(len(out_codes), bool)
        if distinct:
            ok &= _distinct_from(table, out_codes, starts[st])
        if cancel:
            ok &= _exact_zero(table, out_codes, starts[st], which)
        out_codes, st = out_codes[ok], st[ok]
    e = _end_states(table, out_codes, starts[st])
    return st, e, out_codes


def _canonical(table, codes):
    codes = np.asarray(codes, dtype=np.int64)
    ax, q = table.laxis[codes], table.lq[codes]
    ok = np.ones(len(codes), bool)
    for axis in (0, 1):
        on = ax == axis
        has = on.any(axis=1)
        first = np.argmax(on, axis=1)
        ok &= ~has | (q[np.arange(len(codes)), first] > 0)
    return ok


def _walk_from(table, codes, starts):
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    a, b = starts[:, 0].copy(), starts[:, 1].copy()
    A = np.empty((n, N), np.int64)
    Bb = np.empty((n, N), np.int64)
    for k in range(N):
        A[:, k], Bb[:, k] = a, b
        m = codes[:, k]
        a, b = table.next_a[a, b, m], table.next_b[a, b, m]
    return A, Bb, a, b


def _exact_zero(table, codes, starts, which):
    A, Bb, _, _ = _walk_from(table, codes, starts)
    ints = (table.ints_full if which == "full" else table.ints_dwell)[A, Bb,
                                                                    codes.astype(np.int64)]
    return np.all(ints.sum(axis=1) == 0, axis=1)


def _distinct_from(table, codes, starts):
    A, Bb, _, _ = _walk_from(table, codes, starts)
    c = codes.astype(np.int64)
    o = table.next_a[A, Bb, c] * 4 + table.next_b[A, Bb, c]
    o = np.sort(o, axis=1)
    return np.all(np.diff(o, axis=1) > 0, axis=1)


def _end_states(table, codes, starts):
    if not len(codes):
        return np.zeros((0, 4), np.int64)
    _, _, a, b = _walk_from(table, codes, starts)
    theta = _listed(table, codes)
    return np.stack([a, b, starts[:, 2] + theta[:, -1, 0], starts[:, 3] + theta[:, -1, 1]],
                    axis=1)


@lru_cache(maxsize=None)
def space_size(positions: int, moves: str = "90", reading: str = "base",
               max_angle_deg: float | None = 180.0, closed: bool = False) -> int:
    """Number of letter sequences of ``positions`` moves that the gimbal can perform within
    the listed-sum bound (closed ones only if ``closed``): the raw search space (exact
    Python integer, dynamic programme over the states)."""
    cons = Constraints(positions, moves, reading, max_angle_deg)
    table = move_table(moves, reading)
    B = cons.bound
    W = 2 * B + 1
    cnt = {(0, 0, 0, 0): 1}
    for _ in range(positions):
        new: dict = {}
        for (a, b, cz, cy), c in cnt.items():
            for m in range(len(table.letters)):
                if not table.valid[a, b, m]:
                    continue
                q = int(table.lq[m])
                ncz, ncy = (cz + q, cy) if table.laxis[m] == 0 else (cz, cy + q)
                if abs(ncz) > B or abs(ncy) > B:
                    continue
                k = (int(table.next_a[a, b, m]), int(table.next_b[a, b, m]), ncz, ncy)
                new[k] = new.get(k, 0) + c
        cnt = new
    del W
    if closed:
        return cnt.get((0, 0, 0, 0), 0)
    return sum(cnt.values())


# ------------------------------------------------------------------------------------------
# Metrics and objectives
# ------------------------------------------------------------------------------------------
def metrics_array(codes: np.ndarray, table: MoveTable, chunk: int = 20000) -> dict:
    """Vectorised metrics for many sequences: ``{'max': (n, 4, 3), 'mean': (n, 4, 3)}``
    (error types of :data:`ERROR_TYPES` x axes x, y, z; units in the module docstring)."""
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    mx = np.zeros((n, 4, 3))
    mn = np.zeros((n, 4, 3))
    for s in range(0, n, chunk):
        c = codes[s:s + chunk]
        A, Bb, _, _ = _walk(table, c)
        end = table.resid[A, Bb, c, -1]                # (k, N, 4, 3)
        cum_end = np.cumsum(end, axis=1)
        before = np.concatenate([np.zeros_like(cum_end[:, :1]), cum_end[:, :-1]], axis=1)
        mx[s:s + chunk, 3] = np.abs(cum_end[:, :, 3]).max(axis=1)
        inner = table.resid[:, :, :, :-1, :3].astype(np.float32)[A, Bb, c]  # (k, N, S-1, 3, 3)
        curve = np.abs(before[:, :, None, :3].astype(np.float32) + inner).max(axis=(1, 2))
        mx[s:s + chunk, :3] = np.maximum(curve, np.abs(cum_end[:, :, :3]).max(axis=1))
        mn[s:s + chunk] = np.abs(cum_end).mean(axis=1)
    return {"max": mx, "mean": mn}


def _metrics_dict(mx: np.ndarray, mn: np.ndarray) -> dict:
    out = {}
    for t, et in enumerate(ERROR_TYPES):
        for i, ax in enumerate(AXES3):
            out[f"max_{et}_{ax}"] = round(float(mx[t, i]), 6)
            out[f"mean_{et}_{ax}"] = round(float(mn[t, i]), 6)
    return out


def scheme_metrics(scheme, table: MoveTable | None = None) -> dict:
    """Metrics of one scheme (a :class:`Scheme` or a letter string, read as ``base``):
    ``max_<type>_<axis>`` and ``mean_<type>_<axis>`` (see the module docstring)."""
    from .catalogue import resolve_scheme

    s = resolve_scheme(scheme) if not isinstance(scheme, Scheme) else scheme
    if s.letters is None:
        raise ValueError(f"scheme {s.name!r} has moves without a letter (not a multiple of 90)")
    letters = "".join(sorted(set(s.letters.replace(" ", ""))))
    table = table or move_table("both" if set(letters) - set("EFGH") and set(letters) - set(
        "ABCD") else ("90" if set(letters) <= set("EFGH") else "180"), s.reading)
    codes = sequences_to_codes([s.letters], table.letters)
    m = metrics_array(codes, table)
    return _metrics_dict(m["max"][0], m["mean"][0])


OBJECTIVES = {
    "mean": "sum over drift, scale, install and axes of the mean |residual|",
    "max": "sum over drift, scale, install and axes of the max |residual|",
    "mean_drift": "sum over axes of the mean |drift residual|",
    "max_drift": "sum over axes of the max |drift residual|",
    "mean_scale": "sum over axes of the mean |scale-factor residual|",
    "mean_install": "sum over axes of the mean |installation residual|",
    "paper": "lexicographic: the max over (drift, scale, install) first, then the mean (the "
             "paper's Section 4 argument: equal maxima, smallest average)",
    "dwell": "sum over axes of the mean |dwell residual| (stop-orientation balance)",
    "mean_velocity": "sum over east and north of the mean |velocity error| of Section 5 "
                     "(rinslib.velocity, all sources, unit errors, g = 1, rate 1)",
    "max_velocity": "sum over east and north of the max |velocity error| of Section 5",
}
VELOCITY_OBJECTIVES = ("mean_velocity", "max_velocity")


def velocity_array(codes: np.ndarray, table: MoveTable, reading: str) -> dict:
    """Section-5 velocity metrics of each sequence (``rinslib.velocity.velocity_metrics``,
    source ``all``, unit errors summed, g = 1, unit rate): ``{"vmax", "vmean"}``, (n, 2)
    east/north. A loop over the sequences (about 5 ms each): used only to rank the admissible
    set when a velocity objective is asked for."""
    from .velocity import velocity_metrics

    vmax, vmean = np.zeros((len(codes), 2)), np.zeros((len(codes), 2))
    for k, seq in enumerate(codes_to_sequences(codes, table.letters)):
        m = velocity_metrics(Scheme.from_sequence(seq, reading=reading))["all"]
        vmax[k], vmean[k] = np.abs(m["max"]), np.abs(m["mean"])
    return {"vmax": vmax, "vmean": vmean}


def objective_value(metrics: dict, objective: str = "paper") -> np.ndarray:
    """Objective values (lower is better), shape (n,) or (n, 2) for lexicographic ones."""
    if objective not in OBJECTIVES:
        raise ValueError(f"unknown objective {objective!r}; known: {', '.join(OBJECTIVES)}")
    mx, mn = metrics["max"], metrics["mean"]
    if objective == "mean":
        return mn[:, :3].sum(axis=(1, 2))
    if objective == "max":
        return mx[:, :3].sum(axis=(1, 2))
    if objective == "paper":
        return np.stack([np.round(mx[:, :3].sum(axis=(1, 2)), 9), mn[:, :3].sum(axis=(1, 2))],
                        axis=1)
    if objective == "dwell":
        return mn[:, 3].sum(axis=1)
    if objective in VELOCITY_OBJECTIVES:
        key = "vmean" if objective == "mean_velocity" else "vmax"
        if key not in metrics:
            raise ValueError(f"objective {objective!r} needs the velocity metrics "
                             "(design.velocity_array)")
        return metrics[key].sum(axis=1)
    kind, et = objective.split("_")
    t = ERROR_TYPES.index(et)
    return (mx if kind == "max" else mn)[:, t].sum(axis=1)


def _rank(values: np.ndarray, codes: np.ndarray | None = None) -> np.ndarray:
    """Order by the objective (rounded to 1e-9), ties broken by the letter codes
    (lexicographic), so that the ranking is a total order independent of the input order."""
    v = np.asarray(values)
    v = v[:, None] if v.ndim == 1 else v
    keys = []
    if codes is not None:
        c = np.asarray(codes)
        keys += [c[:, k] for k in reversed(range(c.shape[1]))]
    keys += [np.round(v[:, k], 9) for k in reversed(range(v.shape[1]))]
    return np.lexsort(tuple(keys))


# ------------------------------------------------------------------------------------------
# The search
# ------------------------------------------------------------------------------------------
@dataclass
class SearchResult:
    """Outcome of :func:`search`.

    ``found``: number of sequences meeting every constraint (``found_exact`` says whether
    it is exact or a lower bound because ``limit`` stopped the enumeration); ``codes``: the
    admissible sequences (at most ``limit``) ranked by the objective; ``space``: size of the
    raw space (sequences within the bound, DP count); ``generated``: partial sequences the
    enumeration produced; ``blocks``: admissible blocks per start state visited;
    ``counts``: how many sequences survived each stage; ``seconds``: wall time.
    """

    constraints: Constraints
    objective: str
    table: MoveTable
    codes: np.ndarray
    found: int
    found_exact: bool
    space: int
    generated: int
    seconds: float
    counts: dict = field(default_factory=dict)
    metrics: dict = field(default_factory=dict)
    message: str = ""

    @property
    def sequences(self) -> list[str]:
        return codes_to_sequences(self.codes, self.table.letters)

    def scheme(self, k: int = 0, name: str | None = None, status: str = "user",
               source: str | None = None, **kw) -> Scheme:
        """The k-th ranked sequence as a :class:`Scheme` (source names the criterion)."""
        if not len(self.codes):
            raise ValueError("the search found no scheme")
        seq = self.sequences[k]
        src = source or (f"rinslib.design search: {self.constraints.describe()}; rank {k + 1} "
                         f"of {self.found} by objective {self.objective!r}")
        return Scheme.from_sequence(seq, name=name or f"design-{k + 1}",
                                    reading=self.constraints.reading, status=status,
                                    source=src, **kw)

    def metrics_of(self, k: int) -> dict:
        out = _metrics_dict(self.metrics["max"][k], self.metrics["mean"][k])
        if "vmean" in self.metrics:
            for key, name in (("vmax", "max"), ("vmean", "mean")):
                for i, comp in enumerate(("east", "north")):
                    out[f"{name}_velocity_{comp}"] = round(float(self.metrics[key][k, i]), 6)
        return out

    def best(self, n: int = 5) -> list[dict]:
        return [{"sequence": s, "metrics": self.metrics_of(k)}
                for k, s in enumerate(self.sequences[:n])]

    def to_json(self, n: int = 5) -> dict:
        return {"found": self.found,
                "found_is": "exact" if self.found_exact else "lower bound",
                "searched": self.generated, "space": self.space,
                "seconds": round(self.seconds, 3), "objective": self.objective,
                "constraints": self.constraints.describe(), "counts": self.counts,
                "best": self.best(n)}


class Infeasible(ValueError):
    """No scheme meets the constraints; the message names the constraint that fails."""


def search(cons: Constraints, objective: str = "paper", limit: int = 2_000_000,
           symmetry: bool = True, source: str = "quadrature", raise_empty: bool = True,
           _inner: bool = False) -> SearchResult:
    """Enumerate every sequence meeting ``cons``, rank by ``objective``.

    ``limit`` caps the number of complete sequences materialised (the count is then a lower
    bound). Raises :class:`Infeasible` (a ``ValueError``) naming the first constraint that
    leaves nothing, if nothing is found and ``raise_empty``.
    """
    if objective not in OBJECTIVES:
        raise ValueError(f"unknown objective {objective!r}; known: {', '.join(OBJECTIVES)}")
    if not isinstance(limit, (int, np.integer)) or limit < 1:
        raise ValueError(f"limit must be a positive integer, got {limit!r}")
    key = (cons, objective, int(limit), bool(symmetry), source)
    if key not in _RESULTS:
        loose = replace(cons, odd_min=None, odd_max=None, odd_relations=(),
                        exclude_blocks_of=())
        lkey = (loose, objective, int(limit), bool(symmetry), source)
        base = _RESULTS.get(lkey)
        if base is not None and base.found_exact and loose != cons:
            # the extra constraints only filter complete sequences: reuse the cached set
            t0 = time.perf_counter()
            ok = (check_constraints(base.codes, cons, base.table) if base.found
                  else np.zeros(0, bool))
            counts = dict(base.counts)
            counts["admissible"] = int(ok.sum())
            _RESULTS[key] = SearchResult(
                cons, objective, base.table, base.codes[ok], int(ok.sum()), True, base.space,
                base.generated, base.seconds + time.perf_counter() - t0, counts,
                {k: v[ok] for k, v in base.metrics.items()},
                "" if ok.any() else "nothing was found")
        else:
            _RESULTS[key] = _search(cons, objective, limit, symmetry, source)
    res = _RESULTS[key]
    if not res.found and not _inner and not res.message.startswith(("infeasible", "nothing was found within")):
        res.message = _diagnose_walk(cons, limit)
    if not res.found and raise_empty and not _inner:
        raise Infeasible(res.message)
    return res


_RESULTS: dict = {}


def _search(cons, objective, limit, symmetry, source):
    t0 = time.perf_counter()
    table = move_table(cons.moves, cons.reading, source)
    stats = _Stats()
    counts: dict = {}
    N, L = cons.positions, cons.block_length
    nblk = N // L
    B = cons.bound
    which = cons.block_cancels if cons.block else "full"
    cancel_blocks = bool(cons.block) or cons.cycle_cancels
    if cons.reading == "imu":
        symmetry = False  # the sign symmetry argument is made for base/gimbal readings
    fb = forbidden_blocks(cons.exclude_blocks_of, L, table) if cons.exclude_blocks_of else None

    # -- admissible blocks per start state (cached by the state) ----------------------------
    cache: dict = {}

    def blocks(state, first_block):
        key = (tuple(state), first_block)
        if key not in cache:
            st, e, c = _blocks_from(table, [state], L, cons, which, stats,
                                    canonical=symmetry and first_block, cancel=cancel_blocks,
                                    distinct=cons.distinct_stops)
            if fb is not None and len(c):
                g = _gimbal_codes_from(table, c, np.tile(state, (len(c), 1))).astype(np.uint8)
                keep = np.array([r.tobytes() not in fb for r in g], bool)
                c, e = c[keep], e[keep]
            cache[key] = (e, c)
        return cache[key]

    # -- chain the blocks: forward expansion with backward reachability -----------------------
    zero = np.array([0, 0, 0, 0], np.int64)
    frontier = [(zero, np.zeros((1, 0), np.uint8))]
    truncated = False
    for k in range(nblk):
        last = k == nblk - 1
        new = []
        total = 0
        for state, pref in frontier:
            e, c = blocks(state, k == 0)
            if last and cons.closed:
                sel = np.all(e == zero, axis=1)
                e, c = e[sel], c[sel]
            if not len(c):
                continue
            # group by end state
            ek = _state_key(e[:, 0], e[:, 1], e[:, 2], e[:, 3], B)
            for u in np.unique(ek):
                sel = ek == u
                cc = c[sel]
                rows = np.hstack([np.repeat(pref, len(cc), axis=0),
                                  np.tile(cc, (len(pref), 1))])
                total += len(rows)
                new.append((e[sel][0], rows))
        counts[f"after block {k + 1}"] = int(sum(len(r) for _, r in new))
        # merge identical states
        merged: dict = {}
        for st_, rows in new:
            merged.setdefault(tuple(st_), []).append(rows)
        frontier = [(np.array(s_), np.vstack(r)) for s_, r in merged.items()]
        if sum(len(r) for _, r in frontier) > limit:
            truncated = True
            kept, acc = [], 0
            for s_, r in frontier:
                if acc >= limit:
                    break
                kept.append((s_, r[:limit - acc]))
                acc += len(kept[-1][1])
            frontier = kept
        if not frontier:
            break
    codes = (np.vstack([r for _, r in frontier]) if frontier
             else np.zeros((0, N), np.uint8))
    if cons.closed and len(codes):
        codes = codes[check_closed(table, codes)]
    if cons.block_offset == "any":
        if symmetry and len(codes):
            codes = orbit(codes, table)
        ob = offset_block_sequences(N, L, cons.moves, cons.reading,
                                    cons.max_angle_deg or 90.0 * B)
        extra = ob["sequences"]
        stats.generated += ob["generated"]
        counts["aligned chains"] = int(len(codes))
        counts["chains cut at an offset"] = len(extra)
        if extra:
            codes = np.vstack([codes.reshape(-1, N), sequences_to_codes(extra, table.letters)])
        codes = np.unique(codes, axis=0)
        symmetry = False
    counts["chained (canonical)" if symmetry else "chained"] = int(len(codes))
    # -- whole-sequence constraints: the sign-invariant ones first, then expand the orbits --
    inv = replace(cons, odd_min=None, odd_max=None, odd_relations=())
    if len(codes):
        codes = codes[check_constraints(codes, inv, table, fb)]
        counts["meeting the sign-invariant constraints" + (" (canonical)" if symmetry else "")
               ] = int(len(codes))
    if symmetry and len(codes):
        codes = orbit(codes, table)
        counts["after symmetry expansion"] = int(len(codes))
    if len(codes) and (cons.odd_min is not None or cons.odd_max is not None
                       or cons.odd_relations):
        codes = codes[check_constraints(codes, cons, table, fb)]
    counts["admissible"] = int(len(codes))
    found = int(len(codes))
    metrics = {"max": np.zeros((0, 4, 3)), "mean": np.zeros((0, 4, 3))}
    if found:
        metrics = metrics_array(codes, table)
        if objective in VELOCITY_OBJECTIVES:
            metrics.update(velocity_array(codes, table, cons.reading))
        order = _rank(objective_value(metrics, objective), codes)
        codes = codes[order]
        metrics = {k: v[order] for k, v in metrics.items()}
    res = SearchResult(cons, objective, table, codes.astype(np.uint8), found, not truncated,
                       space_size(N, cons.moves, cons.reading, cons.max_angle_deg),
                       stats.generated, time.perf_counter() - t0, counts, metrics)
    if not found:
        res.message = ("nothing was found within the search limit (the enumeration was "
                       "truncated); raise the limit" if truncated else "nothing was found")
    return res


def check_closed(table, codes):
    _, _, a, b = _walk(table, codes)
    theta = _listed(table, codes)
    return (a == 0) & (b == 0) & np.all(theta[:, -1] == 0, axis=1)


def _gimbal_codes_from(table, codes, starts):
    A, Bb, _, _ = _walk_from(table, codes, starts)
    c = codes.astype(np.int64)
    return table.laxis[c] * 16 + table.gdelta[A, Bb, c] + 8


def orbit(codes: np.ndarray, table: MoveTable) -> np.ndarray:
    """Expand sequences by the sign symmetries (z senses reversed, y senses reversed, both);
    duplicates removed, order: the inputs first."""
    codes = np.asarray(codes, dtype=np.uint8)
    letters = table.letters
    flips = []
    for fz in (False, True):
        for fy in (False, True):
            lut = np.arange(len(letters))
            for i, c in enumerate(letters):
                ax, deg = LETTERS[c]
                if (ax == "z" and fz) or (ax == "y" and fy):
                    target = next(k for k, v in LETTERS.items() if v == (ax, -deg))
                    if target not in letters:
                        raise ValueError("the move set is not closed under sense reversal")
                    lut[i] = letters.index(target)
            flips.append(lut[codes.astype(np.int64)].astype(np.uint8))
    allc = np.vstack(flips)
    _, idx = np.unique(allc, axis=0, return_index=True)
    return allc[np.sort(idx)]


def _diagnose_walk(cons: Constraints, limit: int) -> str:
    """Add the constraints one at a time (bound+closure+cancellation first) and report the
    first one after which nothing is left."""
    steps = []
    c = Constraints(cons.positions, cons.moves, cons.reading, cons.max_angle_deg,
                    closed=cons.closed, block=cons.block, block_cancels=cons.block_cancels,
                    cycle_cancels=cons.cycle_cancels)
    steps.append(("bound, closure and cancellation (" + c.describe() + ")", c))
    for name, kw in (("distinct stops", {"distinct_stops": cons.distinct_stops}),
                     ("max_run", {"max_run": cons.max_run}),
                     ("reciprocating", {"reciprocating": cons.reciprocating}),
                     ("no_reversal", {"no_reversal": cons.no_reversal}),
                     ("odd-symmetry count", {"odd_min": cons.odd_min, "odd_max": cons.odd_max,
                                             "odd_cross_axis_only": cons.odd_cross_axis_only}),
                     ("required odd-symmetric relations", {"odd_relations": cons.odd_relations}),
                     ("exclusion of reference blocks",
                      {"exclude_blocks_of": cons.exclude_blocks_of})):
        nc = replace(steps[-1][1], **kw)
        if nc != steps[-1][1]:
            steps.append((name, nc))
    prev = None
    for name, c in steps:
        r = search(c, limit=limit, raise_empty=False, _inner=True)
        if r.found == 0:
            if prev is None:
                return (f"infeasible: no sequence meets {name}"
                        + ("" if r.found_exact else " within the search limit"))
            return (f"infeasible: the constraint '{name}' cannot be met together with the "
                    f"others ({prev} sequences met the constraints before it)")
        prev = r.found
    return "nothing was found"


# ------------------------------------------------------------------------------------------
# Catalogue
# ------------------------------------------------------------------------------------------
def catalogue_csv(scheme: Scheme, name: str | None = None, status: str | None = None,
                  source: str | None = None, option: int | None = None,
                  aliases: tuple[str, ...] | None = None, notes: str | None = None) -> str:
    """The catalogue CSV text of a scheme (format of :func:`rinslib.schemes.scheme_to_csv`),
    with optional overrides of its name and provenance fields."""
    kw = {k: v for k, v in dict(name=name, status=status, source=source, option=option,
                                aliases=aliases, notes=notes).items() if v is not None}
    return scheme_to_csv(replace(scheme, **kw))


def save_to_catalogue(scheme, name: str, folder: str | Path | None = None,
                      overwrite: bool = False, **fields) -> Path:
    """Write ``scheme`` as ``<folder>/<name>.csv`` (default folder: ``data/schemes``) and
    clear the catalogue cache, so that ``rinslib.get_scheme(name)`` finds it at once.

    ``scheme``: a :class:`Scheme` or a letter string (read as ``base``, status ``user``).
    ``fields`` override ``status``, ``source``, ``option``, ``aliases``, ``notes``.
    Refuses to overwrite an existing file unless ``overwrite``.
    """
    import importlib
    import re

    cat = importlib.import_module("rinslib.catalogue")

    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_.-]*", name):
        raise ValueError(f"catalogue name must be letters, digits, '-', '_' or '.', got {name!r}")
    if not isinstance(scheme, Scheme):
        scheme = Scheme.from_sequence(str(scheme), name=name, status="user",
                                      source="rinslib.design.save_to_catalogue")
    folder = Path(folder) if folder is not None else cat.data_dir() / "schemes"
    if not folder.is_dir():
        raise ValueError(f"the catalogue folder {folder} does not exist")
    path = folder / f"{name}.csv"
    if path.exists() and not overwrite:
        raise ValueError(f"{path} exists; pass overwrite=True to replace it")
    path.write_text(catalogue_csv(scheme, name=name, **fields), encoding="utf-8")
    cat.catalogue.cache_clear()
    return path


def offset_block_sequences(positions: int = 64, block: int = 16, moves: str = "90",
                           reading: str = "base", max_angle_deg: float = 180.0,
                           block_cancels: str = "full") -> dict:
    """Sequences whose blocks cancel at a non-zero alignment offset.

    "Every ``block`` positions" need not start at position 1: the repeated cycle may be
    cut anywhere. This enumerates every chain of cancelling blocks that starts from any
    listed-sum state ``(cz, cy)`` within the bound, cuts it cyclically at every offset
    o = 1 .. block-1, reads the result from alpha = beta = 0 with zero listed sums, and
    keeps those that are realisable, closed and within the bound. Returns ``{'blocks_per_
    state': {(cz, cy): n}, 'sequences': [...], 'offsets': {o: n}}``.
    """
    table = move_table(moves, reading)
    B = round(max_angle_deg / 90)
    cons = Constraints(block, moves, reading, max_angle_deg, closed=False, block=block,
                       block_cancels=block_cancels, cycle_cancels=False)
    nblk = positions // block
    per, found, offsets = {}, set(), {}
    stats = _Stats()
    for cz in range(-B, B + 1):
        for cy in range(-B, B + 1):
            st = np.array([[cz % 4, 0, cz, cy]])
            _, e, c = _blocks_from(table, st, block, cons, block_cancels, stats, False)
            closed = np.all(e == st, axis=1)
            per[(cz, cy)] = int(len(c))
            c = c[closed]
            if not len(c):
                continue
            idx = np.array(np.meshgrid(*[np.arange(len(c))] * nblk, indexing="ij")).reshape(
                nblk, -1).T
            chains = np.hstack([c[idx[:, k]] for k in range(nblk)])
            for o in range(1, block):
                rot = np.roll(chains, -o, axis=1)
                ok = np.zeros(len(rot), bool)
                valid = np.ones(len(rot), bool)
                a = np.zeros(len(rot), np.int64)
                b = np.zeros(len(rot), np.int64)
                r64 = rot.astype(np.int64)
                for k in range(positions):
                    valid &= table.valid[a, b, r64[:, k]]
                    m = np.where(valid, r64[:, k], 0)
                    a, b = table.next_a[a, b, m], table.next_b[a, b, m]
                vi = np.nonzero(valid)[0]
                if len(vi):
                    ok[vi] = check_constraints(rot[vi], Constraints(
                        positions, moves, reading, max_angle_deg, cycle_cancels=False), table)
                for row in rot[ok]:
                    key = row.tobytes()
                    if key not in found:
                        found.add(key)
                        offsets[o] = offsets.get(o, 0) + 1
    seqs = codes_to_sequences(np.array([np.frombuffer(k, np.uint8) for k in sorted(found)])
                              .reshape(len(found), positions), table.letters) if found else []
    return {"blocks_per_state": per, "sequences": seqs, "offsets": offsets,
            "generated": stats.generated}


def cancelling_offsets(codes, L: int, table: MoveTable, which: str = "full") -> np.ndarray:
    """Boolean (n, L): whether the cyclic L-blocks starting at offset o (o = 0 .. L-1) of
    the repeated cycle all cancel ``which`` terms (exact integers; o = 0 is the aligned
    case of :func:`rinslib.properties.compensation_period`)."""
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    if N % L:
        raise ValueError(f"block length {L} does not divide {N}")
    A, B, aN, bN = _walk(table, codes)
    src = table.ints_full if which == "full" else table.ints_dwell
    ints = src[A, B, codes]                                # (n, N, d); cycle repeats
    if not (np.all(aN == 0) and np.all(bN == 0)):
        raise ValueError("cancelling_offsets needs closed cycles")
    out = np.zeros((n, L), bool)
    for o in range(L):
        r = np.roll(ints, -o, axis=1).reshape(n, N // L, L, -1).sum(axis=2)
        out[:, o] = np.all(r == 0, axis=(1, 2))
    return out


# ------------------------------------------------------------------------------------------
# The reconstructions of Options 3 and 5 (the formalisations are documented here)
# ------------------------------------------------------------------------------------------
#: Option 3 (ref [25], 16 positions): "rotation-axis switching" = the axis changes at least
#: every second move (``max_run=2``; strict alternation, ``max_run=1``, is infeasible with
#: full cancellation, see the book); "reciprocating rotation" = each axis swings back and
#: forth between 0 and +-180 deg (the 180-deg bound with 180-deg moves from 0 enforces it;
#: strict sense alternation per axis is infeasible); 180-deg moves A-D like every 16-position
#: scheme of the paper; closed; drift, scale-factor and installation terms cancel over the
#: cycle; not Option 1 or Option 2 or a mirror / relabelling of them.
OPTION3 = Constraints(16, "180", max_run=2, block=16,
                      exclude_blocks_of=("option1", "option2"))

#: Option 5 (the paper's 64-position scheme): moves E-H; |listed cumulative| <= 180 deg;
#: closed; "full error compensation every 16 positions" = every 16 consecutive positions of
#: the repeated cycle, cut at some position, cancel drift (stops and moves), scale-factor
#: and installation terms (the aligned cut 0 only admits option4's blocks, which the
#: paper excludes); odd-symmetry count (rinslib.properties definition) = 12; "not merely a
#: permutation of the 16- or 32-position sequences" = neither the aligned 16-blocks nor the
#: cancelling ones are 16-blocks of option4 (= option2 split) or of a mirror / z<->y
#: relabelling of it.
OPTION5 = Constraints(64, "90", block=16, block_offset="any", odd_min=12, odd_max=12,
                      exclude_blocks_of=("option4",))

#: The alternative reading of Option 5 kept for comparison: aligned 16-blocks balance only
#: the dwell orientations, the whole 64-cycle cancels the rest.
OPTION5_DWELL = Constraints(64, "90", block=16, block_cancels="dwell", odd_min=12, odd_max=12,
                            exclude_blocks_of=("option4",))

RECONSTRUCTION_OBJECTIVE = "paper"


def reconstruct(option: int, **kw) -> SearchResult:
    """Run the documented search for Option 3 or 5 (``OPTION3`` / ``OPTION5``)."""
    cons = {3: OPTION3, 5: OPTION5}.get(option)
    if cons is None:
        raise ValueError(f"only options 3 and 5 are reconstructed by search, got {option!r}")
    return search(cons, objective=kw.pop("objective", RECONSTRUCTION_OBJECTIVE), **kw)


def reconstructed_scheme(result: SearchResult, option: int) -> Scheme:
    """The catalogue entry of a reconstruction: rank 1 of ``result``, status
    ``reconstructed``, source naming the criterion and the number of alternatives."""
    names = {3: ("option3", ("redundant-16", "option-3", "o3"),
                 "Chen et al. 2026 ref [25] (Micromachines 2023 14(2) 351, "
                 "doi:10.3390/mi14020351); the sequence is not public."),
             5: ("option5", ("64-position", "option-5", "o5"),
                 "Chen et al. 2026 Table 2 (the paper own 64-position scheme); the sequence is "
                 "not public.")}
    name, aliases, ref = names[option]
    src = (f"{ref} RECONSTRUCTED by the rinslib.design search (issue 6): {result.found} "
           f"sequences meet [{result.constraints.describe()}]; this is rank 1 by objective "
           f"{result.objective!r} ({OBJECTIVES[result.objective]}); the other "
           f"{result.found - 1} admissible alternatives are listed in the book chapter "
           "Designing a rotation scheme.")
    notes = ("RECONSTRUCTION, not the paper table: one of several sequences that meet every "
             "stated property; the choice among them is by the stated objective.")
    if result.constraints.block_offset == "any":
        off = cancelling_offsets(result.codes[:1], result.constraints.block, result.table)[0]
        cuts = ", ".join(str(int(o)) for o in np.nonzero(off)[0])
        notes += (f" Its {result.constraints.block}-position blocks cancel fully when the "
                  f"repeated cycle is cut after position(s) {cuts} (so the aligned "
                  "compensation period from position 1 is the whole cycle); the listed "
                  "cumulative angle stays within the bound from position 1.")
    return result.scheme(0, name=name, status="reconstructed", source=src, option=option,
                         aliases=aliases, notes=notes)


# ------------------------------------------------------------------------------------------
# Studies used by the book chapter "Designing a rotation scheme"
# ------------------------------------------------------------------------------------------
#: the four relations the paper quotes from its Fig. 5 (axis in, axis out, center)
FIG5_RELATIONS = (("z", "y", 18), ("z", "y", 17), ("y", "z", 18), ("y", "z", 17))


def option5_interpretations(limit: int = 5_000_000) -> list[dict]:
    """How many 64-position E-H schemes meet each reading of "full error compensation every
    16 positions", before and after the exclusion of option4's blocks and the odd-symmetry
    count 12, and with the four Fig. 5 relations."""
    rows = []
    readings = {
        "A: aligned 16-blocks cancel everything": dict(block=16),
        "B: 16-blocks cancel everything at some cut of the cycle": dict(block=16,
                                                                       block_offset="any"),
        "C: aligned 16-blocks balance the dwell orientations, the 64-cycle cancels the rest":
            dict(block=16, block_cancels="dwell"),
        "B and C together": dict(block=16, block_offset="any", dwell_block=16),
    }
    for name, kw in readings.items():
        row = {"reading": name}
        base = search(Constraints(64, "90", **kw), limit=limit, raise_empty=False, _inner=True)
        row["admissible"] = base.found
        for label, extra in (("not a permutation", {"exclude_blocks_of": ("option4",)}),
                             ("not a permutation, odd = 12", {"exclude_blocks_of": ("option4",),
                                                              "odd_min": 12, "odd_max": 12}),
                             ("with the 4 Fig. 5 relations", {"odd_relations": FIG5_RELATIONS})):
            c = Constraints(64, "90", **kw, **extra)
            row[label] = int(check_constraints(base.codes, c, base.table).sum()) if base.found \
                else 0
        rows.append(row)
    return rows


def dominates(m1: dict, m2: dict, types=("drift", "scale", "install"), tol=1e-9) -> bool:
    """Whether metrics ``m1`` are <= ``m2`` on every max and mean of ``types`` and axes, and
    < on at least one (Pareto dominance on the paper's own metrics)."""
    keys = [f"{s}_{t}_{a}" for s in ("max", "mean") for t in types for a in AXES3]
    le = all(m1[k] <= m2[k] + tol for k in keys)
    lt = any(m1[k] < m2[k] - tol for k in keys)
    return le and lt


BEYOND_SPACES = {
    "16 x E-H, cycle cancels": Constraints(16, "90"),
    "16 x A-D, cycle cancels": Constraints(16, "180"),
    "32 x E-H, aligned 16-blocks cancel": Constraints(32, "90", block=16),
    "32 x E-H, aligned 16-blocks dwell-balanced, cycle cancels": Constraints(
        32, "90", block=16, block_cancels="dwell"),
    "48 x E-H, aligned 16-blocks cancel": Constraints(48, "90", block=16),
    "64 x E-H, aligned 16-blocks cancel": Constraints(64, "90", block=16),
    "64 x E-H, 16-blocks cancel at some cut": Constraints(64, "90", block=16,
                                                          block_offset="any"),
    "64 x E-H, aligned 16-blocks dwell-balanced, cycle cancels": Constraints(
        64, "90", block=16, block_cancels="dwell"),
}


def beyond_paper(reference: Scheme | str = "option5", spaces: dict | None = None,
                 objective: str = "paper", top: int = 3) -> list[dict]:
    """Search each space of ``spaces`` (default :data:`BEYOND_SPACES`) for schemes that
    Pareto-dominate ``reference`` on the max and mean drift, scale-factor and installation
    residuals; per space: how many were searched, how many dominate, how many are better on
    ``objective``, and the best ``top`` dominating ones."""
    from .catalogue import resolve_scheme

    ref = resolve_scheme(reference) if not isinstance(reference, Scheme) else reference
    mref = scheme_metrics(ref)
    vref = objective_value({"max": np.array([[[mref[f"max_{t}_{a}"] for a in AXES3]
                                              for t in ERROR_TYPES]]),
                            "mean": np.array([[[mref[f"mean_{t}_{a}"] for a in AXES3]
                                               for t in ERROR_TYPES]])}, objective)[0]
    out = []
    for name, cons in (spaces or BEYOND_SPACES).items():
        r = search(cons, objective=objective, raise_empty=False, _inner=True)
        v = objective_value(r.metrics, objective) if r.found else np.zeros((0,))
        dom = [k for k in range(r.found) if dominates(r.metrics_of(k), mref)]
        if v.ndim == 2 and len(v):
            better = int(sum(tuple(np.round(x, 9)) < tuple(np.round(vref, 9)) for x in v))
        else:
            better = int(np.sum(np.round(v, 9) < np.round(vref, 9)))
        out.append({"space": name, "positions": cons.positions, "admissible": r.found,
                    "dominate the reference": len(dom), "better objective": better,
                    "best": [{"sequence": r.sequences[k], "metrics": r.metrics_of(k)}
                             for k in dom[:top]]})
    return out


def linear_indicators(schemes, errors="default", case: str = "b", metric: str = "max_rms",
                      hours: float = 24.0, turntable=None) -> np.ndarray:
    """The 24 h indicators of the linear error model (:func:`rinslib.errormodel.analyse`)
    for each scheme (Scheme, catalogue name or letter string), shape (n, 7), in the order of
    :data:`rinslib.errormodel.INDICATORS`, SI units (m, m/s, rad).

    ``case`` ``"b"``: constant errors drawn per run with standard deviations ``errors``;
    ``metric``: a key of :func:`rinslib.errormodel.table6_expected` (default ``max_rms``,
    the RMS over runs of the indicator curve's maximum-over-time envelope).
    """
    from . import errormodel
    from .catalogue import resolve_scheme
    from .sensors import SensorErrors

    se = SensorErrors.from_json(errors)
    out = []
    for s in schemes:
        sc = s if isinstance(s, Scheme) else resolve_scheme(s)
        r = errormodel.analyse(sc, se, turntable=turntable, hours=hours, case=case)
        if metric not in r["expected"]:
            raise ValueError(f"unknown metric {metric!r}; known: {', '.join(r['expected'])}")
        out.append(np.asarray(r["expected"][metric], dtype=float))
    return np.array(out).reshape(len(out), -1)
