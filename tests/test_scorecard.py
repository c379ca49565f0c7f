"""The claims scorecard: rows, verdict words, agreement with direct checks, the intro, the CLI."""
import itertools
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from rinslib.catalogue import get_scheme
from rinslib.design.families import families
from rinslib.modulation import residual_curves
from rinslib.properties import compensation_period, odd_symmetry_count
from rinslib.report import scorecard as sc
from rinslib.velocity import velocity_metrics

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def rows():
    return sc.scorecard()


@pytest.fixture(scope="module")
def small():
    """A scorecard over 2 members per family and one emulated experiment (brute-forceable)."""
    return {r["claim"]: r for r in sc.scorecard(sample=2, experiments=1)}


def _by(rows):
    return {r["claim"]: r for r in rows}


@pytest.mark.slow
def test_every_row_has_every_key_and_a_verdict_of_the_vocabulary(rows):
    ids = [r["claim"] for r in rows]
    assert len(ids) == len(set(ids))
    assert {int(re.match(r"\d+", i).group()) for i in ids} == set(range(1, 8))
    for r in rows:
        assert set(sc.KEYS) <= set(r), r["claim"]
        assert sc.verdict_ok(r["verdict"]), r["verdict"]
        assert r["chapter"] == sc.CHAPTERS[int(re.match(r"\d+", r["claim"]).group())]
        assert r["paper"] and r["of"] and r["evidence"]
        if r["share"] is not None:
            assert 0.0 <= r["share"] <= 1.0
        m = re.fullmatch(r"reproduced by ([\d,]+) of ([\d,]+) admissible reconstructions",
                         r["verdict"])
        if m:  # the words carry the counts of holds_in / of
            n, total = (int(g.replace(",", "")) for g in m.groups())
            assert n == r["holds_in"] and 0 < n <= total
            assert r["of"].startswith(f"{total:,} admissible")
            assert math.isclose(r["share"], n / total)
        if r["verdict"] == "not reproduced by any admissible reconstruction":
            assert r["holds_in"] == 0 and r["share"] == 0.0


def test_the_vocabulary_refuses_other_words():
    for word in ("agrees", "partly", "holds mostly", "reproduced by 3 of 4 reconstructions",
                 "holds in 12 % of everything", "not supported"):
        assert not sc.verdict_ok(word)
    assert sc.verdict_ok("reproduced by 1,024 of 12,288 admissible reconstructions")
    assert sc.verdict_ok("holds in 4.5 % of the envelope")


def _members(option, sample):
    return [(f, s) for f in families(option, sample=sample, seed=sc.SEED) for s in f.schemes]


@pytest.mark.slow
def test_claims_1_to_3_agree_with_direct_property_checks(rows):
    by = _by(rows)
    o1 = get_scheme("option1")
    mc = max(math.degrees(v) for v in o1.max_cumulative().values())
    assert (by["1a"]["verdict"] == "holds") == (abs(mc - 720) < 1e-6)
    checks = {"1b": (2, lambda s: max(map(math.degrees, s.max_cumulative().values())) <= 180 + 1e-6),
              "1c": (4, lambda s: max(map(math.degrees, s.max_cumulative().values())) <= 180 + 1e-6),
              "1d": (5, lambda s: max(map(math.degrees, s.max_cumulative().values())) <= 180 + 1e-6),
              "3a": (5, lambda s: odd_symmetry_count(s) == 12),
              "3b": (2, lambda s: odd_symmetry_count(s) == 8),
              "3c": (4, lambda s: odd_symmetry_count(s) == 4)}
    for claim, (option, ok) in checks.items():
        mem = _members(option, sc.SAMPLE)
        assert by[claim]["holds_in"] == sum(ok(s) for _, s in mem), claim
        assert by[claim]["of"].startswith(f"{len(mem):,} admissible")
        if by[claim]["verdict"] == "untestable for the paper's own sequence":
            # imposed by every family: so the catalogue's scheme has it wherever it is the
            # representative of its family
            assert by[claim]["holds_in"] == len(mem)
            for f in families(option, sample=1):
                if f.catalogued:
                    assert ok(get_scheme(f"option{option}")), claim
    # 2b: the literal reading counted from position 1, over the readings that do not impose it
    rest = [s for f, s in _members(5, sc.SAMPLE) if f.reading != "A"]
    literal = sum(compensation_period(s) is not None and 16 % compensation_period(s) == 0
                  for s in rest)
    assert (by["2b"]["holds_in"], len(rest)) == (literal, int(by["2b"]["of"].split()[0]))
    # reading A imposes it: its members all do
    assert all(compensation_period(s) == 16 for f, s in _members(5, 2) if f.reading == "A")


