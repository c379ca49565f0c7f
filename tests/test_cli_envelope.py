"""``python -m rinslib envelope --option all``: claim 6 judged first at the paper's setting,
then per setting of the envelope as a probability over a stated distribution, never a mean
over the settings; a probability of one within rounding is "holds in every setting"."""
import json
from types import SimpleNamespace

import numpy as np
import pytest

from rinslib.cli import main


@pytest.fixture(scope="module")
def setting():
    """The evaluation at the paper's setting (catalogue schemes, every start stop, 60 s dwell,
    default and calibrated sensors): a real envelope with one timing, small enough to run."""
    from rinslib.studies.envelope import paper_setting

    return paper_setting()


def _run(monkeypatch, capsys, setting, *extra):
    """The envelope command on the paper's-setting envelope (instead of the full grid)."""
    import rinslib.studies.envelopes as study

    monkeypatch.setattr(study, "evaluate_envelope", lambda **kw: setting.envelope)
    assert main(["envelope", "--option", "all", "--quiet", *extra]) == 0
    return capsys.readouterr().out


def _below_everywhere(x5, xo, idx, factor):
    return bool(np.all(np.asarray(x5)[idx] < factor * np.asarray(xo)[idx]))


SPECS = {"6a": (("option1", "option2", "option3", "option4"), [0, 1, 2, 3, 4, 5, 6], 1.0),
         "6b": (("option1",), [0, 1, 2, 3], 0.4),
         "6c": (("option2",), [1, 2, 6], 0.7),
         "6d": (("option4",), [1, 2, 6], 0.7)}
"""The paper's sub-claims of claim 6 as Section 6 states them (the other options, the
indicators lat, lon, ve, vn, roll, pitch, yaw by index, the factor)."""


@pytest.mark.slow
def test_envelope_judges_claim6_at_the_paper_setting_first(monkeypatch, capsys, setting):
    rec = json.loads(_run(monkeypatch, capsys, setting, "--json"))
    assert "shares" not in rec and set(rec["claim6"]) == set(SPECS)
    assert "no mean over them" in rec["distribution"]
    for cid, (others, idx, factor) in SPECS.items():
        c = rec["claim6"][cid]
        # the verdict at stop 1 from the indicators themselves (values here are not ties)
        ok = {case: all(_below_everywhere(setting.at_start("option5", "default", case),
                                          setting.at_start(o, "default", case), idx, factor)
                        for o in others) for case in ("a", "b")}
        words = c["paper_setting"]
        assert ("does not hold" in words) == (not ok["a"] and not ok["b"])
        assert (words == "holds at the paper's setting") == (ok["a"] and ok["b"])
        # per setting: the probability over a start stop uniform over each cycle
        for case in ("a", "b"):
            x5 = setting.values("option5", "default", case)
            p = np.ones(len(x5))
            for o in others:
                xo = setting.values(o, "default", case)
                p *= np.mean([[_below_everywhere(a, b, idx, factor) for b in xo] for a in x5],
                             axis=1)
            assert c["by_setting"]["default"]["dwell 60"][case] == pytest.approx(p.mean(),
                                                                                 abs=1e-12)
        vals = [v for t in c["by_setting"].values() for cs in t.values() for v in cs.values()]
        assert c["extremes"]["low"][0] == min(vals) and c["extremes"]["high"][0] == max(vals)
        assert c["extremes"]["settings"] == len(vals) == 8
    text = _run(monkeypatch, capsys, setting)
    first = text.index("judged first at the paper's setting")
    assert first < text.index("then per setting") < text.index("over: within one setting")
    assert "share" not in text[first:]


def test_a_probability_of_one_within_rounding_holds_in_every_setting():
    """Ten configurations of weight 1/10 sum to 0.9999999999999999: still every draw."""
    from rinslib.envelope import claim_shares

    rng = np.random.default_rng(3)
    x = rng.lognormal(size=(10, 1, 1, 1, 7))
    w = np.full(10, 0.1)
    opts = ("option1", "option2", "option3", "option4", "option5")
    env = SimpleNamespace(options=opts, presets=("default",), timings=(("dwell", 60.0),),
                          cases=("b",), weights={o: w for o in opts},
                          values={o: x * (0.1 if o == "option5" else 1e3) for o in opts})
    shares = claim_shares(env)
    p = shares["lowest"]["by_setting"].item()
    assert p != 1.0 and p == pytest.approx(1.0, abs=1e-15)  # the rounding this is about
    assert all(v["holds_everywhere"] and not v["fails_everywhere"] for v in shares.values())
    assert all(set(v) == {"text", "families", "by_setting", "holds_everywhere",
                          "fails_everywhere"} and v["families"] == "all"  # no adopted family
               for v in shares.values())


