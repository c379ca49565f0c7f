"""The catalogue's schemes: the numbers of the chapter-1 tables (orientations, readings,
properties, odd symmetries), claims 1-3 against the paper's stated facts
(``data/paper_facts.json``), and the options evaluated beside a scheme.

Angles in rad, except the records of :func:`rinslib.properties.scheme_properties` (deg).
"""
from __future__ import annotations

import json
import math
from functools import lru_cache

import numpy as np

from ..catalogue import data_dir, get_scheme, paper_options
from ..properties import (ODD_SYMMETRY_KINDS, compensation_period, cyclic_compensation_period,
                          dwell_balance_period, odd_symmetries, odd_symmetry_count,
                          scale_factor_residual, scheme_properties)
from .. import ties
from ..schemes import Scheme
from ._checks import _require_scheme

__all__ = ["paper_facts", "schemes_by_option", "sequence_orientations", "reading_sums",
           "scheme_claims", "odd_symmetry_counts", "properties_records",
           "odd_symmetry_relations", "option_evaluations"]

_AXIS_NAMES = ("x", "y", "z")


@lru_cache(maxsize=None)
def paper_facts() -> dict:
    """The paper's stated facts with provenance: ``data/paper_facts.json`` (cached)."""
    return json.loads((data_dir() / "paper_facts.json").read_text(encoding="utf-8"))


def schemes_by_option(schemes) -> dict[int, Scheme]:
    """``{option number: Scheme}`` for the schemes among ``schemes`` that have one."""
    return {s.option: s for s in schemes if s.option is not None}


def _signed_axis(row) -> str:
    """The IMU axis (with its sign) along a base axis whose p-frame components are ``row``."""
    i = ties.argmax(np.abs(row))
    return ("+" if row[i] > 0 else "-") + _AXIS_NAMES[i]


def sequence_orientations(scheme: Scheme) -> dict:
    """After every move of the catalogued cycle: the listed running sums ``cum`` (N, 2) (z, inner)
    and the gimbal angles ``alpha``, ``beta`` (N,) in rad, and the IMU axes pointing ``up`` and
    ``north``."""
    path = _require_scheme(scheme).catalogued_path()
    C = path.stop_dcm()
    return {"cum": scheme.listed_cumulative()[1:], "alpha": path.alpha[1:], "beta": path.beta[1:],
            "up": [_signed_axis(c[2]) for c in C], "north": [_signed_axis(c[1]) for c in C]}


def reading_sums(sequences) -> list[dict]:
    """Per letter string (inner axis y): the maximum listed sums ``max_cumulative`` {z, y} (rad)
    and, per reading, the maximum |scale-factor attitude residual| (x, y, z) for a unit scale
    factor on all gyros, Earth rate ignored (rad)."""
    return [{"letters": seq, "max_cumulative": Scheme.from_sequence(seq).max_cumulative(),
             **{rd: np.abs(scale_factor_residual(Scheme.from_sequence(seq, reading=rd))).max(axis=0)
                for rd in ("imu", "base", "gimbal")}} for seq in sequences]


def scheme_claims() -> list[dict]:
    """Claims 1-3 on each scheme the paper states facts of: what it states, what is found, agreement.

    One record per (claim, scheme): claim 1 ``found`` max listed cumulative angle (rad);
    claim 2 the ``period``, ``dwell_balance``, ``cyclic`` period and its ``cut`` (positions),
    ``agrees`` (period aligned from position 1) and ``agrees_with_cut``; claim 3 the odd-symmetry
    ``count``, ``cross`` (across axes) and ``half_width``.
    """
    rows = []
    for name, stated in paper_facts()["schemes"].items():
        s = get_scheme(name)
        base = {"scheme": name, "status": s.status}
        if "max_cumulative_deg" in stated:
            mc = max(s.max_cumulative().values())
            rows.append({**base, "claim": 1, "stated": stated["max_cumulative_deg"], "found": mc,
                         "agrees": abs(math.degrees(mc) - stated["max_cumulative_deg"]) < 1e-6})
        if "compensation_every_positions" in stated:
            n = stated["compensation_every_positions"]
            cp, ccp_cut = compensation_period(s), cyclic_compensation_period(s)
            ok = cp is not None and cp <= n
            rows.append({**base, "claim": 2, "stated": n, "period": cp,
                         "dwell_balance": dwell_balance_period(s), "cyclic": ccp_cut[0],
                         "cut": ccp_cut[1], "agrees": ok,
                         "agrees_with_cut": not ok and ccp_cut[0] is not None and ccp_cut[0] <= n})
        if "odd_symmetry" in stated:
            c = odd_symmetry_count(s)
            rows.append({**base, "claim": 3, "stated": stated["odd_symmetry"], "count": c,
                         "cross": odd_symmetry_count(s, cross_axis_only=True),
                         "half_width": max(1, s.positions // 8), "agrees": c == stated["odd_symmetry"]})
    return rows


def odd_symmetry_counts() -> list[dict]:
    """Per scheme the paper counts odd symmetries of: its count and, per definition of
    :data:`rinslib.properties.ODD_SYMMETRY_KINDS`, ``(all, across axes)`` counts."""
    rows = []
    for name, stated in paper_facts()["schemes"].items():
        if "odd_symmetry" in stated:
            s = get_scheme(name)
            rows.append({"scheme": name, "status": s.status, "paper": stated["odd_symmetry"],
                         "counts": {k: (odd_symmetry_count(s, kind=k),
                                        odd_symmetry_count(s, kind=k, cross_axis_only=True))
                                    for k in ODD_SYMMETRY_KINDS}})
    return rows


def properties_records(schemes) -> list[dict]:
    """:func:`rinslib.properties.scheme_properties` of each scheme (angles in deg)."""
    return [scheme_properties(s) for s in schemes]


def odd_symmetry_relations(scheme: Scheme) -> list[dict]:
    """The odd-symmetric relations (project definition): ``axis_in``, ``axis_out``, ``center``,
    ``half_width`` and the ``windows`` ((a0, a1), (b0, b1)) of positions."""
    return [{"axis_in": r.axis_in, "axis_out": r.axis_out, "center": r.center,
             "half_width": r.half_width, "windows": r.windows()}
            for r in odd_symmetries(_require_scheme(scheme))]


def option_evaluations(evaluation, force: bool = False) -> list:
    """The paper's options evaluated (:func:`rinslib.evaluate`) in the settings of ``evaluation``,
    in option order (the evaluated scheme itself where it is one of them)."""
    from ..evaluate import evaluate

    by = schemes_by_option(paper_options())
    st = evaluation.settings
    out = []
    for opt in sorted(by):
        s = by[opt]
        if s.name == evaluation.scheme.name and s.sequence == evaluation.scheme.sequence:
            out.append(evaluation)
            continue
        out.append(evaluate(s, turntable=evaluation.turntable, errors=evaluation.errors,
                            site=evaluation.site, hours=evaluation.hours,
                            section4_dwell_s=st.get("section4_dwell_s", 0.0),
                            dt=evaluation.dt, force=force))
    return out