def _maxima(s, err):
    return np.abs(residual_curves(s, err)).max(axis=0)


def _means(s, err):
    return np.abs(residual_curves(s, err))[1:].mean(axis=0)


@pytest.mark.slow
def test_claim_4_and_5_counts_are_the_brute_force_counts_over_combinations(small):
    """Every combination of one member per option, counted one by one."""
    mem = {o: _members(o, 2) for o in (2, 4, 5)}

    def pairs(*options):  # each option under either axis assignment, independently
        yield from itertools.product(*[[s for f, s in mem[o]] for o in options])

    tol = 1e-9
    eq = sum(np.allclose(_maxima(a, "install"), _maxima(b, "install"), rtol=tol, atol=tol)
             for a, b in pairs(4, 5))
    assert small["4c"]["holds_in"] == eq
    smaller = total = 0
    for s2, s4, s5 in pairs(2, 4, 5):
        ref = _maxima(s2, "drift")
        total += 1
        smaller += all(_maxima(s, "drift")[k] < ref[k] - tol * max(1, ref[k])
                       for s in (s4, s5) for k in (1, 2))
    assert (small["4d"]["holds_in"], int(small["4d"]["of"].split()[0].replace(",", ""))) == \
        (smaller, total)
    best = sum(all(_means(s5, "drift")[k] < _means(s, "drift")[k] - tol * max(1, _means(s, "drift")[k])
                   for s in (s2, s4) for k in range(3)) for s2, s4, s5 in pairs(2, 4, 5))
    assert small["4g"]["holds_in"] == best
    east = sum(all(velocity_metrics(s5)["all"]["mean"][0] < velocity_metrics(s)["all"]["mean"][0]
                   - tol * max(1, velocity_metrics(s)["all"]["mean"][0]) for s in (s2, s4))
               for s2, s4, s5 in pairs(2, 4, 5))
    assert small["5d"]["holds_in"] == east
    def back_to_zero(s):
        m = velocity_metrics(s, ("gyro_scale", "accel_scale"), combine="rss")
        return all(np.all(m[k]["final"] < 1e-9) for k in m)

    assert small["5a"]["holds_in"] == sum(back_to_zero(s) for _, s in mem[4])


@pytest.mark.slow
def test_claim_7_rows_are_the_emulated_rankings(small):
    from rinslib.experiment import rankings

    from rinslib.sensor_presets import lab_turntable

    r = rankings("lab", experiments=1, seed=sc.SEED, turntable=lab_turntable())
    assert small["7a"]["verdict"] == "cannot be checked: data not public"
    assert small["7a"]["holds_in"] is None
    for claim, v in (("7b", "reconstructed"), ("7c", "null")):
        assert small[claim]["share"] == pytest.approx(r.claim[v])
        assert small[claim]["of"].startswith("1 emulated experiments")
    # 7d: each Option 5 reading's representative in Option 5's place, readings weighted equally
    from rinslib.experiment import candidate_rankings
    from rinslib.sensor_presets import lab_turntable

    axis = get_scheme("option5").inner_axis
    reps = [f.representative for f in families(5, sample=1) if f.inner_axis == axis]
    c = candidate_rankings(reps, "lab", experiments=1, seed=sc.SEED, turntable=lab_turntable())
    assert small["7d"]["share"] == pytest.approx(np.mean(c["joint"]))


