"""Check the built book in a real browser, page by page, as a reader gets it.

Usage: ``python tools/check_book.py [--html book/_build/html] [--width 1400] [--json]``
(``make check-book``), or ``python tools/check_book.py --page report.html`` for one HTML
file or a folder of HTML files that is not a book (e.g. a ``python -m rinslib report``
page; same checks, MathJax only if the page has it), or
``python tools/check_book.py --print-pdf book/_build/book.pdf --html book/_build/singlehtml``
to print a single-page build to PDF (``make pdf``). Serves the built HTML on 127.0.0.1 and
opens every page in headless Chromium (the system browser, ``/usr/bin/chromium``, driven by
Playwright; it never downloads a browser). For every page, at the window width (1400 px):

* no request leaves 127.0.0.1 (every other request is blocked and reported);
* no console error and no uncaught page error;
* MathJax has typeset every formula: no raw ``$...$``, ``\\(``, ``\\[`` left in the text;
* every image has loaded and has real alt text (not empty, not a file name);
* no element is wider than the content column (horizontal overflow) at the window width;
* every internal link resolves to a file of the build (and its anchor, if it has one);
* no progress residue: no progress-bar line and no empty output box in a cell's output;
* the page weight (bytes of every response) is reported.

For the pages of a book (``--html``), besides:

* every figure is a link to its own image (a tap opens it full size);
* every page has the repository button; every chapter (a notebook page) its Binder and
  Colab launch links, its edit link and the issue link, all naming one repository, the
  launch and edit links naming the chapter's own notebook (``notebooks/NAME.ipynb``);
* at a phone's width (``--phone-width``, 390 px): the page does not scroll sideways, no
  element sticks out of the column except inside a table's own scroll box, figures show their
  text at least 7 px high (the figures' smallest font, ``rinslib.report.plotting``, at the
  displayed scale) and the code of a cell wraps at spaces, not inside a token that would
  fit on a line;
* the introduction's answer (``--answer``: selectors, default ``#the-answer``) lies within
  the first 900 px of its page at 1400 x 900;
* each chapter links at least one glossary term, and the first use in its prose of each
  word of ``rinslib.report.glossary.GLOSSARY_TERMS`` (outside code, outputs, formulas,
  headings, tables, figure captions and other links) is a link to its glossary entry
  (``--require-glossary-links``, as ``make check-book`` runs it; without it, notes);
* each chapter opens with its box of computed findings (``.rl-findings``: the generated
  ``book/_generated/chapters/<chapter>.md`` of ``rinslib.report.scorecard``, or
  ``rinslib.report.plotting.findings_box``) above its first figure and table, and folds every
  table taller than a screen (the book's script ``rinslib.js`` folds a computed table taller
  than the window; ``book_table(..., fold=True)`` folds one everywhere) (``--require-layout``; without
  it, notes; ``make check-book`` requires it);
* every reference in prose to another chapter (``chapter 3``, ``chapter "Robust verdicts"``)
  or to a table (``Table 4.5``) is a link (``--require-layout``; without it, notes);
* the whole-book PDF (``book.pdf`` beside the HTML folder) is a PDF of at least one page per
  chapter, when it exists (``--require-pdf``: it must; ``make check-book`` builds it with
  ``make pdf`` when it is missing).

Screenshots of each page go to ``book/_build/screenshots/`` (``phone/`` for the narrow
window). The exit code is 1 when any finding is reported (each names the page and the
element), 2 on bad usage, else 0.
"""
from __future__ import annotations

import argparse
import functools
import http.server
import json
import re
import sys
import threading
from pathlib import Path
from urllib.parse import unquote, urldefrag, urlparse

CHROMIUM = "/usr/bin/chromium"
RAW_MATH = re.compile(r"(?<![\\$])\$[^$\s][^$]*\$|\\\(|\\\[")
SKIP_PAGES = {"genindex.html", "search.html"}
PROGRESS_BAR = re.compile(r"\d+%\|")
DEFAULT_ANSWER = "#the-answer"
FIRST_SCREEN = (1400, 900)
MIN_PHONE_TEXT_PX = 7.0

