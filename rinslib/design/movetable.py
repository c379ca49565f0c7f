"""The per-``(a, b, letter)`` move table of the scheme-design search.

Every move is a multiple of a quarter turn, so the gimbal state is ``(a, b)`` = (alpha, beta)
in quarter turns mod 4 and a move's contribution depends only on that state and the letter:
the stop orientation ``C_p^b``, the drift integral ``J`` (rad per rad/s of rate) and the
scale-factor/installation tensor ``K`` (rad), from :func:`rinslib.quadrature.move_integrals`
or the closed forms (``source="modulation"``). Each entry is exactly ``p + q pi/2`` with small
integers; the table stores them and a random 64-bit linear hash of the term vectors. Which
letters the gimbal can perform where is :func:`rinslib.schemes.reading_sign`
(book/conventions.md, "Frames, letters and readings").
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np

from ..closed_forms import closed_move_integrals
from ..quadrature import move_integrals
from ..schemes import LETTERS, READINGS, GimbalPath, reading_sign

__all__ = ["QUARTER", "ERROR_TYPES", "AXES3", "letters_of", "quarter_turn_sign", "MoveTable",
           "move_table", "sequences_to_codes", "codes_to_sequences", "walk", "listed_sums",
           "gimbal_codes"]

QUARTER = math.pi / 2
"""A quarter turn (rad)."""
_MOVE_SETS = {"90": "EFGH", "180": "ABCD", "both": "ABCDEFGH"}
"""Named move sets: quarter turns E-H, half turns A-D, or both."""
ERROR_TYPES = ("drift", "scale", "install", "dwell")
"""The residual types of the metrics, in the order of the metric arrays."""
AXES3 = ("x", "y", "z")
"""The IMU axes of the metric arrays."""
_SAMPLES = 8
"""Samples per move of the ``max`` metrics (fractions 1/8 .. 1 of the move)."""


def letters_of(moves: str) -> str:
    """Letters of a move set: ``"90"`` (E-H), ``"180"`` (A-D), ``"both"`` or distinct letters."""
    if moves in _MOVE_SETS:
        return _MOVE_SETS[moves]
    letters = "".join(moves.split()).upper()
    if not letters or any(c not in LETTERS for c in letters) or len(set(letters)) != len(letters):
        raise ValueError(f"move set must be one of {', '.join(_MOVE_SETS)} or distinct letters "
                         f"A-H, got {moves!r}")
    return letters


def quarter_turn_sign(reading: str, axis: str, a: int, b: int) -> int | None:
    """Gimbal sign (+1/-1) of an ``axis`` letter at alpha = a pi/2, beta = b pi/2 in a
    reading, None where the gimbal cannot perform it (:func:`rinslib.schemes.reading_sign`).
    """
    return reading_sign(reading, axis, (a % 4) * QUARTER, (b % 4) * QUARTER)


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


@dataclass(frozen=True)
class MoveTable:
    """Precomputed per-``(a, b, letter)`` data (``a, b`` gimbal quarter turns mod 4).

    Arrays are indexed ``[a, b, m]`` (m = index of the letter in ``letters``) and are
    read-only.

    Attributes
    ----------
    letters, reading, source : str
        The move set's letters, the reading and the contribution source.
    valid : numpy.ndarray
        bool (4, 4, nm): whether the gimbal can perform the letter at (a, b).
    next_a, next_b : numpy.ndarray
        int64 (4, 4, nm): gimbal state after the move (quarter turns mod 4).
    gdelta : numpy.ndarray
        int64 (4, 4, nm): gimbal increment (quarter turns, signed).
    laxis, lq : numpy.ndarray
        int64 (nm,): per letter, the listed axis (0 = z, 1 = y) and quarter turns.
    stop : numpy.ndarray
        (4, 4, nm, 3, 3): DCM ``C_p^b`` at the stop after the move.
    J : numpy.ndarray
        (4, 4, nm, 3, 3): drift integral of the move (rad per rad/s of rate).
    K : numpy.ndarray
        (4, 4, nm, 3, 3, 3): scale-factor/installation tensor of the move (rad).
    ints_full, ints_dwell : numpy.ndarray
        int64 (4, 4, nm, 90) and (4, 4, nm, 18): the exact integer form ``p, q`` (entry
        ``p + q pi/2``) of the full (stop, J, K) and the dwell (stop) term vectors.
    h_full, h_dwell : numpy.ndarray
        uint64 (4, 4, nm): linear 64-bit hashes of those term vectors.
    resid : numpy.ndarray
        (4, 4, nm, 8, 4, 3): residual increments within the move at fractions
        1/8 .. 1 for the error types of :data:`ERROR_TYPES` (``dwell`` only at the end).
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

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, np.ndarray):
                v.flags.writeable = False

    def index(self, letter: str) -> int:
        """Index of ``letter`` in :attr:`letters`.

        Parameters
        ----------
        letter : str
            One letter A-H of the move set.

        Returns
        -------
        int
            Its code ``m`` in the arrays of the table.
        """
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
    elif source == "modulation":
        J, K = closed_move_integrals(path)
    else:
        raise ValueError(f"unknown contribution source {source!r}; use 'quadrature' or "
                         "'modulation'")
    return path.stop_dcm()[0], J[0], K[0]