def test_rankings_shows_the_null_pooled_over_its_slots_with_a_test(capsys):
    """Option 5's all-four probability stands against the null pooled over its five slots
    (not against the null's fifth slot alone), with intervals, a test and a ratio."""
    argv = ["rankings", "--experiments", "10", "--hours", "0.5", "--quiet"]
    rec = json.loads(_main(capsys, argv + ["--json"]))
    t, null = rec["null_test"], rec["null"]["joint"]
    assert t["p"] == rec["reconstructed"]["claim"]
    assert t["p0"] == pytest.approx(sum(null.values()) / 5, abs=1e-15)
    assert t["p_interval"][0] <= t["p"] <= t["p_interval"][1]
    assert (t["relation"] == "as often as") == (t["p_value"] >= 0.05)
    text = _main(capsys, argv)
    line = text.splitlines()[-1]
    assert "pooled over its five slots" in line and f"{100 * t['p0']:.1f} %" in line
    assert t["relation"] in line and "p-value" in line


def _main(capsys, argv):
    assert main(argv) == 0
    return capsys.readouterr().out


def test_scorecard_shares_only_for_counts_ties_are_ties(monkeypatch, capsys):
    """The scorecard command on the stored scorecard's rows: a tie, a construction or a
    verdict at the paper's setting has no share; a count's share is its count over its set;
    extensions are named as outside the paper's verdict."""
    import rinslib.studies.scorecard as study
    from rinslib.catalogue import data_dir

    rows = json.loads((data_dir() / "results" / "scorecard.json").read_text(encoding="utf-8"))
    rows = rows if isinstance(rows, list) else rows.get("rows") or rows["claims"]
    monkeypatch.setattr(study, "scorecard", lambda **kw: [dict(r) for r in rows])
    argv = ["scorecard", "--sample", "1", "--experiments", "2", "--quiet"]
    out = {r["claim"]: r for r in json.loads(_main(capsys, argv + ["--json"]))["claims"]}
    assert set(out) == {r["claim"] for r in rows}
    kinds = {r["kind"] for r in out.values()}
    assert {"tie", "construction", "count", "setting"} <= kinds
    for r in out.values():
        if r["kind"] == "count":
            assert r["share"] == r["holds_in"] / r["of"]
        elif r["kind"] != "null":
            assert r["share"] is None, r["claim"]
    lines = {ln.split()[0]: ln for ln in _main(capsys, argv).splitlines()[3:] if ln.strip()}
    for cid, r in out.items():
        if r["kind"] == "tie":
            assert "tied in all" in lines[cid] and "0.0 %" not in lines[cid]
        if not r["in_paper_verdict"]:
            assert "outside the paper's verdict" in lines[cid]


def test_claim_shares_draw_from_the_adopted_family_and_all_families_as_the_sensitivity():
    """Option 5 with two families of one configuration each: its adopted family (reading A,
    inner axis y) far below Option 1, the other far above. Over the adopted family the
    sub-claim holds in every draw; with both families equally likely in half of them."""
    from rinslib.envelope import adopted_family, claim_shares, configuration_weights

    assert adopted_family("option5") == "A-y" and adopted_family("option1") == "recovered-y"
    x1 = np.ones((1, 1, 1, 1, 7))
    x5 = np.concatenate([0.1 * x1, 10.0 * x1])           # (adopted, the other reading)
    env = SimpleNamespace(options=("option1", "option5"), presets=("default",),
                          timings=(("dwell", 60.0),), cases=("b",),
                          values={"option1": x1, "option5": x5},
                          weights={"option1": np.ones(1), "option5": np.full(2, 0.5)},
                          configs={"option1": [("recovered-y", "option1", 1)],
                                   "option5": [("A-y", "m1", 1), ("B-y", "m2", 1)]})
    assert configuration_weights(env, "option5").tolist() == [1.0, 0.0]
    assert configuration_weights(env, "option5", "all").tolist() == [0.5, 0.5]
    adopted, every = claim_shares(env), claim_shares(env, families="all")
    key = "pv_60_below_option1"
    assert adopted[key]["families"] == "adopted" and every[key]["families"] == "all"
    assert adopted[key]["by_setting"].item() == 1.0 and adopted[key]["holds_everywhere"]
    assert every[key]["by_setting"].item() == 0.5 and not every[key]["holds_everywhere"]
    with pytest.raises(ValueError, match="families"):
        claim_shares(env, families="rejected")
    env.configs["option5"] = [("B-y", "m2", 1), ("C-y", "m3", 1)]
    with pytest.raises(ValueError, match="adopted family 'A-y'"):
        claim_shares(env, families="adopted")
    assert claim_shares(env)[key]["families"] == "all"  # the default adapts to given families
