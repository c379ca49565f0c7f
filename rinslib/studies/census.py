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

import numpy as np

from ..closed_forms import ERRORS
from ..design import families as fam
from ..properties import cyclic_compensation_period
from ..schemes import READINGS, Scheme
from ..statements import (AXIS_DECISIONS, AXIS_STATEMENTS, PERIOD_STATEMENT, letter_maxima,
                          statement_holds)
from ..store import compare, load_study

__all__ = ["family_census", "reconstruction_decisions", "axis_evidence", "period_evidence",
           "evidence_summary", "axis_decision", "CENSUS_STUDY", "census_record", "StoredCensus",
           "stored_census", "census_spot_check"]

CENSUS_STUDY = "family_census"
"""The stored study of the census (``data/results/family_census.json``, :mod:`rinslib.stored`)."""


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


@lru_cache(maxsize=256)
def _live_members(option: int, reading, axis: str, sample, seed) -> tuple:
    """(representative's letters, members' letters) of one family (built once per process)."""
    f = fam.family(option, reading, axis, sample=sample, seed=seed)
    return f.representative.letters, tuple(s.letters for s in f.schemes)


def _members(option: int, reading, axis: str, sample, seed, census=None) -> tuple:
    if census is None:
        return _live_members(option, reading, axis, sample, seed)
    if sample is not None:
        raise ValueError("the stored census holds every member: give sample=None with census=")
    return census.members(option, reading, axis)


def _maxima(letters: str, reading: str, axis: str, census=None):
    return letter_maxima(letters, reading, axis) if census is None else \
        census.maxima(letters, reading, axis)


def axis_evidence(letter_readings=READINGS, sample: int | None = None,
                  seed: int = 0, census: "StoredCensus | None" = None) -> list[dict]:
    """The Section 4 axis statements over the families, one row per statement, family
    reading(s), axis assignment and letter reading: ``holds_in`` members (or member pairs for
    the two-option statements) of ``of`` realisable in the reading, ``unrealisable``, and the
    ``representative``'s verdict (None if unrealisable); ``sample`` members per family (seeded);
    ``census``: the members and their maxima read from a :class:`StoredCensus` (the same rows,
    without recomputing a maximum).
    """
    rows = []
    for st in AXIS_STATEMENTS:
        opts = st["options"]
        fam_readings = [[(r,) for r in fam.readings_of(opts[0])]] if len(opts) == 1 else \
            [[(r4, r5) for r4 in fam.readings_of(opts[0]) for r5 in fam.readings_of(opts[1])]]
        for combo in fam_readings[0]:
            for axis in ("y", "x"):
                for lr in letter_readings:
                    groups = [_members(o, r, axis, sample, seed, census)
                              for o, r in zip(opts, combo)]
                    mx = [[_maxima(s, lr, axis, census) for s in seqs] for _, seqs in groups]
                    bad = sum(v is None for g in mx for v in g)
                    rep_m = [_maxima(rep, lr, axis, census) for rep, _ in groups]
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
                    seed: int = 0, census: "StoredCensus | None" = None) -> list[dict]:
    """The Section 5 period statement over the Option 4 and 5 families, one row per (Option 4
    reading, Option 5 reading, letter reading): ``holds_in`` member pairs whose smallest cyclic
    compensation periods are in the ratio 2, of ``of``; ``periods_4``, ``periods_5``
    ``{period: count}`` (None: no cut cancels) and the representatives' verdict; ``census``:
    the members and their periods read from a :class:`StoredCensus`.
    """
    period = _period_of if census is None else census.period
    rows = []
    for lr in letter_readings:
        per = {}
        for o in (4, 5):
            for r in fam.readings_of(o):
                rep, seqs = _members(o, r, "y", sample, seed, census)
                ps = [period(s, lr) for s in seqs]
                per[(o, r)] = (ps, period(rep, lr))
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


# -- the stored census ---------------------------------------------------------------------------
_AXES = ("y", "x")
_PERIOD_OPTIONS = (4, 5)


