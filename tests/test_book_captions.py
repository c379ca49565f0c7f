"""The captions of the chapters, as a reader meets them: every figure and every table caption
opens with what to see ("What to see: ..."), in one sentence short enough for a phone; the
tables of a chapter are numbered N.1, N.2, ... in the order they appear (N the chapter's
number); every anchor ``(tab-...)=`` labels a table caption, and every ``{ref}`` to a table
(in the chapters and in ``book/``) shows the number of the table it links to.

Figures are numbered by Sphinx (``{numref}``) in the order they appear, so only their
captions are checked. Reads the notebooks' JSON only (no execution).
"""
from __future__ import annotations

import json
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CHAPTERS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
OPENING = "What to see:"
MAX_SENTENCE = 300          # characters of the opening sentence (a few lines on a phone)
CAPTION = re.compile(r"\*\*Table (\d+)\.(\d+)\.\*\*\s*")
ANCHOR = re.compile(r"^\((tab-[\w-]+)\)=[ \t]*\n(.*)", re.M)
TABLE_REF = re.compile(r"\{ref\}`(?:Tables? )?(\d+\.\d+) <(tab-[\w-]+)>`")
# the first sentence ends at a full stop followed by a new sentence (not "1.5", not "e.g. x")
SENTENCE = re.compile(r"What to see:.*?[.!?](?=\s+[A-Z0-9({`*\[$]|\s*$)", re.S)


def _opening_problems(where: str, text: str) -> list[str]:
    if not text.startswith(OPENING):
        return [f"{where}: caption does not open with {OPENING!r}: {text[:60]!r}"]
    m = SENTENCE.match(text)
    if m is None:
        return [f"{where}: no end of the opening sentence"]
    if len(m.group(0)) > MAX_SENTENCE:
        return [f"{where}: opening sentence of {len(m.group(0))} characters (> {MAX_SENTENCE})"]
    return []


def caption_problems(cells: list[dict], chapter: int, name: str) -> tuple[list[str], dict]:
    """Problems of one chapter's captions and its labels ``{label: "N.M"}``."""
    problems, labels, numbers = [], {}, []
    for k, cell in enumerate(cells):
        source = "".join(cell["source"])
        if cell["cell_type"] == "code":
            fig = cell.get("metadata", {}).get("mystnb", {}).get("figure")
            if fig is not None:
                problems += _opening_problems(f"{name} cell {k} ({fig.get('name')})",
                                              fig.get("caption", ""))
            continue
        if cell["cell_type"] != "markdown":
            continue
        for m in CAPTION.finditer(source):
            number = f"{m.group(1)}.{m.group(2)}"
            numbers.append((int(m.group(1)), int(m.group(2))))
            problems += _opening_problems(f"{name} Table {number}", source[m.end():])
        for m in ANCHOR.finditer(source):
            c = CAPTION.match(m.group(2))
            if c is None:
                problems.append(f"{name}: anchor {m.group(1)} does not label a table caption")
            else:
                labels[m.group(1)] = f"{c.group(1)}.{c.group(2)}"
    expected = [(chapter, j) for j in range(1, len(numbers) + 1)]
    if numbers != expected:
        problems.append(f"{name}: tables numbered {['%d.%d' % n for n in numbers]}, "
                        f"expected {['%d.%d' % n for n in expected]} (order of appearance)")
    return problems, labels


def _ref_problems(where: str, text: str, labels: dict) -> list[str]:
    out = []
    for m in TABLE_REF.finditer(text):
        number, label = m.groups()
        if label not in labels:
            out.append(f"{where}: {{ref}} to unknown table label {label}")
        elif labels[label] != number:
            out.append(f"{where}: {{ref}} shows Table {number} for {label}, "
                       f"which is Table {labels[label]}")
    return out


def _chapter_cells():
    return {p: json.loads(p.read_text("utf-8"))["cells"] for p in CHAPTERS}


def test_every_caption_opens_with_what_to_see_and_tables_are_numbered_in_order():
    problems, n_tables, n_figures = [], 0, 0
    for path, cells in _chapter_cells().items():
        found, labels = caption_problems(cells, int(path.name[:2]), path.name)
        problems += found
        n_tables += sum(len(CAPTION.findall("".join(c["source"]))) for c in cells
                        if c["cell_type"] == "markdown")
        n_figures += sum("figure" in c.get("metadata", {}).get("mystnb", {}) for c in cells)
    assert not problems, "\n".join(problems)
    assert n_tables > 50 and n_figures > 10        # the book's captions were found at all


def test_table_references_show_the_number_of_their_table():
    chapters = _chapter_cells()
    labels, problems = {}, []
    for path, cells in chapters.items():
        labels.update(caption_problems(cells, int(path.name[:2]), path.name)[1])
    for path, cells in chapters.items():
        for k, c in enumerate(cells):
            if c["cell_type"] == "markdown":
                problems += _ref_problems(f"{path.name} cell {k}", "".join(c["source"]), labels)
    for md in sorted((ROOT / "book").glob("*.md")):
        problems += _ref_problems(md.name, md.read_text("utf-8"), labels)
    assert not problems, "\n".join(problems)


def test_the_checks_catch_what_they_are_meant_to_catch():
    def md(text):
        return {"cell_type": "markdown", "source": [text], "metadata": {}}

    def fig(caption):
        return {"cell_type": "code", "source": ["fig"], "outputs": [],
                "metadata": {"mystnb": {"figure": {"name": "fig-99-x", "caption": caption}}}}

    good = [md("(tab-99-a)=\n**Table 9.1.** What to see: the Fig. 5 count is 1.5 times. Rest."),
            fig("What to see: a tie. The rest.")]
    assert caption_problems(good, 9, "good") == ([], {"tab-99-a": "9.1"})
    bad = [md("(tab-99-b)=\n**Table 9.2.** Counts of the schemes."),
           md("**Table 9.1.** What to see: " + "long " * 70 + "words."),
           md("(tab-99-c)=\nno caption here"),
           fig("Spread of the maxima.")]
    problems, labels = caption_problems(bad, 9, "bad")
    text = "\n".join(problems)
    assert "Table 9.2: caption does not open" in text
    assert "Table 9.1: opening sentence of" in text
    assert "anchor tab-99-c does not label a table caption" in text
    assert "fig-99-x" in text and "expected ['9.1', '9.2']" in text
    refs = _ref_problems("x", "{ref}`Table 9.1 <tab-99-b>` and {ref}`9.3 <tab-99-z>`", labels)
    assert len(refs) == 2 and "which is Table 9.2" in refs[0] and "unknown" in refs[1]
