"""The design search ranked by the navigation error: per-term objectives, then the 24 h model.

:func:`nav_search` takes the admissible set of a constraint set (every sequence, from
:func:`rinslib.design.search`; when the work budget refuses that, a seeded uniform sample of
the chained space, :func:`rinslib.design.sampling.sample_chains`, and the result says so),
ranks it by a per-term navigation objective of :mod:`rinslib.design.navigation` at a
turntable timing, and re-ranks the best few by the exact 24 h linear model
(:func:`indicators_24h`): the seven indicators of case a with the worst sign pattern of the
constant terms (:func:`rinslib.envelope.signs.extremes`, exact) and of case b, each the worst
over the cyclic start stops. The re-ranking score ``nav_24h`` is the larger of the latitude
and longitude indicators (m) of the worst sign pattern at the worst start.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from .. import ties
from ..errormodel import (ErrorModel, estimate_linear_model, noise_indicator_var, noise_levels,
                          parameter_vector)
from ..terms import PARAMS
from ..errormodel.propagation import unit_responses_all_starts
from ..schemes import Scheme
from ..sensors import SensorErrors
from ..turntable import Trajectory, Turntable
from ..units import ARCSEC, INDICATOR_NAMES, indicator_factors
from ..validation import (MEMORY_BUDGET_BYTES, ResourceLimitError, check_budget,
                          positive_integer, positive_number)
from .constraints import Constraints
from .movetable import codes_to_sequences, move_table
from .navigation import NAV_OBJECTIVES, nav_objectives, nav_table
from .objectives import metrics_array, metrics_dict, rank_order
from .sampling import sample_chains
from .search import search

__all__ = ["SAMPLE_DRAWS", "NavSearchResult", "nav_search", "indicators_24h", "NAV_24H",
           "DESIGN_SPACES", "designed_scheme", "repeated_block"]

NAV_24H = "nav_24h"
"""The re-ranking objective: max(latitude, longitude) of case a, worst signs, worst start (m)."""
_NAV_SEARCH_OBJECTIVES = tuple(NAV_OBJECTIVES) + (NAV_24H,)
"""Objectives of :func:`nav_search`."""
SAMPLE_DRAWS = 20000
"""Draws of the uniform sample when the admissible set is too large to enumerate."""
_MAX_ENUMERATED = 1_000_000
"""Default ``max_candidates`` of the enumeration (beyond it the set is sampled): about a
minute of navigation objectives and 1 GB of chained candidates."""
_DRAW_BYTES = 2400
"""Peak bytes per sampled draw besides its codes (the objectives of the error terms)."""
_DRAW_SECONDS = 5e-5
"""Time per sampled draw (s), generous (20,000 draws take about a second)."""


class _Budget:
    """The memory/time budget callable of the block enumeration (``bytes_limit`` read)."""

    bytes_limit = MEMORY_BUDGET_BYTES

    def __init__(self, force: bool):
        self.force = force

    def __call__(self, estimate: dict, what: str) -> None:
        check_budget(estimate, f"the sampled design search ({what})",
                     "the positions, the angle bound or the block length", self.force)


def _errors(errors) -> SensorErrors:
    if errors is None or isinstance(errors, str):
        return SensorErrors.from_preset(errors or "default")
    return errors


def indicators_24h(scheme: Scheme, turntable: Turntable | None = None, errors=None,
                   hours: float = 24.0, starts=None, model: ErrorModel | None = None,
                   dt: float = 10.0) -> dict:
    """The seven 24 h indicators (SI, :data:`rinslib.units.INDICATORS`) of case a (worst signs)
    and case b, each the maximum over the start stops of ``max_t`` RMS (``a_worst``, ``b``), at
    start 1 (``*_start1``), the minimum over the starts (``*_min_start``), the starts of each
    (``worst_start_*``, ``best_start_*``; ties by :mod:`rinslib.ties`) and ``nav_24h`` (m); one
    dict per entry when ``errors`` is a list (on the same unit responses).
    """
    from ..envelope.signs import extremes

    many = isinstance(errors, (list, tuple))
    errs = [_errors(e) for e in (errors if many else [errors])]
    ps = [parameter_vector(e) for e in errs]
    noise = [noise_levels(e) for e in errs]
    model = model or ErrorModel()
    cycle = Trajectory(scheme, turntable).cycle_time
    dt = positive_number(dt, "output step dt (s)")
    step = cycle / max(1, round(cycle / dt))              # the divisor of the cycle nearest dt
    a_all, b_all, ks, vn = [[] for _ in errs], [[] for _ in errs], [], None
    for k, r in unit_responses_all_starts(scheme, turntable, hours, model=model, dt=step,
                                          starts=starts):
        if vn is None:
            vn = [noise_indicator_var(model, r.times, arw, vrw) for arw, vrw in noise]
        Y = r.Y
        for q, p in enumerate(ps):
            a_all[q].append(extremes(Y, p, vn[q], best=False)["worst"])
            b_all[q].append(np.sqrt((Y * Y) @ (p * p) + vn[q]).max(axis=0))
        ks.append(k)
    ks = np.array(ks)
    out = []
    for q in range(len(errs)):
        aq, bq = np.array(a_all[q]), np.array(b_all[q])
        a, b = aq.max(axis=0), bq.max(axis=0)
        out.append({"a_worst": a, "b": b, "a_worst_start1": aq[0], "b_start1": bq[0],
                    "a_worst_min_start": aq.min(axis=0), "b_min_start": bq.min(axis=0),
                    "worst_start_a": ks[ties.argmax(aq, axis=0)],
                    "worst_start_b": ks[ties.argmax(bq, axis=0)],
                    "best_start_a": ks[ties.argmin(aq, axis=0)],
                    "best_start_b": ks[ties.argmin(bq, axis=0)], NAV_24H: float(max(a[0], a[1]))})
    return out if many else out[0]


@dataclass(frozen=True)
class NavSearchResult:
    """Outcome of :func:`nav_search`: ``codes`` (m, N) ranked best first (re-ranked ones first
    for ``nav_24h``), their objective ``values``, ``found`` admissible evaluated, ``space``,
    ``sampled`` (the sampling, or None when exhaustive), ``reranked`` (:func:`indicators_24h` of
    the re-ranked, with ``rank_by_objective``) and ``rank_objective`` of the first ranking.
    """

    constraints: Constraints
    objective: str
    turntable: Turntable
    codes: np.ndarray
    values: dict
    found: int
    space: int
    sampled: dict | None
    seconds: float
    reranked: list = field(default_factory=list)
    rank_objective: str = ""

    @property
    def sequences(self) -> list[str]:
        """The ranked sequences (letter strings, best first)."""
        return codes_to_sequences(self.codes, move_table(self.constraints.moves).letters)

    def scheme(self, k: int = 0, name: str | None = None, status: str = "user",
               source: str | None = None, **kw) -> Scheme:
        """The k-th ranked candidate (0 = best) as a scheme."""
        if not len(self.codes):
            raise ValueError("the search found no scheme")
        src = source or (f"rinslib.design nav_search: {self.constraints.describe()}; rank "
                         f"{k + 1} of {self.found} by objective {self.objective!r}")
        return Scheme.from_sequence(self.sequences[k], name=name or f"design-{k + 1}",
                                    reading=self.constraints.reading, status=status,
                                    source=src, **kw)

    def objectives_of(self, k: int) -> dict:
        """The navigation objectives of the k-th candidate in arcsec of equivalent tilt, plus
        ``worst_term``, ``worst_start``, ``cycle_s`` and, when re-ranked, ``nav_24h_m`` and the
        indicators.
        """
        out = {key: round(float(self.values[key][k]) / ARCSEC, 4) for key in NAV_OBJECTIVES}
        out["worst_term"] = PARAMS[int(self.values["worst_term"][k])]
        out["worst_start"] = int(self.values["worst_start"][k])
        out["cycle_s"] = round(float(self.values["cycle"][k]), 3)
        if k < len(self.reranked):
            r = self.reranked[k]
            out["nav_24h_m"] = round(r[NAV_24H], 3)
            out["rank_by_objective"] = r["rank_by_objective"]
            for case in ("a_worst", "b"):
                out[case] = {n: round(float(v), 6) for n, v in
                             zip(INDICATOR_NAMES, r[case] * indicator_factors())}
        return out

    def to_json(self, n: int = 5) -> dict:
        """A JSON-ready summary of the ``n`` best (the CLI's output)."""
        table = move_table(self.constraints.moves, self.constraints.reading)
        top = self.codes[:n]
        m = metrics_array(top, table) if len(top) else None
        best = [{"sequence": s, "metrics": metrics_dict(m["max"][k], m["mean"][k]),
                 "objectives": self.objectives_of(k)}
                for k, s in enumerate(codes_to_sequences(top, table.letters))]
        tt = self.turntable
        return {"found": self.found,
                "found_is": "sampled" if self.sampled else "exact",
                "searched": self.sampled["draws"] if self.sampled else self.found,
                "space": self.space, "seconds": round(self.seconds, 3),
                "objective": self.objective, "constraints": self.constraints.describe(),
                "counts": {"admissible evaluated": self.found,
                           "re-ranked by the 24 h model": len(self.reranked)},
                "sampled": self.sampled or False,
                "timing": {"rate_dps": round(float(np.degrees(tt.rate)), 9),
                           "accel_dps2": round(float(np.degrees(tt.accel)), 9),
                           "dwell_s": tt.dwell},
                "best": best}


def _admissible(cons, sample, seed, max_candidates, force, progress, source):
    """All admissible codes, or a sample when the enumeration is refused (unless the caller
    bounded it with ``max_candidates``)."""
    if isinstance(sample, (int, np.integer)) and not isinstance(sample, bool):
        n = positive_integer(sample, "sample")
        check_budget({"bytes": n * (cons.positions + _DRAW_BYTES), "seconds": n * _DRAW_SECONDS},
                     f"a sample of {n} draws", "the sample", force)
        s = sample_chains(cons, n, seed, source, _Budget(force))
        return s.codes, s.chains, {"method": s.method, "seed": s.seed, "draws": s.draws,
                                   "distinct": s.distinct, "chains": s.chains}
    try:
        res = search(cons, "mean", force=force,
                     max_candidates=_MAX_ENUMERATED if max_candidates is None else max_candidates,
                     progress=progress, source=source)
        return np.asarray(res.codes), res.found, None
    except ResourceLimitError:
        if sample != "auto" or max_candidates is not None:
            raise
    return _admissible(cons, SAMPLE_DRAWS, seed, max_candidates, force, progress, source)


def nav_search(cons: Constraints, objective: str = "mean_residual_rss_starts",
               turntable: Turntable | None = None, errors=None, rerank: int = 5,
               sample="auto", seed: int = 0, max_candidates: int | None = None,
               force: bool = False, progress=None, source: str = "quadrature",
               hours: float = 24.0, dt: float = 10.0) -> NavSearchResult:
    """Rank the admissible set of ``cons`` by a navigation objective (module docstring).

    ``objective`` ``nav_24h`` ranks by ``mean_residual_rss_starts`` and re-ranks the best
    ``rerank`` by the 24 h model (``hours``, output step ``dt`` s: the divisor of the cycle
    nearest it). ``sample``: ``"auto"`` enumerates and samples :data:`SAMPLE_DRAWS` chains when
    the enumeration (at most ``max_candidates`` chained candidates) is refused; an integer always
    samples that many draws; None refuses. ``force``, ``progress``, ``source`` as for
    :func:`rinslib.design.search`.
    """
    if objective not in _NAV_SEARCH_OBJECTIVES:
        raise ValueError(f"unknown navigation objective {objective!r}; known: "
                         f"{', '.join(_NAV_SEARCH_OBJECTIVES)}")
    if isinstance(rerank, bool) or not isinstance(rerank, (int, np.integer)) or rerank < 0:
        raise ValueError(f"rerank must be an integer >= 0, got {rerank!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    if objective == NAV_24H and rerank < 1:  # this objective is the 24 h model's ranking
        raise ValueError(f"rerank must be at least 1 with the objective {NAV_24H} (it ranks "
                         f"the best candidates by the 24 h model), got {rerank!r}")
    if not isinstance(cons, Constraints):
        raise TypeError(f"cons must be rinslib.design.Constraints, got {type(cons).__name__}")
    if turntable is not None and not isinstance(turntable, Turntable):
        raise TypeError(f"turntable must be a rinslib Turntable, got {type(turntable).__name__}")
    if errors is not None and not isinstance(errors, (str, SensorErrors)):
        raise TypeError(f"errors must be SensorErrors or a preset name, got "
                        f"{type(errors).__name__}")
    if sample is not None and sample != "auto" and (isinstance(sample, bool) or not isinstance(
            sample, (int, np.integer))):
        raise ValueError(f"sample must be 'auto', a positive integer or None, got {sample!r}")
    t0 = time.perf_counter()
    tt = turntable or Turntable()
    codes, space, sampled = _admissible(cons, sample, seed, max_candidates, force, progress,
                                        source)
    first = "mean_residual_rss_starts" if objective == NAV_24H else objective
    table = nav_table(cons.moves, cons.reading, tt)
    vals = nav_objectives(codes, table, errors)
    order = rank_order(vals[first] / ARCSEC, codes)   # ties below 1e-9 arcsec: by the codes
    codes = codes[order]
    vals = {k: v[order] for k, v in vals.items()}
    nre = min(len(codes), rerank)
    reranked = []
    letters = move_table(cons.moves).letters
    if nre:
        first_scheme = Scheme.from_sequence(codes_to_sequences(codes[:1], letters)[0],
                                            reading=cons.reading)
        one = estimate_linear_model(first_scheme, tt, hours, dt=dt)
        check_budget({"bytes": one["bytes"], "seconds": 2 * nre * one["seconds"]},
                     f"the {hours:g} h model of {nre} candidates",
                     "rerank or hours, or raise the turntable rate", force)
    for k, seq in enumerate(codes_to_sequences(codes[:nre], letters)):
        s = Scheme.from_sequence(seq, reading=cons.reading)
        r = indicators_24h(s, tt, errors, hours, dt=dt)
        r["rank_by_objective"] = k + 1
        reranked.append(r)
    if objective == NAV_24H and reranked:
        sc = np.array([r[NAV_24H] for r in reranked])
        o = rank_order(sc, codes[:nre])
        head = codes[:nre][o]
        codes = np.vstack([head, codes[nre:]])
        vals = {k: np.concatenate([v[:nre][o], v[nre:]]) for k, v in vals.items()}
        reranked = [reranked[i] for i in o]
    return NavSearchResult(cons, objective, tt, codes.astype(np.uint8), vals, int(len(codes)),
                           int(space), sampled, time.perf_counter() - t0, reranked, first)



DESIGN_SPACES = {
    "designed-16": Constraints(16, "180"),
    "designed-32": Constraints(32, "180", block=16),
    "designed-64": Constraints(64, "90", block=16),
}
"""The search spaces of the catalogue's designed schemes (besides the defaults: closed,
cancelling over the cycle, |listed cumulative| <= 180 deg).
"""
_DESIGN_RULE = ("rank the admissible set by mean_residual_rss_starts (the RSS over the 24 "
                "error terms of the cycle-mean residual's equivalent tilt, worst over the start "
                "stops, default sensor preset), re-rank the best 5 by nav_24h (24 h linear "
                "model, case a with the worst sign pattern, worst start; 10 deg/s, 10 deg/s^2, "
                "60 s dwell, 60 s output step) and take rank 1")
"""The selection rule of the designed schemes, fixed before their navigation results."""


def repeated_block(sequence: str, reading: str = "base") -> tuple[str, int]:
    """``(block, repeats)``: the shortest block whose repetition is the cycle and that returns
    the IMU to its start orientation in ``reading`` (the whole cycle, 1 when none).
    """
    moves = sequence.split()
    n = len(moves)
    for p in range(1, n):
        if n % p == 0 and moves == moves[:p] * (n // p):
            block = " ".join(moves[:p])
            if Scheme.from_sequence(block, reading=reading).closed():
                return block, n // p
    return " ".join(moves), 1


def designed_scheme(name: str, seed: int = 0) -> Scheme:
    """Recompute the designed catalogue scheme ``name`` (a key of :data:`DESIGN_SPACES`) by
    the module's selection rule (fixed before the results), status ``designed``.
    """
    if name not in DESIGN_SPACES:
        raise ValueError(f"unknown designed scheme {name!r}; known: {', '.join(DESIGN_SPACES)}")
    cons = DESIGN_SPACES[name]
    r = nav_search(cons, NAV_24H, rerank=5, seed=seed, dt=60.0)
    how = (f"sampled: {r.sampled['draws']} uniform draws (seed {r.sampled['seed']}) of "
           f"{r.sampled['chains']} block chains, {r.found} distinct admissible"
           if r.sampled else f"all {r.found} admissible sequences")
    obj = r.objectives_of(0)
    block, reps = repeated_block(r.sequences[0], cons.reading)
    times = {2: "twice", 3: "three times", 4: "four times"}.get(reps, f"{reps} times")
    shape = (f"the {len(block.split())}-position block {block.replace(' ', '')} run {times}"
             if reps > 1 else "no repeated block")
    source = (f"DESIGNED by rinslib.design.navsearch (not from the paper): {cons.describe()}; "
              f"{how}; rule: {_DESIGN_RULE}")
    notes = (f"designed for the navigation error, not a paper scheme; {shape}; at design time: "
             f"mean_residual_worst_starts {obj['mean_residual_worst_starts']} arcsec, "
             f"mean_residual_rss_starts {obj['mean_residual_rss_starts']} arcsec (equivalent "
             f"tilt), nav_24h {obj['nav_24h_m']} m (default preset, assumed sensor errors "
             "and timing)")
    return r.scheme(0, name=name, status="designed", source=source, notes=notes)
