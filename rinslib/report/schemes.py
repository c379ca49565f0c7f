"""Tables of chapter 1 (rotation schemes) and shared helpers of the report modules (pandas).

* :func:`sequence_table` - a scheme in the layout of the paper's Tables 1 and 2.
* :func:`catalogue_table` - provenance of the paper's five options.
* :func:`readings_cumulative_table` - the same letters under the three readings: listed
  cumulative sums and the maximum scale-factor residual (the conventions chapter,
  book/conventions.md, "Frames, letters and readings").
* :func:`scheme_claims_table` - claims 1-3 of the paper against the computed properties.
* :func:`odd_symmetry_definitions_table` - odd-symmetry counts under each definition.
* :func:`paper_facts` - the paper's stated facts (``data/paper_facts.json``).
* :func:`properties_table`, :func:`odd_symmetry_listing` - the computed properties.
* :func:`cumulative_angle_figure`, :func:`odd_symmetry_figure` - the chapter's two figures.
* :func:`catalogue_schemes`, :func:`schemes_by_option` - the schemes a table shows (names
  resolved here, at the edge; the models take Scheme objects only).
"""
from __future__ import annotations

import json
import math
from functools import lru_cache

import numpy as np
import pandas as pd

from ..catalogue import data_dir, get_scheme, paper_options, resolve_scheme
from ..properties import (compensation_period, cyclic_compensation_period,
                          dwell_balance_period, odd_symmetry_count, scale_factor_residual)
from ..schemes import Scheme
from .. import ties

__all__ = ["sequence_table", "catalogue_table", "readings_cumulative_table",
           "scheme_claims_table", "paper_facts", "up_axis", "odd_symmetry_definitions_table",
           "catalogue_schemes", "schemes_by_option", "properties_table", "odd_symmetry_listing",
           "cumulative_angle_figure", "odd_symmetry_figure"]


def catalogue_schemes(schemes=None) -> list[Scheme]:
    """The schemes a table or figure shows.

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Schemes, catalogue names/aliases, CSV paths or inline sequences
        (:func:`rinslib.catalogue.resolve_scheme`); default the paper's five options
        (:func:`rinslib.catalogue.paper_options`).

    Returns
    -------
    list of Scheme
        In the given order (option order by default).
    """
    return paper_options() if schemes is None else [resolve_scheme(s) for s in schemes]


def schemes_by_option(schemes) -> dict[int, Scheme]:
    """The catalogue options among ``schemes``.

    Parameters
    ----------
    schemes : iterable of Scheme
        Resolved schemes.

    Returns
    -------
    dict
        ``{option number: Scheme}`` for the schemes that have an option number.
    """
    return {s.option: s for s in schemes if s.option is not None}


_AXIS_NAMES = ("x", "y", "z")


@lru_cache(maxsize=None)
def paper_facts() -> dict:
    """The paper's stated facts with provenance.

    Returns
    -------
    dict
        The content of ``data/paper_facts.json`` (cached).
    """
    return json.loads((data_dir() / "paper_facts.json").read_text(encoding="utf-8"))


def up_axis(C: np.ndarray) -> str:
    """Which IMU axis points up.

    Parameters
    ----------
    C : array (3, 3)
        ``C_p^b``, IMU frame p to the ENU base frame b.

    Returns
    -------
    str
        The IMU axis along base +z (up), with its sign, e.g. ``'-y'``.
    """
    row = C[2]  # base z expressed in p
    i = ties.argmax(np.abs(row))
    return ("+" if row[i] > 0 else "-") + _AXIS_NAMES[i]


