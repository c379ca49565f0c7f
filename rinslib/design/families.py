"""Reconstruction families: every admissible sequence of each option, per reading.

Only Option 1's sequence is recovered; Options 2-5 are reconstructions from the properties
the paper states. Each option is carried as its **admissible set** per reading of each stated
property (a :class:`Family`), with one representative chosen by a rule stated before any
navigation result was looked at (:data:`RULE`); the catalogue holds the representative of the
adopted family (:data:`ADOPTED`; axis decisions in :data:`rinslib.statements.AXIS_DECISIONS`).

Families (:func:`family_constraints`; letters read as ``base`` rotations, book/conventions.md):

* Option 1 (ref [20]): the recovered sequence alone.
* Option 2 (ref [24]): 16 half turns A-D; |listed cumulative| <= 180 deg; closed; drift,
  scale-factor and installation terms cancel over the cycle; odd-symmetry count
  (:func:`rinslib.properties.odd_symmetry_count`, h = N/8 = 2) = 8.
* Option 3 (ref [25]): :data:`rinslib.design.OPTION3`, its exclusions frozen as letters
  (:data:`OPTION3_EXCLUDED`) so that the family does not move with the catalogue.
* Option 4 (ref [30], readings ``"free"``, ``"twice"``): 16 half turns each split into two
  quarter turns of the same sense with a stop between (A -> E E, ...; the construction the
  paper attributes to ref [28]; that [30] uses it is an **assumption**: the general space of
  32 E-H moves has 3.7e13 closed sequences); bound 180 deg; closed; full cancellation;
  odd-symmetry count (h = 4) = 4. ``"twice"`` adds Section 5's "the rotation period of the
  32-position scheme is twice that of the 64-position one": the smallest compensation period
  over every cut (:func:`rinslib.properties.cyclic_compensation_period`) is 32 positions.
* Option 5 (Table 2, readings of "full error compensation every 16 positions"): 64 quarter
  turns; bound 180 deg; closed; full cancellation over the cycle; odd-symmetry count (h = 8)
  = 12; **A** every aligned 16-block cancels the full set; **B** every 16 consecutive
  positions cancel it for some cut (:data:`rinslib.design.OPTION5`); **C** aligned 16-blocks
  balance the dwell orientations (:data:`rinslib.design.OPTION5_DWELL`). B and C exclude the
  16-blocks of the first Option 4 candidate and its mirrors (:data:`OPTION5_EXCLUDED`, "not
  merely a permutation"); A needs no exclusion: its only cancelling 16-blocks are no blocks
  of the adopted Option 4 (tested).

Every family of Options 2-5 exists for the inner axis along base y and along base x: the
same sequences (the cancellation sums transform by ``T = Rz(-90 deg)`` and vanish together).
Nothing is identified by symmetry: mirrors, time-reversed and z<->y relabelled sequences are
different motions, each a member in its own right. Members are ranked by :data:`RULE` and
named ``option<N>-<reading>[-x]-<rank:03d>``; the sets are built once (about 20 s on one
core), then read from a disk cache keyed by the code that decides them (:func:`cache_dir`).
"""
from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..catalogue import get_scheme
from ..properties import cyclic_compensation_period
from ..schemes import Scheme
from ..statements import meets_patterns
from .constraints import Constraints, check_constraints
from .movetable import codes_to_sequences, move_table
from .objectives import metrics_array, objective_value, rank_order
from .reconstruct import EXCLUDED_16, EXCLUDED_32, OPTION3, OPTION5, OPTION5_DWELL
from .search import search

__all__ = ["Family", "family", "families", "family_sizes", "family_constraints", "readings_of",
           "clear_family_cache", "cache_dir", "split_half_turns", "ADOPTED", "RULE",
           "OPTION3_EXCLUDED", "OPTION5_EXCLUDED", "PERIOD_TWICE", "INNER_AXES_OF"]

OPTION3_EXCLUDED = EXCLUDED_16
"""The sequences whose blocks Option 3 excludes."""

OPTION5_EXCLUDED = EXCLUDED_32
"""The sequence whose 16-blocks Option 5's readings B and C exclude."""

PERIOD_TWICE = 32
"""The smallest compensation period over all cuts of the ``"twice"`` Option 4 (positions;
2 x the 64-position scheme's stated 16).
"""

