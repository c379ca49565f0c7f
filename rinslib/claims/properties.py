"""Claims 1-3: the cumulative angle, compensation every 16 positions, the odd symmetries.

Only Option 1 is recovered, so only its 720 deg tests the paper's own sequence. The other
properties are the constraints the reconstructions were built from: they hold (or are
excluded) by construction under the adopted reading, and the other readings are the
sensitivity. The text's four Figure 5 relations are not a constraint of any family, so
they are a test.
"""
from __future__ import annotations

import math

import numpy as np

from ..design.families import ADOPTED, PERIOD_TWICE, family_constraints, readings_of
from ..design.reconstruct import FIG5_RELATIONS
from .claim import Claim
from .verdicts import Verdict, count_words

__all__ = ["CLAIMS_1_3", "reading_label"]

_REF = {2: "ref. [24] (Option 2)", 4: "ref. [30] (Option 4)", 5: "the 64-position scheme "
        "(Option 5)"}
_PLAIN = {2: "ref. [24]", 4: "the 32-position scheme", 5: "the 64-position scheme"}
_BY_CONSTRUCTION = ("holds by construction when the adopted reading's constraint set "
                    "imposes it, excluded by construction when it rules it out, otherwise "
                    "the count over the adopted family (census)")


def reading_label(option: int, reading) -> str:
    """``"Option 5, reading A"`` or ``"Option 2"`` (no reading)."""
    return f"Option {option}" + ("" if reading is None else f", reading {reading}")


def _facts(ev, option: int) -> dict:
    return ev.facts["schemes"][f"option{option}"]


def _adopted(option: int):
    return ADOPTED[option]


def _others(option: int) -> tuple:
    return tuple(r for r in readings_of(option) if r != ADOPTED[option])


def _imposed_verdict(ev, option: int, imposed, what: str, statement_of=None,
                     excluded=None) -> Verdict:
    """A property of one option judged by construction (the module docstring).

    ``imposed(cons)``: whether a reading's constraint set imposes it; ``excluded(cons)``:
    whether it rules it out; ``statement_of(reading)``: what the reading's own statement
    is (for the sensitivity line).
    """
    r0 = _adopted(option)
    size = ev.census.size(option)
    cons = family_constraints(option, r0)
    over = (f"the {size:,} admissible reconstructions of {reading_label(option, r0)} "
            f"(the adopted reading)")
    parts = []
    for r in readings_of(option):
        c = family_constraints(option, r)
        how = ("imposes it" if imposed(c) else "excludes it" if excluded and excluded(c)
               else "leaves it open")
        parts.append(f"reading {r} ({ev.census.size(option, (r,)):,}) {how}"
                     if r is not None else how)
    sens = "; ".join(parts)
    if imposed(cons):
        return Verdict("holds by construction", over,
                       f"a constraint of every admissible reconstruction: {what}",
                       size, size, "census", sensitivity=sens)
    if excluded is not None and excluded(cons):
        return Verdict("excluded by construction", over,
                       f"ruled out by the constraints of every reconstruction: {what}",
                       0, size, "census", sensitivity=sens)
    raise ValueError(f"option {option}: {what} is neither imposed nor excluded")


def _test_1a(ev) -> Verdict:
    from ..catalogue import get_scheme

    s = get_scheme("option1")
    got = max(math.degrees(v) for v in s.max_cumulative().values())
    stated = _facts(ev, 1)["max_cumulative_deg"]
    ok = abs(got - stated) < 1e-6
    return Verdict("holds" if ok else "does not hold",
                   "the recovered Option 1 (the traditional 16-position scheme, ref. [20])",
                   f"maximum listed cumulative angle {got:.0f}° (the paper: {stated}°)",
                   int(ok), 1, "exact", data={"degrees": got})


def _test_angle(option: int):
    def test(ev) -> Verdict:
        bound = _facts(ev, option)["max_cumulative_deg"]
        v = _imposed_verdict(
            ev, option, lambda c: c.max_angle_deg is not None and c.max_angle_deg <= bound,
            f"|listed cumulative angle| <= {bound}° on each axis")
        reached = ev.census.largest_angle_deg(option)
        return Verdict(v.words, v.over, v.evidence + f" (largest reached {reached:.0f}°)",
                       v.holds_in, v.of, v.count, sensitivity=v.sensitivity)
    return test


