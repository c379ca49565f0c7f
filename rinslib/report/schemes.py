"""Tables and figures of chapter 1 (rotation schemes), from :mod:`rinslib.studies.catalogue`;
:func:`catalogue_schemes` resolves the names a table or figure is given (the studies take
Scheme objects only). Angles in deg at this edge.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..catalogue import paper_options, resolve_scheme
from ..schemes import Scheme
from ..studies.catalogue import paper_facts  # noqa: F401 (the scorecard reads it from here)
from ..studies.catalogue import (odd_symmetry_counts, odd_symmetry_relations, properties_records,
                                 reading_sums, scheme_claims, sequence_orientations)
from .plotting import BOOK_FIG_WIDTH, scheme_label

__all__ = ["catalogue_schemes", "sequence_table", "catalogue_table", "readings_cumulative_table",
           "scheme_claims_table", "odd_symmetry_definitions_table", "PROPERTY_COLUMNS",
           "properties_table", "odd_symmetry_listing", "cumulative_angle_figure",
           "odd_symmetry_figure"]


def catalogue_schemes(schemes=None) -> list[Scheme]:
    """The schemes a table shows, names, files or sequences resolved (default the paper's options)."""
    return paper_options() if schemes is None else [resolve_scheme(s) for s in schemes]


def sequence_table(scheme: Scheme) -> pd.DataFrame:
    """A scheme in the layout of the paper's Tables 1 and 2, with the orientation after every move."""
    o = sequence_orientations(scheme)
    cum = np.degrees(o["cum"])
    inner = scheme.inner_axis
    rows = [{"position": k + 1, "letter": m.letter or "",
             "axis": "Z" if m.axis == "z" else inner.upper(),
             "direction": "+" if m.angle > 0 else "-", "angle (deg)": round(abs(m.angle_deg), 6),
             "cum. z (deg)": round(float(cum[k, 0]), 6),
             f"cum. {inner} (deg)": round(float(cum[k, 1]), 6),
             "alpha (deg)": round(math.degrees(o["alpha"][k]) % 360, 6),
             "beta (deg)": round(math.degrees(o["beta"][k]) % 360, 6),
             "IMU axis up": o["up"][k], "IMU axis north": o["north"][k]}
            for k, m in enumerate(scheme.moves)]
    return pd.DataFrame(rows).set_index("position")


def catalogue_table() -> pd.DataFrame:
    """Provenance of the paper's five options in the catalogue."""
    rows = [{"option": s.option, "name": s.name, "alias": s.aliases[0] if s.aliases else "",
             "positions": s.positions, "status": s.status, "sequence": s.sequence,
             "source": s.source} for s in paper_options()]
    return pd.DataFrame(rows).set_index("option")


def readings_cumulative_table(sequences=("A D A D D A D A B C B C C B C B",
                                         "A C B D D B C A B D A C C A D B")) -> pd.DataFrame:
    """The same letters under the three readings: max listed sums (deg) and the max
    scale-factor residual (units of pi); default the conventions chapter's two fixed strings."""
    rows = []
    for r in reading_sums(sequences):
        mc = r["max_cumulative"]
        rows.append({"letters": r["letters"], "listed sums z/y (deg)":
                     f"{math.degrees(mc['z']):.0f}/{math.degrees(mc['y']):.0f}",
                     **{rd: ", ".join(f"{round(v / math.pi, 6) + 0:g}" for v in r[rd])
                        for rd in ("imu", "base", "gimbal")}})
    return pd.DataFrame(rows).set_index("letters")


def _verdict(ok: bool) -> str:
    return "agrees" if ok else "disagrees"


def _claim_row(r: dict) -> dict:
    """What the paper states, what the code finds and the verdict of one claim record."""
    if r["claim"] == 1:
        return {"paper states": f"max cumulative angle {r['stated']} deg",
                "code finds": f"{math.degrees(r['found']):.0f} deg", "verdict": _verdict(r["agrees"])}
    if r["claim"] == 2:
        found = f"aligned from position 1: period {r['period']} (dwell balance {r['dwell_balance']})"
        if r["cyclic"] != r["period"]:
            found += f"; cycle cut after position {r['cut']}: period {r['cyclic']}"
        return {"paper states": f"full compensation every {r['stated']} positions",
                "code finds": found, "verdict": f"agrees only with the cycle cut after position "
                f"{r['cut']}" if r["agrees_with_cut"] else _verdict(r["agrees"])}
    return {"paper states": f"{r['stated']} odd-symmetric relations",
            "code finds": f"{r['count']} (of which {r['cross']} across axes), half-width "
            f"{r['half_width']}", "verdict": _verdict(r["agrees"])}


def scheme_claims_table() -> pd.DataFrame:
    """Claims 1-3 of the paper against the computed scheme properties, by (claim, scheme)."""
    rows = [{"claim": r["claim"], "scheme": f"{r['scheme']} ({r['status']})", **_claim_row(r)}
            for r in scheme_claims()]
    return pd.DataFrame(rows).sort_values(["claim", "scheme"]).set_index(["claim", "scheme"])


def odd_symmetry_definitions_table() -> pd.DataFrame:
    """Odd-symmetry counts of the schemes the paper counts, under each candidate definition."""
    rows = [{"scheme": f"{r['scheme']} ({r['status']})", "paper": r["paper"],
             **{f"{k}: {w}": n for k, c in r["counts"].items()
                for w, n in zip(("all", "across axes"), c)}} for r in odd_symmetry_counts()]
    return pd.DataFrame(rows).set_index("scheme")


PROPERTY_COLUMNS = {
    "option": "option", "positions": "positions", "reading": "reading",
    "max_cumulative_deg.z": "max cum. z (deg)", "max_cumulative_deg.y": "max cum. y (deg)",
    "max_gimbal_deg.alpha": "max alpha (deg)", "max_gimbal_deg.beta": "max beta (deg)",
    "closed": "closed", "compensation_period": "compensation period",
    "cyclic_compensation_period.period": "cyclic compensation period",
    "cyclic_compensation_period.cut": "cycle cut after position",
    "dwell_balance_period": "dwell-balance period", "odd_symmetry": "odd symmetries",
    "status": "status",
}
"""Flat, readable column names of :func:`properties_table` for the nested property keys."""


def _flatten(record: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in record.items():
        if isinstance(v, dict):
            out.update(_flatten(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def properties_table(schemes=None, by_property: bool = False) -> pd.DataFrame:
    """The computed properties per scheme, one column per component (names
    :data:`PROPERTY_COLUMNS`); transposed (one column per scheme) when ``by_property``."""
    rows = []
    for rec in properties_records(catalogue_schemes(schemes)):
        rec = {k: v for k, v in rec.items() if k not in ("source", "sequence", "aliases")}
        if rec.get("cyclic_compensation_period") is None:
            rec["cyclic_compensation_period"] = {"period": None, "cut": None}
        flat = _flatten(rec)
        rows.append({"name": flat.pop("name"),
                     **{PROPERTY_COLUMNS.get(k, k): v for k, v in flat.items()}})
    df = pd.DataFrame(rows).set_index("name")
    if by_property:
        df = df.astype(object).T
        df.index.name = "property"
        df.columns.name = None
    return df


def odd_symmetry_listing(scheme, limit: int = 12) -> str:
    """The odd-symmetric relations of a scheme as text: the count, the half-width, the windows."""
    s = catalogue_schemes([scheme])[0]
    rel = odd_symmetry_relations(s)
    lines = [f"{scheme_label(s)}: {len(rel)} relations with half-width "
             f"{rel[0]['half_width'] if rel else s.positions // 8}"]
    for r in rel[:limit]:
        (a0, a1), (b0, b1) = r["windows"]
        lines.append(f"  {r['axis_in']} positions {a0}-{a1}  ->  {r['axis_out']} positions {b0}-{b1}")
    if len(rel) > limit:
        lines.append(f"  ... and {len(rel) - limit} more")
    return "\n".join(lines)


def cumulative_angle_figure(schemes=None):
    """Listed running sums (the paper's Figures 2-5) and the gimbal angles (deg) per scheme."""
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MultipleLocator

    schemes = catalogue_schemes(schemes)
    fig, axes = plt.subplots(len(schemes), 2, figsize=(BOOK_FIG_WIDTH, 1.75 * len(schemes) + 1.0),
                             squeeze=False)
    for row, s in zip(axes, schemes):
        k = np.arange(s.positions + 1)
        cum = np.degrees(s.listed_cumulative())
        p = s.catalogued_path()
        row[0].step(k, cum[:, 0], where="post", label="z (listed sum)")
        row[0].step(k, cum[:, 1], where="post", label=f"{s.inner_axis} (listed sum)", ls="--")
        row[1].step(k, np.degrees(p.alpha), where="post", label="alpha (outer gimbal)")
        row[1].step(k, np.degrees(p.beta), where="post", label="beta (inner gimbal)", ls="--")
        row[0].set_title(scheme_label(s), loc="left")
        for ax in row:
            lo, hi = ax.get_ylim()
            step = 180 if hi - lo <= 1000 else 720 if hi - lo <= 3000 else 1440
            ax.yaxis.set_major_locator(MultipleLocator(step))
            ax.xaxis.set_major_locator(MultipleLocator(max(1, s.positions // 4)))
            ax.set_xlim(0, s.positions)
        row[0].set_ylabel("deg")
    for c, title in enumerate(("listed sums (the paper's measure)", "physical gimbal angles")):
        axes[0, c].legend(loc="lower left", bbox_to_anchor=(0.0, 1.25), ncol=1,
                          title=title, alignment="left")
        axes[-1, c].set_xlabel("position")
    fig.tight_layout(h_pad=0.6)
    return fig


def odd_symmetry_figure(scheme):
    """The listed running sums (deg) of a scheme with its first odd-symmetric pair across the
    axes hatched, else the first on each axis (cf. the paper's Figure 5)."""
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MultipleLocator

    s = catalogue_schemes([scheme])[0]
    cum = np.degrees(s.listed_cumulative())
    k = np.arange(s.positions + 1)
    fig, ax = plt.subplots(figsize=(BOOK_FIG_WIDTH, 3.4))
    ax.step(k, cum[:, 0], where="post", label="z (listed sum)")
    ax.step(k, cum[:, 1], where="post", ls="--", label="y (listed sum)")
    rel = odd_symmetry_relations(s)
    # the first relation across the axes; without one, the first on each axis (the y one
    # apart from the z one where the sequence allows)
    shown = [r for r in rel if r["axis_in"] != r["axis_out"]][:1]
    if not shown:
        for a in ("z", "y"):
            on = [r for r in rel if r["axis_in"] == r["axis_out"] == a]
            apart = [r for r in on if all(abs(r["center"] - q["center"]) >= 2 * r["half_width"]
                                          for q in shown)]
            shown += (apart or on)[:1]
    for r, hatch in zip(shown, ("//", "\\\\")):
        (a0, a1), (b0, b1) = r["windows"]
        ax.axvspan(a0, b1, facecolor="none", edgecolor="0.45", hatch=hatch, lw=0.6,
                   label=f"{r['axis_in']} positions {a0}-{a1} / {r['axis_out']} positions {b0}-{b1}")
        ax.axvline(r["center"], color="0.45", lw=0.8)
    ax.set_xlabel("position")
    ax.set_ylabel("deg")
    ax.set_xlim(0, s.positions)
    lo, hi = ax.get_ylim()
    ax.yaxis.set_major_locator(MultipleLocator(90 if hi - lo <= 400 else 180))
    ax.legend(ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.22))
    what = ("an odd-symmetric pair across the axes"
            if shown and shown[0]["axis_in"] != shown[0]["axis_out"]
            else "the first odd-symmetric pair on each axis" if shown else "no odd-symmetric pair")
    ax.set_title(f"{scheme_label(s)}: listed cumulative angles;\nhatched: {what} "
                 "(line: its centre)")
    fig.tight_layout()
    return fig
