"""The claims scorecard: rows from the claim objects, verdicts of the tied, by-construction and
null rows, counts over the adopted families, the introduction's answer and findings, the CLI."""
import json
import re
from pathlib import Path

import numpy as np
import pytest

from rinslib.claims import CHAPTERS, CLAIMS, verdict_ok
from rinslib.ties import TIE_RTOL
from rinslib.claims.answer import answer_figure_data, answer_sentences, finding_sentences
from rinslib.report import scorecard as sc
from rinslib.studies.members import SAMPLE, SEED, MemberCensus
from rinslib.studies.experiment import EXPERIMENTS
from rinslib.studies.scorecard import KEYS, stored_scorecard

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def rows():
    """The scorecard of this code: the stored one while its digest is current for the code,
    the catalogue and the inputs (tests/test_freshness.py checks that), else computed here."""
    return stored_scorecard()[0]


def _by(rows):
    return {r["claim"]: r for r in rows}


def test_one_row_per_claim_object_in_the_vocabulary(rows):
    assert [r["claim"] for r in rows] == [c.id for c in CLAIMS]
    for r in rows:
        assert set(KEYS) <= set(r) and verdict_ok(r["verdict"]), r["claim"]
        assert r["chapter"] == CHAPTERS[int(r["claim"][0])]
        assert r["over"] and r["evidence"]
        if r["share"] is not None:
            assert 0.0 <= r["share"] <= 1.0
        if r["count"] == "seeded sample":
            lo, hi = r["interval"]
            assert lo <= r["share"] <= hi
        m = re.fullmatch(r"reproduced by ([\d,]+) of ([\d,]+) admissible reconstructions",
                         r["verdict"])
        if m:
            assert (int(m[1].replace(",", "")), int(m[2].replace(",", ""))) == \
                (r["holds_in"], r["of"])


def test_tied_rows_are_ties_not_failures(rows):
    """Scale-factor maxima of every admissible member are (0, pi, pi): 4b and 4e are equal
    in every admissible sequence; installation y and z too (4f)."""
    by = _by(rows)
    for cid in ("4b", "4e", "4f"):
        assert by[cid]["verdict"] == "equal in every admissible sequence", cid
    assert by["4h"]["status"] == "extension" and not by["4h"]["in_paper_verdict"]
    assert by["4i"]["data"]["tied_columns"] == [1, 2]  # counted on x only


def test_the_book_table_shows_ties_as_ties_and_shares_only_over_counts(rows):
    """The count column of the chapters' scorecard table: a tie reads "tied in all N", a
    by-construction row a plain count, and a percentage stands only beside a count over the
    admissible reconstructions or the emulated experiments."""
    frame = sc.scorecard_frame(rows, "verdicts")
    by = _by(rows)
    for cid in ("4b", "4e", "4f"):
        assert frame.loc[cid, "count"].startswith("tied"), frame.loc[cid, "count"]
    for cid, text in frame["count"].items():
        if "%" in text:
            assert by[cid]["kind"] in ("count", "null"), (cid, text)


def test_by_construction_rows(rows):
    by = _by(rows)
    for cid in ("1b", "1c", "1d", "2a", "2b", "2c", "3a", "3b", "3c"):
        assert by[cid]["verdict"] == "holds by construction", cid
    assert by["1a"]["verdict"] == "holds"
    assert "excludes it" in by["2b"]["sensitivity"]
    assert by["2b"]["data"]["excluded_hits"] == {"B": 0, "C": 0}


def test_counts_are_over_the_adopted_families(rows):
    """Claim 4's counts are the census of the adopted readings (Option 4 'twice', Option 5
    'A'), pairs and triples counted directly."""
    c = MemberCensus(SAMPLE, SEED)
    x4 = c.residuals(4)["max"][:, 2]
    x5 = c.residuals(5)["max"][:, 2]
    assert len(x4) == c.size(4, ("twice",)) and len(x5) == c.size(5, ("A",))
    by = _by(rows)
    assert by["4c"]["of"] == len(x4) * len(x5) and by["4c"]["count"] == "census"
    # Option 5's installation maxima are the same in every member of A, so a pair is equal
    # when its Option 4 member has them
    assert np.allclose(x5, x5[0], rtol=1e-9, atol=0)
    eq = sum(np.allclose(a, x5[0], rtol=1e-9, atol=0) for a in x4) * len(x5)
    assert by["4c"]["holds_in"] == eq


