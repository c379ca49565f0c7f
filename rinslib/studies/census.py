"""The census of the reconstruction families and the evidence of the paper's axis-pattern and
period statements over them.

Every Section 4 statement of :data:`rinslib.statements.AXIS_STATEMENTS` and the Section 5
period statement are evaluated on every member (or a seeded sample) of every reconstruction
family under both axis assignments and the letter readings ``base``, ``imu`` and ``gimbal``;
the adopted assignment per option follows (:data:`rinslib.statements.AXIS_DECISIONS`). The
maxima are those of :func:`rinslib.statements.letter_maxima` (the modulation model's residual
curves, unit errors, rate 1 rad/s, no dwell, per ENU axis).
"""
from __future__ import annotations

from functools import lru_cache

from ..design import families as fam
from ..properties import cyclic_compensation_period
from ..schemes import READINGS, Scheme
from ..statements import (AXIS_DECISIONS, AXIS_STATEMENTS, PERIOD_STATEMENT, letter_maxima,
                          statement_holds)

__all__ = ["family_census", "reconstruction_decisions", "axis_evidence", "period_evidence",
           "evidence_summary", "axis_decision"]


def family_census() -> list[dict]:
    """Every reconstruction family of options 1-5: ``option``, ``reading`` (None for none),
    ``inner_axis``, ``size`` (admissible members), ``adopted``, ``representative`` (name) and
    ``constraints`` (the formalised statements)."""
    return [{"option": o, "reading": f.reading, "inner_axis": f.inner_axis, "size": f.size,
             "adopted": f.adopted, "representative": f.representative.name,
             "constraints": f.constraints} for o in range(1, 6) for f in fam.families(o)]


def reconstruction_decisions() -> list[dict]:
    """Per option 1-5: the ``adopted`` family reading (None for none) and :func:`axis_decision`."""
    return [{"option": o, "adopted": fam.ADOPTED[o], **axis_decision(o)} for o in range(1, 6)]


def _members(option: int, reading, axis: str, sample, seed):
    f = fam.family(option, reading, axis, sample=sample, seed=seed)
    return f, [s.letters for s in f.schemes]


def axis_evidence(letter_readings=READINGS, sample: int | None = None,
                  seed: int = 0) -> list[dict]:
    """The Section 4 axis statements over the families, one row per statement, family
    reading(s), axis assignment and letter reading: ``holds_in`` members (or member pairs for
    the two-option statements) of ``of`` realisable in the reading, ``unrealisable``, and the
    ``representative``'s verdict (None if unrealisable); ``sample`` members per family (seeded).
    """
    rows = []
    for st in AXIS_STATEMENTS:
        opts = st["options"]
        fam_readings = [[(r,) for r in fam.readings_of(opts[0])]] if len(opts) == 1 else \
            [[(r4, r5) for r4 in fam.readings_of(opts[0]) for r5 in fam.readings_of(opts[1])]]
        for combo in fam_readings[0]:
            for axis in ("y", "x"):
                for lr in letter_readings:
                    groups = [_members(o, r, axis, sample, seed) for o, r in zip(opts, combo)]
                    mx = [[letter_maxima(s, lr, axis) for s in seqs] for _, seqs in groups]
                    bad = sum(v is None for g in mx for v in g)
                    rep_m = [letter_maxima(f.representative.letters, lr, axis) for f, _ in groups]
                    ok_rep = None if any(r is None for r in rep_m) else \
                        statement_holds(st, rep_m[0], rep_m[1] if len(rep_m) > 1 else None)
                    if len(opts) == 1:
                        good = [v for v in mx[0] if v is not None]
                        holds = sum(statement_holds(st, v) for v in good)
                        total = len(good)
                    else:
                        holds, total = _pair_count(st, mx[0], mx[1])
                    rows.append(dict(
                        statement=st["id"], section=st["section"], text=st["text"],
                        decisive=st["decisive"], option="+".join(map(str, opts)),
                        family="/".join("-" if r is None else r for r in combo),
                        inner_axis=axis, reading=lr, holds_in=int(holds), of=int(total),
                        unrealisable=int(bad), representative=ok_rep))
    return rows


