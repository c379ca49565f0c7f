"""Book tables of the reconstruction families and of the axis-statement evidence.

The tables of the reconstruction decisions: :func:`family_table` (every family of every
option, its admissible count, whether it is the adopted one and its representative),
:func:`axis_evidence_table` (the Section 4 axis-pattern statements over the families under
both axis assignments, from :func:`rinslib.design.evidence.axis_evidence`) and
:func:`period_table` (the Section 5 period statement, from
:func:`rinslib.design.evidence.period_evidence`). Every row concerns reconstructions
(Options 2-5 are not the paper's tables), and the tables say so in their column names.
"""
from __future__ import annotations

import pandas as pd

from ..studies import census as ev
from ..design import families as fam
from ..statements import AXIS_DECISIONS

__all__ = ["family_table", "axis_evidence_table", "period_table", "decision_table"]


def family_table() -> pd.DataFrame:
    """Every reconstruction family: size, adoption and representative.

    Returns
    -------
    pandas.DataFrame
        One row per option, reading and axis assignment: ``option``, ``reading``,
        ``inner axis``, ``admissible`` (count), ``adopted`` (yes/no), ``representative``
        (the catalogue name when it is the catalogue's scheme, else the member name),
        ``properties`` (the formalised statements).
    """
    rows = []
    for option in range(1, 6):
        for f in fam.families(option):
            rows.append({"option": option, "reading": f.reading or "-",
                         "inner axis": f.inner_axis, "admissible": f.size,
                         "adopted": "yes" if f.adopted else "no",
                         "representative": f.representative.name,
                         "properties": f.constraints})
    return pd.DataFrame(rows)


def _share(r: dict) -> str:
    if not r["of"]:
        return "not realisable" if r["unrealisable"] else "-"
    return f"{r['holds_in']} of {r['of']}"


def _verdict(v) -> str:
    return {True: "holds", False: "fails", None: "not realisable"}[v]


def axis_evidence_table(rows: list[dict] | None = None, decisive: bool = True) -> pd.DataFrame:
    """The Section 4 axis statements over the families, per axis assignment.

    Parameters
    ----------
    rows : list of dict, optional
        :func:`rinslib.design.evidence.axis_evidence` rows (default: computed for every
        member and the three letter readings, about a minute or two).
    decisive : bool
        The pattern statements of one scheme (True) or the "same maxima for 32 and 64"
        statements (False; the paper's claim 4, counted over member pairs).

    Returns
    -------
    pandas.DataFrame
        One row per statement, family reading(s) and letter reading; columns
        ``statement``, ``option``, ``family reading``, ``letters read as``,
        ``inner axis y: members`` / ``inner axis x: members`` (how many members, or member
        pairs, meet it, of how many) and ``representative, y`` / ``representative, x``
        (holds / fails / not realisable).
    """
    rows = ev.axis_evidence() if rows is None else rows
    out: dict = {}
    for r in rows:
        if r["decisive"] != decisive:
            continue
        key = (r["statement"], r["option"], r["family"], r["reading"])
        rec = out.setdefault(key, {"statement": r["statement"], "text": r["text"],
                                   "option": r["option"], "family reading": r["family"],
                                   "letters read as": r["reading"]})
        rec[f"inner axis {r['inner_axis']}: members"] = _share(r)
        rec[f"representative, {r['inner_axis']}"] = _verdict(r["representative"])
    return pd.DataFrame(list(out.values()))


def period_table(rows: list[dict] | None = None) -> pd.DataFrame:
    """The Section 5 period statement over the Option 4 and Option 5 families.

    Parameters
    ----------
    rows : list of dict, optional
        :func:`rinslib.design.evidence.period_evidence` rows (default: computed).

    Returns
    -------
    pandas.DataFrame
        One row per (Option 4 reading / Option 5 reading, letter reading): the member pairs
        whose periods are in the ratio 2, the periods found (positions: members) and the
        representatives' verdict.
    """
    rows = ev.period_evidence() if rows is None else rows

    def hist(h):
        return ", ".join(f"{'none' if k is None else k}: {n}" for k, n in
                         sorted(h.items(), key=lambda kv: str(kv[0])))

    return pd.DataFrame([{
        "readings (option 4 / option 5)": r["family"], "letters read as": r["reading"],
        "pairs meeting it": _share(r), "option 4 periods": hist(r["periods_4"]),
        "option 5 periods": hist(r["periods_5"]),
        "representatives": _verdict(r["representative"])} for r in rows])


def decision_table() -> pd.DataFrame:
    """The adopted reading and axis assignment per option, with the reason.

    Returns
    -------
    pandas.DataFrame
        ``option``, ``adopted reading``, ``inner axis``, ``reason`` (reconstruction
        decisions of :data:`rinslib.design.families.ADOPTED` and
        :data:`rinslib.statements.AXIS_DECISIONS`).
    """
    return pd.DataFrame([{"option": o, "adopted reading": fam.ADOPTED[o] or "-",
                          "inner axis": AXIS_DECISIONS[o][0], "reason": AXIS_DECISIONS[o][1]}
                         for o in range(1, 6)])