def test_simulation_rows_are_judged_at_the_paper_setting(rows):
    from rinslib.studies.envelope import paper_setting

    ps = paper_setting()
    by = _by(rows)
    for cid in ("6a", "6b", "6c", "6d"):
        r = by[cid]
        assert r["kind"] == "setting" and r["holds_in"] is None  # no grand mean
        assert "paper's setting" in r["over"] and "stop 1, 60 s dwell" in r["over"]
    lat = by["6a"]["data"]["lat_b"]
    for o, v in lat.items():
        assert v == pytest.approx(ps.at_start(o, "default", "b")[0])
    x = {o: ps.at_start(o, "default", "b") for o in ps.options}
    lowest = all((x["option5"] < x[o]).all() for o in ps.options if o != "option5")
    assert by["6a"]["data"]["holds"]["b"] == lowest


def test_the_null_is_the_yardstick_of_claim_7(rows):
    by = _by(rows)
    assert "7c" not in by
    t = by["7b"]["data"]
    assert by["7b"]["kind"] == "null" and t["relation"] in by["7b"]["verdict"]
    assert 0.0 <= t["p0"] <= 0.2 and t["p0_interval"][0] <= t["p0"] <= t["p0_interval"][1]


def test_the_answer_and_the_findings_say_what_the_rows_say(rows):
    by = _by(rows)
    s1, s2, s3 = answer_sentences(rows)
    a = by["6a"]["data"]
    assert f"{a['lat_b']['option5']:,.0f} m" in s1
    assert ("not better" in s1) == (not (a["holds"]["b"] and a["holds"]["a"]))
    assert f"{100 * a['start_probability']['b']:.1f} %" in s2
    assert f"{100 * by['7b']['data']['p']:.1f} %" in s2 and by["7b"]["data"]["relation"] in s2
    lo, hi = a["lat_b_starts"]["option5"]
    assert f"{lo:,.0f}–{hi:,.0f} m" in s3 and "Schuler" in s3 and "calibrat" in s3
    fig = answer_figure_data(rows)
    assert set(fig) == set(a["lat_b"]) and all(v["min"] <= v["start1"] <= v["max"]
                                               for v in fig.values())
    found = finding_sentences(rows)
    assert set(found) == set(range(1, 8))
    for k, (_, text) in found.items():
        assert not re.search(r"\b[1-7][a-z]\b", text), text  # no codes
        for r in rows:
            if r["in_paper_verdict"] and int(r["claim"][0]) == k:
                assert r["short"] in text, r["claim"]
            if not r["in_paper_verdict"]:
                assert r["short"] not in text