_PAGE_JS = r"""
(width) => {
  const out = {overflow: [], images: [], text: "", links: [], anchors: []};
  const article = document.querySelector("article.bd-article") || document.querySelector("main");
  const limit = article ? article.getBoundingClientRect().right + 1 : width;
  const seen = new Set();
  const boxes = ".rl-scroll, .pst-scrollable-table-container, mjx-container[display='true'], mjx-container.rl-wide-math";
  for (const el of (article ? article.querySelectorAll("*") : [])) {
    if (el.closest(boxes) && !el.matches(boxes)) continue;
    if (el.closest("mjx-container") && !el.matches("mjx-container")) continue;  // parts of a formula
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    let wide = r.right > limit;
    const st = getComputedStyle(el);
    if (!wide && (st.overflowX === "auto" || st.overflowX === "scroll")
        && el.scrollWidth > el.clientWidth + 1
        && !(el.matches(boxes) && (el.matches("mjx-container") || el.parentElement.classList.contains("rl-scrollable")))) wide = true;
    if (!wide) continue;
    let p = el.parentElement, nested = false;
    while (p) { if (seen.has(p)) { nested = true; break; } p = p.parentElement; }
    seen.add(el);
    if (nested) continue;
    const id = el.id ? "#" + el.id : "";
    const cls = el.className && typeof el.className === "string"
      ? "." + el.className.trim().split(/\s+/).slice(0, 2).join(".") : "";
    out.overflow.push(`${el.tagName.toLowerCase()}${id}${cls} `
      + `(${Math.round(Math.max(r.width, el.scrollWidth))} px, text "${(el.innerText || "").slice(0, 60).replace(/\s+/g, " ")}")`);
  }
  for (const img of document.images) {
    out.images.push({src: img.getAttribute("src") || "", alt: img.getAttribute("alt"),
                     loaded: img.complete && img.naturalWidth > 0});
  }
  const clone = (article || document.body).cloneNode(true);
  for (const el of clone.querySelectorAll("pre, code, script, style, mjx-container, .MathJax, textarea"))
    el.remove();
  out.text = clone.innerText || clone.textContent || "";
  for (const a of document.querySelectorAll("a[href]")) out.links.push(a.getAttribute("href"));
  for (const el of document.querySelectorAll("[id]")) out.anchors.push(el.id);
  out.residue = [];
  for (const o of (article ? article.querySelectorAll(".cell_output .output, .cell_output .stderr") : [])) {
    const text = (o.textContent || "").trim();   // a folded output is not empty
    if (!text && !o.querySelector("img, svg, table, mjx-container, iframe, canvas"))
      out.residue.push(`empty output box (${o.className.trim().split(/\s+/).slice(0, 2).join(".")})`);
    else if (/\d+%\|/.test(text)) out.residue.push(`progress bar line: "${text.split("\n").find(l => /\d+%\|/.test(l)).slice(0, 60)}"`);
  }
  out.unzoomable = [];
  for (const img of (article ? article.querySelectorAll("figure img, div.cell_output img") : [])) {
    const a = img.closest("a");
    if (!a || a.href !== img.src) out.unzoomable.push(img.getAttribute("src").slice(0, 80));
  }
  out.glossary = [...document.querySelectorAll("article a[href*='glossary.html#term-'], article a.reference[href^='#term-']")].length;
  out.external = [...document.querySelectorAll("a[href^='http']")].map(a => a.href);
  out.tall = [];                         // tables taller than a screen, not folded
  for (const t of (article ? article.querySelectorAll("table") : [])) {
    const h = t.getBoundingClientRect().height;
    if (h > innerHeight && !t.closest("details:not([open])")) {
      let e = t.closest(".cell") || t, cap = "";
      for (let k = 0; k < 6 && e && !cap; k++) {
        e = e.previousElementSibling;
        const m = e && (e.textContent || "").match(/Table \d+\.\d+/);
        if (m) cap = m[0];
      }
      out.tall.push(`${cap || "a table"} (${Math.round(h)} px)`);
    }
  }
  const box = article && article.querySelector(".rl-findings");
  const first = article && [...article.querySelectorAll("figure, table")]
    .filter(e => !e.closest("details:not([open])") && !e.closest(".rl-findings"))
    .map(e => e.getBoundingClientRect().top + scrollY).sort((a, b) => a - b)[0];
  out.findings = box ? (first === undefined || box.getBoundingClientRect().top + scrollY < first
                        ? "ok" : "below the first figure or table") : "missing";
  return out;
}
"""

