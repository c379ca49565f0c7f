"""The claim objects and their verdict logic: ties, own frames, construction, counts, the
null, the paper's setting; each rule checked against an independent computation."""
import itertools
import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.claims import CLAIMS, VOCABULARY, Verdict, claim, own_frame, quote, verdict_ok, wilson
from rinslib.claims.simulation import COMPARISONS, sign_bounds, start_probability
from rinslib.claims.verdicts import count_equal, count_smaller, null_test, tied_everywhere
from rinslib.studies.members import MemberCensus

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def census():
    return MemberCensus(sample=16, seed=0)


# -- the claim objects -------------------------------------------------------------------------
def test_every_claim_object_is_complete_and_quotes_only_the_data_file():
    facts = json.loads((ROOT / "data" / "paper_facts.json").read_text(encoding="utf-8"))
    ids = [c.id for c in CLAIMS]
    assert len(ids) == len(set(ids)) and {c.number for c in CLAIMS} == set(range(1, 8))
    for c in CLAIMS:
        assert c.statement and c.scope and c.rule and c.short and callable(c.test), c.id
        assert (ROOT / f"{c.chapter}.ipynb").is_file()
        if c.status == "stated":
            assert c.quotes and all(facts["quotes"][k]["text"] in c.paper for k in c.quotes)
            assert c.section != "—"
        else:  # an extension: the book's words, kept out of the paper's verdict
            assert not c.in_paper_verdict and c.paper == c.statement
    assert claim("4h").status == "extension" and claim("4i").status == "extension"
    assert "7c" not in ids  # the null hypothesis is the yardstick, not a claim
    with pytest.raises(KeyError):
        quote("no-such-quote")


def test_the_vocabulary_refuses_other_words():
    for words in ("agrees", "partly", "holds in 12 % of the envelope",
                  "reproduced by 3 of 4 reconstructions",
                  "untestable for the paper's own sequence"):
        assert not verdict_ok(words)
        with pytest.raises(ValueError):
            Verdict(words, "over", "evidence")
    assert verdict_ok("reproduced by 1,024 of 12,288 admissible reconstructions")
    assert verdict_ok("holds at the paper's setting in case b only")
    assert verdict_ok("holds in 5.0 % of the emulated experiments, as often as under the null "
                      "hypothesis")
    assert len({k for k, _ in VOCABULARY.values()}) == 7
    with pytest.raises(ValueError, match="interval"):
        Verdict("reproduced by every admissible reconstruction", "o", "e", 3, 3, "seeded sample")


# -- ties, counts, frames ------------------------------------------------------------------------
def _brute_smaller(lo, hi, cols, rtol=1e-9):
    """Count combinations one by one: (reproduced, tied, contradicted)."""
    counts = [0, 0, 0]
    for combo in itertools.product(*[range(len(a)) for a in lo + hi]):
        lo_rows = [a[i] for a, i in zip(lo, combo[:len(lo)])]
        hi_rows = [a[i] for a, i in zip(hi, combo[len(lo):])]
        signs = []
        for a in lo_rows:
            for b in hi_rows:
                for k in cols:
                    tie = abs(a[k] - b[k]) <= rtol * max(abs(a[k]), abs(b[k]))
                    signs.append(0 if tie else (-1 if a[k] < b[k] else 1))
        if any(s > 0 for s in signs):
            counts[2] += 1
        elif all(s < 0 for s in signs):
            counts[0] += 1
        else:
            counts[1] += 1
    return counts


def test_count_smaller_is_the_brute_force_count_and_ties_are_never_failures():
    rng = np.random.default_rng(3)
    a = rng.integers(0, 4, (6, 3)).astype(float)
    b = rng.integers(0, 4, (5, 3)).astype(float)
    c = rng.integers(0, 4, (4, 3)).astype(float)
    a[:, 2] = b[:, 2][0]  # column 2 tied everywhere: left out
    b[:, 2] = c[:, 2] = a[0, 2]
    for lo, hi in (([a], [b, c]), ([a, b], [c])):
        got = count_smaller(lo, hi, (0, 1, 2))
        assert got["tied_columns"] == [2] and got["compared"] == [0, 1]
        want = _brute_smaller(lo, hi, (0, 1))
        assert [got["reproduced"], got["tied"], got["contradicted"]] == want
        assert got["total"] == sum(want)
    # every column tied in every member: a tie, not a failed "smaller"
    same = np.full((3, 2), math.pi)
    got = count_smaller([same], [same * (1 + 1e-12)], (0, 1))
    assert got["compared"] == [] and got["contradicted"] == 0 and got["reproduced"] == 0
    eq = count_equal(same, same * (1 + 1e-12), (0, 1))
    assert eq["equal"] == eq["total"] == 9 and eq["tied_columns"] == [0, 1]
    assert list(tied_everywhere(a, b, c)) == [False, False, True]


