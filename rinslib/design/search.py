"""The exhaustive search: chaining of admissible blocks, constraints, ranking.

Blocks from :func:`rinslib.design.blocks.blocks_from` are chained state by state. The space is
reduced by the sign symmetries (z-sense reversal E<->F, A<->B; y-sense reversal G<->H, C<->D):
only sequences whose first z and first y moves have the positive sense are kept, and the
orbits are expanded (:func:`orbit`) before the constraints that a single-axis flip changes
(odd symmetries).
"""
from __future__ import annotations

import time
from collections import OrderedDict
from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np

from ..schemes import LETTERS, Scheme
from ..validation import MEMORY_BUDGET_BYTES, ResourceLimitError, check_budget
from .blocks import (EnumerationStats, blocks_from, estimate_blocks, offset_block_sequences,
                     state_key)
from .constraints import Constraints, check_constraints, forbidden_blocks
from .movetable import (MoveTable, codes_to_sequences, gimbal_codes, listed_sums, move_table,
                        sequences_to_codes, walk)
from .objectives import (OBJECTIVES, VELOCITY_OBJECTIVES, metrics_array, metrics_dict,
                         objective_value, rank_order, velocity_array)

__all__ = ["SearchResult", "Infeasible", "search", "clear_search_cache", "space_size",
           "orbit", "check_closed", "estimate_search"]

_CANDIDATE_BYTES = 16
"""Bytes per chained candidate sequence, plus three per move."""


class _Guard:
    """The work bound of one search: budgets, ``max_candidates``, ``force`` and progress."""

    def __init__(self, force=False, max_candidates=None, progress=None):
        self.force = bool(force)
        self.bytes_limit = MEMORY_BUDGET_BYTES
        self.max_candidates = max_candidates
        self.progress = progress

    def __call__(self, estimate: dict, what: str) -> None:
        check_budget(estimate, f"the design search ({what})",
                     "the positions, the angle bound or add --block/constraints", self.force)

    def candidates(self, n: float, positions: int, what: str) -> None:
        if self.force:
            return
        if self.max_candidates is not None and n > self.max_candidates:
            raise ResourceLimitError(
                f"the design search ({what}) would chain about {n:.3g} candidate sequences, "
                f"more than max_candidates = {self.max_candidates}: tighten the constraints "
                "or raise max_candidates, or force it (force=True)",
                {"candidates": n, "bytes": n * (_CANDIDATE_BYTES + 3 * positions)})
        self({"bytes": n * (_CANDIDATE_BYTES + 3 * positions), "candidates": n}, what)

    def report(self, stage: str, done: int, total: int, candidates: int) -> None:
        if self.progress is not None:
            self.progress({"stage": stage, "done": int(done), "total": int(total),
                           "candidates": int(candidates)})


def estimate_search(cons: Constraints, source: str = "quadrature") -> dict:
    """Memory and time of the first block enumeration of :func:`search`, without running it.

    An upper bound by a dynamic programme over the half-block paths
    (:func:`rinslib.design.blocks.estimate_blocks`); the later stages are bounded while the search
    runs.

    Parameters
    ----------
    cons : Constraints
        The constraint set.
    source : str
        Contribution source of the move table (``"quadrature"`` or ``"modulation"``).

    Returns
    -------
    dict
        ``bytes`` (peak memory, B), ``seconds``, ``first_paths``, ``second_paths``,
        ``generated``, ``complete`` (False when the count stopped beyond 64 times the memory
        budget: ``bytes`` is then a lower bound), ``block_length``.
    """
    if not isinstance(cons, Constraints):
        raise ValueError(f"cons must be a rinslib.design Constraints, got {type(cons).__name__}")
    table = move_table(cons.moves, cons.reading, source)
    est = estimate_blocks(table, np.zeros((1, 4), np.int64), cons.block_length, cons.bound,
                          64 * MEMORY_BUDGET_BYTES)
    est["block_length"] = cons.block_length
    return est


@lru_cache(maxsize=128)
def space_size(positions: int, moves: str = "90", reading: str = "base",
               max_angle_deg: float | None = 180.0, closed: bool = False) -> int:
    """The raw search space: the number of letter sequences the gimbal can perform within the
    bound (closed ones only with ``closed``), by a dynamic programme over the states.
    """
    cons = Constraints(positions, moves, reading, max_angle_deg)
    table = move_table(moves, reading)
    B = cons.bound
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
    if closed:
        return cnt.get((0, 0, 0, 0), 0)
    return sum(cnt.values())