# At a phone's width: sideways scrolling, over-wide elements outside a table's scroll box,
# the displayed scale of the figures and code wrapped inside a token.
_PHONE_JS = r"""
() => {
  const out = {pageWidth: document.documentElement.scrollWidth, window: window.innerWidth,
               overflow: [], figures: [], wraps: [], column: 0};
  const article = document.querySelector("article.bd-article") || document.querySelector("main");
  if (!article) return out;
  out.column = article.getBoundingClientRect().width;
  const limit = Math.min(window.innerWidth, article.getBoundingClientRect().right) + 1;
  const boxes = ".rl-scroll, .pst-scrollable-table-container, mjx-container[display='true'], mjx-container.rl-wide-math";
  for (const el of article.querySelectorAll("*")) {
    if (el.closest(boxes) && !el.matches(boxes)) continue;   // inside a table's or formula's own scroll box
    if (el.closest("mjx-container") && !el.matches("mjx-container")) continue;  // parts of a formula
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    const st = getComputedStyle(el);
    const scrolls = (st.overflowX === "auto" || st.overflowX === "scroll") && el.scrollWidth > el.clientWidth + 1;
    const cued = el.matches("mjx-container") || el.parentElement.classList.contains("rl-scrollable");
    if (r.right > limit || (scrolls && !(el.matches(boxes) && cued))) {
      if (out.overflow.some(o => o.el.contains(el))) continue;
      out.overflow.push({el, text: `${el.tagName.toLowerCase()}${el.className && typeof el.className === "string" ? "." + el.className.trim().split(/\s+/).slice(0, 2).join(".") : ""} (${Math.round(Math.max(r.width, el.scrollWidth))} px, text "${(el.innerText || "").slice(0, 50).replace(/\s+/g, " ")}")`});
    }
  }
  out.overflow = out.overflow.map(o => o.text);
  for (const img of article.querySelectorAll("figure img, div.cell_output img")) {
    if (img.naturalWidth) out.figures.push({src: img.getAttribute("src").slice(0, 80),
                                            scale: img.getBoundingClientRect().width / img.naturalWidth});
  }
  for (const pre of article.querySelectorAll("div.cell_input pre")) {
    const pst = getComputedStyle(pre);
    const width = pre.clientWidth - parseFloat(pst.paddingLeft) - parseFloat(pst.paddingRight);
    const walker = document.createTreeWalker(pre, NodeFilter.SHOW_TEXT);
    const chars = [];
    for (let n = walker.nextNode(); n; n = walker.nextNode())
      for (let i = 0; i < n.data.length; i++) chars.push([n, i]);
    const range = document.createRange();
    let prevTop = null, token = "", tokenStart = 0;
    const text = chars.map(([n, i]) => n.data[i]).join("");
    for (let k = 0; k < chars.length; k++) {
      const c = text[k];
      if (c === "\n") { prevTop = null; continue; }
      range.setStart(chars[k][0], chars[k][1]); range.setEnd(chars[k][0], chars[k][1] + 1);
      const rects = range.getClientRects();
      if (!rects.length) continue;
      const top = rects[0].top;
      if (prevTop !== null && top > prevTop + 2 && !/\s/.test(text[k - 1]) && !/\s/.test(c)) {
        let a = k, b = k;
        while (a > 0 && !/\s/.test(text[a - 1])) a--;
        while (b < text.length && !/\s/.test(text[b])) b++;
        range.setStart(chars[a][0], chars[a][1]); range.setEnd(chars[b - 1][0], chars[b - 1][1] + 1);
        let w = 0; for (const r of range.getClientRects()) w += r.width;
        if (w < width) out.wraps.push(text.slice(a, b).slice(0, 60));
      }
      prevTop = top;
    }
    if (out.wraps.length > 20) break;
  }
  return out;
}
"""