def test_the_generated_files_are_current(rows, tmp_path):
    """book/_generated (make findings) against the scorecard: text and the figure's data."""
    gen = sc.generated_dir()
    for name, text in (("findings.md", sc.findings_markdown(rows)),
                       ("answer.md", sc.answer_markdown(rows))):
        assert (gen / name).read_text(encoding="utf-8") == text, (
            f"book/_generated/{name} is stale: run make findings")
    for doc in sc.CHAPTER_FINDINGS:                # each chapter's box of findings
        path = ROOT / sc.chapter_findings_path(doc)
        assert path.read_text(encoding="utf-8") == sc.chapter_findings_markdown(doc, rows), (
            f"{sc.chapter_findings_path(doc)} is stale: run make findings")
    svg = (gen / sc.ANSWER_FIGURE).read_text(encoding="utf-8")
    data = json.loads(re.search(r"<!-- rinslib-data: (.*?) -->", svg)[1])
    # the figure's numbers agree to the reproducibility promise (1e-9 relative), not to the
    # last digit: another BLAS kernel rounds the linear model's sums differently
    want = json.loads(json.dumps(answer_figure_data(rows)))
    assert data.keys() == want.keys(), "book/_generated/answer.svg is stale: run make findings"
    for option, values in want.items():
        assert data[option].keys() == values.keys(), option
        for key, value in values.items():
            assert data[option][key] == pytest.approx(value, rel=TIE_RTOL), (
                f"book/_generated/answer.svg is stale ({option} {key}): run make findings")
    intro = (ROOT / "book" / "intro.md").read_text(encoding="utf-8")
    head = intro.split("\n## ", 1)[0]
    assert re.search(r"```\{include\} _generated/answer\.md\s*```", head)
    section = intro.split("## Findings at a glance", 1)[1].split("\n## ", 1)[0]
    assert re.search(r"```\{include\} _generated/findings\.md\s*```", section)


def test_the_chapter_tables_and_verdict_cells(rows):
    html = sc.scorecard_table(rows).data
    assert html.count("<tr>") == len(rows) + 1
    for doc in {r["chapter"] for r in rows}:
        assert f'href="{Path(doc).name}.html"' in html
    for cols in ("evidence", "sensitivity"):
        assert list(sc.scorecard_frame(rows, cols).index) == [r["claim"] for r in rows]
    with pytest.raises(ValueError, match="columns"):
        sc.scorecard_frame(rows, "everything")
    lines = sc.verdict_lines(rows, claims=["4"])
    assert [ln.split(" ", 1)[0] for ln in lines] == [r["claim"] for r in rows
                                                    if r["claim"][0] == "4"]
    assert all(r["verdict"] in ln for r, ln in zip([r for r in rows if r["claim"][0] == "4"],
                                                   lines))


# -- the command line ---------------------------------------------------------------------------
def _cli(argv, capsys):
    import rinslib.cli as cli

    try:
        rc = cli.main(["scorecard", *argv])
    except SystemExit as exc:
        rc = exc.code
    out, err = capsys.readouterr()
    return rc, out, err


def test_cli_json_is_the_library(rows, capsys):
    rc, out, err = _cli(["--json"], capsys)
    assert rc == 0 and err == ""
    obj = json.loads(out)
    assert [r["claim"] for r in obj["claims"]] == [r["claim"] for r in rows]
    for got, want in zip(obj["claims"], rows):
        assert {k: got[k] for k in KEYS} == {k: json.loads(json.dumps(want[k])) for k in KEYS}
    assert obj["settings"] == {"sample": SAMPLE, "seed": SEED, "experiments": EXPERIMENTS}


def test_cli_table_and_generated_files(rows, capsys, tmp_path):
    out_file = tmp_path / "findings.md"
    rc, out, _ = _cli(["--findings", str(out_file)], capsys)
    assert rc == 0
    for r in rows:
        assert re.search(rf"^{r['claim']}\s+{r['status']}(: outside the paper's verdict)?\s+"
                         rf"{re.escape(r['verdict'])}", out, re.M)
    assert out_file.read_text(encoding="utf-8") == sc.findings_markdown(rows)
    assert (tmp_path / "answer.md").read_text(encoding="utf-8") == sc.answer_markdown(rows)
    assert (tmp_path / sc.ANSWER_FIGURE).is_file()


@pytest.mark.parametrize("argv, option", [
    (["--sample", "0"], "--sample"), (["--sample", "two"], "--sample"),
    (["--experiments", "0"], "--experiments"), (["--seed", "-1"], "--seed"),
    (["--findings", "/nonexistent-folder/f.md"], "--findings"),
    (["--bogus"], "--bogus"),
])
def test_cli_bad_input_is_one_line_and_status_2(argv, option, capsys):
    rc, out, err = _cli(argv, capsys)
    assert rc == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and option in lines[0]