def sequence_table(scheme: Scheme) -> pd.DataFrame:
    """A scheme in the layout of the paper's Tables 1 and 2.

    Parameters
    ----------
    scheme : Scheme
        The rotation scheme.

    Returns
    -------
    pandas.DataFrame
        Index position 1..N (the catalogued order, whatever the scheme's start); letter,
        axis (Z or the inner axis, Y or X by the scheme's axis assignment), direction,
        angle (deg), the running sums of the listed angles (deg), and the orientation
        reached: the physical gimbal angles (alpha, beta) modulo 360 deg and the IMU axes
        that point up and north (base +z and +y expressed in p).
    """
    path = scheme.catalogued_path()
    C = path.stop_dcm()
    cum = np.degrees(scheme.listed_cumulative()[1:])
    inner = scheme.inner_axis
    rows = []
    for k, m in enumerate(scheme.moves):
        rows.append({
            "position": k + 1, "letter": m.letter or "",
            "axis": "Z" if m.axis == "z" else inner.upper(),
            "direction": "+" if m.angle > 0 else "-", "angle (deg)": round(abs(m.angle_deg), 6),
            "cum. z (deg)": round(float(cum[k, 0]), 6),
            f"cum. {inner} (deg)": round(float(cum[k, 1]), 6),
            "alpha (deg)": round(math.degrees(path.alpha[k + 1]) % 360, 6),
            "beta (deg)": round(math.degrees(path.beta[k + 1]) % 360, 6),
            "IMU axis up": up_axis(C[k]),
            "IMU axis north": ("+" if C[k][1][ties.argmax(np.abs(C[k][1]))] > 0 else "-")
            + _AXIS_NAMES[ties.argmax(np.abs(C[k][1]))],
        })
    return pd.DataFrame(rows).set_index("position")


def catalogue_table() -> pd.DataFrame:
    """Provenance of the paper's five options in the catalogue.

    Returns
    -------
    pandas.DataFrame
        Index option; name, first alias, positions, status, sequence and source.
    """
    rows = [{"option": s.option, "name": s.name, "alias": s.aliases[0] if s.aliases else "",
             "positions": s.positions, "status": s.status, "sequence": s.sequence,
             "source": s.source} for s in paper_options()]
    return pd.DataFrame(rows).set_index("option")


def readings_cumulative_table(sequences=("A D A D D A D A B C B C C B C B",
                                         "A C B D D B C A B D A C C A D B")) -> pd.DataFrame:
    """The same letters under the three readings: listed sums and scale-factor residual.

    Parameters
    ----------
    sequences : tuple of str
        Letter strings, inner axis y (default: the Option 1 letters and the project's first
        16-position Option 2 candidate, the example of the conventions chapter; fixed
        strings, not the catalogue).

    Returns
    -------
    pandas.DataFrame
        Index the letters; the maximum listed cumulative sums z/y (deg) and, per reading
        (imu, base, gimbal), the maximum ``|scale-factor attitude residual|`` (x, y, z) in
        units of pi for a unit scale factor on all gyros, Earth rate ignored
        (:func:`rinslib.properties.scale_factor_residual`).
    """
    rows = []
    for seq in sequences:
        s = Scheme.from_sequence(seq)
        mc = s.max_cumulative()
        row = {"letters": seq, "listed sums z/y (deg)":
               f"{math.degrees(mc['z']):.0f}/{math.degrees(mc['y']):.0f}"}
        for reading in ("imu", "base", "gimbal"):
            r = np.abs(scale_factor_residual(Scheme.from_sequence(seq, reading=reading))).max(axis=0)
            row[reading] = ", ".join(f"{round(v / math.pi, 6) + 0:g}" for v in r)
        rows.append(row)
    return pd.DataFrame(rows).set_index("letters")


def _verdict(ok: bool | None) -> str:
    return "n/a" if ok is None else ("agrees" if ok else "disagrees")