# The first use of each glossary word in a chapter's prose (not its code, outputs, formulas,
# headings, captions of figures or tables, or the text of another link) is a glossary link.
_GLOSSARY_JS = r"""
(terms) => {
  const article = document.querySelector("article.bd-article") || document.querySelector("main");
  if (!article) return [];
  const skip = "pre, code, script, style, mjx-container, .MathJax, h1, h2, h3, h4, h5, h6, "
             + "figcaption, table, .cell_output, .headerlink, nav, a:not([href*='#term-'])";
  const starts = [], nodes = [];
  let text = "";
  const walker = document.createTreeWalker(article, NodeFilter.SHOW_TEXT, {acceptNode: n =>
    n.parentElement && n.parentElement.closest(skip) ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT});
  for (let n = walker.nextNode(); n; n = walker.nextNode()) { starts.push(text.length); nodes.push(n); text += n.data; }
  const out = [];
  for (const [pattern, term] of terms) {
    const m = new RegExp(pattern).exec(text);
    if (!m) continue;
    let k = 0;
    while (k + 1 < starts.length && starts[k + 1] <= m.index) k++;
    if (!nodes[k].parentElement.closest("a[href*='#term-']"))
      out.push(`first use of "${term}" not linked to the glossary: "...${text.slice(Math.max(0, m.index - 40), m.index + m[0].length + 20).replace(/\s+/g, " ")}..."`);
  }
  return out;
}
"""


# A reference to another chapter or to a table, in prose, that is not a link (a table's own
# caption label, the text of links, code, outputs, tables and figure captions aside).
_PLAIN_REFS_JS = r"""
() => {
  const article = document.querySelector("article.bd-article") || document.querySelector("main");
  if (!article) return [];
  const skip = "pre, code, script, style, mjx-container, .MathJax, h1, h2, h3, h4, h5, h6, "
             + "figcaption, table, .cell_output, .headerlink, nav, a";
  const out = [];
  const rx = /\bchapters? "[^"]+"|\bchapter \d+\b(?!\.\d)|\bTables? \d+\.\d+\b/g;
  const walker = document.createTreeWalker(article, NodeFilter.SHOW_TEXT, {acceptNode: n =>
    n.parentElement && n.parentElement.closest(skip) ? NodeFilter.FILTER_REJECT : NodeFilter.FILTER_ACCEPT});
  for (let n = walker.nextNode(); n; n = walker.nextNode()) {
    const strong = n.parentElement.closest("strong");
    if (strong && /^Table \d+\.\d+\.?$/.test(strong.textContent.trim())) continue;  // a caption's label
    for (const m of n.data.replace(/\s+/g, " ").matchAll(rx)) out.push(m[0]);
  }
  return out;
}
"""


def _glossary_terms() -> list:
    """``[[JavaScript pattern, term], ...]`` of the words a chapter links at first use."""
    try:
        from rinslib.report.glossary import GLOSSARY_TERMS, term_pattern
    except ImportError:                      # run outside the project's environment
        return []
    return [[term_pattern(p), t] for p, t in GLOSSARY_TERMS]


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def _serve(root: Path):
    handler = functools.partial(_Quiet, directory=str(root))
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def _pages(root: Path) -> list[Path]:
    pages = []
    for p in sorted(root.rglob("*.html")):
        rel = p.relative_to(root)
        if rel.parts[0].startswith("_") or rel.name in SKIP_PAGES:
            continue
        head = p.read_text(encoding="utf-8", errors="replace")[:600].lower()
        if 'http-equiv="refresh"' in head:
            continue  # a redirect stub (index.html -> the root page); its target is a page
        pages.append(rel)
    return pages


def _alt_is_real(alt: str | None, src: str) -> bool:
    if not alt or not alt.strip():
        return False
    a = alt.strip()
    return not (a == src or re.search(r"\.(png|jpe?g|svg|gif)$", a, re.I) or "/" in a)


def _link_findings(root: Path, page: Path, links, anchors_of) -> list[str]:
    out = []
    for href in links:
        if not href or href.startswith(("mailto:", "javascript:")):
            continue
        u = urlparse(href)
        if u.scheme or u.netloc:
            continue  # external links are not followed (nothing leaves the machine)
        path, frag = urldefrag(href)
        target = (root / page.parent / unquote(path)).resolve() if path else (root / page).resolve()
        if target.is_dir():
            target = target / "index.html"
        if not target.is_file():
            out.append(f"broken link {href!r}")
            continue
        if frag and target.suffix == ".html" and frag not in anchors_of(target):
            out.append(f"link {href!r}: no anchor #{frag}")
    return out


