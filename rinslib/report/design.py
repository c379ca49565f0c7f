"""Tables and figures of the chapter "Designing a rotation scheme", from the scheme-search
studies :mod:`rinslib.studies.design`. Residual metrics in the units of
:mod:`rinslib.design.objectives`; indicators shown in m, m/s and arcsec
(:func:`rinslib.units.indicator_factors`). Catalogue names are resolved by the studies.
"""
from __future__ import annotations

import textwrap

import numpy as np
import pandas as pd

from ..studies.design import (candidates_beating, interpretation_counts, max_drift_counts,
                              metric_spreads, option5_facts, ranked_metrics,
                              residual_metric_records, search_summary, space_sizes,
                              strict_option3, summed_metrics)
from ..units import INDICATORS, indicator_factors
from .plotting import scheme_label

TABLE = {"left": "text", "decimals": 3, "mono": ("sequence",)}
"""Options of :func:`~rinslib.report.plotting.book_table` for the chapter's tables: text
columns aligned left, floats to 3 decimals, letter sequences in monospace groups of 16."""

__all__ = ["TABLE", "interpretations_table", "interpretation_check_line", "indicator_check_line", "space_table", "strict_option3_table",
           "search_table", "ranking_table", "blocks_per_state_table", "offset_cut_line",
           "option5_table", "metric_spread_figure", "spread_table", "max_drift_table", "beyond_table",
           "best_dominating", "metrics_comparison_table", "candidate_indicator_table",
           "indicator_comparison_table"]

_INDICATOR_COLUMNS = [f"{short} ({ind.unit})" for short, ind in zip(
    ("lat", "lon", "vE", "vN", "roll", "pitch", "yaw"), INDICATORS)]
"""Short column headers of the seven indicators of :data:`rinslib.units.INDICATORS`."""


def interpretations_table(counts: dict | None = None, limit: int = 5_000_000) -> pd.DataFrame:
    """How many 64-position E-H schemes meet each reading of Option 5's compensation claim,
    and how many after each narrowing: ``counts`` (e.g. the stored ``counts`` of
    :func:`rinslib.studies.design.interpretation_record`), default computed here by
    :func:`rinslib.studies.design.interpretation_counts` (``limit``)."""
    counts = interpretation_counts(limit) if counts is None else counts
    return pd.DataFrame([{"reading": k, **v} for k, v in counts.items()]).set_index("reading")


def _agreement(check: dict) -> str:
    return "agree with it" if check["agree"] else "DISAGREE with it: regenerate it"


def interpretation_check_line(check: dict) -> str:
    """One line: the stored reading counts' sample rechecked live
    (:func:`rinslib.studies.design.interpretation_spot_check`)."""
    return (f"Stored counts (data/results/design_interpretations.json): the verdicts of "
            f"{check['sequences']} sampled admissible sequences, rechecked live, "
            f"{_agreement(check)}.")


def indicator_check_line(check: dict) -> str:
    """One line: stored candidate indicators recomputed live
    (:func:`rinslib.studies.design.indicator_spot_check`)."""
    rows = ", ".join(f"{lab} #{i + 1}" for lab, i in check["rows"])
    return (f"Stored indicators (data/results/design_candidate_indicators.json): {len(check['rows'])} "
            f"rows recomputed live ({rows}) {_agreement(check)} (relative tolerance "
            f"{check['tolerance']:.0e}).")


def space_table(spaces: dict | None = None) -> pd.DataFrame:
    """Size of the search spaces: raw sequences within the bound, generated, admissible."""
    return pd.DataFrame([{"space": k, "raw sequences": f"{v['space']:.3g}",
                          "generated": v["generated"], "admissible": v["admissible"]}
                         for k, v in space_sizes(spaces).items()])


def strict_option3_table(formalisations=({"max_run": 1}, {"reciprocating": True})
                         ) -> pd.DataFrame:
    """The strict formalisations of ref [25]'s principles on 16 A-D moves and the search's answer."""
    return pd.DataFrame([{"added constraint": ", ".join(f"{k} = {v}" for k, v in kw.items()),
                          "result of the search": msg}
                         for kw, msg in strict_option3(formalisations)])


def search_table(res, extra: dict | None = None) -> pd.DataFrame:
    """A search's constraints (one per row), admissible count and objective, then ``extra`` rows."""
    s = search_summary(res)
    rows = [("constraint", c) for c in s["constraints"]]
    rows += [("admissible sequences", str(s["found"])),
             ("objective", f"{s['objective']}: {s['objective_text']}")]
    rows += [(k, str(v)) for k, v in (extra or {}).items()]
    return pd.DataFrame(rows, columns=["item", "value"])


def ranking_table(res, n: int = 8,
                  keys=("max_drift", "mean_drift", "max_scale", "mean_install")) -> pd.DataFrame:
    """The best ``n`` sequences of a search with their metrics ``keys`` as x/y/z (2 decimals)."""
    out = []
    for k, (seq, m) in enumerate(ranked_metrics(res, n)):
        row = {"rank": k + 1, "sequence": seq}
        for key in keys:
            row[key.replace("_", " ") + " x/y/z"] = "/".join(f"{m[f'{key}_{a}']:.2f}"
                                                             for a in "xyz")
        out.append(row)
    return pd.DataFrame(out).set_index("rank")


def blocks_per_state_table(ob: dict) -> pd.DataFrame:
    """Cancelling blocks per start state of the listed sums (:func:`rinslib.design.
    offset_block_sequences`): rows ``cz deg``, columns ``cy deg``."""
    bps = pd.Series(ob["blocks_per_state"])
    bps.index = pd.MultiIndex.from_tuples([(90 * a, 90 * b) for a, b in bps.index],
                                          names=["cz deg", "cy deg"])
    return bps.unstack("cy deg")