@lru_cache(maxsize=16)
def move_table(moves: str = "90", reading: str = "base", source: str = "quadrature",
               seed: int = 20260613) -> MoveTable:
    """The per-move contribution table of a move set in a reading (cached, read-only).

    Parameters
    ----------
    moves : str
        Move set (:func:`letters_of`).
    reading : str
        ``"base"``, ``"imu"`` or ``"gimbal"``.
    source : str
        ``"quadrature"`` (:func:`rinslib.quadrature.move_integrals`) or ``"modulation"``
        (the closed forms, :func:`rinslib.closed_forms.closed_move_integrals`), unit rate (1 rad/s).
    seed : int
        Seed of the random odd 64-bit weights of the linear hashes.

    Returns
    -------
    MoveTable
        The table; the same object for the same arguments (a bounded cache).
    """
    letters = letters_of(moves)
    if reading not in READINGS:
        raise ValueError(f"unknown reading {reading!r}; known: {', '.join(READINGS)}")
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
    ones, A = np.ones(3), np.ones((3, 3)) - np.eye(3)   # all six misalignments = 1
    for a in range(4):
        for b in range(4):
            for m in range(nm):
                ax = int(laxis[m])
                s = quarter_turn_sign(reading, "zy"[ax], a, b)
                if s is None:
                    continue
                q = s * int(lq[m])
                valid[a, b, m] = True
                gd[a, b, m] = q
                na[a, b, m] = (a + q) % 4 if ax == 0 else a
                nb[a, b, m] = (b + q) % 4 if ax == 1 else b
                stop[a, b, m], J[a, b, m], K[a, b, m] = _move_terms(a, b, ax, q, source)
                for k in range(_SAMPLES):
                    _, j, kk = _move_terms(a, b, ax, q, source, (k + 1) / _SAMPLES)
                    resid[a, b, m, k, 0] = j @ ones
                    resid[a, b, m, k, 1] = np.einsum("ijj->i", kk)
                    resid[a, b, m, k, 2] = np.einsum("ijl,jl->i", kk, A)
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


def sequences_to_codes(seqs, letters: str) -> np.ndarray:
    """Letter strings to a code array.

    Parameters
    ----------
    seqs : iterable of str
        Sequences of equal length, e.g. ``"E G F ..."`` (spaces ignored).
    letters : str
        The move set's letters (:attr:`MoveTable.letters`).

    Returns
    -------
    numpy.ndarray
        uint8 codes (n, N): the index of each letter in ``letters``.
    """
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
    """Code array to letter strings (the inverse of :func:`sequences_to_codes`).

    Parameters
    ----------
    codes : numpy.ndarray
        Integer codes (n, N).
    letters : str
        The move set's letters.

    Returns
    -------
    list of str
        One space-separated sequence per row.
    """
    lut = np.array(list(letters))
    return [" ".join(r) for r in lut[np.asarray(codes, dtype=np.int64)]]


def walk(table: MoveTable, codes: np.ndarray, starts: np.ndarray | None = None):
    """Gimbal states before every move of many sequences.

    Parameters
    ----------
    table : MoveTable
        The move table of the sequences' move set and reading.
    codes : numpy.ndarray
        Letter codes (n, N).
    starts : numpy.ndarray, optional
        Start states (n, >= 2), columns ``a, b`` in quarter turns; default all zero.

    Returns
    -------
    tuple of numpy.ndarray
        ``(A, B, a_end, b_end)``: the gimbal quarter turns before every move, (n, N) each,
        and after the last move, (n,) each. ``ValueError`` if a move cannot be performed.
    """
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    if starts is None:
        a, b = np.zeros(n, np.int64), np.zeros(n, np.int64)
    else:
        st = np.asarray(starts, dtype=np.int64)
        a, b = st[:, 0].copy(), st[:, 1].copy()
    A = np.empty((n, N), np.int64)
    B = np.empty((n, N), np.int64)
    for k in range(N):
        A[:, k], B[:, k] = a, b
        m = codes[:, k]
        if not table.valid[a, b, m].all():
            raise ValueError(f"move {k + 1} cannot be performed in the {table.reading} reading")
        a, b = table.next_a[a, b, m], table.next_b[a, b, m]
    return A, B, a, b


def listed_sums(table: MoveTable, codes: np.ndarray) -> np.ndarray:
    """Listed running sums (the paper's cumulative angle) of many sequences.

    Parameters
    ----------
    table : MoveTable
        The move table of the sequences' move set.
    codes : numpy.ndarray
        Letter codes (n, N).

    Returns
    -------
    numpy.ndarray
        int64 (n, N+1, 2): running sums of the listed z and y angles in quarter turns,
        starting at 0.
    """
    codes = np.asarray(codes, dtype=np.int64)
    inc = np.zeros(codes.shape + (2,), np.int64)
    ax, q = table.laxis[codes], table.lq[codes]
    inc[..., 0] = np.where(ax == 0, q, 0)
    inc[..., 1] = np.where(ax == 1, q, 0)
    out = np.zeros((codes.shape[0], codes.shape[1] + 1, 2), np.int64)
    out[:, 1:] = np.cumsum(inc, axis=1)
    return out


def gimbal_codes(table: MoveTable, codes: np.ndarray,
                 starts: np.ndarray | None = None) -> np.ndarray:
    """Physical gimbal increment of every move (n, N): ``axis * 16 + quarter turns + 8``
    (axis 0 = alpha, 1 = beta), for block comparisons.
    """
    A, B, _, _ = walk(table, codes, starts)
    codes = np.asarray(codes, dtype=np.int64)
    return table.laxis[codes] * 16 + table.gdelta[A, B, codes] + 8