def _read_only(a: np.ndarray) -> np.ndarray:
    a = np.asarray(a)
    if a.flags.writeable:
        a = a.copy() if a.base is not None else a
        a.flags.writeable = False
    return a


@dataclass(frozen=True)
class SearchResult:
    """Outcome of :func:`search` (frozen; its arrays are read-only).

    Attributes
    ----------
    constraints : Constraints
        The constraint set searched.
    objective : str
        The ranking objective (a key of :data:`rinslib.design.OBJECTIVES`).
    table : MoveTable
        The move table of the search.
    codes : numpy.ndarray
        uint8 (n, N): the best ``limit`` admissible sequences, ranked best first.
    found : int
        Number of sequences meeting every constraint.
    found_exact : bool
        Whether ``found`` is exact (always, since ``limit`` only cuts what is returned;
        kept for compatibility).
    space : int
        Size of the raw space (sequences within the bound, dynamic-programme count).
    generated : int
        Partial sequences the enumeration produced.
    seconds : float
        Wall time (s).
    counts : dict
        How many sequences survived each stage.
    metrics : dict
        :func:`rinslib.design.metrics_array` of ``codes`` (with the velocity arrays for a
        velocity objective), in the ranked order.
    message : str
        Why nothing was found (empty when something was).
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

    def __post_init__(self):
        object.__setattr__(self, "codes", _read_only(self.codes))
        object.__setattr__(self, "metrics", {k: _read_only(v) for k, v in self.metrics.items()})
        object.__setattr__(self, "counts", dict(self.counts))

    @property
    def sequences(self) -> list[str]:
        """The ranked admissible sequences.

        Returns
        -------
        list of str
            Letter strings (``"E E G G ..."``), best first.
        """
        return codes_to_sequences(self.codes, self.table.letters)

    def scheme(self, k: int = 0, name: str | None = None, status: str = "user",
               source: str | None = None, **kw) -> Scheme:
        """The k-th ranked sequence as a scheme.

        Parameters
        ----------
        k : int
            Rank, 0 = best.
        name, status, source : str, optional
            Scheme fields; the default source names the criterion and the rank.
        **kw
            Further :meth:`rinslib.schemes.Scheme.from_sequence` fields (option, aliases,
            notes).

        Returns
        -------
        Scheme
            The sequence in the search's reading.
        """
        if not len(self.codes):
            raise ValueError("the search found no scheme")
        seq = self.sequences[k]
        src = source or (f"rinslib.design search: {self.constraints.describe()}; rank {k + 1} "
                         f"of {self.found} by objective {self.objective!r}")
        return Scheme.from_sequence(seq, name=name or f"design-{k + 1}",
                                    reading=self.constraints.reading, status=status,
                                    source=src, **kw)

    def metrics_of(self, k: int) -> dict:
        """The metrics of the k-th ranked sequence.

        Parameters
        ----------
        k : int
            Rank, 0 = best.

        Returns
        -------
        dict
            :func:`rinslib.design.metrics_dict` keys, plus ``max_velocity_east`` ... when
            the velocity arrays were computed (m/s per unit error).
        """
        out = metrics_dict(self.metrics["max"][k], self.metrics["mean"][k])
        if "vmean" in self.metrics:
            for key, name in (("vmax", "max"), ("vmean", "mean")):
                for i, comp in enumerate(("east", "north")):
                    out[f"{name}_velocity_{comp}"] = round(float(self.metrics[key][k, i]), 6)
        return out

    def best(self, n: int = 5) -> list[dict]:
        """The best ``n`` sequences.

        Parameters
        ----------
        n : int
            How many.

        Returns
        -------
        list of dict
            ``{"sequence", "metrics"}`` per rank (:meth:`metrics_of`).
        """
        return [{"sequence": s, "metrics": self.metrics_of(k)}
                for k, s in enumerate(self.sequences[:n])]

    def to_json(self, n: int = 5) -> dict:
        """A JSON-ready summary (the CLI's output).

        Parameters
        ----------
        n : int
            How many best sequences to list.

        Returns
        -------
        dict
            ``found``, ``found_is``, ``searched``, ``space``, ``seconds`` (s), ``objective``,
            ``constraints``, ``counts``, ``best``.
        """
        return {"found": self.found,
                "found_is": "exact" if self.found_exact else "lower bound",
                "searched": self.generated, "space": self.space,
                "seconds": round(self.seconds, 3), "objective": self.objective,
                "constraints": self.constraints.describe(), "counts": dict(self.counts),
                "best": self.best(n)}


class Infeasible(ValueError):
    """No scheme meets the constraints; the message names the constraint that fails."""


_CACHE_SIZE = 64
_RESULTS: OrderedDict = OrderedDict()


def clear_search_cache() -> None:
    """Forget the cached search results (each later search runs afresh)."""
    _RESULTS.clear()


def _remember(key, res: SearchResult) -> SearchResult:
    _RESULTS[key] = res
    _RESULTS.move_to_end(key)
    while len(_RESULTS) > _CACHE_SIZE:
        _RESULTS.popitem(last=False)
    return res


def _cached_search(cons: Constraints, objective: str, limit: int, symmetry: bool,
                   source: str, guard: _Guard | None = None) -> SearchResult:
    """The search without diagnosis: cached, filtered from a cached looser result, or afresh."""
    key = (cons, objective, int(limit), bool(symmetry), source)
    if guard is not None and guard.max_candidates is not None and not guard.force:
        res = _search(cons, objective, symmetry, source, guard)  # the bound holds every time
        return _remember(key, _best(res, limit))
    if key in _RESULTS:
        _RESULTS.move_to_end(key)
        return _RESULTS[key]
    full_key = (cons, objective, None, bool(symmetry), source)
    if full_key in _RESULTS:
        _RESULTS.move_to_end(full_key)
        return _remember(key, _best(_RESULTS[full_key], limit))
    loose = replace(cons, odd_min=None, odd_max=None, odd_relations=(), exclude_blocks_of=())
    base = _RESULTS.get((loose, objective, None, bool(symmetry), source))
    if base is not None and base.found_exact and loose != cons:
        t0 = time.perf_counter()
        ok = (check_constraints(base.codes, cons, base.table) if base.found
              else np.zeros(0, bool))
        counts = dict(base.counts)
        counts["admissible"] = int(ok.sum())
        res = SearchResult(
            cons, objective, base.table, base.codes[ok], int(ok.sum()), True, base.space,
            base.generated, base.seconds + time.perf_counter() - t0, counts,
            {k: v[ok] for k, v in base.metrics.items()},
            "" if ok.any() else "nothing was found")
    else:
        res = _search(cons, objective, symmetry, source, guard or _Guard())
    _remember(full_key, res)
    return _remember(key, _best(res, limit))


def _best(res: SearchResult, limit: int) -> SearchResult:
    """The result with its ``limit`` best sequences (itself when it has no more)."""
    if len(res.codes) <= limit:
        return res
    return replace(res, codes=res.codes[:limit],
                   metrics={k: v[:limit] for k, v in res.metrics.items()})


def search(cons: Constraints, objective: str = "paper", limit: int = 2_000_000,
           symmetry: bool = True, source: str = "quadrature",
           raise_empty: bool = True, max_candidates: int | None = None,
           force: bool = False, progress=None) -> SearchResult:
    """Enumerate every sequence meeting ``cons`` and rank it by ``objective``.

    Parameters
    ----------
    cons : Constraints
        The constraint set.
    objective : str
        A key of :data:`rinslib.design.OBJECTIVES` (lower is better).
    limit : int
        How many of the best sequences are returned; ``found`` counts all (the work is bounded by
        ``max_candidates`` and the budgets, not by ``limit``).
    symmetry : bool
        Use the sign-symmetry reduction (exact; ignored in the ``imu`` reading).
    source : str
        Contribution source of the move table (``"quadrature"`` or ``"modulation"``).
    raise_empty : bool
        Raise :class:`Infeasible` when nothing is found (else return the empty result, whose
        ``message`` names the failing constraint).
    max_candidates : int, optional
        Refuse when the chaining would form more candidate sequences than this; default only the
        memory budget.
    force : bool
        Run even beyond the budgets (otherwise each enumeration, join and chaining step is
        checked by its estimate, :func:`rinslib.validation.check_budget`).
    progress : callable, optional
        ``progress(info)``, ``info = {"stage", "done", "total", "candidates"}``, at the start and
        after each chained block.

    Returns
    -------
    SearchResult
        The ranked admissible set (bounded cache: the same arguments give the same object).

    Raises
    ------
    rinslib.validation.ResourceLimitError
        When an estimate exceeds the budget (or ``max_candidates``) and not ``force``.
    Infeasible
        When nothing is found and ``raise_empty``.
    """
    if not isinstance(cons, Constraints):
        raise ValueError(f"cons must be a rinslib.design Constraints, got {type(cons).__name__}")
    if max_candidates is not None and (isinstance(max_candidates, (bool, np.bool_)) or not
                                       isinstance(max_candidates, (int, np.integer))
                                       or max_candidates < 1):
        raise ValueError(f"max_candidates must be a positive integer, got {max_candidates!r}")
    guard = _Guard(force, max_candidates, progress)
    if objective not in OBJECTIVES:
        raise ValueError(f"unknown objective {objective!r}; known: {', '.join(OBJECTIVES)}")
    if isinstance(limit, (bool, np.bool_)) or not isinstance(limit, (int, np.integer)) \
            or limit < 1:
        raise ValueError(f"limit must be a positive integer, got {limit!r}")
    res = _cached_search(cons, objective, limit, symmetry, source, guard)
    if not res.found and not res.message.startswith(("infeasible",
                                                     "nothing was found within")):
        res = _remember((cons, objective, int(limit), bool(symmetry), source),
                        replace(res, message=_diagnose_walk(cons, limit, guard)))
    if not res.found and raise_empty:
        raise Infeasible(res.message)
    return res


def _search(cons, objective, symmetry, source, guard: _Guard):
    t0 = time.perf_counter()
    table = move_table(cons.moves, cons.reading, source)
    stats = EnumerationStats()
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
            st, e, c = blocks_from(table, [state], L, cons, which, stats,
                                    canonical=symmetry and first_block, cancel=cancel_blocks,
                                    distinct=cons.distinct_stops, budget=guard)
            if fb is not None and len(c):
                g = gimbal_codes(table, c, np.tile(state, (len(c), 1))).astype(np.uint8)
                keep = np.array([r.tobytes() not in fb for r in g], bool)
                c, e = c[keep], e[keep]
            cache[key] = (e, c)
        return cache[key]

    # -- chain the blocks: forward expansion with backward reachability -----------------------
    zero = np.array([0, 0, 0, 0], np.int64)
    frontier = [(zero, np.zeros((1, 0), np.uint8))]
    guard.report("chaining blocks", 0, nblk, 1)
    for k in range(nblk):
        last = k == nblk - 1
        new = []
        total = 0
        pending = []
        for state, pref in frontier:
            e, c = blocks(state, k == 0)
            if last and cons.closed:
                sel = np.all(e == zero, axis=1)
                e, c = e[sel], c[sel]
            pending.append((state, pref, e, c))
        guard.candidates(float(sum(len(p) * len(c) for _, p, _, c in pending)), N,
                         f"block {k + 1} of {nblk}")
        for state, pref, e, c in pending:
            if not len(c):
                continue
            # group by end state
            ek = state_key(e[:, 0], e[:, 1], e[:, 2], e[:, 3], B)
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
        guard.report("chaining blocks", k + 1, nblk, sum(len(r) for _, r in frontier))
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
                                    cons.max_angle_deg or 90.0 * B, budget=guard)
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
        order = rank_order(objective_value(metrics, objective), codes)
        codes = codes[order]
        metrics = {k: v[order] for k, v in metrics.items()}
    message = "" if found else "nothing was found"
    return SearchResult(cons, objective, table, codes.astype(np.uint8), found, True,
                        space_size(N, cons.moves, cons.reading, cons.max_angle_deg),
                        stats.generated, time.perf_counter() - t0, counts, metrics, message)


def check_closed(table: MoveTable, codes: np.ndarray) -> np.ndarray:
    """Which sequences (n,) return the gimbal to alpha = beta = 0 and the listed sums to 0."""
    _, _, a, b = walk(table, codes)
    theta = listed_sums(table, codes)
    return (a == 0) & (b == 0) & np.all(theta[:, -1] == 0, axis=1)


def orbit(codes: np.ndarray, table: MoveTable) -> np.ndarray:
    """The sequences with z senses, y senses or both reversed, uint8 (m, N), duplicates removed,
    inputs first.
    """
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


def _diagnose_walk(cons: Constraints, limit: int, guard: _Guard | None = None) -> str:
    """The first constraint (added one at a time) after which nothing is left."""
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
        try:
            r = _cached_search(c, "paper", limit, True, "quadrature",
                               _Guard(guard.force if guard else False))
        except ResourceLimitError as exc:  # a looser search is heavier: do not diagnose
            return f"nothing was found (the failing constraint was not diagnosed: {exc})"
        if r.found == 0:
            if prev is None:
                return (f"infeasible: no sequence meets {name}"
                        + ("" if r.found_exact else " within the search limit"))
            return (f"infeasible: the constraint '{name}' cannot be met together with the "
                    f"others ({prev} sequences met the constraints before it)")
        prev = r.found
    return "nothing was found"
