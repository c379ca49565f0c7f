"""The offline scheme report (rinslib.report.scheme_report) and its command (rinslib.cli.report)."""
from __future__ import annotations

import re
from html.parser import HTMLParser

import pytest

import rinslib
from rinslib import cli
from rinslib.report.scheme_report import scheme_report_html
from rinslib.studies.catalogue import option_evaluations

INLINE = "A D A D D A D A B C B C C B C B"
HOURS = 0.5  # the linear model's cost grows with the duration: a short run keeps this fast


class _Page(HTMLParser):
    """Images, resource references and the rows of each table of a page."""

    def __init__(self):
        super().__init__()
        self.images, self.refs, self.tables, self.tags = [], [], [], set()
        self._tbody = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        self.tags.add(tag)
        if tag == "img":
            self.images.append(a)
        for key in ("src", "href", "srcset", "data", "poster", "action"):
            if a.get(key):
                self.refs.append(a[key])
        if tag == "table":
            self.tables.append(0)
        if tag == "tbody":
            self._tbody = True
        if tag == "tr" and self._tbody:
            self.tables[-1] += 1

    def handle_endtag(self, tag):
        if tag == "tbody":
            self._tbody = False


def _parse(page: str) -> _Page:
    p = _Page()
    p.feed(page)
    return p


@pytest.fixture(scope="module")
def pages():
    user = rinslib.evaluate(rinslib.resolve_scheme(INLINE), hours=HOURS)
    opts = option_evaluations(user)
    o5 = next(e for e in opts if e.scheme.name == "option5")
    return {"user": (user, scheme_report_html(user, options=opts)),
            "option5": (o5, scheme_report_html(o5, options=opts))}


@pytest.mark.slow
@pytest.mark.parametrize("which", ["user", "option5"])
def test_the_page_is_self_contained(pages, which):
    _, page = pages[which]
    p = _parse(page)
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r"https?://", page)  # no external reference, not even as text
    assert all(r.startswith(("data:image/png;base64,", "#")) for r in p.refs), p.refs
    assert not {"script", "link", "iframe", "object", "embed"} & p.tags
    assert "@import" not in page and "url(" not in page


@pytest.mark.slow
@pytest.mark.parametrize("which", ["user", "option5"])
def test_every_image_has_alt_text(pages, which):
    imgs = _parse(pages[which][1]).images
    assert len(imgs) >= 6  # gimbal path, three residual grids, velocity, budget
    for img in imgs:
        alt = (img.get("alt") or "").strip()
        assert len(alt) > 20 and "/" not in alt and not alt.endswith(".png")


@pytest.mark.slow
@pytest.mark.parametrize("which", ["user", "option5"])
def test_the_sequence_table_has_every_row(pages, which):
    ev, page = pages[which]
    tables = _parse(page).tables
    assert tables[0] == ev.scheme.positions
    for k, m in enumerate(ev.scheme.moves, start=1):
        assert f"<th>{k}</th>" in page
    assert "<td>—</td>" not in page.split("</table>")[0]  # no missing cell


@pytest.mark.slow
@pytest.mark.parametrize("which", ["user", "option5"])
def test_the_page_names_its_assumptions_and_the_options(pages, which):
    ev, page = pages[which]
    for words in ("Assumed items", "Sensor errors", "Turntable timing", "Site",
                  "Options 2-5 are reconstructions", "default</code> preset",
                  f"rate {ev.settings['rate_dps']:g} deg/s", "latitude 34.8°"):
        assert words in page, words
    for opt in range(1, 6):
        assert f"Option {opt} (" in page
    assert page.count(" h indicators of the linear error model") == 1
    assert "Error budget" in page and "rms total" in page
    assert "issue" not in page.lower() and "session" not in page.lower()


@pytest.mark.slow
def test_the_user_scheme_is_compared_with_the_five_options(pages):
    ev, page = pages["user"]
    tables = _parse(page).tables
    assert 2 * 6 in tables  # the comparison: user scheme + Options 1-5, cases a and b
    assert ev.linear["a"]["max_rms"]["lat_m"] > 0


# ---- the command -------------------------------------------------------------------------
@pytest.fixture
def report_cli():
    """``rinslib.cli.main``, whose command table holds ``report``."""
    assert "report" in cli.COMMANDS
    return cli.main


@pytest.mark.parametrize("out, words", [
    ("{tmp}/missing/r.html", "does not exist"),
    ("{tmp}", "is a directory"),
    ("", "empty file name"),
])
def test_a_bad_out_is_refused_before_the_work(report_cli, tmp_path, capsys, out, words):
    rc = report_cli(["report", "--scheme", "option5", "--out", out.format(tmp=tmp_path)])
    err = capsys.readouterr().err
    assert rc == 2
    assert err.count("\n") == 1 and err.startswith("error: --out") and words in err


def test_an_existing_file_is_kept_without_force(report_cli, tmp_path, capsys):
    f = tmp_path / "r.html"
    f.write_text("mine")
    rc = report_cli(["report", "--scheme", "option1", "--out", str(f)])
    err = capsys.readouterr().err
    assert rc == 2 and "--force" in err and err.count("\n") == 1
    assert f.read_text() == "mine"


@pytest.mark.slow
def test_the_command_writes_the_page(report_cli, tmp_path, capsys):
    f = tmp_path / "r.html"
    f.write_text("old")
    rc = report_cli(["report", "--scheme", INLINE, "--hours", str(HOURS), "--dwell-s", "30",
                     "--out", str(f), "--force"])
    out = capsys.readouterr().out
    assert rc == 0 and str(f) in out
    page = f.read_text(encoding="utf-8")
    assert page.startswith("<!DOCTYPE html>") and "dwell 30 s per position" in page
    assert not [p for p in tmp_path.iterdir() if p.name != "r.html"]  # no temporary left


@pytest.mark.slow
@pytest.mark.parametrize("terminal, quiet", [(True, False), (True, True), (False, False)])
def test_progress_over_the_stages_on_a_terminal_only(report_cli, tmp_path, capsys, monkeypatch,
                                                      terminal, quiet):
    """The bar on a terminal's stderr unless --quiet; nothing at all on a pipe."""
    import sys

    f = tmp_path / "r.html"
    monkeypatch.setattr(sys.stderr, "isatty", lambda: terminal, raising=False)
    argv = ["report", "--scheme", INLINE, "--hours", str(HOURS), "--out", str(f), "--force"]
    assert report_cli(argv + (["--quiet"] if quiet else [])) == 0
    out, err = capsys.readouterr()
    assert ("stage/s" in err) is (terminal and not quiet) and "\r" not in out
    if not terminal:
        assert err == ""


def test_the_assumptions_name_the_matching_sensor_preset():
    import numpy as np

    from rinslib.report.scheme_report import sensor_errors_source
    from rinslib.sensors import PRESETS, SensorErrors

    for name in PRESETS:
        text = sensor_errors_source(SensorErrors.from_preset(name))
        assert text.startswith(f"the <code>{name}</code> preset: "), (name, text)
    cal = SensorErrors.from_preset("calibrated")
    assert "1.5 arcsec" in sensor_errors_source(cal)
    mine = cal.replace(gyro_sf=np.array([3e-6, 2e-6, 2e-6]))
    assert sensor_errors_source(mine) == "given by the user (<code>--imu</code>)"