_SIX = (("6a", "lowest"), ("6b", "pv_60_below_option1"), ("6c", "lon_ve_yaw_30_below_option2"),
        ("6d", "lon_ve_yaw_30_below_option4"))


@pytest.mark.slow
def test_claim_6_rows_are_the_shares_of_the_envelope(rows):
    from rinslib.envelope.results import SHARES_FILE, load_results, stale

    got = sc.envelope_shares()
    by = _by(rows)
    if got["source"] == "stored":  # the full envelope, computed for the current catalogue
        rec = load_results(SHARES_FILE)
        assert stale(rec) == []
        assert by["6a"]["of"].startswith(f"the envelope of {rec['configs']:,} indicator sets")
        want = rec["shares"]
    else:
        want = got["shares"]
    for claim, key in _SIX:
        assert by[claim]["share"] == pytest.approx(want[key]["share"])
        assert by[claim]["verdict"] == (f"holds in {sc.words.percent(want[key]['share'])} % of "
                                        "the envelope")


@pytest.mark.slow
def test_without_a_current_stored_envelope_claim_6_is_the_reduced_envelope(monkeypatch):
    from rinslib.catalogue import OPTIONS
    from rinslib.envelope import results
    from rinslib.envelope.claims import claim_shares
    from rinslib.envelope.evaluate import PRESETS

    def missing(*a, **k):
        raise FileNotFoundError("no stored envelope")

    monkeypatch.setattr(results, "load_results", missing)
    sc.envelope_shares.cache_clear()
    try:
        got = sc.envelope_shares()
        rows = {r["claim"]: r for r in sc.claims._claim_6()}
    finally:
        sc.envelope_shares.cache_clear()
    assert got["source"] == "reduced"
    env = sc.scorecard_envelope()
    assert env.options == tuple(OPTIONS) and env.presets == tuple(PRESETS)
    shares = claim_shares(env)
    for claim, key in _SIX:
        assert rows[claim]["share"] == pytest.approx(shares[key]["share"])
        assert rows[claim]["of"].startswith(f"an envelope of {env.n_configs:,} indicator sets")
    # 6d compares with Option 4 alone: at each setting, the probability over independent
    # draws of a start of each option, counted pair by pair
    x5, x4 = env.values["option5"], env.values["option4"]
    w5, w4 = env.weights["option5"], env.weights["option4"]
    grid = []
    for p in range(x5.shape[1]):
        for k in range(x5.shape[3]):
            grid.append(sum(w5[i] * w4[j] for i in range(len(w5)) for j in range(len(w4))
                            if all(x5[i, p, 0, k, q] < 0.7 * x4[j, p, 0, k, q] for q in (1, 2, 6))))
    assert rows["6d"]["share"] == pytest.approx(np.mean(grid))


@pytest.mark.slow
def test_the_intro_includes_the_generated_findings_and_they_agree(rows):
    intro = (ROOT / "book" / "intro.md").read_text(encoding="utf-8")
    section = intro.split("## Findings at a glance", 1)[1].split("\n## ", 1)[0]
    assert re.search(r"```\{include\} _generated/findings\.md\s*```", section)
    assert "|---|" not in section  # no hand-written table beside the generated one
    generated = sc.findings_path().read_text(encoding="utf-8")
    assert generated == sc.findings_markdown(rows), (
        "book/_generated/findings.md is stale: regenerate it with "
        "python -m rinslib scorecard --findings book/_generated/findings.md")
    for k in range(1, 8):  # one line per claim: its sub-claims condensed, and its chapter
        line = next(x for x in generated.splitlines() if x.startswith(f"| {k}. "))
        assert f"{{doc}}`/{sc.CHAPTERS[k]}`" in line
        mine = [r for r in rows if sc.words.claim_number(r) == k]
        assert sc.condensed_verdict(mine) in line
        assert mine[0]["claim"] in line


def test_every_linked_chapter_is_a_notebook_of_the_book():
    for doc in {*sc.CHAPTERS.values(), sc.SCORECARD_CHAPTER}:
        assert (ROOT / f"{doc}.ipynb").is_file(), doc


