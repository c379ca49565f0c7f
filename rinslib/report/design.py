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

import textwrap

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..catalogue import resolve_scheme
from ..design import (AXES3, ERROR_TYPES, FIG5_RELATIONS, OBJECTIVES, Constraints, Infeasible,
                      SearchResult, cancelling_offsets, candidate_metrics, check_constraints,
                      objective_value, search)
from ..properties import odd_symmetry_count
from ..schemes import Scheme
from ..sensors import SensorErrors, require_errors
from ..studies import analyse
from ..units import INDICATORS, indicator_factors
from .plotting import group_letters, scheme_label

TABLE = {"left": "text", "decimals": 3, "mono": ("sequence",)}
"""Options of :func:`~rinslib.report.plotting.book_table` for the chapter's tables: text
columns aligned left, floats to 3 decimals, letter sequences in monospace groups of 16."""

__all__ = ["SIZE_SPACES", "BEYOND_SPACES", "interpretations_table", "dominates",
           "beyond_paper", "linear_indicators", "space_table", "strict_option3_table",
           "search_table", "ranking_table", "group_letters", "TABLE",
           "blocks_per_state_table", "offset_cut_line", "option5_table", "spread_figure",
           "spread_table", "max_drift_table", "beyond_table", "best_dominating",
           "candidate_scheme", "metrics_comparison_table", "candidate_indicators",
           "indicator_table", "indicator_comparison_table"]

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

_INDICATOR_COLUMNS = [f"{short} ({ind.unit})" for short, ind in zip(
    ("lat", "lon", "vE", "vN", "roll", "pitch", "yaw"), INDICATORS)]
"""Short column headers of the seven indicators of :data:`rinslib.units.INDICATORS`."""


# ------------------------------------------------------------------------------------------
# Studies
# ------------------------------------------------------------------------------------------
def interpretations_table(limit: int = 5_000_000) -> pd.DataFrame:
    """How many 64-position E-H schemes meet each reading of Option 5's compensation claim.

    Parameters
    ----------
    limit : int
        Cap on the sequences materialised per search.

    Returns
    -------
    pandas.DataFrame
        Indexed by the reading of "full error compensation every 16 positions": the
        ``admissible`` count, and the counts after the exclusion of option4's blocks, after
        that with the odd-symmetry count 12, and with the four Fig. 5 relations.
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
    return pd.DataFrame(rows).set_index("reading")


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
    se = require_errors(errors, "linear_indicators", names=True)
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


def strict_option3_table(formalisations=({"max_run": 1}, {"reciprocating": True})
                         ) -> pd.DataFrame:
    """The strict formalisations of ref [25]'s principles and why they are infeasible.

    Parameters
    ----------
    formalisations : iterable of dict
        Extra :class:`rinslib.design.Constraints` fields on 16 A-D moves.

    Returns
    -------
    pandas.DataFrame
        Per formalisation: ``added constraint`` (``field = value``) and ``result of the
        search`` (the :class:`rinslib.design.Infeasible` message, or ``"feasible"``).
    """
    rows = []
    for kw in formalisations:
        try:
            search(Constraints(16, "180", **kw))
            msg = "feasible"
        except Infeasible as exc:
            msg = str(exc)
        rows.append({"added constraint": ", ".join(f"{k} = {v}" for k, v in kw.items()),
                     "result of the search": msg})
    return pd.DataFrame(rows)


def search_table(res: SearchResult, extra: dict | None = None) -> pd.DataFrame:
    """A search's constraints (one per row), its admissible count and its objective.

    Parameters
    ----------
    res : SearchResult
        A search result.
    extra : dict, optional
        ``{item: value}`` rows appended at the end.

    Returns
    -------
    pandas.DataFrame
        Columns ``item`` and ``value``; the rows ``constraint`` split
        :meth:`rinslib.design.Constraints.describe` at its ``"; "``.
    """
    rows = [("constraint", c) for c in res.constraints.describe().split("; ")]
    rows += [("admissible sequences", str(res.found)),
             ("objective", f"{res.objective}: {OBJECTIVES[res.objective]}")]
    rows += [(k, str(v)) for k, v in (extra or {}).items()]
    return pd.DataFrame(rows, columns=["item", "value"])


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
        Indexed by rank, with the full sequence and one ``"<max|mean> <type> x/y/z"`` column
        per key (2 decimals).
    """
    out = []
    for k in range(min(n, res.found)):
        m = res.metrics_of(k)
        row = {"rank": k + 1, "sequence": res.sequences[k]}
        for key in keys:
            row[key.replace("_", " ") + " x/y/z"] = "/".join(f"{m[f'{key}_{a}']:.2f}"
                                                             for a in "xyz")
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


def offset_cut_line(ob: dict, positions: int = 64, width: int = 88) -> str:
    """How many sequences come from cutting block chains at an offset, by cut (wrapped text).

    Parameters
    ----------
    ob : dict
        :func:`rinslib.design.offset_block_sequences` output.
    positions : int
        Cycle length of ``ob`` (moves).
    width : int
        Line width of the wrapped text (characters).

    Returns
    -------
    str
        The count, then ``cut: count`` per cut position, wrapped at ``width``.
    """
    by_cut = ", ".join(f"{k}: {v}" for k, v in sorted(ob["offsets"].items()))
    return textwrap.fill(f"{positions}-position sequences cut at an offset: "
                         f"{len(ob['sequences'])}; by cut position, {by_cut}.", width)