def scheme_claims_table() -> pd.DataFrame:
    """Claims 1-3 of the paper against the computed scheme properties.

    Returns
    -------
    pandas.DataFrame
        Index (claim, scheme); what the paper states (``data/paper_facts.json``),
        what the code finds and the verdict (the conventions chapter, book/conventions.md,
        "Claims tested").
    """
    facts = paper_facts()["schemes"]
    rows = []
    for name, stated in facts.items():
        s = get_scheme(name)
        mc = max(math.degrees(v) for v in s.max_cumulative().values())
        label = f"{name} ({s.status})"
        if "max_cumulative_deg" in stated:
            rows.append({"claim": 1, "scheme": label, "paper states": f"max cumulative angle "
                         f"{stated['max_cumulative_deg']} deg", "code finds": f"{mc:.0f} deg",
                         "verdict": _verdict(abs(mc - stated["max_cumulative_deg"]) < 1e-6)})
        if "compensation_every_positions" in stated:
            n = stated["compensation_every_positions"]
            cp, db = compensation_period(s), dwell_balance_period(s)
            ccp, cut = cyclic_compensation_period(s)
            found = f"aligned from position 1: period {cp} (dwell balance {db})"
            if ccp != cp:
                found += f"; cycle cut after position {cut}: period {ccp}"
            ok = cp is not None and cp <= n
            verdict = _verdict(ok) if ok or ccp is None or ccp > n else \
                f"agrees only with the cycle cut after position {cut}"
            rows.append({"claim": 2, "scheme": label,
                         "paper states": f"full compensation every {n} positions",
                         "code finds": found, "verdict": verdict})
        if "odd_symmetry" in stated:
            c = odd_symmetry_count(s)
            cx = odd_symmetry_count(s, cross_axis_only=True)
            rows.append({"claim": 3, "scheme": label,
                         "paper states": f"{stated['odd_symmetry']} odd-symmetric relations",
                         "code finds": f"{c} (of which {cx} across axes), half-width "
                         f"{max(1, s.positions // 8)}",
                         "verdict": _verdict(c == stated["odd_symmetry"])})
    return pd.DataFrame(rows).sort_values(["claim", "scheme"]).set_index(["claim", "scheme"])


def odd_symmetry_definitions_table() -> pd.DataFrame:
    """Odd-symmetry counts of the schemes the paper counts, under each candidate definition.

    Returns
    -------
    pandas.DataFrame
        Index scheme (with status); the paper's count and, per definition of
        :data:`rinslib.properties.ODD_SYMMETRY_KINDS`, the count of all relations and of the
        relations across axes only.
    """
    from ..properties import ODD_SYMMETRY_KINDS

    facts = paper_facts()["schemes"]
    rows = []
    for name, stated in facts.items():
        if "odd_symmetry" not in stated:
            continue
        s = get_scheme(name)
        row = {"scheme": f"{name} ({s.status})", "paper": stated["odd_symmetry"]}
        for kind in ODD_SYMMETRY_KINDS:
            row[f"{kind}: all"] = odd_symmetry_count(s, kind=kind)
            row[f"{kind}: across axes"] = odd_symmetry_count(s, kind=kind, cross_axis_only=True)
        rows.append(row)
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
    """The computed properties of each scheme (:func:`rinslib.properties.scheme_properties`).

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme.
    by_property : bool
        ``True``: one row per property and one column per scheme (the narrow layout of the
        book's column).

    Returns
    -------
    pandas.DataFrame
        Index the scheme name; every property of the record except source, sequence and
        aliases, the nested ones split into one column per component (no dict-valued
        column; names :data:`PROPERTY_COLUMNS`; angles in deg, periods in positions; a
        missing cyclic period is empty). Transposed when ``by_property``.
    """
    from ..properties import scheme_properties

    rows = []
    for s in catalogue_schemes(schemes):
        rec = {k: v for k, v in scheme_properties(s).items()
               if k not in ("source", "sequence", "aliases")}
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
    """The odd-symmetric relations of a scheme as text (project definition, half-width N/8).

    Parameters
    ----------
    scheme : Scheme or str
        The rotation scheme (names resolved here).
    limit : int
        Relations listed; the rest are counted.

    Returns
    -------
    str
        A heading with the count and the half-width, then one line per relation: the
        positions of the arriving and the leaving profile.
    """
    from ..properties import odd_symmetries
    from .plotting import scheme_label

    s = catalogue_schemes([scheme])[0]
    rel = odd_symmetries(s)
    lines = [f"{scheme_label(s)}: {len(rel)} relations with half-width "
             f"{rel[0].half_width if rel else s.positions // 8}"]
    for r in rel[:limit]:
        (a0, a1), (b0, b1) = r.windows()
        lines.append(f"  {r.axis_in} positions {a0}-{a1}  ->  {r.axis_out} positions {b0}-{b1}")
    if len(rel) > limit:
        lines.append(f"  ... and {len(rel) - limit} more")
    return "\n".join(lines)


