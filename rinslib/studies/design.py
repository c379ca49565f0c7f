"""The scheme-search studies of the design chapter (:mod:`rinslib.design`): which reading of
Option 5's "full error compensation every 16 positions" admits what, how the admissible
candidates spread on the residual metrics and on the 24 h indicators, and whether a scheme
beyond the paper dominates the reconstructed Option 5.

Residual metrics in the units of :mod:`rinslib.design.objectives`; indicators SI (m, m/s, rad).
"""
from __future__ import annotations

import numpy as np

from ..catalogue import paper_options, resolve_scheme
from ..design import (AXES3, ERROR_TYPES, FIG5_RELATIONS, OBJECTIVES, OPTION5_DWELL,
                      Constraints, Infeasible, cancelling_offsets, candidate_metrics,
                      check_constraints, move_table, objective_value, reconstruct,
                      search, sequences_to_codes)
from ..design.families import family_constraints
from ..properties import odd_symmetry_count
from ..schemes import Scheme
from ..store import compare, load_study, same_inputs
from ..validation import nonnegative_integer, positive_integer
from .linear import linear_indicators

__all__ = ["BEYOND_SPACES", "interpretation_counts", "dominates", "beyond_paper", "space_sizes",
           "strict_option3", "search_summary", "ranked_metrics", "option5_facts", "summed_metrics",
           "metric_spreads", "max_drift_counts", "residual_metric_records", "candidate_scheme",
           "candidate_indicators", "candidates_beating", "INTERPRETATIONS_STUDY",
           "interpretation_record", "stored_interpretations", "interpretation_spot_check",
           "CANDIDATES_STUDY", "chapter_candidates", "candidate_indicator_record",
           "stored_candidate_indicators", "indicator_spot_check"]

INTERPRETATIONS_STUDY = "design_interpretations"
"""The stored study of :func:`interpretation_counts` (``data/results/design_interpretations.json``,
:mod:`rinslib.stored`)."""
CANDIDATES_STUDY = "design_candidate_indicators"
"""The stored study of the chapter's :func:`candidate_indicators`."""

_SIZE_SPACES = {
    "16 x A-D, cycle cancels": Constraints(16, "180"),
    "16 x E-H, cycle cancels": Constraints(16, "90"),
    "32 x E-H, 16-blocks cancel": Constraints(32, "90", block=16),
    "64 x E-H, 16-blocks cancel": Constraints(64, "90", block=16),
}
"""The spaces whose sizes the chapter reports (:func:`space_sizes`)."""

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
"""The spaces searched for schemes beyond the paper (:func:`beyond_paper`)."""

_READINGS_OF_OPTION5 = {
    "A: aligned 16-blocks cancel everything": dict(block=16),
    "B: 16-blocks cancel everything at some cut of the cycle": dict(block=16, block_offset="any"),
    "C: aligned 16-blocks balance the dwell orientations, the 64-cycle cancels the rest":
        dict(block=16, block_cancels="dwell"),
    "B and C together": dict(block=16, block_offset="any", dwell_block=16),
}
"""The readings of Option 5's "full error compensation every 16 positions" as extra
:class:`rinslib.design.Constraints` fields on 64 E-H moves."""

_NARROWINGS = (("not a permutation", {"exclude_blocks_of": ("option4",)}),
               ("not a permutation, odd = 12", {"exclude_blocks_of": ("option4",),
                                                "odd_min": 12, "odd_max": 12}),
               ("with the 4 Fig. 5 relations", {"odd_relations": FIG5_RELATIONS}))


def interpretation_counts(limit: int = 5_000_000) -> dict:
    """Per reading of Option 5: the ``admissible`` 64-position E-H schemes and
    how many remain after excluding option4's blocks, with odd-symmetry count 12 too, and with
    the four Fig. 5 relations (``limit``: sequences materialised per search)."""
    out = {}
    for name, kw in _READINGS_OF_OPTION5.items():
        base = search(Constraints(64, "90", **kw), limit=limit, raise_empty=False)
        row = {"admissible": base.found}
        for label, extra in _NARROWINGS:
            c = Constraints(64, "90", **kw, **extra)
            row[label] = int(check_constraints(base.codes, c, base.table).sum()) if base.found \
                else 0
        out[name] = row
    return out


def dominates(m1: dict, m2: dict, types=("drift", "scale", "install"), tol=1e-9) -> bool:
    """Pareto dominance on the paper's metrics: ``m1`` <= ``m2`` on every max and mean of ``types``
    and axes (:func:`rinslib.design.metrics_dict` keys), and < on at least one (tolerance ``tol``)."""
    keys = [f"{s}_{t}_{a}" for s in ("max", "mean") for t in types for a in AXES3]
    return all(m1[k] <= m2[k] + tol for k in keys) and any(m1[k] < m2[k] - tol for k in keys)


