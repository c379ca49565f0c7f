"""The design search ranked by the navigation objectives (rinslib.design.navsearch), the
seeded sample of large spaces (rinslib.design.sampling) and the design CLI's navigation
options."""
import json

import numpy as np
import pytest

from rinslib.cli import main
from rinslib.design import Constraints, check_constraints, move_table, search
from rinslib.design.navsearch import indicators_24h, nav_search
from rinslib.design.sampling import sample_chains
from rinslib.envelope import sign_extremes
from rinslib.errormodel import noise_levels, parameter_vector, statistics, unit_responses
from rinslib.schemes import Scheme
from rinslib.sensors import SensorErrors
from rinslib.turntable import Turntable
from rinslib.units import ARCSEC
from rinslib.validation import ResourceLimitError
from rinslib.terms import N_TERMS


def test_sample_covers_a_small_space_and_stays_inside_it():
    cons = Constraints(32, "90", block=16)
    full = {c.tobytes() for c in search(cons, "mean").codes}
    s = sample_chains(cons, 3000, seed=3)
    assert s.chains == len(full) == 64
    assert {c.tobytes() for c in s.codes} == full        # 3000 uniform draws hit all 64


def test_sample_is_seeded_and_admissible():
    cons = Constraints(32, "180", block=16)
    a = sample_chains(cons, 300, seed=1)
    b = sample_chains(cons, 300, seed=1)
    c = sample_chains(cons, 300, seed=2)
    assert np.array_equal(a.codes, b.codes)
    assert not np.array_equal(a.codes, c.codes)
    assert a.chains > 10**7 and a.distinct <= 300
    assert check_constraints(a.codes, cons, move_table("180")).all()


def test_sample_draws_uniformly_over_the_chains():
    # n uniform draws with replacement from 64 chains give 64 (1 - (63/64)^n) distinct
    # ones on average (standard deviation about 2.5 for n = 40)
    cons = Constraints(32, "90", block=16)
    d = [sample_chains(cons, 40, seed=k).distinct for k in range(8)]
    assert abs(np.mean(d) - 64 * (1 - (63 / 64) ** 40)) < 3


@pytest.mark.slow
def test_nav_search_ranks_by_the_objective_and_reranks_by_the_24h_model():
    cons = Constraints(16, "180")
    r = nav_search(cons, "mean_residual_rss_starts", rerank=0)
    v = r.values["mean_residual_rss_starts"]
    assert r.found == search(cons, "mean").found and r.sampled is None
    assert np.all(np.diff(v) >= -1e-9 * ARCSEC)   # ties within 1e-9 arcsec go by the codes
    assert check_constraints(r.codes[:50], cons, move_table("180")).all()
    r24 = nav_search(cons, "nav_24h", rerank=3, dt=60.0)
    scores = [x["nav_24h"] for x in r24.reranked]
    assert scores == sorted(scores) and len(scores) == 3
    # the re-ranked three are the objective's best three
    assert sorted(x["rank_by_objective"] for x in r24.reranked) == [1, 2, 3]
    assert {c.tobytes() for c in r24.codes[:3]} == {c.tobytes() for c in r.codes[:3]}


def test_indicators_24h_are_the_envelope_and_case_b_statistics_at_start_1():
    s = Scheme.from_sequence("A C B D D B C A A C B D D B C A")
    tt = Turntable()
    err = SensorErrors.from_preset("default")
    ind = indicators_24h(s, tt, err, starts=[1, 5])
    resp = unit_responses(s, tt, 24.0, keep_states=False)
    p = parameter_vector(err)
    arw, vrw = noise_levels(err)
    assert np.allclose(ind["a_worst_start1"], sign_extremes(resp, p, arw, vrw)["worst"],
                       rtol=1e-9)
    st = statistics(resp, np.zeros(N_TERMS), arw, vrw, "b", sigma=np.abs(p))
    assert np.allclose(ind["b_start1"], st.rms.max(axis=0), rtol=1e-9)
    assert np.all(ind["a_worst"] >= ind["a_worst_start1"])
    assert np.all(ind["b"] >= ind["b_start1"])
    assert ind["nav_24h"] == pytest.approx(max(ind["a_worst"][:2]))


def test_nav_search_samples_when_the_space_is_refused():
    cons = Constraints(32, "180", block=16)
    with pytest.raises(ResourceLimitError):
        nav_search(cons, "mean_residual_worst", sample=None, max_candidates=10**5, rerank=0)
    r = nav_search(cons, "mean_residual_worst", sample=500, seed=4, rerank=0)
    assert r.sampled["draws"] == 500 and r.sampled["seed"] == 4
    out = r.to_json(2)
    assert out["found_is"] == "sampled" and out["sampled"]["chains"] == r.space


def test_nav_search_refuses_unknown_objectives():
    with pytest.raises(ValueError, match="objective"):
        nav_search(Constraints(16, "180"), "beauty")


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_cli_navigation_objective(capsys):
    out = _json(capsys, ["design", "--positions", "16", "--moves", "180", "--objective",
                         "mean-residual-worst", "--timing", "10,10,30", "--rerank", "1",
                         "--top", "2", "--json"])
    assert out["objective"] == "mean_residual_worst_starts"
    assert out["timing"] == {"rate_dps": 10.0, "accel_dps2": 10.0, "dwell_s": 30.0}
    assert {"found", "found_is", "searched", "space", "seconds", "constraints", "counts",
            "best"} <= set(out)
    b = out["best"][0]
    assert {"sequence", "metrics", "objectives"} <= set(b)
    assert "nav_24h_m" in b["objectives"] and "nav_24h_m" not in out["best"][1]["objectives"]
    tt = Turntable.from_degrees(10, 10, 30)
    r = nav_search(Constraints(16, "180"), "mean_residual_worst_starts", tt, rerank=0)
    assert b["sequence"] == r.sequences[0]


@pytest.mark.parametrize("argv,word", [
    (["--objective", "nav-24h", "--timing", "10,10"], "--timing"),
    (["--objective", "nav-24h", "--timing", "10,-1,60"], "--timing"),
    (["--objective", "nav-24h", "--timing", "a,b,c"], "--timing"),
    (["--timing", "10,10,60"], "--timing"),
    (["--objective", "nav-24h", "--errors", "nope"], "--errors"),
    (["--objective", "nav-24h", "--rerank", "-1"], "--rerank"),
    (["--objective", "nav-24h", "--sample", "0"], "--sample"),
])
def test_cli_navigation_bad_input(capsys, argv, word):
    assert main(["design", "--positions", "16", "--moves", "180", *argv]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and word in err[0]


@pytest.mark.slow
def test_catalogue_designed_schemes_are_the_rule_recomputed():
    from rinslib.catalogue import catalogue, get_scheme
    from rinslib.design.navsearch import DESIGN_SPACES, designed_scheme

    if "designed-16" not in catalogue():
        pytest.skip("the designed schemes are not in the catalogue")
    for name, cons in DESIGN_SPACES.items():
        s = get_scheme(name)
        assert s.status == "designed" and "DESIGNED" in s.source
        assert check_constraints(s, cons, move_table(cons.moves)).all()
    s = designed_scheme("designed-16")
    assert s.moves == get_scheme("designed-16").moves