def option5_table(res: SearchResult, scheme: Scheme | str = "option5") -> pd.DataFrame:
    """The constraints, count, cancelling cuts and odd-symmetry counts of Option 5.

    Parameters
    ----------
    res : SearchResult
        :func:`rinslib.design.reconstruct` ``(5)``.
    scheme : Scheme or str
        The catalogue's Option 5 (resolved).

    Returns
    -------
    pandas.DataFrame
        :func:`search_table` with two more rows: the cuts at which the 16-blocks of rank 1
        cancel, and the odd-symmetry counts of ``scheme`` by kind.
    """
    off = cancelling_offsets(res.codes, res.constraints.block, res.table)
    s = resolve_scheme(scheme)
    kinds = ", ".join(f"{k} {odd_symmetry_count(s, kind=k)}"
                      for k in ("point", "mirror", "negated-copy"))
    cuts = ", ".join(str(int(o)) for o in np.nonzero(off[0])[0])
    return search_table(res, {"cuts at which the 16-blocks of rank 1 cancel": cuts,
                              "odd-symmetry counts of the catalogue's Option 5": kinds})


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
        Three panels (drift, scale factor, installation), 7 in wide at 150 dpi: max and
        mean of the sum over x, y, z per result (units of :mod:`rinslib.design.objectives`),
        rounded to 1e-9 so that equal values plot as equal.
    """
    fig, axes = plt.subplots(1, 3, figsize=(7, 3.0), dpi=150)
    titles = {"drift": "drift", "scale": "scale factor", "install": "installation"}
    for ax, et in zip(axes, ("drift", "scale", "install")):
        data, labels = [], []
        for kind in ("max", "mean"):
            for lab, res in results.items():
                data.append(np.round(_summed(res, kind, et), 9))  # no rounding noise
                labels.append(lab)
        ax.boxplot(data, tick_labels=labels, widths=0.6)
        n = len(results)
        ax.axvline(n + 0.5, color="0.6", lw=0.8)
        for j, kind in enumerate(("max", "mean")):
            ax.text(j * n + (n + 1) / 2, 1.0, kind, ha="center", va="top",
                    transform=ax.get_xaxis_transform())
        ax.set_title(titles[et])
        ax.set_ylim(bottom=0)
        ax.set_ylim(top=ax.get_ylim()[1] * 1.12)
    axes[0].set_ylabel("residual, sum over x, y, z")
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


def max_drift_table(reference: Scheme | str, results: dict) -> pd.DataFrame:
    """How many admissible schemes reach a reference's maximum drift residual on every axis.

    Parameters
    ----------
    reference : Scheme or str
        The reference (resolved), e.g. ``"option4"``.
    results : dict
        ``{label: SearchResult}``.

    Returns
    -------
    pandas.DataFrame
        Indexed by ``reading``: the admissible count and how many have a max drift residual
        <= the reference's on every axis (its x/y/z values, eps/omega, in the header).
    """
    s = resolve_scheme(reference)
    m = candidate_metrics(s)
    ref = np.array([m[f"max_drift_{a}"] for a in "xyz"])
    head = (f"max drift <= Option {s.option}'s ({'/'.join(f'{v:.3f}' for v in ref)}) "
            "on every axis")
    rows = [{"reading": lab, "admissible schemes": res.found,
             head: int(np.all(res.metrics["max"][:, 0] <= ref + 1e-6, axis=1).sum())}
            for lab, res in results.items()]
    return pd.DataFrame(rows).set_index("reading")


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
        Metric keys ``<max|mean>_<type>_<axis>`` (:func:`rinslib.design.candidate_metrics`).

    Returns
    -------
    pandas.DataFrame
        One row per scheme (labelled with its provenance status, index ``scheme``), columns
        ``(<max|mean> <type>, axis)``.
    """
    cmp = [(s, candidate_metrics(s)) for s in schemes]
    df = pd.DataFrame({scheme_label(s): {k: m[k] for k in keys} for s, m in cmp}).T
    df.columns = pd.MultiIndex.from_tuples([(" ".join(k.split("_")[:2]), k.split("_")[2])
                                            for k in keys])
    df.index.name = "scheme"
    return df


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


def indicator_comparison_table(schemes, ind: dict, labels: dict) -> pd.DataFrame:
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
    pandas.DataFrame
        Indexed by ``reading``: the candidates and how many beat Option 4 and the
        catalogue's Option 5 on lat, lon, vE and vN.
    """
    by_option = {s.option: v for s, v in zip(schemes, ind["catalogue"])}
    o4, o5 = by_option[4], by_option[5]
    rows = [{"reading": lab, "candidates": len(ind[key]),
             "beat Option 4 on all four": int(np.all(ind[key][:, :4] < o4[:4], axis=1).sum()),
             "beat the catalogue's Option 5 on all four":
                 int(np.all(ind[key][:, :4] < o5[:4], axis=1).sum())}
            for key, lab in labels.items()]
    return pd.DataFrame(rows).set_index("reading")