def _pair_count(st: dict, a, b) -> tuple[int, int]:
    """Pairs (member of a, member of b) with equal maxima on the statement's axes."""
    ax = st["axes"]

    def keys(vals):
        out = {}
        for v in vals:
            if v is not None:
                k = tuple(round(float(v[st["error"]][i]), 6) for i in ax)
                out[k] = out.get(k, 0) + 1
        return out

    ka, kb = keys(a), keys(b)
    total = sum(ka.values()) * sum(kb.values())
    return sum(n * kb.get(k, 0) for k, n in ka.items()), total


def period_evidence(letter_readings=READINGS, sample: int | None = None,
                    seed: int = 0) -> list[dict]:
    """The Section 5 period statement over the Option 4 and 5 families, one row per (Option 4
    reading, Option 5 reading, letter reading): ``holds_in`` member pairs whose smallest cyclic
    compensation periods are in the ratio 2, of ``of``; ``periods_4``, ``periods_5``
    ``{period: count}`` (None: no cut cancels) and the representatives' verdict.
    """
    rows = []
    for lr in letter_readings:
        per = {}
        for o in (4, 5):
            for r in fam.readings_of(o):
                f, seqs = _members(o, r, "y", sample, seed)
                ps = [_period_of(s, lr) for s in seqs]
                per[(o, r)] = (ps, _period_of(f.representative.letters, lr))
        for r4 in fam.readings_of(4):
            for r5 in fam.readings_of(5):
                p4, rep4 = per[(4, r4)]
                p5, rep5 = per[(5, r5)]
                c4, c5 = _histogram(p4), _histogram(p5)
                holds = sum(n4 * c5.get(k4 / 2, 0) for k4, n4 in c4.items()
                            if k4 not in (None, "unrealisable"))
                n4 = sum(n for k, n in c4.items() if k != "unrealisable")
                n5 = sum(n for k, n in c5.items() if k != "unrealisable")
                ok = (None if "unrealisable" in (rep4, rep5) else
                      rep4 is not None and rep5 is not None and rep4 == 2 * rep5)
                rows.append(dict(statement="5-period", text=PERIOD_STATEMENT,
                                 family=f"{r4}/{r5}", reading=lr, holds_in=int(holds),
                                 of=int(n4 * n5), periods_4=c4, periods_5=c5,
                                 representative=ok))
    return rows


def _histogram(values) -> dict:
    out: dict = {}
    for v in values:
        out[v] = out.get(v, 0) + 1
    return out


@lru_cache(maxsize=65536)
def _period_of(letters: str, reading: str):
    try:
        s = Scheme.from_sequence(letters, reading=reading)
    except ValueError:
        return "unrealisable"
    if not s.closed():
        return None
    return cyclic_compensation_period(s)[0]


def axis_decision(option: int) -> dict:
    """The adopted axis assignment of option 1..5: ``inner_axis``, ``reason`` and ``status``
    (``"reconstruction decision"``).
    """
    if option not in AXIS_DECISIONS:
        raise ValueError(f"option must be 1..5, got {option!r}")
    ax, why = AXIS_DECISIONS[option]
    return {"inner_axis": ax, "reason": why, "status": "reconstruction decision"}


def evidence_summary(rows: list[dict], option: int, reading: str = "base") -> dict:
    """``{"y": (holds_in, of), "x": ...}``: the decisive statements of one option that hold,
    summed over its family readings, per axis assignment.
    """
    out = {}
    for axis in ("y", "x"):
        sel = [r for r in rows if r["decisive"] and r["option"] == str(option)
               and r["inner_axis"] == axis and r["reading"] == reading]
        out[axis] = (sum(r["holds_in"] for r in sel), sum(r["of"] for r in sel))
    return out
