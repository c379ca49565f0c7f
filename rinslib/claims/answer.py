"""The introduction's answer and one plain sentence per claim, generated from the verdicts.

Everything here reads the scorecard rows (:func:`rinslib.studies.scorecard.scorecard`, one
per :class:`rinslib.claims.Claim`) and writes no number of its own: the tests compare
every number of the sentences with the rows. Only the paper's own sub-claims enter
(:attr:`rinslib.claims.Claim.in_paper_verdict`); the extensions and the codes of the
sub-claims stay in the scorecard chapter.
"""
from __future__ import annotations

from .claim import CLAIM_TITLES

__all__ = ["answer_sentences", "finding_sentences", "answer_figure_data"]

_OPT = {f"option{i}": f"Option {i}" for i in range(1, 6)}


def _by(rows) -> dict:
    return {r["claim"]: r for r in rows}


def _m(x: float) -> str:
    return f"{x:,.0f} m"


def _pct(x: float) -> str:
    p = 100 * float(x)
    return f"{p:.1f}" if p < 99.95 else "100"


def _range_m(values) -> str:
    v = sorted(values)
    return f"{v[0]:,.0f}–{v[-1]:,.0f} m"


def answer_figure_data(rows) -> dict:
    """The answer's figure: each option's 24 h latitude error at the paper's setting.

    Parameters
    ----------
    rows : list of dict
        The scorecard.

    Returns
    -------
    dict
        ``{option: {"start1", "min", "max"}}`` (m; case b, default sensors, 60 s dwell;
        ``min`` and ``max`` over the option's start stops), from claim 6a's data.
    """
    d = _by(rows)["6a"]["data"]
    return {o: {"start1": d["lat_b"][o], "min": d["lat_b_starts"][o][0],
                "max": d["lat_b_starts"][o][1]} for o in d["lat_b"]}


def answer_sentences(rows) -> list:
    """Two or three sentences: is the 64-position scheme better, and what sets the error.

    Parameters
    ----------
    rows : list of dict
        The scorecard.

    Returns
    -------
    list of str
        Markdown sentences (the introduction's first paragraph).
    """
    by = _by(rows)
    a = by["6a"]["data"]
    lat = a["lat_b"]
    others = {o: v for o, v in lat.items() if o != "option5"}
    rank = 1 + sum(v < lat["option5"] for v in others.values())
    better = a["holds"]["b"] and a["holds"]["a"]
    place = {1: "the lowest", 5: "the highest"}.get(rank, f"number {rank} from the lowest")
    s1 = (f"At the paper's setting (stop 1, 60 s dwell, default sensors, 24 h) the "
          f"reconstructed 64-position scheme is "
          + ("better than" if better else "not better than")
          + f" the other four: its 24 h latitude error is {_m(lat['option5'])} in case b, "
          f"{place} of the five (Options 1–4: {_range_m(others.values())}), and it is lowest "
          f"in every indicator in "
          + ("both case b and case a." if better else
             "case b only." if a["holds"]["b"] else
             "case a only." if a["holds"]["a"] else "neither case b nor case a."))
    p = a["start_probability"]
    t = by["7b"]["data"]
    s2 = (f"Over the stated distributions it is lowest in every indicator with probability "
          f"{_pct(p['b'])} % (case b) for a start stop drawn uniformly over each cycle, and "
          f"lowest in the paper's four experiment indicators in {_pct(t['p'])} % of emulated "
          f"laboratory runs (95 % interval {_pct(t['p_interval'][0])}–"
          f"{_pct(t['p_interval'][1])} %), {t['relation']} if all five performed alike "
          f"({_pct(t['p0'])} %).")
    st = a["lat_b_starts"]["option5"]
    cal = a["lat_b_calibrated"]
    sch = a["cycle_schuler"]
    s3 = (f"The 24 h error is set less by the scheme than by the cycle-mean attitude residual "
          f"(its installation floor no scheme removes), the start stop ({_range_m(st)} for "
          f"the 64-position scheme), calibration ({_range_m(cal.values())} for all five with "
          f"calibrated sensors) and the cycle time against the 84.4 min Schuler period "
          f"({sch['option5']:.2f} periods for the 64-position cycle at 60 s dwell).")
    return [s1, s2, s3]


_PREDICATE = {
    "holds": ("holds", "hold"), "does not hold": ("does not hold", "do not hold"),
    "holds by construction": ("holds by construction", "hold by construction"),
    "excluded by construction": ("is excluded by construction", "are excluded by construction"),
    "not reproduced by any admissible reconstruction":
        ("is not reproduced by any admissible reconstruction",
         "are not reproduced by any admissible reconstruction"),
    "reproduced by every admissible reconstruction":
        ("is reproduced by every admissible reconstruction",
         "are reproduced by every admissible reconstruction"),
    "holds at the paper's setting": ("holds at the paper's setting",
                                     "hold at the paper's setting"),
    "does not hold at the paper's setting": ("does not hold at the paper's setting",
                                             "do not hold at the paper's setting"),
    "cannot be checked: data not public": ("cannot be checked (the data are not public)",
                                           "cannot be checked (the data are not public)"),
}


def _statements(rows) -> str:
    """``the statement that A`` / ``the statements that A, that B and that C``."""
    that = [f"that {r['short']}" for r in rows]
    if len(that) == 1:
        return f"the statement {that[0]}"
    return f"the statements {', '.join(that[:-1])} and {that[-1]}"


def _group(rows) -> list:
    """Clauses of one claim: its rows grouped by verdict, in order of first appearance."""
    groups: dict = {}
    for r in rows:
        key = r["verdict"] if r["verdict"] in _PREDICATE or r["kind"] == "tie" else r["claim"]
        groups.setdefault(key, []).append(r)
    out = []
    for key, rs in groups.items():
        if key in _PREDICATE:
            out.append(f"{_statements(rs)} {_PREDICATE[key][len(rs) > 1]}")
        elif key == "equal in every admissible sequence":
            out.append(f"for {_statements(rs)} the values are equal in every admissible "
                       "sequence (a tie)")
        else:
            r = rs[0]
            if r["kind"] == "count" and r["count"] == "seeded sample":
                lo, hi = r["interval"]
                out.append(f"{_statements(rs)} is reproduced by {_pct(r['share'])} % of a "
                           f"seeded sample of the admissible reconstructions (95 % interval "
                           f"{_pct(lo)}–{_pct(hi)} %)")
            elif r["kind"] == "count":
                out.append(f"{_statements(rs)} is reproduced by {_pct(r['share'])} % of the "
                           "admissible reconstructions")
            else:  # the paper's setting in one case, the emulation against the null
                out.append(f"{_statements(rs)}: {r['verdict']}")
    return out


def finding_sentences(rows) -> dict:
    """One plain sentence per claim, from the verdicts of its stated sub-claims.

    The sub-claims of a claim are grouped by verdict (the words of the vocabulary; each
    count as the share of the admissible reconstructions that reproduce it); the
    extensions stay out; the codes of the sub-claims stay in the scorecard chapter.

    Parameters
    ----------
    rows : list of dict
        The scorecard (each row with ``short``).

    Returns
    -------
    dict
        Claim number -> ``(title, sentence)``.
    """
    out = {}
    for k in sorted({int(r["claim"][0]) for r in rows}):
        mine = [r for r in rows if int(r["claim"][0]) == k and r["in_paper_verdict"]]
        if not mine:
            continue
        text = "; ".join(_group(mine)) + "."
        out[k] = (CLAIM_TITLES[k], text[0].upper() + text[1:])
    return out
