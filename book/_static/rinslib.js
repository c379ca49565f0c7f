// The rinslib book on every screen (see rinslib.css): each table of a page in its own
// horizontal scroll box, marked when it has columns beyond the edge, and folded when it is
// a computed table taller than the window; each figure a link to its image, so that a tap
// opens it full size.
(function () {
  "use strict";
  function mark(wrap) {
    var box = wrap.firstElementChild;
    wrap.classList.toggle("rl-scrollable", box.scrollWidth > box.clientWidth + 1);
  }
  // Code cells: every word (a run of characters without white space, possibly over several
  // highlighted tokens) in one span that does not break; the text itself is unchanged.
  function words(pre) {
    var nodes = Array.prototype.slice.call(pre.childNodes), word = null;
    pre.textContent = "";
    nodes.forEach(function (node) {
      var text = node.textContent;
      text.split(/(\s+)/).forEach(function (part) {
        if (!part) return;
        var piece = node.nodeType === 3 ? document.createTextNode(part) : node.cloneNode(false);
        if (node.nodeType !== 3) piece.textContent = part;
        if (/^\s+$/.test(part)) { word = null; pre.appendChild(piece); return; }
        if (!word) { word = document.createElement("span"); word.className = "rl-word"; pre.appendChild(word); }
        word.appendChild(piece);
      });
    });
    var st = getComputedStyle(pre);
    var line = pre.clientWidth - parseFloat(st.paddingLeft) - parseFloat(st.paddingRight);
    pre.querySelectorAll("span.rl-word").forEach(function (w) {  // longer than a line: may break
      if (w.getBoundingClientRect().width > line) w.style.whiteSpace = "pre-wrap";
    });
  }
  // A computed table taller than the window is folded: a button names it (the "Table N.M"
  // of its caption, which stays visible above it, and its rows); print shows it open.
  function label(el) {
    var e = el.closest(".cell") || el;
    for (var k = 0; k < 6 && e; k++) {
      e = e.previousElementSibling;
      var m = e && (e.textContent || "").match(/Table \d+\.\d+/);
      if (m) return m[0];
    }
    return "the table";
  }
  function fold(wrap) {
    var table = wrap.querySelector("table");
    if (!table || !wrap.closest("div.cell_output") || wrap.closest("details")) return;
    if (table.getBoundingClientRect().height <= window.innerHeight) return;
    var body = table.tBodies.length ? table.tBodies[0] : table;
    var details = document.createElement("details");
    var summary = document.createElement("summary");
    details.className = "rl-fold";
    summary.textContent = "Show " + label(wrap) + " (" + body.rows.length + " rows)";
    wrap.parentNode.insertBefore(details, wrap);
    details.appendChild(summary);
    details.appendChild(wrap);
    details.addEventListener("toggle", function () { mark(wrap); });
  }
  function setup() {
    var article = document.querySelector("article.bd-article") || document.querySelector("main");
    if (!article) return;
    var wraps = [];
    article.querySelectorAll("table").forEach(function (table) {
      if (table.closest(".rl-scroll, .pst-scrollable-table-container")) {
        var pst = table.closest(".pst-scrollable-table-container");
        if (pst && !pst.parentElement.classList.contains("rl-table-wrap")) {
          var outer0 = document.createElement("div");
          outer0.className = "rl-table-wrap";
          pst.parentNode.insertBefore(outer0, pst);
          outer0.appendChild(pst);
          wraps.push(outer0);
        }
        return;
      }
      var outer = document.createElement("div");
      var box = document.createElement("div");
      outer.className = "rl-table-wrap";
      box.className = "rl-scroll";
      table.parentNode.insertBefore(outer, table);
      outer.appendChild(box);
      box.appendChild(table);
      wraps.push(outer);
    });
    wraps.forEach(mark);
    wraps.forEach(fold);
    window.addEventListener("resize", function () { wraps.forEach(mark); });
    article.querySelectorAll("div.cell_input div.highlight pre").forEach(words);
    article.querySelectorAll("figure img, div.cell_output img").forEach(function (img) {
      if (img.closest("a")) return;
      var a = document.createElement("a");
      a.href = img.getAttribute("src");
      a.className = "rl-zoom";
      a.title = "open the figure full size";
      img.parentNode.insertBefore(a, img);
      a.appendChild(img);
    });
  }
  // An inline formula wider than the column scrolls inside its own box, as display ones do.
  function wideMath() {
    var article = document.querySelector("article.bd-article");
    if (!article) return;
    article.querySelectorAll("mjx-container:not([display='true'])").forEach(function (m) {
      if (m.getBoundingClientRect().width > article.clientWidth) m.classList.add("rl-wide-math");
    });
  }
  window.addEventListener("load", function () {
    if (window.MathJax && MathJax.startup && MathJax.startup.promise) MathJax.startup.promise.then(wideMath);
  });
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", setup);
  else setup();
})();
