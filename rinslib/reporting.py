"""Tables for the book and the command line (pandas), built from the library's results.

* :func:`sequence_table` - a scheme in the layout of the paper's Tables 1 and 2.
* :func:`catalogue_table` - provenance of every catalogue scheme.
* :func:`readings_table` - the same letters under the three readings (``schemes.md`` s. 1).
* :func:`scheme_claims_table` - claims 1-3 of the paper against the computed properties.
* :func:`paper_facts` - the paper's stated facts (``data/paper_facts.json``).
"""
from __future__ import annotations

import json
import math
from functools import lru_cache

import numpy as np
import pandas as pd

from .catalogue import catalogue, data_dir, get_scheme
from .properties import (compensation_period, cyclic_compensation_period,
                         dwell_balance_period, odd_symmetry_count, scale_factor_residual)
from .rotations import gimbal_dcm
from .schemes import Scheme

__all__ = ["sequence_table", "catalogue_table", "readings_table", "scheme_claims_table",
           "paper_facts", "up_axis", "odd_symmetry_definitions_table"]

_AXIS_NAMES = ("x", "y", "z")


@lru_cache(maxsize=None)
def paper_facts() -> dict:
    """The paper's stated facts with provenance (``data/paper_facts.json``)."""
    return json.loads((data_dir() / "paper_facts.json").read_text(encoding="utf-8"))


def up_axis(C: np.ndarray) -> str:
    """Which IMU axis points along base +z (up) for ``C = C_p^b``, e.g. ``'-y'``."""
    row = C[2]  # base z expressed in p
    i = int(np.argmax(np.abs(row)))
    return ("+" if row[i] > 0 else "-") + _AXIS_NAMES[i]


def sequence_table(scheme: Scheme) -> pd.DataFrame:
    """Position, letter, axis, direction, angle, and the orientation reached.

    "Orientation reached" is given as the physical gimbal angles (alpha, beta) modulo 360
    deg and the IMU axes that point up and north (base +z and +y expressed in p).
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
    rows = [{"option": s.option, "name": s.name, "alias": s.aliases[0] if s.aliases else "",
             "positions": s.positions, "status": s.status, "sequence": s.sequence,
             "source": s.source} for s in catalogue().values()]
    return pd.DataFrame(rows).set_index("option")


def readings_table(sequences=("A D A D D A D A B C B C C B C B",
                              "A C B D D B C A B D A C C A D B")) -> pd.DataFrame:
    """Max |scale-factor attitude residual| (x, y, z) in units of pi for unit scale factor on
    all gyros, Earth rate ignored, for each letter string under each reading."""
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
    """Claims 1-3 (``data/paper_facts.json``) against the computed scheme properties."""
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
    """Odd-symmetry counts of the schemes the paper counts, under each candidate definition
    (``rinslib.properties.ODD_SYMMETRY_KINDS``), all relations and across axes only, beside
    the paper's counts."""
    from .properties import ODD_SYMMETRY_KINDS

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
