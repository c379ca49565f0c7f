"""Check the built book in a real browser, page by page, as a reader gets it.

Usage: ``python tools/check_book.py [--html book/_build/html] [--width 1400] [--json]``
(``make check-book``), or ``python tools/check_book.py --page report.html`` for one HTML
file or a folder of HTML files that is not a book (e.g. a ``python -m rinslib report``
page; same checks, MathJax only if the page has it). Serves the built HTML on 127.0.0.1 and opens every page in headless
Chromium (the system browser, ``/usr/bin/chromium``, driven by Playwright). For every page:

* no request leaves 127.0.0.1 (every other request is blocked and reported);
* no console error and no uncaught page error;
* MathJax has typeset every formula: no raw ``$...$``, ``\\(``, ``\\[`` left in the text;
* every image has loaded and has real alt text (not empty, not a file name);
* no element is wider than the content column (horizontal overflow) at the window width;
* every internal link resolves to a file of the build (and its anchor, if it has one);
* the page weight (bytes of every response) is reported.

Screenshots of each page go to ``book/_build/screenshots/``. The exit code is 1 when any
finding is reported (each names the page and the element), 2 on bad usage, else 0.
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

_PAGE_JS = r"""
(width) => {
  const out = {overflow: [], images: [], text: "", links: [], anchors: []};
  const article = document.querySelector("article.bd-article") || document.querySelector("main");
  const limit = article ? article.getBoundingClientRect().right + 1 : width;
  const seen = new Set();
  for (const el of (article ? article.querySelectorAll("*") : [])) {
    const r = el.getBoundingClientRect();
    if (r.width === 0 || r.height === 0) continue;
    let wide = r.right > limit;
    const st = getComputedStyle(el);
    if (!wide && (st.overflowX === "auto" || st.overflowX === "scroll")
        && el.scrollWidth > el.clientWidth + 1) wide = true;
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
  return out;
}
"""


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


def check(root: Path, width: int = 1400, shots: Path | None = None,
          pages: list[Path] | None = None) -> dict:
    from playwright.sync_api import sync_playwright

    server = _serve(root)
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    anchors_cache: dict[Path, set] = {}

    def anchors_of(target: Path) -> set:
        if target not in anchors_cache:
            html = target.read_text(encoding="utf-8", errors="replace")
            anchors_cache[target] = set(re.findall(r'\bid="([^"]+)"', html))
        return anchors_cache[target]

    report = {"pages": {}, "findings": 0}
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=[
            "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
            "--disable-background-networking", "--disable-component-update", "--disable-sync",
            "--proxy-server=127.0.0.1:9", "--proxy-bypass-list=127.0.0.1"])
        for rel in (_pages(root) if pages is None else pages):
            context = browser.new_context(viewport={"width": width, "height": 900})  # no cache
            page = context.new_page()
            found, weight, blocked = [], [0], []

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
            data = page.evaluate(_PAGE_JS, width)
            weight[0] = page.evaluate(
                "() => performance.getEntries().reduce((n, e) => n + (e.decodedBodySize || 0), 0)")
            found += [f"request leaving 127.0.0.1: {u[:120]}" for u in blocked]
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
            if shots is not None:
                out = shots / (rel.as_posix().replace("/", "__").removesuffix(".html") + ".png")
                out.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(out), full_page=True)
            found = [f.encode("utf-8", "replace").decode("utf-8") for f in found]
            report["pages"][rel.as_posix()] = {"weight_bytes": weight[0], "findings": found}
            report["findings"] += len(found)
            context.close()
        browser.close()
    server.shutdown()
    return report


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--html", default="book/_build/html", help="the built book (default: %(default)s)")
    ap.add_argument("--width", type=int, default=1400, help="window width in px (default 1400)")
    ap.add_argument("--page", help="check this HTML file, or every HTML file of this folder, "
                                   "instead of a built book")
    ap.add_argument("--screenshots", default="book/_build/screenshots",
                    help="folder for the page screenshots ('' for none)")
    ap.add_argument("--json", action="store_true", help="print the report as JSON")
    args = ap.parse_args(argv)
    root, pages = Path(args.html), None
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
    if not Path(CHROMIUM).is_file():
        print(f"error: {CHROMIUM} is missing (apt-get install chromium)", file=sys.stderr)
        return 2
    rep = check(root.resolve(), args.width, Path(args.screenshots) if args.screenshots else None,
                pages)
    if args.json:
        print(json.dumps(rep, indent=2))
    else:
        for name, p in rep["pages"].items():
            print(f"{name}: {p['weight_bytes'] / 1e6:.2f} MB, {len(p['findings'])} finding(s)")
            for f in p["findings"]:
                print(f"    {f}")
        print(f"{len(rep['pages'])} pages, {rep['findings']} finding(s)")
    return 1 if rep["findings"] else 0


if __name__ == "__main__":
    sys.exit(main())
