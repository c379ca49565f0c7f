// The rinslib book on every screen (see rinslib.css): each table of a page in its own
// horizontal scroll box, marked when it has columns beyond the edge; each figure a link to
// its image, so that a tap opens it full size.
(function () {
  "use strict";
  function mark(wrap) {
    var box = wrap.firstElementChild;
    wrap.classList.toggle("rl-scrollable", box.scrollWidth > box.clientWidth + 1);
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
    window.addEventListener("resize", function () { wraps.forEach(mark); });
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
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", setup);
  else setup();
})();