def test_condensed_verdicts_group_the_sub_claims():
    rows = [{"claim": "1a", "verdict": "holds", "holds_in": 1, "share": 1.0},
            {"claim": "1b", "verdict": "untestable for the paper's own sequence",
             "holds_in": 4, "share": 1.0},
            {"claim": "1c", "verdict": "untestable for the paper's own sequence",
             "holds_in": 4, "share": 1.0},
            {"claim": "1d", "verdict": "untestable for the paper's own sequence",
             "holds_in": 4, "share": 1.0},
            {"claim": "1e", "verdict": "reproduced by 1 of 4 admissible reconstructions",
             "holds_in": 1, "share": 0.25}]
    assert sc.condensed_verdict(rows) == (
        "1a: holds; 1b-1d: untestable for the paper's own sequence; reproduced by some "
        "admissible reconstructions: 1e 25 %")


# -- the command line ---------------------------------------------------------------------------
def _cli(argv, capsys, monkeypatch):
    import rinslib.cli as cli

    if "scorecard" not in cli.COMMANDS:  # until the command table lists it
        from rinslib.cli import scorecard as module
        real = cli._module
        monkeypatch.setitem(cli.COMMANDS, "scorecard", ("scorecard", "claims scorecard"))
        monkeypatch.setattr(cli, "_module",
                            lambda path: module if path == "scorecard" else real(path))
    try:
        rc = cli.main(["scorecard", *argv])
    except SystemExit as exc:  # argparse's usage errors
        rc = exc.code
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.mark.slow
def test_cli_json_is_the_library(rows, capsys, monkeypatch):
    rc, out, err = _cli(["--json"], capsys, monkeypatch)
    assert rc == 0 and err == ""
    obj = json.loads(out)
    assert [r["claim"] for r in obj["claims"]] == [r["claim"] for r in rows]
    for got, want in zip(obj["claims"], rows):
        assert set(got) == {*sc.KEYS, "share"}
        assert {k: got[k] for k in sc.KEYS} == {k: want[k] for k in sc.KEYS}
    assert obj["settings"] == {"sample": sc.SAMPLE, "seed": sc.SEED,
                               "experiments": sc.EXPERIMENTS}


@pytest.mark.slow
def test_cli_table_and_findings_file(rows, capsys, monkeypatch, tmp_path):
    out_file = tmp_path / "findings.md"
    rc, out, err = _cli(["--findings", str(out_file)], capsys, monkeypatch)
    assert rc == 0
    for r in rows:
        assert re.search(rf"^{r['claim']}\s+{re.escape(r['verdict'])}\s", out, re.M)
    assert out_file.read_text(encoding="utf-8") == sc.findings_markdown(rows)


@pytest.mark.parametrize("argv, option", [
    (["--sample", "0"], "--sample"), (["--sample", "two"], "--sample"),
    (["--experiments", "0"], "--experiments"), (["--seed", "-1"], "--seed"),
    (["--findings", "/nonexistent-folder/f.md"], "--findings"),
    (["--bogus"], "--bogus"),
])
def test_cli_bad_input_is_one_line_and_status_2(argv, option, capsys, monkeypatch):
    rc, out, err = _cli(argv, capsys, monkeypatch)
    assert rc == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and option in lines[0]


@pytest.mark.slow
def test_the_chapter_tables_are_complete_and_link_each_chapter(rows):
    html = sc.scorecard_table(rows).data
    assert html.count("<tr>") == len(rows) + 1  # header + one row per sub-claim
    for doc in {r["chapter"] for r in rows}:
        assert f'href="{Path(doc).name}.html"' in html
    ev = sc.scorecard_frame(rows, "evidence")
    assert list(ev.index) == [r["claim"] for r in rows]
    assert list(sc.findings_frame(rows).index) == [f"{k}. {sc.CLAIM_TITLES[k]}" for k in range(1, 8)]
    with pytest.raises(ValueError, match="columns"):
        sc.scorecard_frame(rows, "everything")
