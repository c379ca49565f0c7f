"""Constraint sets of the scheme-design search and their vectorised checks.

:class:`Constraints` states what an admissible sequence meets (each constraint in the package
docstring); :func:`check_constraints` is the search's own fast verdict on many sequences,
cross-checked in the tests against the independent code of :mod:`rinslib.properties`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..catalogue import resolve_scheme
from ..schemes import READINGS, Scheme
from ..validation import finite_number
from .movetable import (QUARTER, MoveTable, gimbal_codes, letters_of, listed_sums, move_table,
                        sequences_to_codes, walk)

__all__ = ["Constraints", "check_constraints", "forbidden_blocks", "odd_counts",
           "local_rules_ok", "cancelling_offsets"]

_CHECK_CHUNK = 20000
"""Sequences per batch of :func:`check_constraints` (memory only)."""


@dataclass(frozen=True)
class Constraints:
    """A constraint set for :func:`rinslib.design.search`.

    Parameters
    ----------
    positions : int
        Number of moves (positions) of the cycle.
    moves : str
        Move set (:func:`rinslib.design.movetable.letters_of`): ``"90"``, ``"180"``,
        ``"both"`` or letters.
    reading : str
        ``"base"``, ``"imu"`` or ``"gimbal"``.
    max_angle_deg : float or None
        Bound on |listed running sum| on both axes (deg, a multiple of 90); ``None``:
        unbounded.
    closed : bool
        Orientation and listed sums return to zero over the cycle.
    block, block_cancels, block_offset : int or None, str, int or str
        Every ``block``-block cancels ``"full"`` (drift over stops and moves, scale-factor
        and installation terms) or ``"dwell"`` (stop orientations); aligned with position 1
        (``block_offset=0``) or at some cut of the repeated cycle (``"any"``).
    dwell_block : int or None
        Every aligned ``dwell_block``-block balances the dwell orientations.
    cycle_cancels : bool
        The whole cycle cancels the full set of terms.
    distinct_stops : bool
        Every block stops once at each of the 16 gimbal orientations.
    max_run, reciprocating, no_reversal : int or None, bool, bool
        Alternation rules: at most ``max_run`` consecutive moves about one axis;
        consecutive moves about one axis alternate in sense; no move undoes the previous.
    odd_min, odd_max, odd_cross_axis_only : int or None, int or None, bool
        Bounds on :func:`rinslib.properties.odd_symmetry_count` (cross-axis count only).
    odd_relations : tuple of (str, str, int)
        Odd-symmetric relations that must be present: (axis in, axis out, center position).
    exclude_blocks_of : tuple of str
        Reference schemes (catalogue names) whose blocks, mirrors and relabellings may not
        be a block of the result.

    Returns
    -------
    Constraints
        A frozen, validated constraint set (``ValueError`` on contradictions).
    """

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
        letters_of(self.moves)
        if self.reading not in READINGS:
            raise ValueError(f"unknown reading {self.reading!r}; known: {', '.join(READINGS)}")
        if self.max_angle_deg is not None:
            m = finite_number(self.max_angle_deg, "max_angle_deg")
            if m < 90 or abs(m / 90 - round(m / 90)) > 1e-9:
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
        """The listed-sum bound in quarter turns.

        Returns
        -------
        int
            ``max_angle_deg / 90`` (``2 * positions`` when unbounded).
        """
        if self.max_angle_deg is None:
            return 2 * self.positions
        return round(float(self.max_angle_deg) / 90.0)

    @property
    def block_length(self) -> int:
        """The block length.

        Returns
        -------
        int
            ``block`` in positions (the whole cycle without ``block``).
        """
        return self.block or self.positions

    def describe(self) -> str:
        """One line naming every active constraint (used in catalogue sources).

        Returns
        -------
        str
            The constraints joined by ``"; "``, angles in deg.
        """
        p = [f"{self.positions} positions", f"moves {letters_of(self.moves)}",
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
# Local checks (vectorised; cross-checked against rinslib.properties in the tests)
# ------------------------------------------------------------------------------------------
def _relation_ok(theta: np.ndarray, h: int, ia: int, ib: int, c: int) -> np.ndarray:
    """Whether the odd-symmetric relation (axis ia in, axis ib out) holds at center c."""
    j = np.arange(1, h + 1)
    before = theta[:, c - j, ia] - theta[:, c, ia][:, None]
    after = theta[:, c + j, ib] - theta[:, c, ib][:, None]
    moving = (np.ptp(theta[:, c - h:c + 1, ia], axis=1) > 0) & (
        np.ptp(theta[:, c:c + h + 1, ib], axis=1) > 0)
    return moving & np.all(after == -before, axis=1)


def odd_counts(theta: np.ndarray, h: int, cross_only: bool) -> np.ndarray:
    """Vectorised :func:`rinslib.properties.odd_symmetry_count` on listed sums.

    Parameters
    ----------
    theta : numpy.ndarray
        Listed running sums (n, N+1, 2) in quarter turns (:func:`listed_sums`).
    h : int
        Half-window in positions (the properties definition uses ``max(1, N // 8)``).
    cross_only : bool
        Count only the relations between different axes.

    Returns
    -------
    numpy.ndarray
        int64 (n,): the number of odd-symmetric relations of each sequence.
    """
    n, N1, _ = theta.shape
    N = N1 - 1
    count = np.zeros(n, np.int64)
    for ia in range(2):
        for ib in range(2):
            if cross_only and ia == ib:
                continue
            for c in range(h, N - h + 1):
                count += _relation_ok(theta, h, ia, ib, c)
    return count


def local_rules_ok(table: MoveTable, codes: np.ndarray, cons: Constraints) -> np.ndarray:
    """Which sequences (n,) meet the alternation rules no_reversal, max_run and reciprocating."""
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
        A, B, _, _ = walk(table, c)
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
    """Whether every aligned L-block stops once at each of the 16 orientations."""
    codes = np.asarray(codes, dtype=np.int64)
    A, B, _, _ = walk(table, codes)
    o = table.next_a[A, B, codes] * 4 + table.next_b[A, B, codes]
    n, N = o.shape
    o = np.sort(o.reshape(n, N // L, L), axis=2)
    return np.all(np.diff(o, axis=2) > 0, axis=(1, 2)) & (L == 16)


def forbidden_blocks(refs, L: int, table: MoveTable, axis_swap: bool = True) -> set[bytes]:
    """Gimbal-increment codes (:func:`~rinslib.design.movetable.gimbal_codes`) of every
    L-block of the reference schemes, of their z<->y relabelling (``axis_swap``) and of their
    mirror images: z sense, y sense or both reversed, each also time-reversed.
    """
    out: set[bytes] = set()
    swap = str.maketrans("EFGHABCD", "GHEFCDAB")
    expanded = []
    for ref in refs:
        s = resolve_scheme(ref)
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


def cancelling_offsets(codes, L: int, table: MoveTable, which: str = "full") -> np.ndarray:
    """At which cuts of the repeated cycle all L-blocks cancel.

    Parameters
    ----------
    codes : numpy.ndarray
        Letter codes (n, N) of closed cycles; L must divide N.
    L : int
        Block length in positions.
    table : MoveTable
        The move table.
    which : str
        ``"full"`` (drift, scale-factor, installation) or ``"dwell"`` (stop orientations).

    Returns
    -------
    numpy.ndarray
        bool (n, L): whether the cyclic L-blocks starting at offset o (o = 0 .. L-1) all
        cancel (exact integers; o = 0 is the aligned case of
        :func:`rinslib.properties.compensation_period`).
    """
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    if N % L:
        raise ValueError(f"block length {L} does not divide {N}")
    A, B, aN, bN = walk(table, codes)
    src = table.ints_full if which == "full" else table.ints_dwell
    ints = src[A, B, codes]                                # (n, N, d); cycle repeats
    if not (np.all(aN == 0) and np.all(bN == 0)):
        raise ValueError("cancelling_offsets needs closed cycles")
    out = np.zeros((n, L), bool)
    for o in range(L):
        r = np.roll(ints, -o, axis=1).reshape(n, N // L, L, -1).sum(axis=2)
        out[:, o] = np.all(r == 0, axis=(1, 2))
    return out


def check_constraints(scheme_or_codes, cons: Constraints, table: MoveTable | None = None,
                      forbidden: set | None = None) -> np.ndarray:
    """Which sequences meet every constraint of ``cons`` (vectorised).

    Parameters
    ----------
    scheme_or_codes : Scheme, list of str or numpy.ndarray
        One scheme, letter strings, or letter codes (n, N) of ``table``.
    cons : Constraints
        The constraint set.
    table : MoveTable, optional
        Default ``move_table(cons.moves, cons.reading)``.
    forbidden : set of bytes, optional
        Precomputed :func:`forbidden_blocks` of ``cons.exclude_blocks_of``.

    Returns
    -------
    numpy.ndarray
        bool (n,). The search's own fast check; the tests confirm its verdicts with
        :mod:`rinslib.properties`.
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
    if n > _CHECK_CHUNK:   # bounded memory: the cancellation checks hold ~90 ints per move
        fb = forbidden
        if cons.exclude_blocks_of and fb is None:
            fb = forbidden_blocks(cons.exclude_blocks_of, cons.block, table)
        return np.concatenate([check_constraints(codes[s:s + _CHECK_CHUNK], cons, table, fb)
                               for s in range(0, n, _CHECK_CHUNK)])
    codes = codes.astype(np.int64)
    A, B, aN, bN = walk(table, codes)
    theta = listed_sums(table, codes)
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
    ok &= local_rules_ok(table, codes, cons)
    if cons.odd_min is not None or cons.odd_max is not None:
        cnt = odd_counts(theta, max(1, N // 8), cons.odd_cross_axis_only)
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
            g = gimbal_codes(table, codes[idx]).astype(np.uint64)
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
