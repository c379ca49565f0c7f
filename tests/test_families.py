"""Reconstruction families: every member meets the stated properties, sizes agree with
independent counts, sampling is seeded, the representative follows the stated rule.

The independent counts enumerate the sequences here with exact sums of the per-move terms
of :func:`rinslib.quadrature.move_integrals` (meet in the middle on rounded term vectors,
not the design search's hash) and count the odd symmetries with this file's own code of the
documented definition; the property checks use :mod:`rinslib.properties`.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import representative

import rinslib
from rinslib import properties as P
from rinslib.design import (Constraints, check_constraints, metrics_array, move_table,
                            objective_value, search, sequences_to_codes)
from rinslib.design import families as F
from rinslib.quadrature import move_integrals
from rinslib.schemes import LETTERS, GimbalPath, reading_sign
from rinslib.statements import AXIS_DECISIONS, meets_patterns

Q = math.pi / 2
ALL = [(o, r, ax) for o in range(1, 6) for r in F.readings_of(o) for ax in F.INNER_AXES_OF[o]]


def _id(p):
    return f"option{p[0]}-{p[1]}-{p[2]}"


# -- independent machinery -------------------------------------------------------------------
def _listed_increments(seqs) -> np.ndarray:
    """(n, N, 2) listed quarter turns (z, y) of letter strings."""
    rows = []
    for s in seqs:
        r = []
        for c in s.split():
            ax, deg = LETTERS[c]
            r.append((round(deg / 90), 0) if ax == "z" else (0, round(deg / 90)))
        rows.append(r)
    return np.array(rows, np.int64)


def _odd_count(seqs) -> np.ndarray:
    """The documented point odd symmetry (properties.odd_symmetries), re-implemented:
    d_out(c + j) = d_in(c + 1 - j), j = 1..h, h = N // 8, both windows moving."""
    d = _listed_increments(seqs)
    n, N, _ = d.shape
    h = max(1, N // 8)
    cnt = np.zeros(n, np.int64)
    for ia in range(2):
        for ib in range(2):
            for c in range(h, N - h + 1):
                before = d[:, c - h:c, ia]
                after = d[:, c:c + h, ib]
                moving = np.any(before != 0, axis=1) & np.any(after != 0, axis=1)
                cnt += moving & np.all(after == before[:, ::-1], axis=1)
    return cnt


_TERMS: dict = {}


def _move(a: int, b: int, letter: str):
    """Exact term vector (stop DCM, J, K) and next gimbal state of one base-read letter."""
    key = (a % 4, b % 4, letter)
    if key not in _TERMS:
        ax, deg = LETTERS[letter]
        s = reading_sign("base", ax, a * Q, b * Q)
        if s is None:
            _TERMS[key] = None
        else:
            g = s * round(deg / 90)
            gax = 0 if ax == "z" else 1
            a1, b1 = (a + g, b) if gax == 0 else (a, b + g)
            path = GimbalPath(axis=np.array([gax]), delta=np.array([g * Q]),
                              alpha=np.array([a * Q, a1 * Q]), beta=np.array([b * Q, b1 * Q]))
            J, K = move_integrals(path)
            v = np.concatenate([path.stop_dcm()[0].ravel(), J[0].ravel(), K[0].ravel()])
            _TERMS[key] = (v, a1 % 4, b1 % 4)
    return _TERMS[key]


def _paths(start, macros, steps):
    """All bounded paths of ``steps`` macro moves from ``start`` = (a, b, cz, cy)."""
    out = []

    def rec(state, letters, v, k):
        if k == steps:
            out.append((letters, state, v))
            return
        for mac in macros:
            a, b, cz, cy = state
            w = v.copy()
            ok = True
            for c in mac:
                t = _move(a, b, c)
                if t is None:
                    ok = False
                    break
                w += t[0]
                a, b = t[1], t[2]
                ax, deg = LETTERS[c]
                if ax == "z":
                    cz += round(deg / 90)
                else:
                    cy += round(deg / 90)
                if abs(cz) > 2 or abs(cy) > 2:
                    ok = False
                    break
            if ok:
                rec((a, b, cz, cy), letters + list(mac), w, k + 1)

    rec(start, [], np.zeros(45), 0)
    return out


def _key(v):
    return tuple(np.round(v * 1e6).astype(np.int64))


def _cancelling_cycles(macros, n_macro):
    """Closed sequences of n_macro macros within 180 deg whose terms all cancel (exact
    floats to 1e-6), by meet in the middle from the start and from every middle state."""
    first = _paths((0, 0, 0, 0), macros, n_macro // 2)
    by_state: dict = {}
    for letters, st, v in first:
        by_state.setdefault(st, []).append((letters, v))
    out = []
    for st, halves in by_state.items():
        seconds: dict = {}
        for letters, end, v in _paths(st, macros, n_macro - n_macro // 2):
            if end == (0, 0, 0, 0):
                seconds.setdefault(_key(-v), []).append(letters)
        for letters, v in halves:
            for rest in seconds.get(_key(v), ()):
                out.append(" ".join(letters + rest))
    return out


@pytest.fixture(scope="module")
def half_turn_cycles():
    return _cancelling_cycles([(c,) for c in "ABCD"], 16)


@pytest.fixture(scope="module")
def split_cycles():
    return _cancelling_cycles([(c, c) for c in "EFGH"], 16)


# -- every member meets every stated property --------------------------------------------------
def _stated(option, reading) -> list[Constraints]:
    """The paper's statements per family, written here from the module docstring."""
    if option == 2:
        return [Constraints(16, "180", max_angle_deg=180, closed=True, cycle_cancels=True,
                            odd_min=8, odd_max=8)]
    if option == 3:
        return [Constraints(16, "180", max_run=2, exclude_blocks_of=F.OPTION3_EXCLUDED,
                            block=16)]
    if option == 4:
        return [Constraints(32, "90", odd_min=4, odd_max=4)]
    if option == 5:
        c = [Constraints(64, "90", odd_min=12, odd_max=12)]
        if reading == "A":
            c.append(Constraints(64, "90", block=16))
        elif reading == "B":
            c.append(Constraints(64, "90", block=16, block_offset="any",
                                 exclude_blocks_of=F.OPTION5_EXCLUDED))
        else:
            c.append(Constraints(64, "90", block=16, block_cancels="dwell",
                                 exclude_blocks_of=F.OPTION5_EXCLUDED))
        return c
    return []


@pytest.mark.parametrize("params", ALL, ids=_id)
def test_every_member_meets_the_stated_properties(params):
    option, reading, axis = params
    fam = F.family(option, reading, axis)
    assert fam.size == len(fam.schemes) >= 1 and not fam.sampled
    seqs = fam.sequences
    assert len(set(seqs)) == len(seqs)
    for s in fam.schemes:
        assert s.inner_axis == axis and s.option == option
        assert s.status == ("recovered" if option == 1 else "reconstructed")
    for cons in _stated(option, reading):
        assert check_constraints(seqs, cons).all(), cons.describe()
    if option in (2, 4, 5):
        want = {2: 8, 4: 4, 5: 12}[option]
        assert (_odd_count(seqs) == want).all()
    if option == 4:     # the split construction: moves in equal pairs
        for s in seqs:
            t = s.split()
            assert all(t[2 * k] == t[2 * k + 1] for k in range(16))
    rng = np.random.default_rng(11)
    pick = rng.choice(len(fam.schemes), size=min(6, len(fam.schemes)), replace=False)
    for i in pick:     # rinslib.properties on a seeded sample of each family
        s = fam.schemes[i]
        mc = s.max_cumulative()
        assert s.closed()
        if option == 1:
            assert P.compensation_period(s) == 16
            continue
        assert max(mc.values()) <= math.pi + 1e-9
        assert P.compensation_period(s) is not None          # cancels over the cycle
        if option == 2:
            assert P.odd_symmetry_count(s) == 8
        if option == 4:
            assert P.odd_symmetry_count(s) == 4
            if reading == "twice":
                assert P.cyclic_compensation_period(s)[0] == 32
        if option == 5:
            assert P.odd_symmetry_count(s) == 12
            if reading == "A":
                assert 16 % P.compensation_period(s) == 0
            elif reading == "B":
                assert 16 % P.cyclic_compensation_period(s)[0] == 0
            else:
                assert 16 % P.dwell_balance_period(s) == 0


def test_axis_assignment_keeps_the_letters():
    for option in (2, 3, 4, 5):
        for r in F.readings_of(option):
            y, x = F.family(option, r, "y"), F.family(option, r, "x")
            assert y.sequences == x.sequences and x.size == y.size
            assert {s.inner_axis for s in x.schemes} == {"x"}
    s = F.family(2, inner_axis="x").schemes[0]
    assert not np.allclose(s.gimbal_path().stop_dcm(),
                           s.with_inner_axis("y").gimbal_path().stop_dcm())


# -- sizes against independent counts ---------------------------------------------------------
def test_option2_size_matches_an_independent_count(half_turn_cycles):
    cyc = sorted(half_turn_cycles)
    admitted = [s for s, k in zip(cyc, _odd_count(cyc)) if k == 8]
    assert set(admitted) == set(F.family(2).sequences)
    assert F.family(2).size == len(admitted) > 0


def _gimbal_signature(s: rinslib.Scheme):
    p = s.gimbal_path()
    return tuple(zip(p.axis.tolist(), np.round(p.delta / Q).astype(int).tolist()))


def _excluded_signatures(seqs):
    out = set()
    swap = str.maketrans("EFGHABCD", "GHEFCDAB")
    for seq in seqs:
        for text in (seq, seq.translate(swap)):
            try:
                sig = _gimbal_signature(rinslib.Scheme.from_sequence(text))
            except ValueError:
                continue
            for fz in (1, -1):
                for fy in (1, -1):
                    f = [(a, d * (fz if a == 0 else fy)) for a, d in sig]
                    out.add(tuple(f))
                    out.add(tuple((a, -d) for a, d in reversed(f)))
    return out


def test_option3_size_matches_an_independent_count(half_turn_cycles):
    bad = _excluded_signatures(F.OPTION3_EXCLUDED)
    keep = []
    for s in half_turn_cycles:
        axes = [LETTERS[c][0] for c in s.split()]
        runs = max(len(r) for r in "".join(axes).replace("zy", "z y").replace("yz", "y z")
                   .split())
        if runs <= 2 and _gimbal_signature(rinslib.Scheme.from_sequence(s)) not in bad:
            keep.append(s)
    assert set(keep) == set(F.family(3).sequences)


def _has_16_period(seq: str) -> bool:
    a = b = 0
    terms = []
    for c in seq.split():
        v, a, b = _move(a, b, c)
        terms.append(v)
    t = np.array(terms)
    tt = np.vstack([t, t])
    return any(np.abs(tt[c:c + 16].sum(0)).max() < 1e-6 and
               np.abs(tt[c + 16:c + 32].sum(0)).max() < 1e-6 for c in range(16))


def test_option4_sizes_match_an_independent_count(split_cycles):
    cyc = sorted(split_cycles)
    free = [s for s, k in zip(cyc, _odd_count(cyc)) if k == 4]
    assert set(free) == set(F.family(4, "free").sequences)
    twice = [s for s in free if not _has_16_period(s)]
    old4 = rinslib.Scheme.from_sequence(F.OPTION5_EXCLUDED[0])
    assert _has_16_period(F.OPTION5_EXCLUDED[0]) and P.cyclic_compensation_period(old4)[0] == 16
    assert set(twice) == set(F.family(4, "twice").sequences)
    assert 0 < len(twice) < len(free)
    # the project's earlier Option 4 (Option 2's candidate split) compensates every 16
    old = F.OPTION5_EXCLUDED[0]
    assert old in free and old not in twice


def test_option5_reading_a_is_chains_of_the_cancelling_16_cycles():
    blocks = search(Constraints(16, "90")).sequences      # closed cancelling 16-cycles
    chains = [" ".join(x) for x in
              np.array(np.meshgrid(*[blocks] * 4, indexing="ij")).reshape(4, -1).T]
    aligned = search(Constraints(64, "90", block=16)).found
    assert aligned == len(chains) == len(blocks) ** 4
    odd12 = [s for s, k in zip(chains, _odd_count(chains)) if k == 12]
    assert set(odd12) == set(F.family(5, "A").sequences)
    # "not merely a permutation" would leave nothing under reading A
    excl = Constraints(64, "90", block=16, exclude_blocks_of=F.OPTION5_EXCLUDED)
    assert not check_constraints(odd12, excl).any()


# -- sampling, representative, rule -----------------------------------------------------------
def test_seeded_sampling_is_reproducible():
    a = F.family(5, "C", sample=12, seed=3)
    b = F.family(5, "C", sample=12, seed=3)
    c = F.family(5, "C", sample=12, seed=4)
    whole = F.family(5, "C")
    assert a.sampled and a.size == whole.size and len(a.schemes) == 12
    assert [s.name for s in a.schemes] == [s.name for s in b.schemes]
    assert [s.name for s in a.schemes] != [s.name for s in c.schemes]
    assert whole.representative.letters in a.sequences
    assert set(a.sequences) <= set(whole.sequences)
    ranks = [int(s.name.rsplit("-", 1)[1]) for s in a.schemes]
    assert ranks == sorted(ranks)
    big = F.family(5, "B", sample=10_000)
    assert not big.sampled and len(big.schemes) == big.size


@pytest.mark.parametrize("params", representative(
    ALL, every=1, slow=lambda p: _id(p) in {"option4-free-x", "option4-twice-x",
                                     "option5-A-x", "option5-C-x"},
    one_arg=True),
    ids=_id)
def test_representative_follows_the_rule(params):
    option, reading, axis = params
    fam = F.family(option, reading, axis)
    assert fam.representative.letters in fam.sequences
    if option > 1:
        assert fam.rule == F.RULE and "paper" in fam.rule
        letters = "EFGH" if option in (4, 5) else "ABCD"
        table = move_table("90" if option in (4, 5) else "180", "base")
        seqs = fam.sequences
        codes = sequences_to_codes(seqs, table.letters)
        v = objective_value(metrics_array(codes, table), "paper")
        tr = str.maketrans(letters, "0123")
        order = sorted(range(len(v)), key=lambda i: (round(v[i, 0], 9), round(v[i, 1], 9),
                                                     seqs[i].replace(" ", "").translate(tr)))
        assert order == list(range(len(v)))           # members in the rule's order
        first = next((i for i, s in enumerate(fam.schemes)
                      if meets_patterns(s, option, "base", axis)), 0)
        assert fam.representative.letters == seqs[first]


def test_the_catalogue_holds_the_adopted_representatives():
    for option in range(1, 6):
        fam = F.family(option)
        assert fam.adopted
        cat = rinslib.get_scheme(f"option{option}")
        assert fam.catalogued and fam.representative is cat, option
        assert cat.inner_axis == fam.inner_axis == AXIS_DECISIONS[option][0]
        assert cat.letters in fam.sequences
    # the rule's pattern clause: the adopted representatives meet the Section 4 patterns
    for option in (2, 4, 5):
        assert meets_patterns(rinslib.get_scheme(f"option{option}"), option)


def test_reading_a_is_no_permutation_of_the_adopted_option4():
    seqs = F.family(5, "A").sequences
    cons = Constraints(64, "90", block=16, exclude_blocks_of=(rinslib.get_scheme("option4").letters,))
    assert check_constraints(seqs, cons).all()
    assert P.cyclic_compensation_period(rinslib.get_scheme("option4"))[0] == 32


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match="option"):
        F.family(6)
    with pytest.raises(ValueError, match="reading"):
        F.family(5, "D")
    with pytest.raises(ValueError, match="inner axis"):
        F.family(1, inner_axis="x")
    with pytest.raises(ValueError, match="sample"):
        F.family(5, sample=0)
    with pytest.raises(ValueError, match="seed"):
        F.family(5, sample=3, seed=-1)
    assert F.split_half_turns("A C") == "E E G G"
    with pytest.raises(ValueError):
        F.split_half_turns("A E")


def test_disk_cache_round_trip(tmp_path, monkeypatch):
    before = F.family(2).sequences
    monkeypatch.setenv("RINSLIB_CACHE", str(tmp_path))
    F.clear_family_cache()
    try:
        built = F.family(2)
        assert not built.from_cache and built.sequences == before
        assert list((tmp_path / "families").glob("option2-*.json"))
        F.clear_family_cache()
        read = F.family(2)
        assert read.from_cache and read.sequences == before
        assert read.representative.letters == built.representative.letters
        monkeypatch.setenv("RINSLIB_CACHE", "off")
        assert F.cache_dir() is None
    finally:
        monkeypatch.delenv("RINSLIB_CACHE")
        F.clear_family_cache()
