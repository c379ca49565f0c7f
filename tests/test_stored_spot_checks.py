"""The stored studies of the emulated-experiment and navigation-design chapters: their records
give back the live results bit for bit, and each spot check recomputes its sample live and
reports a disagreement when a stored value is perturbed."""
import copy

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.experiment import rankings
from rinslib.sensors import lab_turntable
from rinslib.store import decode, encode
from rinslib.studies import experiment as XS
from rinslib.studies import navigation_design as ND

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def short_rankings():
    """Four emulated experiments of 2 h at the laboratory's 60 s dwell, as the chapter's
    record stores them (the spot check reads the duration from the rankings' settings)."""
    r = rankings("lab", 4, 0, hours=2.0, turntable=lab_turntable())
    record = {"experiments": 4, "seed": 0, "errors": "lab",
              "dwells": {repr(60.0): {"schemes": {v: list(n) for v, n in r.schemes.items()},
                                      "maxima": dict(r.maxima), "settings": dict(r.settings)}}}
    return r, decode(encode(record))


def test_stored_rankings_rank_as_the_live_ones(short_rankings):
    live, record = short_rankings
    back = XS.rankings_from_record(record)[60.0]
    for v in live.lowest:
        assert np.array_equal(back.maxima[v], live.maxima[v])
        assert np.array_equal(back.lowest[v], live.lowest[v])
        assert np.array_equal(back.joint[v], live.joint[v])
        assert np.array_equal(back.all7[v], live.all7[v])
    assert back.claim == live.claim and back.settings == live.settings


def test_rankings_spot_check_agrees_and_catches_a_perturbed_run(short_rankings):
    _, record = short_rankings
    ranked = XS.rankings_from_record(record)
    check = XS.rankings_spot_check(ranked, runs=2)
    assert check["agree"] and len(check["runs"]) == 4 and check["largest"] <= 1e-9
    d, v, e, j = check["runs"][0]
    bad = copy.deepcopy(record)
    bad["dwells"][repr(d)]["maxima"][v][e, j, 3] *= 1 + 1e-6   # one indicator of one run
    out = XS.rankings_spot_check(XS.rankings_from_record(bad), runs=2)
    assert not out["agree"] and out["largest"] == pytest.approx(1e-6, rel=1e-3)


def test_spaces_spot_check_agrees_and_catches_a_perturbed_objective():
    spaces = decode(encode(ND.run_spaces(ND.SPACES[:1])))
    check = ND.spaces_spot_check(spaces, count=1)
    assert check["agree"] and check["spaces"] == [ND.SPACES[0][0]]
    bad = copy.deepcopy(spaces)
    bad[0]["objectives_rad"]["mean_residual_rss_starts"] *= 1 + 1e-7
    assert not ND.spaces_spot_check(bad, count=1)["agree"]


def test_space_rows_are_the_search_result():
    """The stored rows name the rank-1 sequence of the search and its least objectives."""
    from rinslib.design.navsearch import nav_search

    label, cons = ND.SPACES[0]
    row = ND.run_spaces(ND.SPACES[:1])[0]
    r = nav_search(cons, "mean_residual_rss_starts", rerank=0, dt=60.0)
    assert row["best"]["sequence"] == r.sequences[0]
    assert row["floor"]["found"] == r.found
    assert row["floor"]["rss_starts"] == r.values["mean_residual_rss_starts"].min()


def test_indicators_spot_check_agrees_and_catches_a_perturbed_value():
    raw = ND.indicators([get_scheme("option1")], "dwell", 60.0, presets=("default", "lab"))
    stored = decode(encode({p: raw[p] for p in ("default", "lab")}))
    stored.update(schemes=raw["schemes"], setting=raw["setting"])
    check = ND.indicators_spot_check([stored], count=1)
    assert check["agree"] and check["checked"] == [("dwell", "option1")]
    stored["lab"]["option1"]["b_start1"][6] *= 1 - 1e-6
    assert not ND.indicators_spot_check([stored], count=1)["agree"]


def test_sweep_record_and_spot_check_round_trip_and_catch_a_perturbed_point():
    s = [get_scheme("option1")]
    cycles = [1300.0, 4480.0]
    live = ND.timing_sweep(s, cycles)
    ok = ND.sweep_spot_check(live, s, count=2)
    assert ok["agree"] and len(ok["checked"]) == 2
    bad = copy.deepcopy(live)
    bad["option1"]["b_lat"][1] *= 1 + 1e-6
    out = ND.sweep_spot_check(bad, s, count=2)
    assert not out["agree"] and out["largest"] == pytest.approx(1e-6, rel=1e-3)
