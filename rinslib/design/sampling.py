"""A seeded, uniform sample of the chained search space, for spaces too large to enumerate.

The admissible ``L``-blocks from every reachable state are enumerated exactly
(:func:`rinslib.design.blocks.blocks_from`), the completions ``n_k(s)`` of a state ``s`` with
``k`` blocks to go are counted backwards (``n_0(s) = 1``, or only the start state for a closed
cycle; ``n_k(s) = sum_b n_{k-1}(end(b))`` over the blocks b from s), and each chain is drawn
block by block with probability ``n_{k-1}(end(b)) / n_k(s)``, so that every chain is equally
likely. Draws by ``numpy.random.default_rng(seed)``, with replacement; duplicates are removed
and the whole-sequence constraints applied to what is left.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .blocks import EnumerationStats, blocks_from
from .constraints import Constraints, check_constraints
from .movetable import move_table

__all__ = ["ChainSample", "sample_chains"]

_SAMPLING_METHOD = ("uniform over the chains of admissible blocks (exact backward completion "
                    "counts), numpy default_rng(seed), with replacement, duplicates removed, "
                    "then every whole-sequence constraint")
"""The stated sampling method."""


@dataclass(frozen=True)
class ChainSample:
    """A uniform sample of the chained space: the distinct admissible drawn ``codes`` (m, N), the
    exact size ``chains`` of the chained space, the ``draws``, the ``distinct`` among them, the
    ``seed`` and the ``method``.
    """

    codes: np.ndarray
    chains: int
    draws: int
    distinct: int
    seed: int
    method: str = _SAMPLING_METHOD


def sample_chains(cons: Constraints, n: int, seed: int = 0, source: str = "quadrature",
                  budget=None) -> ChainSample:
    """Draw ``n`` chains of admissible blocks (aligned blocks only) uniformly and keep the
    admissible ones; ``budget(estimate, what)`` guards the block enumeration.
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"the number of draws must be a positive integer, got {n!r}")
    if cons.block_offset != 0:
        raise ValueError("sampling supports aligned blocks only (block_offset 0)")
    table = move_table(cons.moves, cons.reading, source)
    N, L = cons.positions, cons.block_length
    nblk = N // L
    which = cons.block_cancels if cons.block else "full"
    cancel = bool(cons.block) or cons.cycle_cancels
    stats = EnumerationStats()
    blocks: dict = {}
    zero = (0, 0, 0, 0)
    frontier = {zero}
    levels = [frontier]
    for _ in range(nblk):                                   # every reachable state
        nxt = set()
        for st in levels[-1]:
            if st not in blocks:
                _, e, c = blocks_from(table, [np.array(st)], L, cons, which, stats,
                                      canonical=False, cancel=cancel,
                                      distinct=cons.distinct_stops, budget=budget)
                blocks[st] = (e.astype(np.int64), c)
            nxt |= {tuple(int(v) for v in row) for row in np.unique(blocks[st][0], axis=0)}
        levels.append(nxt)
    states = set().union(*levels)
    cnt = [{s: (1 if (not cons.closed or s == zero) else 0) for s in states}]
    for _ in range(nblk):                                   # backward completion counts
        prev = cnt[-1]
        cur = {}
        for s in states:
            if s in blocks:
                e = blocks[s][0]
                cur[s] = sum(prev.get(tuple(int(v) for v in row), 0) for row in e)
            else:
                cur[s] = 0
        cnt.append(cur)
    total = cnt[nblk][zero]
    rng = np.random.default_rng(seed)
    codes = np.zeros((n, N), np.uint8)
    state = [zero] * n
    if total == 0:
        return ChainSample(np.zeros((0, N), np.uint8), 0, int(n), 0, int(seed))
    for k in range(nblk):
        togo = nblk - k - 1
        new_state = list(state)
        for s in sorted(set(state)):
            idx = [i for i, v in enumerate(state) if v == s]
            e, c = blocks[s]
            wts = np.array([cnt[togo].get(tuple(int(v) for v in row), 0) for row in e], float)
            pick = rng.choice(len(c), size=len(idx), p=wts / wts.sum())
            codes[idx, k * L:(k + 1) * L] = c[pick]
            for i, j in zip(idx, pick):
                new_state[i] = tuple(int(v) for v in e[j])
        state = new_state
    uniq = np.unique(codes, axis=0)
    ok = check_constraints(uniq, cons, table)
    return ChainSample(uniq[ok], int(total), int(n), int(len(uniq)), int(seed))
