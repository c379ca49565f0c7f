"""Admissible blocks by meet in the middle, and blocks cut at an offset.

A block of ``L`` moves is the join of all half-blocks from its start state with all
half-blocks from every middle state on ``h_first + h_second = 0`` of the linear hashes of
:mod:`rinslib.design.movetable` (the block cancels); exactness is re-checked on the integers.
A search state is ``(a, b, cz, cy)``: gimbal alpha, beta in quarter turns mod 4 and the listed
running sums in quarter turns. ``canonical`` keeps the first z and the first y move of positive
listed sense (the sign-symmetry reduction of :func:`rinslib.design.search`).
"""
from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from .constraints import Constraints, check_constraints, local_rules_ok
from .movetable import MoveTable, codes_to_sequences, listed_sums, move_table, walk

__all__ = ["EnumerationStats", "state_key", "blocks_from", "offset_block_sequences",
           "path_counts", "estimate_blocks"]

_PATH_BYTES = 100
"""Bytes per partial path, plus one per move."""
_PAIR_BYTES = 48
"""Bytes per joined pair of half-blocks, plus two per move."""
_PATHS_PER_S = 2e6
"""Assumed enumeration rate (partial paths per second)."""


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


class EnumerationStats:
    """A counter of the partial sequences an enumeration produced (``generated``)."""

    def __init__(self):
        self.generated = 0