def _key(option: int, reading) -> str:
    return f"{option}/{'-' if reading is None else reading}"


def _maxima_block(letters: list, reading: str, axis: str) -> tuple:
    """(maxima (n, 3 errors, 3 axes), realisable (n,)) of letter strings in one reading."""
    out = np.zeros((len(letters), len(ERRORS), 3))
    ok = np.zeros(len(letters), bool)
    for i, s in enumerate(letters):
        m = letter_maxima(s, reading, axis)
        if m is not None:
            ok[i] = True
            out[i] = [m[e] for e in ERRORS]
    return out, ok


def _periods_block(letters: list, reading: str) -> list:
    return [_period_of(s, reading) for s in letters]


def census_record(letter_readings=READINGS, sample: int | None = None, seed: int = 0,
                  executor=None) -> dict:
    """The census of every reconstruction family as stored (``data/results/family_census.json``).

    Parameters
    ----------
    letter_readings : sequence of str
        The letter readings whose maxima and periods are computed.
    sample : int, optional
        Members per family (seeded, :func:`rinslib.design.families.family`); default all.
    seed : int
        Seed of the sample.
    executor : concurrent.futures.Executor, optional
        Spreads the maxima and periods, one task per letter reading and axis assignment
        (default: this process; the same numbers whatever the executor).

    Returns
    -------
    dict
        ``families`` (:func:`family_census`), ``letters`` (every member's letter string, sorted),
        ``members`` (``"<option>/<reading or ->/<axis>"`` -> indices into ``letters``, in rank
        order),
        ``representatives`` (``"<option>/<reading>/<axis>"`` -> index), ``maxima``
        (``"<letter reading>/<axis>"`` -> (n, 3, 3) array: :func:`rinslib.statements.
        letter_maxima` per error type of :data:`rinslib.closed_forms.ERRORS` and ENU axis; 0
        where not realisable), ``realisable`` (same keys, (n,) bool), ``period_letters``
        (indices of the Option 4 and 5 members) and ``periods`` (letter reading -> their
        smallest cyclic compensation period in positions, None when no cut cancels,
        ``"unrealisable"``).
    """
    members, reps = {}, {}
    for o in range(1, 6):
        for r in fam.readings_of(o):
            for axis in fam.INNER_AXES_OF[o]:
                rep, seqs = _live_members(o, r, axis, sample, seed)
                members.setdefault(f"{_key(o, r)}/{axis}", seqs)
                reps[f"{_key(o, r)}/{axis}"] = rep
    letters = sorted({s for seqs in members.values() for s in seqs} | set(reps.values()))
    index = {s: i for i, s in enumerate(letters)}
    per = sorted({index[s] for k, seqs in members.items()
                  if int(k.split("/")[0]) in _PERIOD_OPTIONS for s in seqs} |
                 {index[s] for k, s in reps.items() if int(k.split("/")[0]) in _PERIOD_OPTIONS})
    per_letters = [letters[i] for i in per]
    jobs = {f"{lr}/{axis}": (_maxima_block, letters, lr, axis)
            for lr in letter_readings for axis in _AXES}
    jobs.update({f"period/{lr}": (_periods_block, per_letters, lr) for lr in letter_readings})
    if executor is None:
        done = {k: fn(*args) for k, (fn, *args) in jobs.items()}
    else:
        futures = {k: executor.submit(fn, *args) for k, (fn, *args) in jobs.items()}
        done = {k: f.result() for k, f in futures.items()}
    return {"families": family_census(), "letters": letters,
            "members": {k: [index[s] for s in seqs] for k, seqs in members.items()},
            "representatives": {k: index[s] for k, s in reps.items()},
            "maxima": {k: done[k][0] for k in jobs if not k.startswith("period/")},
            "realisable": {k: done[k][1] for k in jobs if not k.startswith("period/")},
            "period_letters": np.array(per, np.int64),
            "periods": {lr: done[f"period/{lr}"] for lr in letter_readings}}