def _loose_pages(target: Path) -> tuple[Path, list[Path]]:
    """The served root and the pages of ``--page``: one HTML file, or every one in a folder."""
    if target.is_file():
        return target.parent, [Path(target.name)]
    return target, [p.relative_to(target) for p in sorted(target.rglob("*.html"))]


REPO_LINK = re.compile(r"^https://github\.com/([^/?#]+)/([^/?#]+)/?$")
LAUNCH_LINKS = {
    "binder": re.compile(r"^https://mybinder\.org/v2/gh/([^/]+)/([^/]+)/[^?]+\?urlpath=lab/tree/(\S+)$"),
    "colab": re.compile(r"^https://colab\.research\.google\.com/github/([^/]+)/([^/]+)/blob/[^/]+/(\S+)$"),
    "edit": re.compile(r"^https://github\.com/([^/]+)/([^/]+)/edit/[^/]+/(\S+)$"),
    "issues": re.compile(r"^https://github\.com/([^/]+)/([^/]+)/issues/new\b()"),
}
LAUNCH_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=127.0.0.1"]


def _repository_findings(rel: Path, links: list[str], repo_root: Path | None):
    """The repository button on every page; the launch, edit and issue links of a chapter."""
    out, repos = [], set()
    for url in links:
        m = REPO_LINK.match(url)
        if m:
            repos.add(m.groups())
    if not repos:
        out.append("no repository link")
    chapter = rel.parts[0] == "notebooks"
    for kind, pattern in LAUNCH_LINKS.items():
        hits = [m for m in map(pattern.match, links) if m]
        if not hits:
            if chapter:
                out.append(f"no {kind} link")
            continue
        for m in hits:
            repos.add(m.groups()[:2])
            target = m.group(3)
            if chapter and kind != "issues":
                want = rel.with_suffix(".ipynb").as_posix()
                if target != want:
                    out.append(f"{kind} link names {target!r}, not the chapter's {want!r}")
                elif repo_root is not None and not (repo_root / want).is_file():
                    out.append(f"{kind} link: {want} is not a file of the repository")
    if len(repos) > 1:
        out.append(f"links name several repositories: {sorted('/'.join(r) for r in repos)}")
    return out, repos


def _phone_findings(data: dict, min_text_pt: float, dpi: float) -> list[str]:
    out = []
    if data["pageWidth"] > data["window"] + 1:
        out.append(f"phone: the page scrolls sideways ({data['pageWidth']} px in a "
                   f"{data['window']} px window)")
    out += [f"phone: overflow: {o}" for o in data["overflow"]]
    for f in data["figures"]:
        px = min_text_pt / 72 * dpi * f["scale"]
        if px < MIN_PHONE_TEXT_PX - 0.05:
            out.append(f"phone: figure text {px:.1f} px high (< {MIN_PHONE_TEXT_PX:g}): {f['src']}")
    out += [f"phone: code wrapped inside the token {w!r}" for w in data["wraps"]]
    return out


def _figure_scale():
    """The smallest font (pt) and the resolution (dpi) of the book's figures."""
    try:
        from rinslib.report.plotting import BOOK_DPI, BOOK_FONT_PT
    except ImportError:                      # run outside the project's environment
        return 10.0, 150.0
    return BOOK_FONT_PT, BOOK_DPI


def pdf_findings(pdf: Path, chapters: int) -> list[str]:
    """The whole-book PDF: a PDF with at least one page per chapter."""
    if not pdf.is_file():
        return [f"{pdf}: missing (make pdf)"]
    data = pdf.read_bytes()
    if not data.startswith(b"%PDF-"):
        return [f"{pdf}: not a PDF"]
    pages = len(re.findall(rb"/Type\s*/Page(?![s\w])", data))
    if pages < max(1, chapters):
        return [f"{pdf}: {pages} page(s) for {chapters} chapters"]
    return []