RULE = ("Representative rule (stated before any navigation result was looked at): among "
        "the members of a family, ranked by the 'paper' objective of "
        "rinslib.design.objectives (lexicographic: the summed maximum of the drift, "
        "scale-factor and installation residuals over the three axes, then their summed "
        "mean, the paper's Section 4 argument; computed by the design search's metrics on "
        "the letters with the inner axis along y; ties broken by the letter order, "
        "rinslib.design.rank_order), the first that meets every Section 4 axis-pattern "
        "statement the paper makes about that scheme (rinslib.statements.meets_patterns, "
        "letters read as base rotations, the family's axis assignment); the first member "
        "if none meets them. The catalogue holds the representative of the adopted family "
        "of each option (rinslib.design.families.ADOPTED and the catalogue's inner axis).")

_SYMMETRY = ("Nothing is identified: sense-reversed mirrors (E<->F, A<->B; G<->H, C<->D), "
             "time-reversed and z<->y relabelled sequences are different physical motions and "
             "each that meets the constraints is a member.")

#: The adopted reading of each option (a reconstruction decision, from the text's
#: statements; the evidence is rinslib.studies.census): Option 4 "twice" (the Section 5
#: period statement; "free" members with a 16-period contradict it), Option 5 "A" (the
#: literal "full error compensation every 16 positions" from position 1; with the adopted
#: Option 4 none of its 16-blocks is a block of the 32-position scheme, so "not merely a
#: permutation" holds; every member meets the Section 4 patterns of the 64-position
#: scheme, which no member of reading B meets); ``None`` = the option has one reading.
ADOPTED = {1: None, 2: None, 3: None, 4: "twice", 5: "A"}

_READINGS = {1: (None,), 2: (None,), 3: (None,), 4: ("free", "twice"), 5: ("A", "B", "C")}

INNER_AXES_OF = {1: ("y",), 2: ("y", "x"), 3: ("y", "x"), 4: ("y", "x"), 5: ("y", "x")}
"""The axis assignments carried per option (Option 1: the recovered scheme only)."""

_SPLIT = {"A": "E E", "B": "F F", "C": "G G", "D": "H H"}


def readings_of(option: int) -> tuple:
    """The readings of an option's stated properties: ``(None,)`` for Options 1-3,
    ``("free", "twice")`` for 4, ``("A", "B", "C")`` for 5.
    """
    if isinstance(option, bool) or option not in _READINGS:
        raise ValueError(f"option must be 1..5, got {option!r}")
    return _READINGS[option]


def _check_reading(option: int, reading):
    known = readings_of(option)
    if reading is None:
        return ADOPTED[option]
    if reading not in known:
        names = ", ".join("None" if r is None else repr(r) for r in known)
        raise ValueError(f"option {option} has no reading {reading!r}; known: {names}")
    return reading


def family_constraints(option: int, reading: str | None = None) -> Constraints:
    """The constraint set of the family of ``option`` 2..5 in ``reading`` (None: adopted); for
    Option 4 that of the split sequence (split and period are checked separately).
    """
    reading = _check_reading(option, reading)
    if option == 1:
        raise ValueError("option 1 is recovered: its family is the one recovered sequence")
    if option == 2:
        return Constraints(16, "180", block=16, odd_min=8, odd_max=8)
    if option == 3:
        return OPTION3
    if option == 4:
        return Constraints(32, "90", odd_min=4, odd_max=4)
    if reading == "A":
        return Constraints(64, "90", block=16, odd_min=12, odd_max=12)
    return OPTION5 if reading == "B" else OPTION5_DWELL


def split_half_turns(sequence: str) -> str:
    """Split every half turn A-D into two quarter turns of the same sense (A -> E E, ...)."""
    s = "".join(str(sequence).split())
    bad = sorted(set(s) - set(_SPLIT))
    if bad or not s:
        raise ValueError(f"split_half_turns takes letters A-D, got {sequence!r}")
    return " ".join(_SPLIT[c] for c in s)


