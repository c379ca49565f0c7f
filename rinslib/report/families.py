"""Book tables of the reconstruction families and of the axis-statement evidence, from
:mod:`rinslib.studies.census`. Every row concerns reconstructions (Options 2-5 are not the
paper's tables), and the tables say so in their column names.
"""
from __future__ import annotations

import pandas as pd

from ..studies.census import family_census, reconstruction_decisions

__all__ = ["family_table", "axis_evidence_table", "period_table", "decision_table",
           "census_check_line"]


def family_table(rows: list[dict] | None = None) -> pd.DataFrame:
    """Every reconstruction family per option, reading and axis assignment: admissible count,
    adoption, representative and the formalised statements (``rows``: e.g. the stored census's
    ``families``; default :func:`rinslib.studies.census.family_census` computed here)."""
    return pd.DataFrame([{"option": f["option"], "reading": f["reading"] or "-",
                          "inner axis": f["inner_axis"], "admissible": f["size"],
                          "adopted": "yes" if f["adopted"] else "no",
                          "representative": f["representative"], "properties": f["constraints"]}
                         for f in (family_census() if rows is None else rows)])


def census_check_line(check: dict) -> str:
    """One line: members of the stored census recomputed live
    (:func:`rinslib.studies.census.census_spot_check`)."""
    verdict = "agree with it" if check["agree"] else "DISAGREE with it: regenerate it"
    return (f"Stored census (data/results/family_census.json): the maxima of {check['maxima']} "
            f"and the periods of {check['periods']} sampled members, recomputed live, "
            f"{verdict}.")


def _share(r: dict) -> str:
    if not r["of"]:
        return "not realisable" if r["unrealisable"] else "-"
    return f"{r['holds_in']} of {r['of']}"


def _verdict(v) -> str:
    return {True: "holds", False: "fails", None: "not realisable"}[v]


def axis_evidence_table(rows: list[dict], decisive: bool = True) -> pd.DataFrame:
    """The Section 4 axis statements over the families (:func:`rinslib.studies.census.
    axis_evidence` rows): per statement, family reading(s) and letter reading, the members (or
    member pairs) meeting it and the representatives' verdict, per axis assignment;
    ``decisive=False``: the "same maxima for 32 and 64" statements (claim 4)."""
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


def period_table(rows: list[dict]) -> pd.DataFrame:
    """The Section 5 period statement over the Option 4 and 5 families
    (:func:`rinslib.studies.census.period_evidence` rows): the pairs meeting it, the periods
    found (positions: members) and the representatives' verdict."""
    def hist(h):
        return ", ".join(f"{'none' if k is None else k}: {n}" for k, n in
                         sorted(h.items(), key=lambda kv: str(kv[0])))

    return pd.DataFrame([{
        "readings (option 4 / option 5)": r["family"], "letters read as": r["reading"],
        "pairs meeting it": _share(r), "option 4 periods": hist(r["periods_4"]),
        "option 5 periods": hist(r["periods_5"]),
        "representatives": _verdict(r["representative"])} for r in rows])


def decision_table() -> pd.DataFrame:
    """The adopted reading and axis assignment per option with the reason (reconstruction decisions)."""
    return pd.DataFrame([{"option": d["option"], "adopted reading": d["adopted"] or "-",
                          "inner axis": d["inner_axis"], "reason": d["reason"]}
                         for d in reconstruction_decisions()])
