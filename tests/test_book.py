"""The book's machinery: the Binder environment, the Colab install cell, the silent progress
bar, the glossary and the book's configuration."""
from __future__ import annotations

import copy
import importlib.util
import io
import json
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _pins(path: Path) -> dict:
    lines = [l.strip() for l in path.read_text(encoding="utf-8").splitlines()]
    pins = [l for l in lines if l and not l.startswith("#")]
    out = {}
    for l in pins:
        name, sep, version = l.partition("==")
        assert sep and version, f"{path.name}: {l!r} is not pinned"
        assert name.lower() not in out, f"{path.name}: {name} twice"
        out[name.lower()] = version
    return out


def _tool(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "tools" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# --- Binder -------------------------------------------------------------------------------

def test_binder_requirements_follow_environment():
    env = _pins(ROOT / "environment.txt")
    req_path = ROOT / "binder" / "requirements.txt"
    req = _pins(req_path)
    left = {w.lower() for l in req_path.read_text(encoding="utf-8").splitlines()
            if l.startswith("# left-out:") for w in l.split(":", 1)[1].split()}
    for name, version in req.items():
        assert env.get(name) == version, f"binder pins {name}=={version}, environment.txt " \
                                         f"{env.get(name)}"
    assert not left & set(req), f"left out and pinned: {sorted(left & set(req))}"
    missing = set(env) - set(req) - left
    assert not missing, f"in environment.txt, neither pinned for Binder nor left out: {sorted(missing)}"
    assert not left - set(env), f"left out but not in environment.txt: {sorted(left - set(env))}"
    # what a chapter imports is there
    for need in ("numpy", "scipy", "sympy", "numba", "pandas", "matplotlib", "tqdm", "ipykernel"):
        assert need in req


def test_binder_postbuild_installs_rinslib():
    post = ROOT / "binder" / "postBuild"
    text = post.read_text(encoding="utf-8")
    assert post.stat().st_mode & 0o111, "postBuild must be executable"
    assert text.startswith("#!/bin/bash") and "set -e" in text
    assert re.search(r"pip install .*-e \.\s*$", text, re.M)
    assert (ROOT / "binder" / "runtime.txt").read_text().strip() == "python-3.11"


# --- the Colab install cell ---------------------------------------------------------------

def _notebook():
    return json.loads((ROOT / "notebooks" / "01_rotation_schemes.ipynb").read_text("utf-8"))


def test_colab_cell_goes_first_among_code_cells_and_is_idempotent():
    cc = _tool("colab_cell")
    nb = _notebook()
    nb["cells"] = [c for c in nb["cells"] if c.get("id") != cc.CELL_ID]   # a chapter without it
    before = copy.deepcopy(nb)
    assert cc.apply(nb, "https://github.com/me/fork") is True
    first_code = next(c for c in nb["cells"] if c["cell_type"] == "code")
    assert first_code["id"] == cc.CELL_ID and first_code["outputs"] == []
    assert "remove-cell" in first_code["metadata"]["tags"]
    assert "https://github.com/me/fork" in "".join(first_code["source"])
    others = [c for c in nb["cells"] if c.get("id") != cc.CELL_ID]
    assert others == before["cells"]          # every other cell (and output) untouched
    again = copy.deepcopy(nb)
    assert cc.apply(again, "https://github.com/me/fork") is False and again == nb
    assert cc.apply(again, "https://github.com/other/repo") is True   # updated in place
    assert sum(c.get("id") == cc.CELL_ID for c in again["cells"]) == 1
    assert "other/repo" in "".join(next(c for c in again["cells"]
                                        if c.get("id") == cc.CELL_ID)["source"])


def test_colab_cell_is_silent_where_rinslib_is_installed(capfd):
    cc = _tool("colab_cell")
    calls = []
    import subprocess
    real = subprocess.run
    subprocess.run = lambda *a, **k: calls.append(a)   # would clone / install
    try:
        exec(compile(cc.cell_source("https://github.com/x/y"), "cell", "exec"), {})
    finally:
        subprocess.run = real
    out = capfd.readouterr()
    assert calls == [] and out.out == "" and out.err == ""


def test_colab_cell_installs_when_rinslib_is_missing(monkeypatch, tmp_path):
    cc = _tool("colab_cell")
    import subprocess
    calls = []
    monkeypatch.setattr(subprocess, "run", lambda cmd, **k: calls.append(cmd))
    monkeypatch.setattr(importlib.util, "find_spec", lambda name: None)
    monkeypatch.chdir(tmp_path)
    path = list(sys.path)
    try:
        exec(compile(cc.cell_source("https://github.com/x/y"), "cell", "exec"), {})
    finally:
        sys.path[:] = path
    assert calls[0][:2] == ["git", "clone"] and "https://github.com/x/y" in calls[0]
    assert calls[1][1:5] == ["-m", "pip", "install", "-q"] and calls[1][-1] == str(tmp_path / "rinslib-src")


def test_colab_cell_tool_check_and_bad_input(tmp_path, capsys):
    cc = _tool("colab_cell")
    nb_path = tmp_path / "n.ipynb"
    nb = _notebook()
    nb["cells"] = [c for c in nb["cells"] if c.get("id") != cc.CELL_ID]   # a chapter without it
    raw = json.dumps(nb, indent=1, ensure_ascii=False) + "\n"
    nb_path.write_text(raw, encoding="utf-8")
    assert cc.main(["--check", str(nb_path)]) == 1 and nb_path.read_text("utf-8") == raw
    assert cc.main([str(nb_path)]) == 0
    assert cc.main(["--check", str(nb_path)]) == 0
    assert cc.main(["--repository", "not a url", str(nb_path)]) == 2
    assert "error: --repository" in capsys.readouterr().err
    assert cc.repository_url() == re.search(r"^  url: (\S+)", (ROOT / "book" / "_config.yml")
                                            .read_text(), re.M).group(1)


def test_every_chapter_carries_the_current_colab_cell():
    """"Run online" needs no manual step: each chapter's first code cell installs rinslib
    from the book's repository when it is missing (tools/colab_cell.py applied)."""
    cc = _tool("colab_cell")
    url = cc.repository_url()
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        nb = json.loads(path.read_text("utf-8"))
        first = next(c for c in nb["cells"] if c["cell_type"] == "code")
        assert first.get("id") == cc.CELL_ID, f"{path.name}: run python tools/colab_cell.py"
        assert "".join(first["source"]) == cc.cell_source(url), f"{path.name}: stale cell"
        assert "remove-cell" in first["metadata"]["tags"] and first["outputs"] == []
    assert cc.main(["--check"]) == 0


# --- the progress bar ---------------------------------------------------------------------

class _Stream(io.StringIO):
    def __init__(self, tty):
        super().__init__()
        self.tty = tty

    def isatty(self):
        return self.tty


@pytest.mark.parametrize("tty", [False, True])
def test_progress_bar_only_on_a_terminal(tty, monkeypatch):
    from rinslib.report.progress import progress_bar

    err = _Stream(tty)
    monkeypatch.setattr(sys, "stderr", err)
    with progress_bar("work", 3) as to:
        to(1)
        to.step("item")
        to(3)
    text = err.getvalue()
    if tty:
        assert re.search(r"work: +\d+%\|", text)   # a bar was drawn (and cleared)
    else:
        assert text == ""


def test_chapters_use_the_silent_progress_bar():
    """No chapter draws its own bar (tqdm straight into the stored outputs and the book)."""
    for nb_path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        nb = json.loads(nb_path.read_text("utf-8"))
        for c in nb["cells"]:
            if c["cell_type"] != "code":
                continue
            src = "".join(c["source"])
            assert "tqdm" not in src, f"{nb_path.name}: a cell uses tqdm directly"
            assert "remove-stderr" not in c["metadata"].get("tags", []), nb_path.name
            for o in c.get("outputs", []):
                assert not (o.get("name") == "stderr" and re.search(r"\d+%\|", "".join(o["text"]))), \
                    f"{nb_path.name}: a stored progress bar"


# --- configuration ------------------------------------------------------------------------

def test_config_has_launch_and_repository_buttons():
    cfg = (ROOT / "book" / "_config.yml").read_text("utf-8")
    for key in ("binderhub_url: https://mybinder.org", "colab_url: https://colab.research.google.com",
                "use_repository_button: true", "use_issues_button: true",
                "use_edit_page_button: true", "substitution"):
        assert key in cfg, key
    wf = (ROOT / ".github" / "workflows" / "book.yml").read_text("utf-8")
    assert "BOOK_REPOSITORY_URL: ${{ github.server_url }}/${{ github.repository }}" in wf


def test_repository_follows_the_environment(monkeypatch):
    sys.path.insert(0, str(ROOT / "book" / "_ext"))
    try:
        import rinslib_book
    finally:
        sys.path.pop(0)

    class Config:
        def __init__(self):
            self.html_theme_options = {"repository_url": "https://github.com/rinslib/rinslib"}
            self.myst_substitutions = {}

    monkeypatch.delenv(rinslib_book.REPOSITORY_ENV, raising=False)
    c = Config()
    rinslib_book._follow_repository(None, c)
    assert c.html_theme_options["repository_url"] == "https://github.com/rinslib/rinslib"
    assert c.myst_substitutions["repository"] == \
        "[rinslib/rinslib](https://github.com/rinslib/rinslib)"
    monkeypatch.setenv(rinslib_book.REPOSITORY_ENV, "https://github.com/me/fork.git")
    c = Config()
    rinslib_book._follow_repository(None, c)
    assert c.html_theme_options["repository_url"] == "https://github.com/me/fork"
    assert c.myst_substitutions["repository"] == "[me/fork](https://github.com/me/fork)"
    ctx = {"header_buttons": [{"type": "group", "buttons": [
        {"url": "https://colab.research.google.com/github/me/fork/blob/main/book/notebooks/01_a.ipynb"},
        {"url": "https://mybinder.org/v2/gh/me/fork/main?urlpath=lab/tree/book/notebooks/01_a.ipynb"},
        {"url": "https://github.com/me/fork/edit/main/book/intro.md"}]}]}
    rinslib_book._chapter_paths(None, "x", None, ctx, None)
    urls = [b["url"] for b in ctx["header_buttons"][0]["buttons"]]
    assert urls[0].endswith("/blob/main/notebooks/01_a.ipynb")
    assert urls[1].endswith("urlpath=lab/tree/notebooks/01_a.ipynb")
    assert urls[2].endswith("/edit/main/book/intro.md")


# --- the browser check's rules (tools/check_book.py) --------------------------------------

def test_repository_and_launch_links_of_a_chapter(tmp_path):
    cb = _tool("check_book")
    (tmp_path / "notebooks").mkdir()
    (tmp_path / "notebooks" / "01_a.ipynb").write_text("{}")
    rel = Path("notebooks/01_a.html")
    good = ["https://github.com/me/fork", "https://github.com/me/fork/issues/new?title=x",
            "https://github.com/me/fork/edit/main/notebooks/01_a.ipynb",
            "https://mybinder.org/v2/gh/me/fork/main?urlpath=lab/tree/notebooks/01_a.ipynb",
            "https://colab.research.google.com/github/me/fork/blob/main/notebooks/01_a.ipynb"]
    found, repos = cb._repository_findings(rel, good, tmp_path)
    assert found == [] and repos == {("me", "fork")}
    found, _ = cb._repository_findings(rel, good[:1], tmp_path)
    assert sorted(found) == ["no binder link", "no colab link", "no edit link", "no issues link"]
    symlinked = [u.replace("/notebooks/", "/book/notebooks/") for u in good]
    found, _ = cb._repository_findings(rel, symlinked, tmp_path)
    assert any("not the chapter's 'notebooks/01_a.ipynb'" in f for f in found)
    other = good[:-1] + [good[-1].replace("me/fork", "up/stream")]
    found, _ = cb._repository_findings(rel, other, tmp_path)
    assert any("several repositories" in f for f in found)
    found, _ = cb._repository_findings(Path("intro.html"), good[:1], tmp_path)
    assert found == []                                     # not a chapter: the button only
    found, _ = cb._repository_findings(Path("intro.html"), [], tmp_path)
    assert found == ["no repository link"]


def test_phone_rules():
    cb = _tool("check_book")
    ok = {"pageWidth": 390, "window": 390, "overflow": [], "wraps": [],
          "figures": [{"src": "a.png", "scale": 358 / 1050}]}
    assert cb._phone_findings(ok, 10.0, 150.0) == []          # 10 pt at 150 dpi shown 358 px wide
    bad = dict(ok, pageWidth=520, figures=[{"src": "b.png", "scale": 294 / 1050}],
               wraps=["argument_value,"])
    found = cb._phone_findings(bad, 10.0, 150.0)
    assert any("scrolls sideways" in f for f in found)
    assert any("figure text 5.8 px" in f for f in found)
    assert any("inside the token 'argument_value,'" in f for f in found)


def test_pdf_rule(tmp_path):
    cb = _tool("check_book")
    pdf = tmp_path / "book.pdf"
    assert cb.pdf_findings(pdf, 3) == [f"{pdf}: missing (make pdf)"]
    pdf.write_bytes(b"<html>")
    assert cb.pdf_findings(pdf, 3) == [f"{pdf}: not a PDF"]
    pdf.write_bytes(b"%PDF-1.4\n" + b"<< /Type /Pages /Count 2 >>\n" + b"<< /Type /Page >>\n" * 2)
    assert cb.pdf_findings(pdf, 3) == [f"{pdf}: 2 page(s) for 3 chapters"]
    assert cb.pdf_findings(pdf, 2) == []


def test_folded_table_and_findings_box():
    import pandas as pd

    from rinslib.report.plotting import book_table, findings_box

    df = pd.DataFrame({"a": range(40), "b": 0.5})
    plain, folded = book_table(df).data, book_table(df, fold=True).data
    assert "<details" not in plain
    assert folded.count('<details class="rl-fold"><summary>Show the table (40 rows × 2 columns)'
                        '</summary>') == 1 and folded.rstrip().endswith("</details>")
    assert plain.split("<table")[1] == folded.split("<table")[1].rsplit("</details>")[0].rstrip()
    assert "<summary>Option 5: all 64 positions</summary>" in \
        book_table(df, fold="Option 5: all 64 positions").data
    box = findings_box(["Option 5 < Option 1 in 4 % of the envelope", "two"]).data
    assert box.startswith('<div class="admonition rl-findings">')
    assert "<li>Option 5 &lt; Option 1 in 4 % of the envelope</li><li>two</li>" in box


def test_glossary_defines_the_terms_of_the_book():
    text = (ROOT / "book" / "glossary.md").read_text("utf-8")
    blocks = re.findall(r"```\{glossary\}\n(.*?)```", text, re.S)
    terms = [l.strip() for b in blocks for l in b.splitlines() if l and not l.startswith(" ")]
    assert len(terms) == len({t.lower() for t in terms}), "a term twice (Sphinx warns)"
    for need in ("case a", "case b", "reading A", "reading B", "reading C", "envelope",
                 "admissible reconstruction", "family", "start stop", "cycle-mean residual",
                 "Schuler period", "Foucault split", "paper's setting", "axis assignment",
                 "odd symmetry", "compensation period", "cumulative angle", "rotation modulation"):
        assert need in terms, need
    # every term has a definition (indented lines follow its name or its aliases)
    for b in blocks:
        entries = re.split(r"\n\s*\n", b.strip())
        for e in entries:
            assert re.search(r"^\s{2,}\S", e, re.M), f"no definition: {e.splitlines()[0]}"
    assert "- file: glossary" in (ROOT / "book" / "_toc.yml").read_text()


# --- glossary links and the chapters' boxes of findings -----------------------------------

def _glossary_terms():
    text = (ROOT / "book" / "glossary.md").read_text("utf-8")
    blocks = re.findall(r"```\{glossary\}\n(.*?)```", text, re.S)
    return [l.strip() for b in blocks for l in b.splitlines() if l and not l.startswith(" ")]


def test_linked_words_are_glossary_terms_and_match_as_words():
    from rinslib.report.glossary import GLOSSARY_TERMS, link_terms, term_pattern

    terms = _glossary_terms()
    for pattern, term in GLOSSARY_TERMS:
        assert term in terms, f"{term!r} is not a term of book/glossary.md"
        assert re.search(term_pattern(pattern), term), f"{pattern!r} does not match {term!r}"
    text = ("In case (b) the start\nstops spread; case a differs; the envelopes, the "
            "family's members, reading A and reading Ax; a casebook; reading B.")
    out = link_terms(text)
    assert "{term}`case (b) <case b>`" in out and "{term}`case a`" in out
    assert "{term}`start stops <start stop>`" in out            # across a line break
    assert "{term}`envelopes <envelope>`" in out and "{term}`family`'s" in out
    assert "{term}`reading A` and reading Ax" in out and "{term}`reading B`" in out
    assert out.count("{term}") == 7                               # each word once
    seen = {"case b"}
    assert "{term}`case (b)" not in link_terms(text, seen) and "case a" in seen


def test_chapters_link_the_first_use_of_each_glossary_word():
    """In each chapter's markdown (not its code, formulas, headings, tables or other links),
    the first use of each glossary word is a {term} link (the box of findings is generated
    linked)."""
    from rinslib.report.glossary import GLOSSARY_TERMS, term_pattern

    masks = re.compile("|".join([r"(?s:```.*?```)", r"(?s:\$\$.*?\$\$)", r"(?<!\\)\$[^$\n]+?\$",
                                 r"\{\w+\}`[^`]*`", r"`[^`]*`", r"\[[^\]]*\]\([^)]*\)",
                                 r"^\s*#.*$", r"^\s*\|.*$"]), re.M)
    roles = re.compile(r"\{term\}`(?:[^`<]*<)?([^`>]+)>?`")
    bad = []
    for path in sorted((ROOT / "notebooks").glob("*.ipynb")):
        cells = json.loads(path.read_text("utf-8"))["cells"]
        text = "\n\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        plain = masks.sub(lambda m: "\0" * len(m.group(0)), text)
        for pattern, term in GLOSSARY_TERMS:
            m = re.search(term_pattern(pattern), plain)
            linked = [r.start() for r in roles.finditer(text) if r.group(1).strip() == term]
            if m and not (linked and linked[0] < m.start()):
                bad.append(f"{path.name}: {term!r} at ...{text[max(0, m.start() - 30):m.end()]}")
    assert not bad, "\n".join(bad)


def test_every_chapter_includes_its_generated_box_of_findings():
    from rinslib.report.scorecard import CHAPTER_FINDINGS, chapter_findings_path

    toc = re.findall(r"- file: (notebooks/\S+)", (ROOT / "book" / "_toc.yml").read_text())
    assert sorted(CHAPTER_FINDINGS) == sorted(toc)
    for doc in toc:
        cells = json.loads((ROOT / f"{doc}.ipynb").read_text("utf-8"))["cells"]
        first = "".join(cells[0]["source"])
        target = chapter_findings_path(doc).removeprefix("book")
        assert re.match(rf"# .+\n\n```{{include}} {re.escape(target)}\n```\n", first), doc
        assert (ROOT / chapter_findings_path(doc)).is_file(), doc


def test_the_store_writes_every_chapter_box():
    from rinslib.report.scorecard import CHAPTER_FINDINGS, chapter_findings_path
    from rinslib.stored import STUDIES

    outputs = next(s["outputs"] for s in STUDIES if s["name"] == "findings")
    assert {chapter_findings_path(d) for d in CHAPTER_FINDINGS} <= set(outputs)


@pytest.mark.slow
def test_first_use_and_plain_reference_rules_in_the_browser():
    cb = _tool("check_book")
    if not Path(cb.CHROMIUM).is_file():
        pytest.skip("no system Chromium")
    from playwright.sync_api import sync_playwright

    html = ('<article class="bd-article"><p>See chapter 3, the chapter "Robust verdicts" and '
            'Table 4.5; <a href="#">Table 4.6</a>.</p><p><strong>Table 4.7.</strong> Its '
            'caption: case (b), <a href="glossary.html#term-envelope">the envelope</a>, an '
            'envelope.</p><figure><figcaption>Table 5.7, case a</figcaption></figure>'
            '<div class="cell_output">chapter 9, case a</div><pre>case a</pre></article>')
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=cb.CHROMIUM, args=cb.LAUNCH_ARGS)
        page = browser.new_page()
        page.set_content(html)
        plain = page.evaluate(cb._PLAIN_REFS_JS)
        first = page.evaluate(cb._GLOSSARY_JS, cb._glossary_terms())
        browser.close()
    assert plain == ["chapter 3", 'chapter "Robust verdicts"', "Table 4.5"]
    assert len(first) == 1 and 'first use of "case b" not linked' in first[0]


