"""The stored studies of the scheme-design chapter: a stored census gives back the live
evidence rows, and each spot check recomputes its sample live and reports a disagreement
when a stored value is perturbed."""
import copy

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.report import design as RD
from rinslib.report import families as RF
from rinslib.store import decode, encode
from rinslib.studies import census as C
from rinslib.studies import design as SD

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def small_census():
    """A census of 3 members per family (seeded), base and imu readings, stored and read back."""
    rec = decode(encode(C.census_record(("base", "imu"), sample=3, seed=2)))
    return C.StoredCensus(rec)


def test_stored_census_gives_the_live_rows(small_census):
    live_axis = C.axis_evidence(("base", "imu"), sample=3, seed=2)
    live_period = C.period_evidence(("base", "imu"), sample=3, seed=2)
    assert C.axis_evidence(("base", "imu"), census=small_census) == live_axis
    assert C.period_evidence(("base", "imu"), census=small_census) == live_period
    assert RF.axis_evidence_table(C.axis_evidence(("base", "imu"), census=small_census)).equals(
        RF.axis_evidence_table(live_axis))


def test_stored_census_rows_are_the_family_census(small_census):
    assert RF.family_table(small_census.families).equals(RF.family_table())
    # the Option 2 family has 212 members whatever the sample (Table 6.9)
    assert {(f["option"], f["size"]) for f in small_census.families} >= {(2, 212)}


def test_census_spot_check_agrees_and_catches_a_perturbed_maximum(small_census):
    everything = 10 ** 6     # every stored member and period is recomputed
    check = C.census_spot_check(small_census, count=everything)
    assert check["agree"] and check["largest"] <= check["tolerance"]
    assert check["maxima"] == 2 * 2 * len(small_census.letters)
    bad = copy.deepcopy(small_census.record)
    i = int(np.flatnonzero(bad["realisable"]["base/y"])[0])
    bad["maxima"]["base/y"][i, 0, 1] *= 1 + 1e-6          # one drift maximum on y
    out = C.census_spot_check(C.StoredCensus(bad), count=everything)
    assert not out["agree"] and out["largest"] == pytest.approx(1e-6, rel=1e-3)
    assert "DISAGREE" in RF.census_check_line(out) and "agree" in RF.census_check_line(check)


def test_census_spot_check_catches_a_perturbed_period(small_census):
    bad = copy.deepcopy(small_census.record)
    bad["periods"]["base"][0] = 7      # no cyclic compensation period of 32 or 64 moves is 7
    out = C.census_spot_check(C.StoredCensus(bad), count=10 ** 6)
    assert not out["agree"] and out["mismatched"] == 1


def test_census_spot_check_draws_a_seeded_sample(small_census):
    a = C.census_spot_check(small_census, count=4, seed=3)
    assert a == C.census_spot_check(small_census, count=4, seed=3)
    assert a["maxima"] == 4 and a["periods"] == 4 and a["agree"]


def test_interpretation_spot_check_rechecks_the_verdicts():
    """The catalogue's Option 5 (reading A, adopted) meets reading A, is not a permutation of
    Option 4's blocks, has 12 odd-symmetric relations and not the four of Fig. 5 (the
    chapter's statements): a stored sample with those verdicts agrees, a flipped one not."""
    readings = ["A: aligned 16-blocks cancel everything",
                "B: 16-blocks cancel everything at some cut of the cycle",
                "C: aligned 16-blocks balance the dwell orientations, the 64-cycle cancels "
                "the rest", "B and C together"]          # the rows of Table 6.6
    name = readings[0]
    record = {"counts": {name: {"admissible": 4096}},
              "sample": {name: {"sequences": [get_scheme("option5").letters],
                                "verdicts": np.array([[True, True, True, False]])}}}
    record["sample"].update({k: {"sequences": [], "verdicts": np.zeros((0, 4), bool)}
                             for k in readings[1:]})
    check = SD.interpretation_spot_check(record)
    assert (check["sequences"], check["mismatched"], check["agree"]) == (1, 0, True)
    bad = copy.deepcopy(record)
    bad["sample"][name]["verdicts"][0, 3] = True
    out = SD.interpretation_spot_check(bad)
    assert not out["agree"] and out["mismatched"] == 1
    assert "DISAGREE" in RD.interpretation_check_line(SD.interpretation_spot_check(bad))


def test_indicator_spot_check_agrees_and_catches_a_perturbed_value():
    schemes, cand = [get_scheme("option1")], {"x": [get_scheme("option2").letters]}
    ind = decode(encode(SD.candidate_indicators(schemes, cand)))
    check = SD.indicator_spot_check(schemes, cand, ind, count=2)
    assert check["agree"] and sorted(check["rows"]) == [("catalogue", 0), ("x", 0)]
    bad = copy.deepcopy(ind)
    bad["x"][0, 1] *= 1 - 1e-6                               # the longitude error of one row
    out = SD.indicator_spot_check(schemes, cand, bad, count=2)
    assert not out["agree"] and out["largest"] == pytest.approx(1e-6, rel=1e-3)
    assert "DISAGREE" in RD.indicator_check_line(out)