class StoredCensus:
    """The census of the families read back (:func:`census_record`'s record): the members, their
    maxima and periods, looked up instead of recomputed (:func:`axis_evidence` and
    :func:`period_evidence` with ``census=``)."""

    def __init__(self, record: dict):
        self.record = record
        self.letters = list(record["letters"])
        self._index = {s: i for i, s in enumerate(self.letters)}
        self._members = {k: tuple(self.letters[i] for i in v)
                         for k, v in record["members"].items()}
        self._period_index = {int(i): j for j, i in enumerate(record["period_letters"])}

    @property
    def families(self) -> list[dict]:
        """The stored :func:`family_census` rows."""
        return self.record["families"]

    def members(self, option: int, reading, axis: str) -> tuple:
        """(representative's letters, members' letters in rank order) of one family."""
        key = f"{_key(option, reading)}/{axis}"
        return self.letters[self.record["representatives"][key]], self._members[key]

    def maxima(self, letters: str, reading: str, axis: str):
        """The stored :func:`rinslib.statements.letter_maxima` of a member (None: unrealisable)."""
        i, key = self._index[letters], f"{reading}/{axis}"
        if not self.record["realisable"][key][i]:
            return None
        v = self.record["maxima"][key][i]
        return {e: v[j].copy() for j, e in enumerate(ERRORS)}

    def period(self, letters: str, reading: str):
        """The stored smallest cyclic compensation period of an Option 4 or 5 member."""
        return self.record["periods"][reading][self._period_index[self._index[letters]]]


def stored_census(compute_if_stale: bool = False) -> StoredCensus:
    """The stored census (:func:`rinslib.store.load_study` of :data:`CENSUS_STUDY`, which
    refuses an absent or stale file and names the command that regenerates it, unless
    ``compute_if_stale``)."""
    return StoredCensus(load_study(CENSUS_STUDY, compute_if_stale=compute_if_stale)[0])


def census_spot_check(census: StoredCensus, count: int = 6, seed: int = 0) -> dict:
    """Recompute a seeded sample of the stored census live and compare.

    Parameters
    ----------
    census : StoredCensus
        The stored census.
    count : int
        Members whose maxima are recomputed (drawn without replacement among every letter
        string, letter reading and axis assignment) and members whose periods are recomputed.
    seed : int
        Seed of the draws (``numpy.random.default_rng``).

    Returns
    -------
    dict
        :func:`rinslib.store.compare` of the maxima (``largest``: their largest relative
        difference; ``mismatched``: members whose realisability or period differs), with
        ``maxima`` and ``periods`` (how many were recomputed).
    """
    rng = np.random.default_rng(seed)
    keys = list(census.record["maxima"])
    n = len(census.letters)
    picks = rng.choice(n * len(keys), size=min(count, n * len(keys)), replace=False)
    pairs, bad = [], 0
    for p in sorted(int(v) for v in picks):
        letters, key = census.letters[p // len(keys)], keys[p % len(keys)]
        reading, axis = key.split("/")
        live, stored = letter_maxima(letters, reading, axis), census.maxima(letters, reading, axis)
        if (live is None) != (stored is None):
            bad += 1
        elif live is not None:
            pairs.append(([stored[e] for e in ERRORS], [live[e] for e in ERRORS]))
    per = census.record["period_letters"]
    readings = list(census.record["periods"])
    m = len(per) * len(readings)
    ppicks = rng.choice(m, size=min(count, m), replace=False)
    for p in sorted(int(v) for v in ppicks):
        letters, reading = census.letters[int(per[p // len(readings)])], readings[p % len(readings)]
        bad += census.period(letters, reading) != _period_of(letters, reading)
    return compare(pairs, f"the maxima of {len(picks)} and the periods of {len(ppicks)} sampled "
                          f"members of the census", mismatched=bad, maxima=len(picks),
                   periods=len(ppicks))