def test_own_frame_is_the_x_assigned_scheme_relabelled(census):
    """With the inner axis along x the residual maxima are those along y with x and y
    swapped: the census (computed along y) is the own frame of both assignments."""
    from rinslib.modulation import combine_components, metric_summary
    from rinslib.closed_forms import ERRORS, unit_error_vector
    from rinslib.modulation import residual_components

    o2 = get_scheme("option2")
    assert o2.inner_axis == "x"
    R = residual_components(o2)
    base = np.array([metric_summary(combine_components(R, unit_error_vector(e)))["max"]
                     for e in ERRORS])                                # (3 errors, 3 axes)
    mem = census.members(2)
    k = next(i for i, (_, s) in enumerate(mem) if s.letters == o2.letters)
    got = census.residuals(2)["max"][k]
    assert np.allclose(own_frame(base, "x"), got, rtol=1e-12, atol=1e-12)
    assert not np.allclose(base, got)  # the base frames differ: x and y are other axes
    with pytest.raises(ValueError):
        own_frame(base, "z")


def test_census_residuals_are_the_closed_form_residuals(census):
    """The move-table census against :func:`rinslib.modulation.residual_components`."""
    from rinslib.modulation import combine_components, metric_summary
    from rinslib.closed_forms import ERRORS, unit_error_vector
    from rinslib.modulation import residual_components

    for option in (2, 4, 5):
        res = census.residuals(option, "all")
        mem = census.members(option, "all")
        for k in np.linspace(0, len(mem) - 1, 4).astype(int):
            R = residual_components(mem[k][1])
            for e, err in enumerate(ERRORS):
                m = metric_summary(combine_components(R, unit_error_vector(err)))
                assert np.allclose(res["max"][k, e], m["max"], rtol=1e-12, atol=1e-12)
                assert np.allclose(res["mean"][k, e], m["mean"], rtol=1e-12, atol=1e-12)


def test_the_scale_factor_residual_is_the_cumulative_angle(census):
    """Letters read as base rotations: a unit scale-factor error leaves the cumulative angle
    as residual, so every admissible member within 180 deg has the maximum pi on y and z
    (the tie of claims 4b and 4e) and 0 on x."""
    for option in (2, 4, 5):
        sf = census.residuals(option, "all")["max"][:, 1]
        assert np.allclose(sf[:, 1:], math.pi, rtol=1e-12)
        assert np.all(sf[:, 0] < 1e-12)
        assert census.largest_angle_deg(option, "all") == 180.0


def test_wilson_interval():
    lo, hi = wilson(0, 128)
    assert lo == 0.0 and hi == pytest.approx(1.96 ** 2 / (128 + 1.96 ** 2), rel=1e-3)
    for k, n in ((3, 40), (20, 40), (40, 40)):
        lo, hi = wilson(k, n)
        p = k / n
        for bound in (lo, hi):  # the score equation at the bounds
            if 0 < bound < 1:
                assert (p - bound) ** 2 == pytest.approx(1.959963984540054 ** 2 * bound *
                                                         (1 - bound) / n, rel=1e-9)
        assert lo <= p <= hi


def test_null_test_pools_the_slots_and_decides_by_the_z_test():
    same = null_test(50, 1000, 0.05, 1000)
    assert same["relation"] == "as often as" and same["likelihood_ratio"] == pytest.approx(1.0)
    more = null_test(120, 1000, 0.05, 1000)
    assert more["relation"] == "more often than" and more["p_value"] < 1e-6
    less = null_test(0, 1000, 0.05, 1000)
    assert less["relation"] == "less often than"
    assert null_test(0, 20, 0.05, 20)["relation"] == "as often as"  # 20 say little
    lo, hi = same["p0_interval"]
    assert lo < 0.05 < hi and hi - lo < same["p_interval"][1] - same["p_interval"][0]


