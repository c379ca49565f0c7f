"""The design search ranked by the navigation error: per-term objectives, then the 24 h model.

:func:`nav_search` takes the admissible set of a constraint set (every sequence, from
:func:`rinslib.design.search`; when that is refused by the work budget, a seeded uniform
sample of the chained space, :func:`rinslib.design.sampling.sample_chains`, and the result
says so), ranks it by a per-term navigation objective of
:mod:`rinslib.design.navigation` at a turntable timing, and re-ranks the best few by the
exact 24 h linear model (:func:`indicators_24h`): the seven indicators of case a with the
worst sign pattern of the 24 constant terms (:func:`rinslib.envelope.signs.extremes`,
exact) and of case b, each the worst over the cyclic start stops
(:func:`rinslib.errormodel.propagation.unit_responses_all_starts`). The re-ranking score
``nav_24h`` is the larger of the latitude and longitude indicators (m) of the worst sign
pattern at the worst start.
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
                          positive_integer)
from .constraints import Constraints
from .movetable import codes_to_sequences, move_table
from .navigation import NAV_OBJECTIVES, nav_objectives, nav_table
from .objectives import metrics_array, metrics_dict, rank_order
from .sampling import sample_chains
from .search import search

__all__ = ["NAV_SEARCH_OBJECTIVES", "SAMPLE_DRAWS", "NavSearchResult", "nav_search",
           "indicators_24h", "NAV_24H", "DESIGN_SPACES", "DESIGN_RULE", "designed_scheme",
           "repeated_block"]

NAV_24H = "nav_24h"
"""The re-ranking objective: max(latitude, longitude) of case a, worst signs, worst start (m)."""
NAV_SEARCH_OBJECTIVES = tuple(NAV_OBJECTIVES) + (NAV_24H,)
"""Objectives of :func:`nav_search`."""
SAMPLE_DRAWS = 20000
"""Draws of the uniform sample when the admissible set is too large to enumerate."""
MAX_ENUMERATED = 1_000_000
DRAW_BYTES = 2400
"""Peak bytes per sampled draw besides its codes (the objectives of the 24 error terms)."""
DRAW_SECONDS = 5e-5
"""Time per sampled draw (s), generous (20,000 draws take about a second)."""
"""Default ``max_candidates`` of the enumeration in :func:`nav_search` (beyond it the set is
sampled): about a minute of navigation objectives and 1 GB of chained candidates."""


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
    """The seven 24 h indicators of case a (worst signs) and case b, worst over the starts.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme at its catalogued start (start 1).
    turntable : rinslib.turntable.Turntable, optional
        Timing (rate rad/s, acceleration rad/s^2, dwell s).
    errors : rinslib.sensors.SensorErrors, str or list of them, optional
        Sensor errors or preset (default ``"default"``): case a fixes the values with the
        worst sign pattern, case b draws them with these magnitudes as standard deviations.
        A list evaluates each on the same unit responses (one dict per entry).
    hours : float
        Duration (h).
    starts : sequence of int, optional
        Cyclic start stops (default all).
    model : rinslib.errormodel.ErrorModel, optional
    dt : float
        Output step (s): the divisor of the cycle nearest it is used.

    Returns
    -------
    dict
        ``a_worst``, ``b`` (7,) SI (:data:`rinslib.units.INDICATORS`): the maximum over the
        starts of ``max_t`` RMS; ``a_worst_start1``, ``b_start1`` (7,) at start 1;
        ``a_worst_min_start``, ``b_min_start`` (7,) the minimum over the starts;
        ``worst_start_a``, ``worst_start_b``, ``best_start_a``, ``best_start_b`` (7,) the
        start stop of each maximum and minimum (ties to the earliest, :mod:`rinslib.ties`);
        ``nav_24h`` (m) = max of the two position entries of ``a_worst``; a list of them
        for a list of ``errors``.
    """
    from ..envelope.signs import extremes

    many = isinstance(errors, (list, tuple))
    errs = [_errors(e) for e in (errors if many else [errors])]
    ps = [parameter_vector(e) for e in errs]
    noise = [noise_levels(e) for e in errs]
    model = model or ErrorModel()
    cycle = Trajectory(scheme, turntable).cycle_time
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
    """Outcome of :func:`nav_search`.

    Attributes
    ----------
    constraints : Constraints
    objective : str
        A name of :data:`NAV_SEARCH_OBJECTIVES`.
    turntable : rinslib.turntable.Turntable
        The timing of the objectives.
    codes : numpy.ndarray
        uint8 (m, N): the ranked candidates (best first; with ``nav_24h`` the re-ranked
        ones first).
    values : dict
        The arrays of :func:`rinslib.design.navigation.nav_objectives`, ranked.
    found : int
        Admissible sequences evaluated (all of them, or the admissible part of the sample).
    space : int
        Admissible set size when exhaustive; the size of the chained space when sampled.
    sampled : dict or None
        ``{"method", "seed", "draws", "distinct", "chains"}`` when the set was sampled.
    seconds : float
    reranked : list of dict
        :func:`indicators_24h` of the re-ranked candidates (in the final order), with
        ``rank_by_objective`` (1-based, before the re-ranking).
    rank_objective : str
        The objective of the first ranking (for ``nav_24h``: ``mean_residual_rss_starts``).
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
        """The ranked sequences (letter strings, best first).

        Returns
        -------
        list of str
        """
        return codes_to_sequences(self.codes, move_table(self.constraints.moves).letters)

    def scheme(self, k: int = 0, name: str | None = None, status: str = "user",
               source: str | None = None, **kw) -> Scheme:
        """The k-th ranked candidate as a scheme.

        Parameters
        ----------
        k : int
            Rank, 0 = best.
        name, status, source : str, optional
            Scheme fields (default source: the constraints, the objective and the rank).
        **kw
            Further :meth:`rinslib.schemes.Scheme.from_sequence` fields.

        Returns
        -------
        Scheme
        """
        if not len(self.codes):
            raise ValueError("the search found no scheme")
        src = source or (f"rinslib.design nav_search: {self.constraints.describe()}; rank "
                         f"{k + 1} of {self.found} by objective {self.objective!r}")
        return Scheme.from_sequence(self.sequences[k], name=name or f"design-{k + 1}",
                                    reading=self.constraints.reading, status=status,
                                    source=src, **kw)

    def objectives_of(self, k: int) -> dict:
        """The navigation objective values of the k-th candidate.

        Parameters
        ----------
        k : int
            Rank, 0 = best.

        Returns
        -------
        dict
            Each key of :data:`rinslib.design.navigation.NAV_OBJECTIVES` in arcsec of
            equivalent tilt (rounded to 1e-4), plus ``worst_term``, ``worst_start``,
            ``cycle_s`` and, for re-ranked candidates, ``nav_24h_m`` and the indicators.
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
        """A JSON-ready summary (the CLI's output).

        Parameters
        ----------
        n : int
            How many best candidates to list.

        Returns
        -------
        dict
            ``found``, ``found_is``, ``searched``, ``space``, ``seconds``, ``objective``,
            ``constraints``, ``counts``, ``sampled``, ``timing``, ``best`` (each
            ``{"sequence", "metrics", "objectives"}``).
        """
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
        check_budget({"bytes": n * (cons.positions + DRAW_BYTES), "seconds": n * DRAW_SECONDS},
                     f"a sample of {n} draws", "the sample", force)
        s = sample_chains(cons, n, seed, source, _Budget(force))
        return s.codes, s.chains, {"method": s.method, "seed": s.seed, "draws": s.draws,
                                   "distinct": s.distinct, "chains": s.chains}
    try:
        res = search(cons, "mean", force=force,
                     max_candidates=MAX_ENUMERATED if max_candidates is None else max_candidates,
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

    Parameters
    ----------
    cons : Constraints
        The constraint set.
    objective : str
        A name of :data:`NAV_SEARCH_OBJECTIVES` (lower is better). ``nav_24h`` ranks by
        ``mean_residual_rss_starts`` first and re-ranks the best ``rerank`` by the 24 h model.
    turntable : rinslib.turntable.Turntable, optional
        Timing of the objectives and of the 24 h model (default ``Turntable()``).
    errors : rinslib.sensors.SensorErrors or str, optional
        Term sizes and the 24 h model's errors (default preset ``"default"``).
    rerank : int
        How many of the best are evaluated by the 24 h model (0: none, except that
        ``nav_24h`` needs at least 1).
    sample : "auto", int or None
        ``"auto"``: enumerate, and when that is refused by the work budget draw
        :data:`SAMPLE_DRAWS` chains (:func:`rinslib.design.sampling.sample_chains`); an
        integer: always sample that many draws; ``None``: refuse.
    seed : int
        Seed of the sample.
    max_candidates : int, optional
        Largest number of chained candidates enumerated (default :data:`MAX_ENUMERATED`);
        beyond it the set is sampled (``sample="auto"``) or refused.
    force, progress, source
        As for :func:`rinslib.design.search`.
    hours : float
        Horizon of the 24 h model (h).
    dt : float
        Output step of the 24 h model (s; the divisor of the cycle nearest it).

    Returns
    -------
    NavSearchResult

    Raises
    ------
    ValueError
        For an unknown objective or a bad ``rerank``.
    rinslib.validation.ResourceLimitError
        When the enumeration is refused and ``sample`` is ``None``, or the sample's block
        enumeration itself exceeds the budget.
    rinslib.design.Infeasible
        When nothing meets the constraints.
    """
    if objective not in NAV_SEARCH_OBJECTIVES:
        raise ValueError(f"unknown navigation objective {objective!r}; known: "
                         f"{', '.join(NAV_SEARCH_OBJECTIVES)}")
    if isinstance(rerank, bool) or not isinstance(rerank, (int, np.integer)) or rerank < 0:
        raise ValueError(f"rerank must be an integer >= 0, got {rerank!r}")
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
    nre = min(len(codes), max(rerank, 1 if objective == NAV_24H else 0))
    reranked = []
    letters = move_table(cons.moves).letters
    if nre:
        first_scheme = Scheme.from_sequence(codes_to_sequences(codes[:1], letters)[0],
                                            reading=cons.reading)
        one = estimate_linear_model(first_scheme, tt, hours, dt=dt)
        check_budget({"bytes": one["bytes"], "seconds": 2 * nre * one["seconds"]},
                     f"the 24 h model of {nre} candidates", "rerank", force)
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
"""The search spaces of the catalogue's designed schemes (every constraint besides the
defaults: closed cycle, cancellation over the cycle, |listed cumulative| <= 180 deg)."""
DESIGN_RULE = ("rank the admissible set by mean_residual_rss_starts (the RSS over the 24 "
               "error terms of the cycle-mean residual's equivalent tilt, worst over the start "
               "stops, default sensor preset), re-rank the best 5 by nav_24h (24 h linear "
               "model, case a with the worst sign pattern, worst start; 10 deg/s, 10 deg/s^2, "
               "60 s dwell, 60 s output step) and take rank 1")
"""The selection rule of the designed schemes, fixed before their navigation results."""


def repeated_block(sequence: str, reading: str = "base") -> tuple[str, int]:
    """The shortest block whose repetition is the whole cycle.

    Parameters
    ----------
    sequence : str
        Space-separated moves (letters or tokens) of one cycle.
    reading : str
        Its reading: a block repeats the same motion only when it returns the IMU to its
        start orientation (:meth:`rinslib.schemes.Scheme.closed`).

    Returns
    -------
    tuple
        ``(block, repeats)``: the block's moves (space-separated) and how often it runs per
        cycle (1 when the cycle is no repetition).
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
    """Recompute a designed catalogue scheme by :data:`DESIGN_RULE` over its space.

    Parameters
    ----------
    name : str
        A key of :data:`DESIGN_SPACES`.
    seed : int
        Seed of the sample where the space is sampled.

    Returns
    -------
    Scheme
        Status ``designed``, with the space, the rule and (when sampled) the sampling in its
        ``source`` and ``notes``.

    Raises
    ------
    ValueError
        For an unknown name.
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
              f"{how}; rule: {DESIGN_RULE}")
    notes = (f"designed for the navigation error, not a paper scheme; {shape}; at design time: "
             f"mean_residual_worst_starts {obj['mean_residual_worst_starts']} arcsec, "
             f"mean_residual_rss_starts {obj['mean_residual_rss_starts']} arcsec (equivalent "
             f"tilt), nav_24h {obj['nav_24h_m']} m (default preset, assumed sensor errors "
             "and timing)")
    return r.scheme(0, name=name, status="designed", source=source, notes=notes)