def _test_2a(ev) -> Verdict:
    n16 = _facts(ev, 5)["compensation_every_positions"]
    v = _imposed_verdict(ev, 5, lambda c: c.block == n16,
                         f"the reading's own statement of compensation every {n16} positions "
                         "(A: every aligned 16-block from position 1 cancels drift, scale "
                         "factor and installation; B: every 16 consecutive positions at some "
                         "cut of the repeated cycle; C: the dwell orientations per aligned "
                         "block, the rest over the cycle)")
    return v


def _aligned_full(c, n16) -> bool:
    return c.block == n16 and c.block_offset == 0 and c.block_cancels == "full"


def _test_2b(ev) -> Verdict:
    n16 = _facts(ev, 5)["compensation_every_positions"]

    def excluded(c):
        return bool(c.exclude_blocks_of) and not _aligned_full(c, n16)

    v = _imposed_verdict(ev, 5, lambda c: _aligned_full(c, n16),
                         f"every aligned {n16}-block, counted from position 1, cancels the "
                         "drift, scale-factor and installation terms", excluded=excluded)
    rest = _others(5)
    per = {r: ev.census.aligned_periods(5, (r,)) for r in rest}
    hits = {r: int(sum(p is not None and n16 % p == 0 for p in v_)) for r, v_ in per.items()}
    sens = (v.sensitivity + "; the readings that do not impose it exclude it: the only "
            "16-position E-H blocks that cancel every term are those of the excluded "
            "32-position candidate and their mirrors and relabellings (census: " + ", ".join(
                f"reading {r} {hits[r]} of {len(per[r]):,}" for r in rest) + ")")
    return Verdict(v.words, v.over, v.evidence, v.holds_in, v.of, v.count, sensitivity=sens,
                   data={"excluded_hits": hits})


def _test_2c(ev) -> Verdict:
    ratio = _facts(ev, 4)["rotation_period_vs_option5_compensation_period"]
    n16 = _facts(ev, 5)["compensation_every_positions"]
    twice = ratio * n16
    r0 = _adopted(4)
    size = ev.census.size(4)
    over = (f"the {size:,} admissible reconstructions of {reading_label(4, r0)} (the adopted "
            "reading)")
    free = _others(4)
    sens = []
    for r in free:
        p = ev.census.cyclic_periods(4, (r,))
        k = int(sum(x == twice for x in p))
        sens.append(f"reading {r} (period left open): {count_words(k, len(p))} ({k:,} of "
                    f"{len(p):,}, census)")
    if not (r0 == "twice" and twice == PERIOD_TWICE):
        k = int(sum(x == twice for x in ev.census.cyclic_periods(4)))
        return Verdict(count_words(k, size), over, f"smallest compensation period over every "
                       f"cut = {twice} positions in {k:,} of {size:,}", k, size, "census",
                       sensitivity="; ".join(sens))
    return Verdict("holds by construction", over,
                   f"a constraint of every admissible reconstruction of reading {r0}: the "
                   f"smallest compensation period over every cut of the repeated cycle is "
                   f"{twice} positions, {ratio} x the 64-position scheme's {n16}",
                   size, size, "census", sensitivity="; ".join(sens))


def _test_odd(option: int):
    def test(ev) -> Verdict:
        k = _facts(ev, option)["odd_symmetry"]
        return _imposed_verdict(
            ev, option, lambda c: c.odd_min == k and c.odd_max == k,
            f"{k} odd-symmetric relations (the project's definition: point reflection, "
            "half-width N/8, on each axis and across the axes; the paper gives none)")
    return test