# -- claims 1-3: construction ---------------------------------------------------------------
def test_readings_b_and_c_exclude_the_literal_reading_by_construction():
    """The only closed 16-position E-H blocks within 180 deg that cancel every term are
    blocks (or mirrors, relabellings) of the 32-position candidate that readings B and C
    exclude: so no member of B or C can cancel in aligned blocks (claim 2b)."""
    from rinslib.design.constraints import Constraints, forbidden_blocks
    from rinslib.design.families import family_constraints
    from rinslib.design.movetable import gimbal_codes, move_table
    from rinslib.design.reconstruct import EXCLUDED_32
    from rinslib.design.search import search

    r = search(Constraints(16, "90"), raise_empty=False)
    table = move_table("90", "base")
    fb = forbidden_blocks(EXCLUDED_32, 16, table)
    g = gimbal_codes(table, np.asarray(r.codes, np.int64))
    assert r.found > 0 and all(bytes(row.astype(np.uint8)) in fb for row in g)
    for reading in ("B", "C"):
        assert family_constraints(5, reading).exclude_blocks_of == EXCLUDED_32


def test_no_member_has_the_four_figure5_relations(census):
    """Checked with :func:`rinslib.properties.odd_symmetries` (independent of the vectorised
    constraint check); the catalogue's Option 5 has its 12 relations along the axes."""
    from rinslib.design.reconstruct import FIG5_RELATIONS
    from rinslib.properties import odd_symmetries

    assert not census.relations(5, FIG5_RELATIONS, "all").any()
    mem = census.members(5, "all")
    for k in np.linspace(0, len(mem) - 1, 12).astype(int):
        rel = {(r.axis_in, r.axis_out, r.center) for r in odd_symmetries(mem[k][1])}
        assert not set(FIG5_RELATIONS) <= rel
    o5 = odd_symmetries(get_scheme("option5"))
    assert len(o5) == 12 and all(r.axis_in == r.axis_out for r in o5)