def offset_cut_line(ob: dict, positions: int = 64, width: int = 88) -> str:
    """How many sequences come from cutting block chains at an offset, by cut (wrapped text)."""
    by_cut = ", ".join(f"{k}: {v}" for k, v in sorted(ob["offsets"].items()))
    return textwrap.fill(f"{positions}-position sequences cut at an offset: "
                         f"{len(ob['sequences'])}; by cut position, {by_cut}.", width)


def option5_table(res, scheme="option5") -> pd.DataFrame:
    """:func:`search_table` of Option 5's reconstruction with the cuts at which the 16-blocks of
    rank 1 cancel and the odd-symmetry counts of the catalogue's ``scheme`` by kind."""
    f = option5_facts(res, scheme)
    return search_table(res, {
        "cuts at which the 16-blocks of rank 1 cancel": ", ".join(map(str, f["cuts"])),
        "odd-symmetry counts of the catalogue's Option 5":
            ", ".join(f"{k} {n}" for k, n in f["counts"].items())})


def metric_spread_figure(results: dict):
    """Box plots of the max and mean residual metrics (sum over x, y, z, rounded to 1e-9)
    among the admissible schemes of each search, one panel per error type."""
    import matplotlib.pyplot as plt

    sums = {lab: summed_metrics(res) for lab, res in results.items()}
    fig, axes = plt.subplots(1, 3, figsize=(7, 3.0), dpi=150)
    titles = {"drift": "drift", "scale": "scale factor", "install": "installation"}
    for ax, et in zip(axes, ("drift", "scale", "install")):
        data, labels = [], []
        for kind in ("max", "mean"):
            for lab in results:
                data.append(np.round(sums[lab][kind, et], 9))  # no rounding noise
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
    """Min, median and max (1e-3) of the summed metrics per ``<max|mean> <type>`` and search."""
    cols = {}
    for lab, rec in metric_spreads(results).items():
        rows = {}
        for et in ("drift", "scale", "install"):
            for kind in ("max", "mean"):
                rows[f"{kind} {et}"] = dict(zip(("min", "median", "max"),
                                                (round(v, 3) for v in rec[f"{kind} {et}"])))
        cols[f"{lab} ({rec['found']})"] = pd.DataFrame(rows).T
    return pd.concat(cols, axis=1)


def max_drift_table(reference, results: dict) -> pd.DataFrame:
    """How many admissible schemes reach the reference's max drift residual on every axis."""
    d = max_drift_counts(reference, results)
    head = (f"max drift <= Option {d['option']}'s ({'/'.join(f'{v:.3f}' for v in d['reference'])}) "
            "on every axis")
    return pd.DataFrame([{"reading": lab, "admissible schemes": n, head: k}
                         for lab, (n, k) in d["counts"].items()]).set_index("reading")


def beyond_table(rows: list[dict]) -> pd.DataFrame:
    """:func:`rinslib.studies.design.beyond_paper` per space, without the best sequences."""
    return pd.DataFrame([{k: v for k, v in r.items() if k != "best"}
                         for r in rows]).set_index("space")


def best_dominating(rows: list[dict], space: str) -> dict:
    """``{"sequence", "metrics"}`` of the first dominating scheme of one space of ``rows``."""
    return next(r for r in rows if r["space"] == space)["best"][0]


def metrics_comparison_table(schemes, keys=("max_drift_x", "max_drift_y", "max_drift_z",
                                            "mean_drift_x", "mean_drift_y", "mean_drift_z",
                                            "max_scale_z", "mean_install_x")) -> pd.DataFrame:
    """Residual metrics ``keys`` of schemes side by side, columns ``(<max|mean> <type>, axis)``."""
    df = pd.DataFrame({scheme_label(s): {k: m[k] for k in keys}
                       for s, m in zip(schemes, residual_metric_records(schemes))}).T
    df.columns = pd.MultiIndex.from_tuples([(" ".join(k.split("_")[:2]), k.split("_")[2])
                                            for k in keys])
    df.index.name = "scheme"
    return df


def candidate_indicator_table(schemes, ind: dict, labels: dict) -> pd.DataFrame:
    """The 24 h indicators (display units, 1e-3) of the catalogue and of candidate sets
    (:func:`rinslib.studies.design.candidate_indicators`); a label with ``{stat}`` gives the
    min and max rows of its set, another the first candidate."""
    f = indicator_factors()
    rows = {scheme_label(s): v * f for s, v in zip(schemes, ind["catalogue"])}
    for key, label in labels.items():
        v = ind[key] * f
        if "{stat}" in label:
            rows[label.format(n=len(v), stat="min")] = v.min(axis=0)
            rows[label.format(n=len(v), stat="max")] = v.max(axis=0)
        else:
            rows[label] = v[0]
    return pd.DataFrame(rows, index=_INDICATOR_COLUMNS).T.round(3)


def indicator_comparison_table(schemes, ind: dict, labels: dict) -> pd.DataFrame:
    """How many candidates beat Option 4 and the catalogue's Option 5 on lat, lon, vE and vN."""
    beat = candidates_beating(schemes, ind, labels)
    return pd.DataFrame([{"reading": lab, "candidates": beat[key][0],
                          "beat Option 4 on all four": beat[key][1],
                          "beat the catalogue's Option 5 on all four": beat[key][2]}
                         for key, lab in labels.items()]).set_index("reading")