def _enumerate(table: MoveTable, starts, length: int, cons: Constraints, which: str,
               stats: EnumerationStats, canonical: bool = False) -> _Paths:
    """All admissible paths of ``length`` moves from each start state (a, b, cz, cy), pruned
    on validity, the bound, the local rules, distinct stops and (``canonical``) the sign symmetry.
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


def path_counts(table: MoveTable, start_states, length: int, B: int,
                stop_above: float | None = None):
    """Paths after each of 1..length moves and the distinct end states, by a dynamic
    programme over ``(a, b, cz, cy)`` (an upper bound of :func:`blocks_from`'s counts).
    """
    st = np.asarray(start_states, dtype=np.int64).reshape(-1, 4)
    W = 2 * B + 1
    key = state_key(st[:, 0], st[:, 1], st[:, 2], st[:, 3], B)
    key, cnt = np.unique(key, return_counts=True)
    cnt = cnt.astype(float)
    counts = []
    nm = len(table.letters)
    for _ in range(int(length)):
        cy = key % W - B
        cz = (key // W) % W - B
        ab = key // (W * W)
        a, b = ab // 4, ab % 4
        nk, nc = [], []
        for m in range(nm):
            ok = table.valid[a, b, m]
            q = int(table.lq[m])
            ncz, ncy = (cz + q, cy) if table.laxis[m] == 0 else (cz, cy + q)
            ok = ok & (np.abs(ncz) <= B) & (np.abs(ncy) <= B)
            nk.append(state_key(table.next_a[a, b, m][ok], table.next_b[a, b, m][ok],
                                ncz[ok], ncy[ok], B))
            nc.append(cnt[ok])
        allk, allc = np.concatenate(nk), np.concatenate(nc)
        key, inv = np.unique(allk, return_inverse=True)
        cnt = np.bincount(inv.reshape(-1), weights=allc, minlength=len(key))
        counts.append(float(cnt.sum()))
        if not len(key) or (stop_above is not None and counts[-1] > stop_above):
            break
    cy = key % W - B
    cz = (key // W) % W - B
    ab = key // (W * W)
    return counts, np.stack([ab // 4, ab % 4, cz, cy], axis=1)


def _peak_bytes(counts) -> float:
    """Peak memory of an enumeration with these per-step path counts (old + parts + new)."""
    peak, prev = 0.0, 1.0
    for k, n in enumerate(counts, 1):
        peak = max(peak, (prev + 2.0 * n) * (_PATH_BYTES + k))
        prev = n
    return peak


def estimate_blocks(table: MoveTable, start_states, L: int, B: int,
                    stop_above_bytes: float | None = None) -> dict:
    """Peak memory (``bytes``), ``seconds`` and path counts of :func:`blocks_from`'s
    enumerations, without enumerating (``complete`` False when stopped early).
    """
    l1 = L // 2
    stop = None if stop_above_bytes is None else stop_above_bytes / _PATH_BYTES
    c1, mids = path_counts(table, start_states, l1, B, stop)
    complete = len(c1) == l1 or (bool(c1) and c1[-1] == 0)
    c2 = []
    if complete and l1 and len(mids):
        c2, _ = path_counts(table, mids, L - l1, B, stop)
        complete = len(c2) == L - l1 or (bool(c2) and c2[-1] == 0)
    elif complete and not l1:
        c2, _ = path_counts(table, start_states, L, B, stop)
    peak = max(_peak_bytes(c1), _peak_bytes(c2))
    generated = sum(c1) + sum(c2)
    return {"bytes": peak, "seconds": generated / _PATHS_PER_S,
            "first_paths": c1[-1] if c1 else 0.0, "second_paths": c2[-1] if c2 else 0.0,
            "generated": generated, "complete": complete}


def state_key(a, b, cz, cy, B):
    """Unique int64 key ``((a * 4 + b) W + cz + B) W + cy + B`` of search states, ``W = 2B + 1``."""
    W = 2 * B + 1
    return ((np.asarray(a) * 4 + np.asarray(b)) * W + (np.asarray(cz) + B)) * W + (
        np.asarray(cy) + B)


def _join(left: _Paths, right: _Paths, B: int, cancel: bool, budget=None, L: int = 0):
    """Pairs (i, j) with left[i] ending where right[j] starts (and hashes summing to 0)."""
    lk = state_key(left.a, left.b, left.cz, left.cy, B).astype(np.uint64)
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
    if budget is not None:
        pairs = float(cnt.sum())
        budget({"bytes": pairs * (_PAIR_BYTES + 2 * L), "pairs": pairs,
                "seconds": pairs / _PATHS_PER_S}, f"the join of {L}-move half-blocks")
    li = np.repeat(np.arange(len(left)), cnt)
    offs = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
    ri = order[np.repeat(lo, cnt) + offs]
    return li, ri


def blocks_from(table: MoveTable, start_states, L: int, cons: Constraints, which: str,
                stats: EnumerationStats, canonical: bool, cancel: bool = True,
                distinct: bool = False, budget=None):
    """All admissible L-blocks from the start states ``(a, b, cz, cy)``: (start index, end
    states, codes (n, L)); ``budget(estimate, what)`` may refuse before enumeration and join.
    """
    B = cons.bound
    l1 = L // 2
    l2 = L - l1
    if budget is not None:
        budget(estimate_blocks(table, start_states, L, B, budget.bytes_limit),
               f"the enumeration of {L}-move blocks")
    first = _enumerate(table, start_states, l1, cons, which, stats, canonical)
    # middle states -> enumerate second halves from each distinct middle state
    mk = state_key(first.a, first.b, first.cz, first.cy, B)
    umk, inv = np.unique(mk, return_inverse=True)
    mids = np.stack([first.a, first.b, first.cz, first.cy], axis=1)[
        np.unique(inv, return_index=True)[1]]
    # canonical pruning in the second half only where the first half has not seen an axis
    second = _enumerate(table, mids, l2, replace(cons, distinct_stops=False), which, stats)
    second.start = umk[second.start]
    li, ri = _join(first, second, B, cancel, budget, L)
    codes = np.hstack([first.codes[li], second.codes[ri]])
    # local rules across the junction, canonical form, distinct stops, exact cancellation
    keep = local_rules_ok(table, codes, cons)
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


def _exact_zero(table, codes, starts, which, chunk: int = 4096):
    """Exact (integer) cancellation of joined blocks, in chunks (90 ints per move each)."""
    src = table.ints_full if which == "full" else table.ints_dwell
    out = np.zeros(len(codes), bool)
    for s in range(0, len(codes), chunk):
        c, st = codes[s:s + chunk], starts[s:s + chunk]
        A, Bb, _, _ = walk(table, c, st)
        out[s:s + chunk] = np.all(src[A, Bb, c.astype(np.int64)].sum(axis=1) == 0, axis=1)
    return out


def _distinct_from(table, codes, starts):
    A, Bb, _, _ = walk(table, codes, starts)
    c = codes.astype(np.int64)
    o = table.next_a[A, Bb, c] * 4 + table.next_b[A, Bb, c]
    o = np.sort(o, axis=1)
    return np.all(np.diff(o, axis=1) > 0, axis=1)


def _end_states(table, codes, starts):
    if not len(codes):
        return np.zeros((0, 4), np.int64)
    _, _, a, b = walk(table, codes, starts)
    theta = listed_sums(table, codes)
    return np.stack([a, b, starts[:, 2] + theta[:, -1, 0], starts[:, 3] + theta[:, -1, 1]],
                    axis=1)


def offset_block_sequences(positions: int = 64, block: int = 16, moves: str = "90",
                           reading: str = "base", max_angle_deg: float = 180.0,
                           block_cancels: str = "full", budget=None) -> dict:
    """Sequences whose blocks cancel at a non-zero alignment offset.

    "Every ``block`` positions" need not start at position 1: the repeated cycle may be
    cut anywhere. This enumerates every chain of cancelling blocks that starts from any
    listed-sum state ``(cz, cy)`` within the bound, cuts it cyclically at every offset
    o = 1 .. block-1, reads the result from alpha = beta = 0 with zero listed sums, and
    keeps those that are realisable, closed and within the bound.

    Parameters
    ----------
    positions : int
        Cycle length in moves.
    block : int
        Block length in moves.
    moves, reading : str
        Move set and reading.
    max_angle_deg : float
        Bound on |listed running sum| per axis (deg).
    block_cancels : str
        ``"full"`` or ``"dwell"``.
    budget : callable, optional
        The guard of :func:`blocks_from`, also called before the chains of each state are
        formed (``{"bytes": .., "chains": ..}``).

    Returns
    -------
    dict
        ``blocks_per_state`` ``{(cz, cy): n}`` (listed sums in quarter turns),
        ``sequences`` (letter strings), ``offsets`` ``{o: n}`` (cut position: count),
        ``generated`` (partial sequences produced).
    """
    Constraints(positions, moves, reading, max_angle_deg, closed=False, block=block,
                block_cancels=block_cancels, cycle_cancels=False)  # the inputs, checked
    table = move_table(moves, reading)
    B = round(max_angle_deg / 90)
    cons = Constraints(block, moves, reading, max_angle_deg, closed=False, block=block,
                       block_cancels=block_cancels, cycle_cancels=False)
    nblk = positions // block
    per, found, offsets = {}, set(), {}
    stats = EnumerationStats()
    for cz in range(-B, B + 1):
        for cy in range(-B, B + 1):
            st = np.array([[cz % 4, 0, cz, cy]])
            _, e, c = blocks_from(table, st, block, cons, block_cancels, stats, False,
                                  budget=budget)
            closed = np.all(e == st, axis=1)
            per[(cz, cy)] = int(len(c))
            c = c[closed]
            if not len(c):
                continue
            if budget is not None:
                n_ch = float(len(c)) ** nblk
                budget({"bytes": n_ch * (4 * positions + 64), "chains": n_ch,
                        "seconds": n_ch * block / _PATHS_PER_S},
                       f"the chains of {nblk} blocks cut at an offset")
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