def check(root: Path, width: int = 1400, shots: Path | None = None,
          pages: list[Path] | None = None, *, book: bool | None = None, phone_width: int = 390,
          answer: str | None = DEFAULT_ANSWER, require_glossary: bool = False,
          require_pdf: bool = False, require_layout: bool = False) -> dict:
    """Every check of the module docstring; ``book`` (default: ``pages`` not given) adds the
    book's own. Returns ``{"pages": {page: {"weight_bytes", "findings", "notes"}},
    "findings": n, "notes": [...]}``."""
    from playwright.sync_api import sync_playwright

    book = pages is None if book is None else book
    server = _serve(root)
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    anchors_cache: dict[Path, set] = {}
    repo_root = root.parents[2] if book and len(root.parents) > 2 and \
        (root.parents[2] / "notebooks").is_dir() else None
    min_pt, dpi = _figure_scale()
    terms = _glossary_terms()

    def anchors_of(target: Path) -> set:
        if target not in anchors_cache:
            html = target.read_text(encoding="utf-8", errors="replace")
            anchors_cache[target] = set(re.findall(r'\bid="([^"]+)"', html))
        return anchors_cache[target]

    report = {"pages": {}, "findings": 0, "notes": []}
    all_repos, unlinked = set(), []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=LAUNCH_ARGS)

        def visit(rel, w, h=900):
            context = browser.new_context(viewport={"width": w, "height": h})  # no cache
            page = context.new_page()
            found, blocked = [], []

            def route(r, request=None):  # playwright passes (route, request)
                # ``blocked`` is this page's list: the handler runs while this page loads
                if r.request.url.startswith(base) or r.request.url.startswith("data:"):
                    r.continue_()
                else:
                    blocked.append(r.request.url)
                    r.abort()

            page.route("**/*", route)
            page.on("console", lambda m, f=found: f.append(f"console {m.type}: {m.text[:200]}")
                    if m.type == "error" else None)
            page.on("pageerror", lambda e, f=found: f.append(f"page error: {str(e)[:200]}"))
            page.goto(base + rel.as_posix(), wait_until="load")
            page.evaluate("() => (window.MathJax && MathJax.startup && MathJax.startup.promise)"
                          " ? MathJax.startup.promise : null")
            page.wait_for_timeout(200)
            found += [f"request leaving 127.0.0.1: {u[:120]}" for u in blocked]
            return context, page, found

        for rel in (_pages(root) if pages is None else pages):
            context, page, found = visit(rel, width)
            notes = []
            data = page.evaluate(_PAGE_JS, width)
            weight = page.evaluate(
                "() => performance.getEntries().reduce((n, e) => n + (e.decodedBodySize || 0), 0)")
            for m in RAW_MATH.finditer(data["text"]):
                s = data["text"][max(0, m.start() - 30): m.end() + 30].replace("\n", " ")
                found.append(f"untypeset math: ...{s}...")
            for img in data["images"]:
                if not img["loaded"]:
                    found.append(f"image not loaded: {img['src'][:100]}")
                if not _alt_is_real(img["alt"], img["src"]):
                    found.append(f"image without real alt text: {img['src'][:80]} (alt {img['alt']!r})")
            found += [f"overflow: {o}" for o in data["overflow"]]
            found += _link_findings(root, rel, data["links"], anchors_of)
            found += data["residue"]
            if book:
                found += [f"figure without a link to its image: {src}" for src in data["unzoomable"]]
                more, repos = _repository_findings(rel, data["external"], repo_root)
                found += more
                all_repos |= repos
                if rel.parts[0] == "notebooks":
                    if not data["glossary"]:
                        (found if require_glossary else notes).append("links no glossary term")
                        unlinked.append(rel.as_posix())
                    first = page.evaluate(_GLOSSARY_JS, terms)
                    (found if require_glossary else notes).extend(first)
                    if first and data["glossary"]:
                        unlinked.append(rel.as_posix())
                    if data["findings"] != "ok":
                        (found if require_layout else notes).append(
                            f"the box of findings (.rl-findings) is {data['findings']}")
                    (found if require_layout else notes).extend(
                        f"not folded, taller than a screen: {t}" for t in data["tall"])
                plain = page.evaluate(_PLAIN_REFS_JS)
                (found if require_layout else notes).extend(
                    f"a reference that is not a link: {r!r}" for r in dict.fromkeys(plain))
                for sel in (answer.split(",") if answer and rel.as_posix() == "intro.html" else ()):
                    sel = sel.strip()
                    box = page.evaluate("(sel) => { const e = document.querySelector(sel);"
                                        " if (!e) return null; const r = e.getBoundingClientRect();"
                                        " return [r.top + scrollY, r.bottom + scrollY]; }", sel)
                    if box is None:
                        found.append(f"the answer ({sel}) is not on the page")
                    elif box[0] < 0 or box[1] > FIRST_SCREEN[1]:
                        found.append(f"the answer ({sel}) spans {box[0]:.0f}-{box[1]:.0f} px, "
                                     f"not within the first screen ({FIRST_SCREEN[1]} px)")
            if shots is not None:
                out = shots / (rel.as_posix().replace("/", "__").removesuffix(".html") + ".png")
                out.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(out), full_page=True)
            context.close()
            if book and phone_width:
                context, page, phone_found = visit(rel, phone_width, 844)
                found += [f for f in phone_found if f not in found]
                found += _phone_findings(page.evaluate(_PHONE_JS), min_pt, dpi)
                if shots is not None:
                    out = shots / "phone" / (rel.as_posix().replace("/", "__").removesuffix(".html") + ".png")
                    out.parent.mkdir(parents=True, exist_ok=True)
                    page.screenshot(path=str(out), full_page=True)
                context.close()
            found = [f.encode("utf-8", "replace").decode("utf-8") for f in found]
            report["pages"][rel.as_posix()] = {"weight_bytes": weight, "findings": found,
                                               "notes": notes}
            report["findings"] += len(found)
        browser.close()
    server.shutdown()
    if book:
        if len(all_repos) > 1:
            report["notes"].append(f"pages name several repositories: {sorted('/'.join(r) for r in all_repos)}")
            report["findings"] += 1
        pdf = root.parent / "book.pdf"
        if pdf.is_file() or require_pdf:
            chapters = sum(1 for r in report["pages"] if r.startswith("notebooks/"))
            bad = pdf_findings(pdf, chapters)
            report["notes"] += bad or [f"{pdf.name}: a PDF of at least {chapters} pages"]
            report["findings"] += len(bad)
        else:
            report["notes"].append(f"{pdf.name} not built (make pdf), not checked")
        if unlinked and not require_glossary:
            report["notes"].append(f"{len(unlinked)} chapter(s) link no glossary term or not "
                                   f"each word's first use (findings with "
                                   f"--require-glossary-links): {', '.join(unlinked)}")
        if not terms:
            report["notes"].append("the glossary words (rinslib.report.glossary) could not be "
                                   "imported: their first uses were not checked")
    return report