def _pair_walk(table, rows, a, b, cz, cy, h, steps: int, bound: int):
    """Extend (rows, state, hash) by ``steps`` split half turns (pairs of equal letters)."""
    for _ in range(steps):
        out = []
        for m in range(len(table.letters)):
            ok = table.valid[a, b, m]
            a1, b1 = table.next_a[a, b, m], table.next_b[a, b, m]
            ok &= table.valid[a1, b1, m]
            a2, b2 = table.next_a[a1, b1, m], table.next_b[a1, b1, m]
            q = 2 * int(table.lq[m])
            nz, ny = (cz + q, cy) if table.laxis[m] == 0 else (cz, cy + q)
            ok &= (np.abs(nz) <= bound) & (np.abs(ny) <= bound)
            with np.errstate(over="ignore"):
                nh = h + table.h_full[a, b, m] + table.h_full[a1, b1, m]
            col = np.full((int(ok.sum()), 2), m, np.uint8)
            out.append((np.hstack([rows[ok], col]), a2[ok], b2[ok], nz[ok], ny[ok], nh[ok]))
        rows, a, b, cz, cy, h = (np.concatenate(x) for x in zip(*out))
    return rows, a, b, cz, cy, h


@lru_cache(maxsize=1)
def _split_cycles() -> np.ndarray:
    """Codes (n, 32) of every closed, fully cancelling split sequence of 16 half turns (meet
    in the middle on the cancellation hash, then the exact integer check).
    """
    table = move_table("90", "base")
    z = np.zeros(1, np.int64)
    first = _pair_walk(table, np.zeros((1, 0), np.uint8), z, z, z, z,
                       np.zeros(1, np.uint64), 8, 2)
    rows1, a1, b1, z1, y1, h1 = first
    key1 = ((a1 * 4 + b1) * 5 + z1 + 2) * 5 + y1 + 2
    found = []
    for k in np.unique(key1):
        sel = key1 == k
        st = [int(v[sel][0]) for v in (a1, b1, z1, y1)]
        one = np.ones(1, np.int64)
        r2, a2, b2, z2, y2, h2 = _pair_walk(table, np.zeros((1, 0), np.uint8), st[0] * one,
                                            st[1] * one, st[2] * one, st[3] * one,
                                            np.zeros(1, np.uint64), 8, 2)
        end = (a2 == 0) & (b2 == 0) & (z2 == 0) & (y2 == 0)
        r2, h2 = r2[end], h2[end]
        if not len(r2):
            continue
        with np.errstate(over="ignore"):
            need = (np.uint64(0) - h1[sel]).astype(np.uint64)
        order = np.argsort(h2, kind="stable")
        hs = h2[order]
        lo = np.searchsorted(hs, need, "left")
        hi = np.searchsorted(hs, need, "right")
        left = rows1[sel]
        for i in np.nonzero(hi > lo)[0]:
            right = r2[order[lo[i]:hi[i]]]
            found.append(np.hstack([np.repeat(left[i:i + 1], len(right), axis=0), right]))
    codes = np.vstack(found) if found else np.zeros((0, 32), np.uint8)
    ok = check_constraints(codes, Constraints(32, "90"), table)     # exact integers
    return codes[ok]


def _ranked(codes: np.ndarray, table) -> np.ndarray:
    """Codes ranked by the representative rule (the 'paper' objective, letter ties)."""
    if not len(codes):
        return codes
    order = rank_order(objective_value(metrics_array(codes, table), "paper"), codes)
    return codes[order]


#: the modules whose code decides a family's members (their text keys the disk cache)
_KEY_MODULES = ("design/families.py", "design/constraints.py", "design/search.py",
                "design/blocks.py", "design/movetable.py", "design/objectives.py",
                "design/reconstruct.py", "properties.py", "quadrature.py", "schemes.py",
                "rotations.py", "statements.py", "modulation.py",
                "closed_forms.py")


def cache_dir() -> Path | None:
    """The families' disk cache: ``$RINSLIB_CACHE/families`` (``off``: None, no disk cache),
    else ``$XDG_CACHE_HOME/rinslib/families`` (default ``~/.cache``).
    """
    env = os.environ.get("RINSLIB_CACHE")
    if env is not None:
        return None if env.strip().lower() in ("off", "") else Path(env) / "families"
    root = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(root) / "rinslib" / "families"


@lru_cache(maxsize=1)
def _code_digest() -> str:
    h = hashlib.sha256()
    pkg = Path(__file__).resolve().parent.parent
    for rel in _KEY_MODULES:
        p = pkg / rel
        h.update(rel.encode())
        h.update(p.read_bytes() if p.exists() else b"")
    return h.hexdigest()[:24]


def _cache_path(option: int, reading) -> Path | None:
    d = cache_dir()
    if d is None:
        return None
    return d / f"option{option}-{reading or 'single'}-{_code_digest()}.json"