def beyond_paper(reference: Scheme | str = "option5", spaces: dict | None = None,
                 objective: str = "paper", top: int = 3) -> list[dict]:
    """Per space (default :data:`BEYOND_SPACES`) the schemes that Pareto-dominate ``reference`` on
    the residual metrics: ``admissible``, ``dominate the reference``, ``better objective`` and
    the ``top`` dominating sequences with their metrics.
    """
    top = nonnegative_integer(top, "top")
    ref = resolve_scheme(reference)
    mref = candidate_metrics(ref)
    vref = objective_value({"max": np.array([[[mref[f"max_{t}_{a}"] for a in AXES3]
                                              for t in ERROR_TYPES]]),
                            "mean": np.array([[[mref[f"mean_{t}_{a}"] for a in AXES3]
                                               for t in ERROR_TYPES]])}, objective)[0]
    out = []
    for name, cons in (spaces or BEYOND_SPACES).items():
        r = search(cons, objective=objective, raise_empty=False)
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


def space_sizes(spaces: dict | None = None) -> dict:
    """Per space (default the chapter's four): the raw ``space`` size within the bound, the
    partial sequences ``generated`` and the ``admissible`` count."""
    out = {}
    for name, cons in (spaces or _SIZE_SPACES).items():
        r = search(cons, raise_empty=False)
        out[name] = {"space": r.space, "generated": r.generated, "admissible": r.found}
    return out


def strict_option3(formalisations=({"max_run": 1}, {"reciprocating": True})) -> list:
    """``(fields, message)`` per strict formalisation of ref [25]'s principles on 16 A-D moves:
    the :class:`rinslib.design.Infeasible` message, or ``"feasible"``."""
    out = []
    for kw in formalisations:
        try:
            search(Constraints(16, "180", **kw))
            msg = "feasible"
        except Infeasible as exc:
            msg = str(exc)
        out.append((kw, msg))
    return out


def search_summary(res) -> dict:
    """A search's ``constraints`` (list of text), ``found`` count, ``objective`` and its text."""
    return {"constraints": res.constraints.describe().split("; "), "found": res.found,
            "objective": res.objective, "objective_text": OBJECTIVES[res.objective]}


def ranked_metrics(res, n: int) -> list:
    """``(sequence, metrics dict)`` of the best ``n`` sequences of a search."""
    return [(res.sequences[k], res.metrics_of(k)) for k in range(min(n, res.found))]


def option5_facts(res, scheme: Scheme | str = "option5") -> dict:
    """For the reconstruction search of Option 5: the ``cuts`` at which the 16-blocks of rank 1
    cancel, and the odd-symmetry ``counts`` of ``scheme`` per kind (point, mirror, negated-copy)."""
    off = cancelling_offsets(res.codes, res.constraints.block, res.table)
    s = resolve_scheme(scheme)
    return {"cuts": [int(o) for o in np.nonzero(off[0])[0]],
            "counts": {k: odd_symmetry_count(s, kind=k) for k in ("point", "mirror", "negated-copy")}}


def summed_metrics(res) -> dict:
    """``{(max | mean, error type): (found,) sums over x, y, z}`` of a search's metrics."""
    return {(kind, et): res.metrics[kind][:, ERROR_TYPES.index(et)].sum(axis=1)
            for et in ("drift", "scale", "install") for kind in ("max", "mean")}


def metric_spreads(results: dict) -> dict:
    """``{label: {"found": n, "<max|mean> <type>": (min, median, max)}}`` of the summed metrics."""
    out = {}
    for lab, res in results.items():
        rec = {"found": res.found}
        for (kind, et), v in summed_metrics(res).items():
            rec[f"{kind} {et}"] = (v.min(), np.median(v), v.max())
        out[lab] = rec
    return out


def max_drift_counts(reference: Scheme | str, results: dict) -> dict:
    """How many schemes of each search reach the reference's max drift residual on every axis
    (to 1e-6): ``{"option", "reference" (3,), "counts": {label: (found, reaching)}}``."""
    s = resolve_scheme(reference)
    m = candidate_metrics(s)
    ref = np.array([m[f"max_drift_{a}"] for a in "xyz"])
    return {"option": s.option, "reference": ref, "counts": {
        lab: (res.found, int(np.all(res.metrics["max"][:, 0] <= ref + 1e-6, axis=1).sum()))
        for lab, res in results.items()}}


