"""Studies, tables and figures of the chapter "Designing a rotation scheme".

Built on the scheme-design search (:mod:`rinslib.design`) and on the linear error model
(:func:`rinslib.studies.analyse`): which reading of Option 5's "full error compensation every
16 positions" admits what, how much the admissible candidates spread on the residual metrics
and on the 24 h indicators, and whether any scheme beyond the paper dominates the
reconstructed Option 5. The residual metrics are in the units of
:mod:`rinslib.design.objectives`; the indicators are computed in SI and shown in the display
units of :func:`rinslib.units.indicator_factors` (m, m/s, arcsec). Catalogue names are
resolved here, at the edge.
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..catalogue import resolve_scheme
from ..design import (AXES3, ERROR_TYPES, FIG5_RELATIONS, OBJECTIVES, Constraints, Infeasible,
                      SearchResult, cancelling_offsets, candidate_metrics, check_constraints,
                      objective_value, search)
from ..properties import odd_symmetry_count
from ..schemes import Scheme
from ..sensors import SensorErrors
from ..studies import analyse
from ..units import INDICATORS, indicator_factors
from .plotting import scheme_label

__all__ = ["SIZE_SPACES", "BEYOND_SPACES", "option5_interpretations", "dominates",
           "beyond_paper", "linear_indicators", "space_table", "strict_option3",
           "result_header", "ranking_table", "blocks_per_state_table", "offset_cut_line",
           "interpretations_table", "option5_summary", "spread_figure", "spread_table",
           "max_drift_lines", "beyond_table", "best_dominating", "candidate_scheme",
           "metrics_comparison_table", "candidate_indicators", "indicator_table",
           "indicator_comparison_lines"]

SIZE_SPACES = {
    "16 x A-D, cycle cancels": Constraints(16, "180"),
    "16 x E-H, cycle cancels": Constraints(16, "90"),
    "32 x E-H, 16-blocks cancel": Constraints(32, "90", block=16),
    "64 x E-H, 16-blocks cancel": Constraints(64, "90", block=16),
}
"""The spaces whose sizes the chapter reports (:func:`space_table`)."""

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

_INDICATOR_COLUMNS = [f"{short} {ind.unit}" for short, ind in zip(
    ("lat", "lon", "vE", "vN", "roll", "pitch", "yaw"), INDICATORS)]
"""Short column headers of the seven indicators of :data:`rinslib.units.INDICATORS`."""


# ------------------------------------------------------------------------------------------
# Studies
# ------------------------------------------------------------------------------------------
def option5_interpretations(limit: int = 5_000_000) -> list[dict]:
    """How many 64-position E-H schemes meet each reading of Option 5's compensation claim.

    Parameters
    ----------
    limit : int
        Cap on the sequences materialised per search.

    Returns
    -------
    list of dict
        Per reading of "full error compensation every 16 positions": ``reading``,
        ``admissible``, and the counts after the exclusion of option4's blocks, after that
        with the odd-symmetry count 12, and with the four Fig. 5 relations.
    """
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
        base = search(Constraints(64, "90", **kw), limit=limit, raise_empty=False)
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
    """Pareto dominance on the paper's own metrics.

    Parameters
    ----------
    m1, m2 : dict
        Metrics (:func:`rinslib.design.metrics_dict` keys).
    types : tuple of str
        Error types compared (of :data:`rinslib.design.ERROR_TYPES`).
    tol : float
        Tolerance of the comparisons (metric units).

    Returns
    -------
    bool
        Whether ``m1`` is <= ``m2`` on every max and mean of ``types`` and axes, and < on
        at least one.
    """
    keys = [f"{s}_{t}_{a}" for s in ("max", "mean") for t in types for a in AXES3]
    le = all(m1[k] <= m2[k] + tol for k in keys)
    lt = any(m1[k] < m2[k] - tol for k in keys)
    return le and lt


def beyond_paper(reference: Scheme | str = "option5", spaces: dict | None = None,
                 objective: str = "paper", top: int = 3) -> list[dict]:
    """Schemes that Pareto-dominate a reference on the residual metrics.

    Parameters
    ----------
    reference : Scheme or str
        The reference scheme (a catalogue name is resolved).
    spaces : dict, optional
        ``{name: Constraints}``; default :data:`BEYOND_SPACES`.
    objective : str
        Objective of the "better objective" count (a key of :data:`rinslib.design.OBJECTIVES`).
    top : int
        How many dominating schemes to list per space.

    Returns
    -------
    list of dict
        Per space: ``space``, ``positions``, ``admissible``, ``dominate the reference``,
        ``better objective`` and ``best`` (the first ``top`` dominating sequences with their
        metrics).
    """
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


def linear_indicators(schemes, errors="default", case: str = "b", metric: str = "max_rms",
                      hours: float = 24.0, turntable=None) -> np.ndarray:
    """The 24 h indicators of the linear error model for each scheme.

    Parameters
    ----------
    schemes : iterable of Scheme or str
        Schemes, catalogue names or letter strings (resolved here).
    errors : str, dict or SensorErrors
        Sensor errors (:meth:`rinslib.sensors.SensorErrors.from_json`); for case ``"b"``
        the standard deviations of constant errors drawn per run.
    case : str
        Monte Carlo case (:data:`rinslib.units.MC_CASES`).
    metric : str
        A key of :func:`rinslib.errormodel.table6_expected` (default ``max_rms``: the RMS
        over runs of the indicator curve's maximum-over-time envelope).
    hours : float
        Duration (h).
    turntable : rinslib.turntable.Turntable, optional
        Default turntable of :func:`rinslib.studies.analyse`.

    Returns
    -------
    numpy.ndarray
        (n, 7) in the order of :data:`rinslib.units.INDICATOR_NAMES`, SI units (m, m/s,
        rad).
    """
    se = SensorErrors.from_json(errors)
    out = []
    for s in schemes:
        r = analyse(resolve_scheme(s), se, turntable=turntable, hours=hours, case=case)
        if metric not in r["expected"]:
            raise ValueError(f"unknown metric {metric!r}; known: {', '.join(r['expected'])}")
        out.append(np.asarray(r["expected"][metric], dtype=float))
    return np.array(out).reshape(len(out), -1)


# ------------------------------------------------------------------------------------------
# Tables and lines of the chapter
# ------------------------------------------------------------------------------------------
def space_table(spaces: dict | None = None) -> pd.DataFrame:
    """Size of the search spaces.

    Parameters
    ----------
    spaces : dict, optional
        ``{name: Constraints}``; default :data:`SIZE_SPACES`.

    Returns
    -------
    pandas.DataFrame
        Per space: the raw sequences (within the bound), the partial sequences generated
        and the admissible count.
    """
    rows = []
    for name, cons in (spaces or SIZE_SPACES).items():
        r = search(cons, raise_empty=False)
        rows.append({"space": name, "raw sequences": f"{r.space:.3g}", "generated": r.generated,
                     "admissible": r.found})
    return pd.DataFrame(rows)


def strict_option3(formalisations=({"max_run": 1}, {"reciprocating": True})) -> list[tuple]:
    """The strict formalisations of ref [25]'s principles and why they are infeasible.

    Parameters
    ----------
    formalisations : iterable of dict
        Extra :class:`rinslib.design.Constraints` fields on 16 A-D moves.

    Returns
    -------
    list of tuple
        ``(fields, message)``: the :class:`rinslib.design.Infeasible` message of each
        (``"feasible"`` if a scheme exists).
    """
    out = []
    for kw in formalisations:
        try:
            search(Constraints(16, "180", **kw))
            out.append((kw, "feasible"))
        except Infeasible as exc:
            out.append((kw, str(exc)))
    return out


def result_header(res: SearchResult) -> str:
    """Two lines naming a search's constraints, its admissible count and its objective.

    Parameters
    ----------
    res : SearchResult
        A search result.

    Returns
    -------
    str
        The constraint description, then ``admissible: n | objective: name - meaning``.
    """
    return (f"{res.constraints.describe()}\nadmissible: {res.found} | objective: "
            f"{res.objective} - {OBJECTIVES[res.objective]}")


def ranking_table(res: SearchResult, n: int = 8,
                  keys=("max_drift", "mean_drift", "max_scale", "mean_install")) -> pd.DataFrame:
    """The best ``n`` sequences of a search with their residual metrics.

    Parameters
    ----------
    res : SearchResult
        A search result.
    n : int
        How many ranks.
    keys : tuple of str
        Metrics ``<max|mean>_<type>`` shown as x/y/z (units of :mod:`rinslib.design`).

    Returns
    -------
    pandas.DataFrame
        Indexed by rank, with the sequence and one ``"<key> x/y/z"`` column per key.
    """
    out = []
    for k in range(min(n, res.found)):
        m = res.metrics_of(k)
        row = {"rank": k + 1, "sequence": res.sequences[k]}
        for key in keys:
            row[key + " x/y/z"] = "/".join(f"{m[f'{key}_{a}']:.2f}" for a in "xyz")
        out.append(row)
    return pd.DataFrame(out).set_index("rank")


def blocks_per_state_table(ob: dict) -> pd.DataFrame:
    """Cancelling blocks per start state of the listed sums.

    Parameters
    ----------
    ob : dict
        :func:`rinslib.design.offset_block_sequences` output.

    Returns
    -------
    pandas.DataFrame
        Counts, rows ``cz deg`` and columns ``cy deg`` (listed sums in deg).
    """
    bps = pd.Series(ob["blocks_per_state"])
    bps.index = pd.MultiIndex.from_tuples([(90 * a, 90 * b) for a, b in bps.index],
                                          names=["cz deg", "cy deg"])
    return bps.unstack("cy deg")


def offset_cut_line(ob: dict, positions: int = 64) -> str:
    """How many sequences come from cutting block chains at an offset, by cut.

    Parameters
    ----------
    ob : dict
        :func:`rinslib.design.offset_block_sequences` output.
    positions : int
        Cycle length of ``ob`` (moves).

    Returns
    -------
    str
        One line: the count and ``{cut position: count}``.
    """
    return (f"{positions}-sequences cut at an offset: {len(ob['sequences'])} | by cut: "
            f"{dict(sorted(ob['offsets'].items()))}")


def interpretations_table(limit: int = 5_000_000) -> pd.DataFrame:
    """:func:`option5_interpretations` as a table indexed by the reading.

    Parameters
    ----------
    limit : int
        Cap on the sequences materialised per search.

    Returns
    -------
    pandas.DataFrame
        Counts per reading of the compensation claim.
    """
    return pd.DataFrame(option5_interpretations(limit)).set_index("reading")


def option5_summary(res: SearchResult, scheme: Scheme | str = "option5") -> str:
    """The constraints, count, cancelling cuts and odd-symmetry counts of Option 5.

    Parameters
    ----------
    res : SearchResult
        :func:`rinslib.design.reconstruct` ``(5)``.
    scheme : Scheme or str
        The catalogue's Option 5 (resolved).

    Returns
    -------
    str
        Four lines: constraints; admissible count; the cuts at which the 16-blocks of rank
        1 cancel; the odd-symmetry counts of ``scheme`` by kind.
    """
    off = cancelling_offsets(res.codes, res.constraints.block, res.table)
    s = resolve_scheme(scheme)
    kinds = {k: odd_symmetry_count(s, kind=k) for k in ("point", "mirror", "negated-copy")}
    return "\n".join([
        res.constraints.describe(), f"admissible: {res.found}",
        f"cuts at which the 16-blocks cancel, rank 1: {[int(o) for o in np.nonzero(off[0])[0]]}",
        f"odd-symmetry counts of the catalogue's Option 5 by kind: {kinds}"])


def _summed(res: SearchResult, kind: str, et: str) -> np.ndarray:
    return res.metrics[kind][:, ERROR_TYPES.index(et)].sum(axis=1)


def spread_figure(results: dict):
    """Box plots of the residual metrics among admissible schemes.

    Parameters
    ----------
    results : dict
        ``{label: SearchResult}``, e.g. the readings B and C of Option 5.

    Returns
    -------
    matplotlib.figure.Figure
        Three panels (drift, scale, install): max and mean of the sum over x, y, z per
        result (units of :mod:`rinslib.design.objectives`).
    """
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6))
    for ax, et in zip(axes, ("drift", "scale", "install")):
        data, labels = [], []
        for lab, res in results.items():
            for kind in ("max", "mean"):
                data.append(_summed(res, kind, et))
                labels.append(f"{kind} {lab}")
        ax.boxplot(data, tick_labels=labels)
        ax.set_title(f"{et}: sum over x, y, z")
        ax.tick_params(axis="x", rotation=45)
    fig.suptitle("Spread of residual metrics among admissible 64-position schemes "
                 "(reconstruction candidates, not the paper's Table 2)")
    fig.tight_layout()
    return fig


def spread_table(results: dict) -> pd.DataFrame:
    """Min, median and max of the summed residual metrics among admissible schemes.

    Parameters
    ----------
    results : dict
        ``{label: SearchResult}``.

    Returns
    -------
    pandas.DataFrame
        Rows ``<max|mean> <type>``, columns ``(label (n), min|median|max)``, rounded to
        1e-3 (units of :mod:`rinslib.design.objectives`).
    """
    def spread(res):
        rows = {}
        for et in ("drift", "scale", "install"):
            for kind in ("max", "mean"):
                v = _summed(res, kind, et)
                rows[f"{kind} {et}"] = {"min": round(v.min(), 3),
                                        "median": round(np.median(v), 3),
                                        "max": round(v.max(), 3)}
        return pd.DataFrame(rows).T

    return pd.concat({f"{lab} ({res.found})": spread(res) for lab, res in results.items()},
                     axis=1)


def max_drift_lines(reference: Scheme | str, results: dict) -> str:
    """How many admissible schemes reach a reference's maximum drift residual on every axis.

    Parameters
    ----------
    reference : Scheme or str
        The reference (resolved), e.g. ``"option4"``.
    results : dict
        ``{label: SearchResult}``.

    Returns
    -------
    str
        The reference's max drift x/y/z (eps/omega), then one line per result.
    """
    s = resolve_scheme(reference)
    m = candidate_metrics(s)
    ref = np.array([m[f"max_drift_{a}"] for a in "xyz"])
    lines = [f"Option {s.option} ({s.status}) max drift x/y/z: {np.round(ref, 3)}"]
    for lab, res in results.items():
        mx = res.metrics["max"][:, 0]
        n_le = int(np.all(mx <= ref + 1e-6, axis=1).sum())
        lines.append(f"reading {lab}: {res.found} schemes, {n_le} with max drift <= "
                     f"Option {s.option}'s on every axis")
    return "\n".join(lines)


def beyond_table(rows: list[dict]) -> pd.DataFrame:
    """:func:`beyond_paper` as a table indexed by the space (without the best sequences).

    Parameters
    ----------
    rows : list of dict
        :func:`beyond_paper` output.

    Returns
    -------
    pandas.DataFrame
        Positions, admissible, dominating and better-objective counts per space.
    """
    return pd.DataFrame([{k: v for k, v in r.items() if k != "best"}
                         for r in rows]).set_index("space")


def best_dominating(rows: list[dict], space: str) -> dict:
    """The best dominating scheme of one space of :func:`beyond_paper`.

    Parameters
    ----------
    rows : list of dict
        :func:`beyond_paper` output.
    space : str
        The space's name.

    Returns
    -------
    dict
        ``{"sequence", "metrics"}`` of its first dominating scheme.
    """
    return next(r for r in rows if r["space"] == space)["best"][0]


def candidate_scheme(sequence: str, name: str = "design-16") -> Scheme:
    """A found sequence as a user scheme.

    Parameters
    ----------
    sequence : str
        Letter string (``base`` reading).
    name : str
        Scheme name.

    Returns
    -------
    Scheme
        Status ``user``, source ``rinslib.report.design.beyond_paper``.
    """
    return Scheme.from_sequence(sequence, name=name, status="user",
                                source="rinslib.report.design.beyond_paper")


def metrics_comparison_table(schemes, keys=("max_drift_x", "max_drift_y", "max_drift_z",
                                            "mean_drift_x", "mean_drift_y", "mean_drift_z",
                                            "max_scale_z", "mean_install_x")) -> pd.DataFrame:
    """Residual metrics of schemes side by side.

    Parameters
    ----------
    schemes : iterable of Scheme
        Schemes with quarter- or half-turn moves.
    keys : tuple of str
        Metric keys (:func:`rinslib.design.candidate_metrics`).

    Returns
    -------
    pandas.DataFrame
        One row per scheme (labelled with its provenance status), one column per key.
    """
    cmp = [(s, candidate_metrics(s)) for s in schemes]
    return pd.DataFrame({scheme_label(s): {k: m[k] for k in keys} for s, m in cmp}).T


def candidate_indicators(schemes, candidates: dict) -> dict:
    """24 h indicators of the catalogue and of admissible candidates, in display units.

    Parameters
    ----------
    schemes : iterable of Scheme
        The catalogue (or any schemes).
    candidates : dict
        ``{label: list of letter strings}`` of candidates (e.g. a search's sequences).

    Returns
    -------
    dict
        ``{"catalogue": (n, 7), label: (m, 7), ...}``: :func:`linear_indicators` times
        :func:`rinslib.units.indicator_factors` (m, m/s, arcsec).
    """
    f = indicator_factors()
    out = {"catalogue": linear_indicators(list(schemes)) * f}
    for lab, seqs in candidates.items():
        out[lab] = linear_indicators(seqs) * f
    return out


def indicator_table(schemes, ind: dict, labels: dict) -> pd.DataFrame:
    """The 24 h indicator table of the chapter.

    Parameters
    ----------
    schemes : iterable of Scheme
        The schemes of ``ind["catalogue"]``, in order.
    ind : dict
        :func:`candidate_indicators` output.
    labels : dict
        ``{key of ind: row label}``; several rows (min and max over the candidates) when
        the label contains ``{stat}``, one row (the first candidate) otherwise.

    Returns
    -------
    pandas.DataFrame
        Rows per scheme and candidate set, columns the seven indicators of
        :data:`rinslib.units.INDICATORS` in display units, rounded to 1e-3.
    """
    rows = {scheme_label(s): v for s, v in zip(schemes, ind["catalogue"])}
    for key, label in labels.items():
        if "{stat}" in label:
            rows[label.format(n=len(ind[key]), stat="min")] = ind[key].min(axis=0)
            rows[label.format(n=len(ind[key]), stat="max")] = ind[key].max(axis=0)
        else:
            rows[label] = ind[key][0]
    return pd.DataFrame(rows, index=_INDICATOR_COLUMNS).T.round(3)


def indicator_comparison_lines(schemes, ind: dict, labels: dict) -> str:
    """How many candidates beat Options 4 and 5 on all four position/velocity indicators.

    Parameters
    ----------
    schemes : iterable of Scheme
        The schemes of ``ind["catalogue"]``, in order (Options 4 and 5 among them).
    ind : dict
        :func:`candidate_indicators` output.
    labels : dict
        ``{key of ind: reading label}``.

    Returns
    -------
    str
        One line per candidate set.
    """
    by_option = {s.option: v for s, v in zip(schemes, ind["catalogue"])}
    o4, o5 = by_option[4], by_option[5]
    lines = []
    for key, lab in labels.items():
        arr = ind[key]
        lines.append(f"reading {lab}: {len(arr)} candidates; "
                     f"{int(np.all(arr[:, :4] < o4[:4], axis=1).sum())} beat Option 4 on all "
                     f"four position/velocity indicators; "
                     f"{int(np.all(arr[:, :4] < o5[:4], axis=1).sum())} beat the catalogue's "
                     "Option 5")
    return "\n".join(lines)