def print_pdf(root: Path, out: Path, page: str = "index.html") -> int:
    """Print one page of a build (a single-page HTML book) to ``out`` with the system
    Chromium, after MathJax has typeset it and every image has loaded; returns the bytes."""
    from playwright.sync_api import sync_playwright

    stub = re.search(r'http-equiv="refresh"[^>]*url=([^"\s]+)',
                     (root / page).read_text(encoding="utf-8", errors="replace")[:600], re.I)
    page = stub.group(1) if stub else page   # the root page, not its redirect stub
    server = _serve(root)
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=CHROMIUM, args=LAUNCH_ARGS)
            context = browser.new_context(viewport={"width": 1400, "height": 900})
            p = context.new_page()
            p.route("**/*", lambda r, request=None: r.continue_()
                    if r.request.url.startswith((base, "data:")) else r.abort())
            p.goto(base + page, wait_until="load", timeout=600_000)
            p.evaluate("() => (window.MathJax && MathJax.startup && MathJax.startup.promise)"
                       " ? MathJax.startup.promise : null")
            p.evaluate("() => Promise.all([...document.images].map(i => i.complete ? null :"
                       " new Promise(r => { i.onload = i.onerror = r; })))")
            # folded outputs (tables a chapter keeps closed) are printed open, folded code not
            p.evaluate("() => document.querySelectorAll('details.below-input, details.rl-fold')"
                       ".forEach(d => { d.open = true; })")
            p.emulate_media(media="print")
            out.parent.mkdir(parents=True, exist_ok=True)
            p.pdf(path=str(out), format="A4", print_background=True, outline=True,
                  margin={"top": "15mm", "bottom": "15mm", "left": "12mm", "right": "12mm"})
            browser.close()
    finally:
        server.shutdown()
    return out.stat().st_size


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--html", default="book/_build/html", help="the built book (default: %(default)s)")
    ap.add_argument("--width", type=int, default=1400, help="window width in px (default 1400)")
    ap.add_argument("--phone-width", type=int, default=390,
                    help="narrow window of the book's phone checks in px (default 390; 0: none)")
    ap.add_argument("--page", help="check this HTML file, or every HTML file of this folder, "
                                   "instead of a built book")
    ap.add_argument("--answer", default=DEFAULT_ANSWER,
                    help="CSS selectors (comma-separated) of the introduction's answer and its "
                         "figure, each of which must lie within its first screen (default "
                         "%(default)s; '' for none)")
    ap.add_argument("--require-glossary-links", action="store_true",
                    help="a chapter that links no glossary term, or does not link the first "
                         "use of each glossary word, is a finding (else a note)")
    ap.add_argument("--require-layout", action="store_true",
                    help="a chapter without its box of findings (.rl-findings) above its first "
                         "figure and table, or with a table taller than a screen not folded, "
                         "is a finding (else a note)")
    ap.add_argument("--require-pdf", action="store_true",
                    help="book.pdf beside the HTML folder must exist (make pdf)")
    ap.add_argument("--print-pdf", metavar="OUT",
                    help="print index.html of --html (a single-page build) to this PDF file "
                         "instead of checking")
    ap.add_argument("--screenshots", default="book/_build/screenshots",
                    help="folder for the page screenshots ('' for none)")
    ap.add_argument("--json", action="store_true", help="print the report as JSON")
    args = ap.parse_args(argv)
    root, pages = Path(args.html), None
    if not Path(CHROMIUM).is_file():
        print(f"error: {CHROMIUM} is missing (apt-get install chromium)", file=sys.stderr)
        return 2
    if args.print_pdf is not None:
        if not (root / "index.html").is_file():
            print(f"error: --html {root}: no index.html there (jupyter-book build --builder "
                  "singlehtml first)", file=sys.stderr)
            return 2
        out = Path(args.print_pdf)
        if out.suffix != ".pdf" or not out.parent.is_dir() and out.parent.exists():
            print(f"error: --print-pdf {out}: not a .pdf path", file=sys.stderr)
            return 2
        size = print_pdf(root.resolve(), out)
        bad = pdf_findings(out, 1)
        print(f"{out}: {size / 1e6:.1f} MB" + (f" ({'; '.join(bad)})" if bad else ""))
        return 1 if bad else 0
    if args.page is not None:
        target = Path(args.page)
        if not (target.is_file() and target.suffix == ".html") and not target.is_dir():
            print(f"error: --page {target}: not an HTML file or a folder", file=sys.stderr)
            return 2
        root, pages = _loose_pages(target.resolve())
        if not pages:
            print(f"error: --page {target}: no HTML file there", file=sys.stderr)
            return 2
    elif not (root / "index.html").is_file():
        print(f"error: --html {root}: no built book there (run make book first)", file=sys.stderr)
        return 2
    rep = check(root.resolve(), args.width, Path(args.screenshots) if args.screenshots else None,
                pages, phone_width=args.phone_width, answer=args.answer or None,
                require_glossary=args.require_glossary_links, require_pdf=args.require_pdf,
                require_layout=args.require_layout)
    if args.json:
        print(json.dumps(rep, indent=2))
    else:
        for name, p in rep["pages"].items():
            print(f"{name}: {p['weight_bytes'] / 1e6:.2f} MB, {len(p['findings'])} finding(s)")
            for f in p["findings"]:
                print(f"    {f}")
            for f in p["notes"]:
                print(f"    note: {f}")
        for f in rep["notes"]:
            print(f"note: {f}")
        print(f"{len(rep['pages'])} pages, {rep['findings']} finding(s)")
    return 1 if rep["findings"] else 0


if __name__ == "__main__":
    sys.exit(main())