def _test_3d(ev) -> Verdict:
    from ..catalogue import get_scheme
    from ..properties import odd_symmetries

    rel = FIG5_RELATIONS
    r0 = _adopted(5)
    has = ev.census.relations(5, rel)
    n, size = int(has.sum()), len(has)
    each = [int(ev.census.relations(5, (r,)).sum()) for r in rel]
    allr = ev.census.relations(5, rel, "all")
    o5 = get_scheme("option5")
    mine = odd_symmetries(o5)
    cross = [r for r in mine if r.axis_in != r.axis_out]
    cross_members = int((ev.census.cross_axis_counts(5) > 0).sum())
    text = ", ".join(f"{a}->{b} at {c}" for a, b, c in rel)
    return Verdict(
        count_words(n, size),
        f"the {size:,} admissible reconstructions of {reading_label(5, r0)} (the adopted "
        "reading; census)",
        f"the four relations ({text}; point reflection, half-width 8) together in {n:,}; "
        f"each alone in " + ", ".join(f"{x:,}" for x in each) + f" of {size:,}. The "
        f"catalogue's Option 5 has {len(mine)} relations, {len(mine) - len(cross)} of them "
        f"along one axis (z-z or y-y) and {len(cross)} across the axes; {cross_members:,} of "
        f"the {size:,} members have any relation across the axes",
        n, size, "census",
        sensitivity=f"every reading (A, B, C; {len(allr):,} sequences): "
                    f"{count_words(int(allr.sum()), len(allr))}",
        data={"cross_axis": len(cross), "relations": len(mine)})


CLAIMS_1_3 = (
    Claim("1a", "the traditional 16-position scheme (ref. [20], Option 1) reaches 720° of "
          "cumulative rotation", "stated", ("angle",),
          "the recovered Option 1", "holds / does not hold: the recovered sequence's maximum "
          "listed cumulative angle against the stated 720°", _test_1a,
          short="the recovered 16-position scheme reaches 720°"),
    *(Claim(cid, f"{_REF[o]} stays within 180° of cumulative rotation", "stated",
            ("angle",), f"the admissible reconstructions of Option {o} (adopted reading)",
            _BY_CONSTRUCTION, _test_angle(o), short=f"{_PLAIN[o]} stays within 180°")
      for cid, o in (("1b", 2), ("1c", 4), ("1d", 5))),
    Claim("2a", "the 64-position scheme compensates the errors fully every 16 positions (as "
          "each reading formalises it)", "stated", ("compensation",),
          "the admissible reconstructions of Option 5 (adopted reading A)", _BY_CONSTRUCTION,
          _test_2a, short="the 64-position scheme compensates fully every 16 positions"),
    Claim("2b", "... counted from position 1: every aligned 16-block cancels the drift, "
          "scale-factor and installation terms", "stated", ("compensation",),
          "the admissible reconstructions of Option 5 (adopted reading A)", _BY_CONSTRUCTION,
          _test_2b, short="every 16-position block from stop 1 compensates fully"),
    Claim("2c", "the rotation period of the 32-position scheme is twice the 64-position "
          "scheme's", "stated", ("period",),
          "the admissible reconstructions of Option 4 (adopted reading 'twice')",
          _BY_CONSTRUCTION, _test_2c,
          short="the 32-position scheme's rotation period is twice the 64-position scheme's"),
    *(Claim(cid, f"{_REF[o]} has {k} odd-symmetric relations", "stated", ("odd_count",),
            f"the admissible reconstructions of Option {o} (adopted reading)",
            _BY_CONSTRUCTION, _test_odd(o), short=f"{_PLAIN[o]} has {k} odd-symmetric relations")
      for cid, o, k in (("3a", 5, 12), ("3b", 2, 8), ("3c", 4, 4))),
    Claim("3d", "the 64-position scheme has the four odd-symmetric relations its Figure 5 "
          "shows (z positions 10-18 with y 18-26, z 9-17 with y 17-25, and the same with the "
          "axes swapped)", "stated", ("odd_figure5",),
          "the admissible reconstructions of Option 5 (adopted reading A); every reading as "
          "the sensitivity",
          "the count (census) of the members that have all four relations (the project's "
          "definition of a relation); not a constraint of any family", _test_3d,
          short="the 64-position scheme has the four relations its Figure 5 shows"),
)
"""Claims 1-3."""