@pytest.mark.slow
def test_chapter_boxes_say_the_claims_verdicts_and_the_answer():
    """A chapter's box holds the verdict sentences of its claims and the answer's sentences,
    word for word (no number of its own), each glossary word linked once."""
    from rinslib.claims import answer_sentences, finding_sentences
    from rinslib.report import scorecard as sc
    from rinslib.studies.scorecard import stored_scorecard

    rows = stored_scorecard()[0]
    claims, answer = finding_sentences(rows), answer_sentences(rows)
    assert sc.chapter_findings("notebooks/01_rotation_schemes", rows) == [
        f"**{claims[k][0]}.** {claims[k][1]}" for k in (1, 2, 3)]
    lines = sc.chapter_findings("notebooks/02_attitude_residuals", rows)
    assert "; ".join(l[0].lower() + l[1:-1] for l in lines) + "." == \
        claims[4][1][0].lower() + claims[4][1][1:]
    assert sc.chapter_findings("notebooks/10_claims_scorecard", rows) == answer
    for doc in sc.CHAPTER_FINDINGS:
        text = sc.chapter_findings_markdown(doc, rows)
        assert ":class: rl-findings" in text and 1 <= text.count("\n- ") <= 5, doc
        targets = re.findall(r"\{term\}`(?:[^`<]*<)?([^`>]+)>?`", text)
        assert len(targets) == len(set(targets)), doc
    with pytest.raises(ValueError, match="no findings for the chapter"):
        sc.chapter_findings("notebooks/99_none", rows)
