"""Tables of chapter 1 (rotation schemes) and shared helpers of the report modules (pandas).

* :func:`sequence_table` - a scheme in the layout of the paper's Tables 1 and 2.
* :func:`catalogue_table` - provenance of every catalogue scheme.
* :func:`readings_cumulative_table` - the same letters under the three readings: listed
  cumulative sums and the maximum scale-factor residual (the conventions chapter,
  book/conventions.md, "Frames, letters and readings").
* :func:`scheme_claims_table` - claims 1-3 of the paper against the computed properties.
* :func:`odd_symmetry_definitions_table` - odd-symmetry counts under each definition.
* :func:`paper_facts` - the paper's stated facts (``data/paper_facts.json``).
* :func:`catalogue_schemes`, :func:`schemes_by_option` - the schemes a table shows (names
  resolved here, at the edge; the models take Scheme objects only).
"""
from __future__ import annotations

import json
import math
from functools import lru_cache

import numpy as np
import pandas as pd

from ..catalogue import catalogue, data_dir, get_scheme, resolve_scheme
from ..properties import (compensation_period, cyclic_compensation_period,
                          dwell_balance_period, odd_symmetry_count, scale_factor_residual)
from ..schemes import Scheme

__all__ = ["sequence_table", "catalogue_table", "readings_cumulative_table",
           "scheme_claims_table", "paper_facts", "up_axis", "odd_symmetry_definitions_table",
           "catalogue_schemes", "schemes_by_option"]


def catalogue_schemes(schemes=None) -> list[Scheme]:
    """The schemes a table or figure shows.

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Schemes, catalogue names/aliases, CSV paths or inline sequences
        (:func:`rinslib.catalogue.resolve_scheme`); default every catalogue scheme.

    Returns
    -------
    list of Scheme
        In the given order (catalogue order by default).
    """
    return list(catalogue().values()) if schemes is None else [resolve_scheme(s) for s in schemes]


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
    i = int(np.argmax(np.abs(row)))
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
        Index position 1..N; letter, axis, direction, angle (deg), the running sums of the
        listed angles (deg), and the orientation reached: the physical gimbal angles (alpha,
        beta) modulo 360 deg and the IMU axes that point up and north (base +z and +y
        expressed in p).
    """
    path = scheme.gimbal_path()
    C = path.stop_dcm()
    cum = np.degrees(scheme.listed_cumulative()[1:])
    rows = []
    for k, m in enumerate(scheme.moves):
        rows.append({
            "position": k + 1, "letter": m.letter or "", "axis": m.axis.upper(),
            "direction": "+" if m.angle > 0 else "-", "angle (deg)": round(abs(m.angle_deg), 6),
            "cum. z (deg)": round(float(cum[k, 0]), 6), "cum. y (deg)": round(float(cum[k, 1]), 6),
            "alpha (deg)": round(math.degrees(path.alpha[k + 1]) % 360, 6),
            "beta (deg)": round(math.degrees(path.beta[k + 1]) % 360, 6),
            "IMU axis up": up_axis(C[k]),
            "IMU axis north": ("+" if C[k][1][np.argmax(np.abs(C[k][1]))] > 0 else "-")
            + _AXIS_NAMES[int(np.argmax(np.abs(C[k][1])))],
        })
    return pd.DataFrame(rows).set_index("position")


def catalogue_table() -> pd.DataFrame:
    """Provenance of every catalogue scheme.

    Returns
    -------
    pandas.DataFrame
        Index option; name, first alias, positions, status, sequence and source.
    """
    rows = [{"option": s.option, "name": s.name, "alias": s.aliases[0] if s.aliases else "",
             "positions": s.positions, "status": s.status, "sequence": s.sequence,
             "source": s.source} for s in catalogue().values()]
    return pd.DataFrame(rows).set_index("option")


def readings_cumulative_table(sequences=("A D A D D A D A B C B C C B C B",
                                         "A C B D D B C A B D A C C A D B")) -> pd.DataFrame:
    """The same letters under the three readings: listed sums and scale-factor residual.

    Parameters
    ----------
    sequences : tuple of str
        Letter strings (default: the Option 1 letters and the Option 2 candidate letters).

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
        One row per claim and scheme: what the paper states (``data/paper_facts.json``),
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
    return pd.DataFrame(rows).sort_values(["claim", "scheme"]).reset_index(drop=True)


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