def residual_metric_records(schemes) -> list[dict]:
    """:func:`rinslib.design.candidate_metrics` of each scheme (quarter- or half-turn moves)."""
    return [candidate_metrics(s) for s in schemes]


def candidate_scheme(sequence: str, name: str = "design-16") -> Scheme:
    """A found letter sequence (``base`` reading) as a user scheme."""
    return Scheme.from_sequence(sequence, name=name, status="user",
                                source="rinslib.studies.design.beyond_paper")


def candidate_indicators(schemes, candidates: dict) -> dict:
    """The 24 h indicators (:func:`rinslib.studies.linear.linear_indicators`, SI) of ``schemes``
    (``"catalogue"``) and of each ``{label: letter strings}`` set of candidates."""
    out = {"catalogue": linear_indicators(list(schemes))}
    for lab, seqs in candidates.items():
        out[lab] = linear_indicators([resolve_scheme(s) for s in seqs])
    return out


def candidates_beating(schemes, ind: dict, labels) -> dict:
    """``{label: (candidates, beating Option 4, beating Option 5)}`` on all four position and
    velocity indicators of :func:`candidate_indicators` (``schemes`` in its order)."""
    by_option = {s.option: v for s, v in zip(schemes, ind["catalogue"])}
    o4, o5 = by_option[4], by_option[5]
    return {k: (len(ind[k]), int(np.all(ind[k][:, :4] < o4[:4], axis=1).sum()),
                int(np.all(ind[k][:, :4] < o5[:4], axis=1).sum())) for k in labels}


# -- the stored studies of the chapter ------------------------------------------------------------
def _narrowed(kw: dict) -> list:
    """The base constraints of one reading of Option 5, then each narrowing's."""
    return [Constraints(64, "90", **kw)] + [Constraints(64, "90", **kw, **extra)
                                            for _, extra in _NARROWINGS]


def interpretation_record(limit: int = 5_000_000, spot: int = 8, seed: int = 0) -> dict:
    """:func:`interpretation_counts` as stored, with a seeded sample to check it by.

    Parameters
    ----------
    limit : int
        Sequences materialised per search.
    spot : int
        Admissible sequences per reading kept with their verdicts (drawn without replacement
        by ``numpy.random.default_rng(seed)``).
    seed : int
        Seed of the draw.

    Returns
    -------
    dict
        ``counts`` (:func:`interpretation_counts`), ``narrowings`` (their labels) and
        ``sample``: per reading, ``sequences`` and ``verdicts`` (one row per sequence: meets
        the reading, then each narrowing; :func:`rinslib.design.check_constraints`).
    """
    limit, spot = positive_integer(limit, "limit"), nonnegative_integer(spot, "spot")
    seed = nonnegative_integer(seed, "seed")
    counts = interpretation_counts(limit)
    rng = np.random.default_rng(seed)
    sample = {}
    for name, kw in _READINGS_OF_OPTION5.items():
        base = search(Constraints(64, "90", **kw), limit=limit, raise_empty=False)
        pick = np.sort(rng.choice(len(base.codes), size=min(spot, len(base.codes)),
                                  replace=False)) if len(base.codes) else np.zeros(0, int)
        codes = base.codes[pick]
        verdicts = np.stack([check_constraints(codes, c, base.table) for c in _narrowed(kw)],
                            axis=1) if len(codes) else np.zeros((0, 1 + len(_NARROWINGS)), bool)
        sample[name] = {"sequences": [base.sequences[int(k)] for k in pick],
                        "verdicts": verdicts}
    return {"counts": counts, "narrowings": [label for label, _ in _NARROWINGS],
            "sample": sample}


def stored_interpretations(compute_if_stale: bool = False) -> dict:
    """The stored :func:`interpretation_record` (:func:`rinslib.store.load_study`, which
    refuses an absent or stale file and names the command that regenerates it, unless
    ``compute_if_stale``)."""
    return load_study(INTERPRETATIONS_STUDY, compute_if_stale=compute_if_stale)[0]