@pytest.mark.slow
def test_by_construction_agrees_with_the_members(census):
    """What the verdicts call 'holds by construction' holds for every member (properties)."""
    from rinslib.properties import compensation_period, odd_symmetry_count

    ev = SimpleNamespace(census=census, facts=json.loads(
        (ROOT / "data" / "paper_facts.json").read_text(encoding="utf-8")))
    for cid, option, ok in (("1d", 5, lambda s: max(map(math.degrees, s.max_cumulative().values()))
                             <= 180 + 1e-9),
                            ("2b", 5, lambda s: compensation_period(s) == 16),
                            ("3a", 5, lambda s: odd_symmetry_count(s) == 12),
                            ("3c", 4, lambda s: odd_symmetry_count(s) == 4)):
        v = claim(cid).test(ev)
        assert v.words == "holds by construction", cid
        mem = census.members(option)
        assert all(ok(s) for _, s in mem[::max(1, len(mem) // 25)]), cid


# -- claim 6: the paper's setting --------------------------------------------------------------
class _Setting:
    """A stub of the paper's setting: K starts, given values per case."""

    options = ("option5", "option1")

    def __init__(self, vals, best_lower):
        self.vals, self.bl = vals, best_lower

    def values(self, option, preset="default", case="b"):
        return self.vals[option][case]

    def best_lower(self, option, preset="default"):
        return self.bl[option]


def test_start_probability_is_the_pair_count():
    rng = np.random.default_rng(1)
    v5, v1 = rng.uniform(1, 2, (8, 7)), rng.uniform(1, 2, (5, 7))
    ps = _Setting({"option5": {"b": v5}, "option1": {"b": v1}}, {})
    spec = COMPARISONS["6b"]
    pairs = [all(v5[i, q] < 0.4 * v1[j, q] for q in spec["indicators"])
             for i in range(8) for j in range(5)]
    assert start_probability(ps, spec, "b") == pytest.approx(np.mean(pairs))
    spec = dict(COMPARISONS["6b"], factor=1.0)
    pairs = [all(v5[i, q] < v1[j, q] for q in spec["indicators"]) for i in range(8)
             for j in range(5)]
    assert start_probability(ps, spec, "b") == pytest.approx(np.mean(pairs))


def test_sign_bounds_decide_only_outside_the_bounds():
    spec = dict(COMPARISONS["6b"], factor=1.0)
    one = np.ones((1, 7))

    def ps(w5, b5, w1, b1):
        return _Setting({"option5": {"a-worst": w5 * one}, "option1": {"a-worst": w1 * one}},
                        {"option5": b5 * one, "option1": b1 * one})

    assert sign_bounds(ps(2.0, 1.0, 4.0, 3.0), spec) == "holds for every sign pattern"
    assert sign_bounds(ps(6.0, 5.0, 4.0, 3.0), spec) == "fails for every sign pattern"
    assert sign_bounds(ps(4.0, 1.0, 5.0, 2.0), spec) == "not decided by the sign bounds"
    assert sign_bounds(ps(3.0, 1.0, 4.0, 3.0), spec) == "not decided by the sign bounds"  # tie


@pytest.mark.slow
def test_the_paper_setting_is_the_linear_model_at_stop_1():
    """Case b at the paper's setting against the exact linear model run directly."""
    from rinslib.errormodel import ErrorModel
    from rinslib.studies import sweep
    from rinslib.studies.envelope import PAPER_DT, paper_setting
    from rinslib.turntable import Turntable

    ps = paper_setting()
    from rinslib.sensors import SensorErrors

    for option in ("option1", "option5"):
        got = sweep(get_scheme(option), [Turntable().with_dwell(60.0)],
                    SensorErrors.from_preset("default"), 24.0, model=ErrorModel(), dt=PAPER_DT)
        assert np.allclose(ps.at_start(option, "default", "b"), got["b_max_rms"][0], rtol=1e-6)
        assert np.allclose(ps.at_start(option, "default", "a"), got["a_max_rms"][0], rtol=1e-6)


# -- units of the stored envelope files ------------------------------------------------------------
def test_the_stored_envelope_files_hold_arcseconds_under_arcsec_keys():
    """Every indicator of the stored files is at least the white-noise floor of the exact
    linear model in its display unit (m, m/s, arcsec): radians under an ``_arcsec`` key
    would be 2e5 times below it. The best sign points of the spot checks (chosen by
    latitude) sit on it in latitude."""
    from rinslib.envelope.results import SHARES_FILE, SPOT_FILE, UNITS, load_results
    from rinslib.errormodel import ErrorModel, noise_indicator_var, noise_levels
    from rinslib.sensors import SensorErrors
    from rinslib.units import INDICATOR_NAMES, indicator_factors

    t = np.arange(0.0, 24 * 3600.0 + 10.0, 10.0)
    floor = np.sqrt(noise_indicator_var(ErrorModel(), t, *noise_levels(
        SensorErrors.from_preset("default"))).max(axis=0))
    floor = dict(zip(INDICATOR_NAMES, floor * indicator_factors()))
    assert UNITS["roll_arcsec"] == "arcsec" and UNITS["lat_m"] == "m"
    spot = load_results(SPOT_FILE)
    assert spot["units"] == UNITS
    for p in spot["points"]:
        for k, v in p["linear"].items():
            assert v >= floor[k] * (1 - 1e-3), (p["option"], p["which"], k, v, floor[k])
        if p["which"] == "best":  # chosen by latitude: the noise floor
            assert p["linear"]["lat_m"] <= 1.05 * floor["lat_m"]
        assert set(p["rel_path"]) == {"lat", "lon", "ve", "vn", "roll", "pitch", "yaw"}
    shares = load_results(SHARES_FILE)
    assert shares["units"] == UNITS
    for per in shares["summary"].values():
        for by_t in per.values():
            for by_c in by_t.values():
                for mm in by_c.values():
                    for k, v in mm["min"].items():
                        assert v >= floor[k] * (1 - 1e-3), (k, v, floor[k])