@lru_cache(maxsize=None)
def _members(option: int, reading) -> tuple:
    """(ranked letter strings, constraint description, seconds, from_cache) of a family."""
    t0 = time.perf_counter()
    if option == 1:
        s = get_scheme("option1")
        return (s.letters,), "the recovered sequence", time.perf_counter() - t0, False
    path = _cache_path(option, reading)
    if path is not None and path.is_file():
        try:
            rec = json.loads(path.read_text(encoding="utf-8"))
            return (tuple(rec["sequences"]), rec["constraints"], time.perf_counter() - t0,
                    True)
        except (OSError, ValueError, KeyError):
            pass  # a damaged entry is rebuilt
    seqs, text = _build(option, reading)
    _write_cache(path, {"option": option, "reading": reading, "constraints": text,
                        "sequences": list(seqs)})
    return seqs, text, time.perf_counter() - t0, False


def _write_cache(path: Path | None, record: dict) -> None:
    """Write a disk-cache entry atomically (skipped when there is no writable cache)."""
    if path is None:
        return
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps(record), encoding="utf-8")
        os.replace(tmp, path)
    except OSError:
        pass  # no writable cache: the set is rebuilt in the next process


def _build(option: int, reading) -> tuple:
    """(ranked letter strings, constraint description) of a family, computed afresh."""
    cons = family_constraints(option, reading)
    if option == 4:
        table = move_table("90", "base")
        codes = _split_cycles()
        codes = codes[check_constraints(codes, cons, table)]
        if reading == "twice":
            keep = [cyclic_compensation_period(Scheme.from_sequence(s))[0] == PERIOD_TWICE
                    for s in codes_to_sequences(codes, table.letters)]
            codes = codes[np.array(keep, bool)]
        text = ("32 positions built from 16 half turns, each split into two quarter turns "
                "of the same sense (E E, F F, G G, H H); " + cons.describe())
        if reading == "twice":
            text += (f"; smallest compensation period over all cuts = {PERIOD_TWICE} "
                     "positions (twice the 64-position scheme's 16)")
        seqs = tuple(codes_to_sequences(_ranked(codes, table), table.letters))
    else:
        res = search(cons, objective="paper", raise_empty=False)
        seqs, text = tuple(res.sequences), cons.describe()
        if res.found != len(seqs):
            raise RuntimeError(f"option {option}: the search returned {len(seqs)} of "
                               f"{res.found} admissible sequences")
    return seqs, text


@dataclass(frozen=True)
class Family:
    """The admissible reconstructions of one option under one reading and axis assignment.

    ``schemes`` are the members (all, or a seeded sample: ``sampled``, ``seed``) in rank order of
    :data:`RULE`; ``size`` counts the whole family. ``representative`` is the rule's pick, the
    catalogue object itself when ``catalogued``; ``adopted`` marks the adopted reading and axis;
    ``seconds`` is the time this process took to build or read the set.
    """

    option: int
    reading: str | None
    inner_axis: str
    schemes: tuple
    size: int
    sampled: bool
    seed: int
    representative: Scheme
    catalogued: bool
    adopted: bool
    rule: str
    constraints: str
    symmetry: str
    seconds: float
    from_cache: bool = False

    @property
    def sequences(self) -> list[str]:
        """The members' letter strings, in order."""
        return [s.letters for s in self.schemes]

    @property
    def label(self) -> str:
        """A short label, e.g. ``"option5 B (inner axis y)"``."""
        r = "" if self.reading is None else f" {self.reading}"
        return f"option{self.option}{r} (inner axis {self.inner_axis})"


def clear_family_cache() -> None:
    """Forget the admissible sets cached in memory (the next :func:`family` reads the disk
    cache or rebuilds).
    """
    _members.cache_clear()
    _split_cycles.cache_clear()
    _schemes.cache_clear()
    _representative_index.cache_clear()


def _member_name(option: int, reading, axis: str, rank: int) -> str:
    parts = [f"option{option}"]
    if reading is not None:
        parts.append(str(reading))
    if axis != "y":
        parts.append(axis)
    return "-".join(parts) + f"-{rank:03d}"