def interpretation_spot_check(record: dict) -> dict:
    """The stored sample's verdicts recomputed live (:func:`rinslib.design.check_constraints`).

    Parameters
    ----------
    record : dict
        :func:`interpretation_record`, e.g. stored.

    Returns
    -------
    dict
        :func:`rinslib.store.compare` with ``mismatched`` the verdicts that differ, the stored
        sequences that do not meet their reading and the readings whose sample exceeds their
        ``admissible`` count, and ``sequences`` (how many were checked).
    """
    checked = bad = 0
    for name, kw in _READINGS_OF_OPTION5.items():
        rec = record["sample"][name]
        if not rec["sequences"]:
            continue
        cons = _narrowed(kw)
        table = move_table(cons[0].moves, cons[0].reading)
        codes = sequences_to_codes(rec["sequences"], table.letters)
        live = np.stack([check_constraints(codes, c, table) for c in cons], axis=1)
        stored = np.asarray(rec["verdicts"], bool)
        checked += len(codes)
        bad += int((live != stored).sum()) + int((~live[:, 0]).sum())
        bad += int(len(codes) > record["counts"][name]["admissible"])
    return compare((), f"the verdicts of {checked} sampled admissible sequences", mismatched=bad,
                   sequences=checked)


def chapter_candidates() -> dict:
    """The chapter's Option 5 candidate sets: the first 30 members of reading A
    (:func:`rinslib.design.families.family_constraints`), every one of reading B
    (:func:`rinslib.design.reconstruct`), the first 30 of reading C
    (:data:`rinslib.design.OPTION5_DWELL`) and the best 16-position A-D scheme that dominates
    the reconstructed Option 5 (:func:`beyond_paper`), ``{label: letter strings}``."""
    ra = search(family_constraints(5, "A"))
    r5 = reconstruct(5)
    rc = search(OPTION5_DWELL, raise_empty=False)
    bp = beyond_paper("option5")
    best16 = next(r for r in bp if r["space"] == "16 x A-D, cycle cancels")["best"][0]
    return {"A": ra.sequences[:30], "B": r5.sequences, "C": rc.sequences[:30],
            "design-16": [best16["sequence"]]}


def candidate_indicator_record(schemes=None) -> dict:
    """:func:`candidate_indicators` of the catalogue's options 1-5 (default) and of
    :func:`chapter_candidates` as stored: ``catalogue`` (names and letters of ``schemes``),
    ``candidates`` (``{label: letter strings}``) and ``indicators`` (``{"catalogue" or label:
    (n, 7) SI}``)."""
    schemes = list(paper_options() if schemes is None else schemes)
    cand = chapter_candidates()
    return {"catalogue": {"names": [s.name for s in schemes],
                          "letters": [s.letters for s in schemes]},
            "candidates": cand, "indicators": candidate_indicators(schemes, cand)}


def stored_candidate_indicators(schemes, candidates: dict,
                                compute_if_stale: bool = False) -> dict:
    """The stored :func:`candidate_indicators` of ``schemes`` and ``candidates``
    (:func:`rinslib.store.load_study`, which refuses an absent or stale file unless
    ``compute_if_stale``; ValueError unless the store holds exactly these)."""
    schemes = list(schemes)
    record = load_study(CANDIDATES_STUDY, compute_if_stale=compute_if_stale)[0]
    same_inputs(CANDIDATES_STUDY, [record["catalogue"], record["candidates"]],
                [{"names": [s.name for s in schemes], "letters": [s.letters for s in schemes]},
                 {k: list(v) for k, v in candidates.items()}], "schemes or candidates")
    return record["indicators"]


def indicator_spot_check(schemes, candidates: dict, ind: dict, count: int = 3,
                         seed: int = 0) -> dict:
    """Recompute ``count`` seeded rows of :func:`candidate_indicators` live and compare.

    Parameters
    ----------
    schemes : sequence of Scheme
        The catalogue schemes of ``ind``.
    candidates : dict
        ``{label: letter strings}`` of ``ind``.
    ind : dict
        :func:`candidate_indicators` result, e.g. stored.
    count : int
        Rows recomputed, drawn without replacement among every row (``"catalogue"`` and the
        labels) by ``numpy.random.default_rng(seed)``.
    seed : int
        Seed of the draw.

    Returns
    -------
    dict
        :func:`rinslib.store.compare` of the rows, with ``rows`` (``(label, index)``
        recomputed).
    """
    schemes = list(schemes)
    rows = [("catalogue", i) for i in range(len(schemes))] + [
        (k, i) for k, seqs in candidates.items() for i in range(len(seqs))]
    pick = np.sort(np.random.default_rng(seed).choice(len(rows), size=min(count, len(rows)),
                                                      replace=False))
    chosen = [rows[int(p)] for p in pick]
    pairs = [(ind[lab][i], linear_indicators([schemes[i] if lab == "catalogue" else
                                              resolve_scheme(candidates[lab][i])])[0])
             for lab, i in chosen]
    return compare(pairs, f"{len(chosen)} rows of the candidate indicators", rows=chosen)