def cumulative_angle_figure(schemes=None):
    """Cumulative rotation angle per scheme (the paper's Figures 2-5) and the gimbal angles.

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme.

    Returns
    -------
    matplotlib.figure.Figure
        One figure, 7 in wide, one row of two panels per scheme: left the running sums of
        the listed z and y angles (deg), right the physical gimbal angles alpha and beta
        (deg), against the position; one shared legend per column on top.
    """
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MultipleLocator

    from .plotting import BOOK_FIG_WIDTH, scheme_label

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
    """The cumulative-angle profile of a scheme with its first cross-axis odd-symmetric pair.

    Parameters
    ----------
    scheme : Scheme or str
        The rotation scheme (names resolved here).

    Returns
    -------
    matplotlib.figure.Figure
        The listed running sums (deg) against the position, the two windows of the first
        relation across axes shaded (cf. the paper's Figure 5); 7 in wide, legend below.
    """
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MultipleLocator

    from ..properties import odd_symmetries
    from .plotting import BOOK_FIG_WIDTH, scheme_label

    s = catalogue_schemes([scheme])[0]
    rel = odd_symmetries(s)
    cum = np.degrees(s.listed_cumulative())
    k = np.arange(s.positions + 1)
    fig, ax = plt.subplots(figsize=(BOOK_FIG_WIDTH, 3.4))
    ax.step(k, cum[:, 0], where="post", label="z (listed sum)")
    ax.step(k, cum[:, 1], where="post", ls="--", label="y (listed sum)")
    # the first relation across the axes; without one, the first on each axis (the y one
    # apart from the z one where the sequence allows)
    shown = [r for r in rel if r.axis_in != r.axis_out][:1]
    if not shown:
        for a in ("z", "y"):
            on = [r for r in rel if r.axis_in == r.axis_out == a]
            apart = [r for r in on if all(abs(r.center - q.center) >= 2 * r.half_width
                                          for q in shown)]
            shown += (apart or on)[:1]
    for r, hatch in zip(shown, ("//", "\\\\")):
        (a0, a1), (b0, b1) = r.windows()
        ax.axvspan(a0, b1, facecolor="none", edgecolor="0.45", hatch=hatch, lw=0.6,
                   label=f"{r.axis_in} positions {a0}-{a1} / {r.axis_out} positions {b0}-{b1}")
        ax.axvline(r.center, color="0.45", lw=0.8)
    ax.set_xlabel("position")
    ax.set_ylabel("deg")
    ax.set_xlim(0, s.positions)
    lo, hi = ax.get_ylim()
    ax.yaxis.set_major_locator(MultipleLocator(90 if hi - lo <= 400 else 180))
    ax.legend(ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.22))
    what = ("an odd-symmetric pair across the axes" if shown and shown[0].axis_in != shown[0].axis_out
            else "the first odd-symmetric pair on each axis" if shown
            else "no odd-symmetric pair")
    ax.set_title(f"{scheme_label(s)}: listed cumulative angles;\nhatched: {what} "
                 "(line: its centre)")
    fig.tight_layout()
    return fig