@lru_cache(maxsize=64)
def _schemes(option: int, reading, axis: str) -> tuple:
    seqs, text, _, _ = _members(option, reading)
    if option == 1:
        s = get_scheme("option1")
        return (s if s.inner_axis == axis else s.with_inner_axis(axis),)
    n = len(seqs)
    src = (f"rinslib.design.families: option {option}"
           + ("" if reading is None else f", reading {reading}")
           + f", inner axis {axis}; {n} sequences meet [{text}]")
    out = []
    for k, seq in enumerate(seqs, start=1):
        out.append(Scheme.from_sequence(
            seq, name=_member_name(option, reading, axis, k), status="reconstructed",
            source=f"{src}; rank {k} of {n} by the representative rule", option=option,
            inner_axis=axis,
            notes="RECONSTRUCTION, not the paper's table: one admissible sequence of the "
                  "family."))
    return tuple(out)


@lru_cache(maxsize=64)
def _representative_index(option: int, reading, axis: str) -> int:
    """Rank index of the rule's pick (:data:`RULE`), disk-cached like the members."""
    if option == 1:
        return 0
    path = _cache_path(option, reading)
    path = None if path is None else path.with_name(path.stem + f"-rep-{axis}.json")
    if path is not None and path.is_file():
        try:
            return int(json.loads(path.read_text(encoding="utf-8"))["index"])
        except (OSError, ValueError, KeyError):
            pass  # rebuilt below
    index = next((i for i, s in enumerate(_schemes(option, reading, axis))
                  if meets_patterns(s, option, "base", axis)), 0)
    _write_cache(path, {"index": index})
    return index


def _catalogue_axis(option: int) -> str:
    return get_scheme(f"option{option}").inner_axis


def family(option: int, reading: str | None = None, inner_axis: str | None = None,
           sample: int | None = None, seed: int = 0) -> Family:
    """The admissible reconstructions of an option 1..5 in ``reading`` (None: adopted) and
    ``inner_axis`` (None: the catalogue's); ``sample=k``: the representative plus ``k - 1`` other
    members drawn without replacement by ``numpy.random.default_rng(seed)``, in rank order.
    """
    reading = _check_reading(option, reading)
    axis = _catalogue_axis(option) if inner_axis is None else inner_axis
    if axis not in INNER_AXES_OF[option]:
        raise ValueError(f"option {option} has no inner axis {axis!r}; known: "
                         f"{', '.join(INNER_AXES_OF[option])}")
    if sample is not None and (isinstance(sample, bool) or not isinstance(sample, (int, np.integer))
                               or sample < 1):
        raise ValueError(f"sample must be a positive integer or None, got {sample!r}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    members = _schemes(option, reading, axis)
    if not members:
        raise ValueError(f"option {option}, reading {reading!r}: no sequence meets the "
                         "stated properties")
    _, text, seconds, from_cache = _members(option, reading)
    adopted = reading == ADOPTED[option] and axis == _catalogue_axis(option)
    ir = _representative_index(option, reading, axis)
    rep, catalogued = members[ir], False
    cat = get_scheme(f"option{option}")
    if adopted and cat.letters == rep.letters and cat.inner_axis == rep.inner_axis:
        rep, catalogued = cat, True
    size = len(members)
    chosen = members
    sampled = sample is not None and sample < size
    if sampled:
        rng = np.random.default_rng(int(seed))
        others = np.array([i for i in range(size) if i != ir])
        idx = rng.choice(others, size=int(sample) - 1, replace=False)
        chosen = tuple(members[i] for i in np.sort(np.append(idx, ir)))
    if catalogued:
        chosen = tuple(rep if s_.letters == rep.letters else s_ for s_ in chosen)
    return Family(option=option, reading=reading, inner_axis=axis, schemes=tuple(chosen),
                  size=size, sampled=sampled, seed=int(seed), representative=rep,
                  catalogued=catalogued, adopted=adopted,
                  rule=RULE if option != 1 else "the recovered sequence (the only member)",
                  constraints=text, symmetry=_SYMMETRY, seconds=seconds,
                  from_cache=from_cache)


def family_sizes(option: int) -> dict:
    """The number of members of every family of an option, ``{(reading, inner axis): n}``
    (the order of :func:`families`), without building the members' schemes."""
    return {(r, ax): 1 if option == 1 else len(_members(option, r)[0])
            for r in readings_of(option) for ax in INNER_AXES_OF[option]}


def families(option: int, sample: int | None = None, seed: int = 0) -> tuple[Family, ...]:
    """Every family of an option: each reading (in order), each axis assignment (y first)."""
    return tuple(family(option, r, ax, sample, seed) for r in readings_of(option)
                 for ax in INNER_AXES_OF[option])
