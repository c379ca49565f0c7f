"""Shared plotting style for the book's figures (matplotlib).

``scheme_label(s)`` names a scheme with its option number, alias and provenance status, so
that no figure can show a reconstruction without saying so; ``OPTION_STYLES`` gives every
option the same colour, line style and marker in every chapter (a colour-blind-safe palette,
Okabe & Ito 2008, whose series stay apart in grayscale by their line styles and markers),
``scheme_style(s)`` the keyword arguments of a scheme's line; ``use_book_style()`` sets the
figure style (150 dpi, 7 in wide, every text :data:`BOOK_FONT_PT`, readable on a phone) and the pandas display options (no truncated table); ``band_plot`` draws a fast
oscillation as its min-max band and its mean; ``book_table(df)`` renders a table that fits
the content column (``fold=True``: folded when taller than a screen); ``findings_box`` the
box of computed findings at the top of a chapter; ``clip_noise`` shows exact zeros as zeros.
"""
from __future__ import annotations

import matplotlib

from ..schemes import Scheme

__all__ = ["OPTION_COLORS", "OPTION_STYLES", "OTHER_COLORS", "BOOK_DPI", "BOOK_FIG_WIDTH",
           "MIN_TEXT_PT", "BOOK_FONT_PT", "PHONE_COLUMN_PX", "MIN_PHONE_TEXT_PX", "scheme_label",
           "scheme_color", "scheme_style", "use_book_style", "min_text_pt", "band_plot",
           "clip_noise", "book_table", "findings_box", "group_letters",
           "INDICATOR_SHORT_LABELS"]

OPTION_STYLES = {
    1: {"color": "#0072B2", "linestyle": "-", "marker": "o"},            # blue
    2: {"color": "#E69F00", "linestyle": "--", "marker": "s"},           # orange
    3: {"color": "#009E73", "linestyle": "-.", "marker": "^"},           # bluish green
    4: {"color": "#CC79A7", "linestyle": ":", "marker": "D"},            # reddish purple
    5: {"color": "#D55E00", "linestyle": (0, (6, 1.5, 1, 1.5, 1, 1.5)), "marker": "v"},  # vermillion
}
"""The line of each option (1-5) in every figure of the book: an Okabe-Ito colour, a line
style and a marker, pairwise different, so that two options never look alike in grayscale
or to a colour-blind reader."""

OPTION_COLORS = {o: st["color"] for o, st in OPTION_STYLES.items()}
"""The colour of each option (1-5) in every figure of the book."""

OTHER_COLORS = ("#000000", "#56B4E9", "#777777")
"""Colours of schemes that are not Options 1-5 (designed or user schemes), in order: black,
sky blue, grey (their grey levels differ from each other and from the options')."""

_OTHER_STYLES = ((0, (3, 1)), (0, (1, 1)), (0, (8, 2)))
_OTHER_MARKERS = ("X", "P", "*")


def scheme_label(scheme: Scheme, short: bool = False) -> str:
    """The label of a scheme in tables and figures, with its provenance status.

    Parameters
    ----------
    scheme : Scheme
        A catalogue or user scheme.
    short : bool
        ``True``: ``'Option 2'`` (catalogue) or the name (user schemes), without status.

    Returns
    -------
    str
        E.g. ``'Option 2 (improved-16, reconstructed)'``; user schemes by name and status.
    """
    alias = scheme.aliases[0] if scheme.aliases else scheme.name
    if scheme.option is None:
        return scheme.name if short else f"{scheme.name} ({scheme.status})"
    if short:
        return f"Option {scheme.option}"
    return f"Option {scheme.option} ({alias}, {scheme.status})"


def scheme_color(scheme: Scheme, index: int = 0) -> str:
    """The figure colour of a scheme.

    Parameters
    ----------
    scheme : Scheme
        A catalogue or user scheme.
    index : int
        For a scheme that is not one of Options 1-5: its place among such schemes in the
        figure (0, 1, ...), which picks one of :data:`OTHER_COLORS`.

    Returns
    -------
    str
        Hex colour of its option (:data:`OPTION_COLORS`), else of :data:`OTHER_COLORS`.
    """
    return scheme_style(scheme, index)["color"]


def scheme_style(scheme: Scheme, index: int = 0) -> dict:
    """The line of a scheme: colour, line style and marker.

    Parameters
    ----------
    scheme : Scheme
        A catalogue or user scheme.
    index : int
        For a scheme that is not one of Options 1-5: its place among such schemes in the
        figure (0, 1, ...).

    Returns
    -------
    dict
        ``{"color", "linestyle", "marker"}``, keyword arguments of ``Axes.plot``
        (:data:`OPTION_STYLES`; other schemes get one of :data:`OTHER_COLORS` with a dash
        pattern and a marker that no option uses).
    """
    if scheme.option in OPTION_STYLES:
        return dict(OPTION_STYLES[scheme.option])
    k = index % len(OTHER_COLORS)
    return {"color": OTHER_COLORS[k], "linestyle": _OTHER_STYLES[k], "marker": _OTHER_MARKERS[k]}


BOOK_DPI = 150
"""Resolution of the book's figures (``figure.dpi`` and ``savefig.dpi``)."""

BOOK_FIG_WIDTH = 7.0
"""Width (in) of a full-column figure: the content column is about 750 px wide."""

PHONE_COLUMN_PX = 374
"""Width (CSS px) of the content column at a 390 px wide phone window (measured in the built
book, whose narrow-screen style leaves 8 px on either side); a figure image is shown at this
width there, whatever its width in pixels."""

MIN_PHONE_TEXT_PX = 7.0
"""The smallest text height (CSS px) a figure may show at :data:`PHONE_COLUMN_PX`."""


def min_text_pt(width_in: float = BOOK_FIG_WIDTH) -> float:
    """The smallest font size (pt) that is still :data:`MIN_PHONE_TEXT_PX` on a phone.

    A figure ``width_in`` wide is shown :data:`PHONE_COLUMN_PX` wide on a 390 px phone, so
    text of ``s`` pt appears ``s / 72 * PHONE_COLUMN_PX / width_in`` px high.

    Parameters
    ----------
    width_in : float
        Figure width (in).

    Returns
    -------
    float
        The font size (pt), rounded up to a half point.
    """
    import math

    return math.ceil(2 * MIN_PHONE_TEXT_PX * 72 * width_in / PHONE_COLUMN_PX) / 2


MIN_TEXT_PT = min_text_pt(BOOK_FIG_WIDTH)
"""The smallest font size (pt) that is still readable on a phone in a full-column figure."""

BOOK_FONT_PT = max(10.0, MIN_TEXT_PT)
"""The font size (pt) of every text of the book's figures (ticks, labels, legends, titles):
at least :data:`MIN_TEXT_PT`, so that a figure whose saved image (tight bounding box) is up
to ``BOOK_FONT_PT * PHONE_COLUMN_PX / (72 * MIN_PHONE_TEXT_PX)`` in wide is readable on a
phone."""


def use_book_style() -> None:
    """Set the book's figure and table style (matplotlib and pandas).

    Matplotlib: 150 dpi, a 7 in wide default figure, every font :data:`BOOK_FONT_PT`
    (readable on a phone), light grid, the colour-blind-safe colour
    cycle of :data:`OPTION_STYLES` with a line style each. Pandas: tables are never
    truncated (``display.max_rows``, ``display.max_columns`` and ``display.max_colwidth``
    set to ``None``).

    Returns
    -------
    None
        ``matplotlib.rcParams`` and the pandas display options are updated in place.
    """
    import pandas as pd
    from cycler import cycler

    pt = BOOK_FONT_PT
    styles = [OPTION_STYLES[o] for o in sorted(OPTION_STYLES)]
    matplotlib.rcParams.update({
        "figure.dpi": BOOK_DPI, "savefig.dpi": BOOK_DPI,
        "figure.figsize": (BOOK_FIG_WIDTH, 3.5),
        "axes.grid": True, "grid.alpha": 0.3, "axes.spines.top": False,
        "axes.spines.right": False, "legend.frameon": False, "font.size": pt,
        "axes.titlesize": pt, "axes.labelsize": pt, "xtick.labelsize": pt,
        "ytick.labelsize": pt, "legend.fontsize": pt, "legend.title_fontsize": pt,
        "figure.titlesize": pt + 1, "figure.labelsize": pt,
        "axes.prop_cycle": cycler(color=[st["color"] for st in styles])
        + cycler(linestyle=[st["linestyle"] for st in styles]),
    })
    pd.set_option("display.max_rows", None, "display.max_columns", None,
                  "display.max_colwidth", None)


def band_plot(ax, t, values, bins: int = 160, label=None, **style):
    """A fast oscillation as its band (min to max) and its mean, per time bin.

    A curve that oscillates faster than the panel can resolve would fill a solid block;
    instead the time axis is cut into ``bins`` equal bins and each bin is drawn as the
    range of the values in it (a light band) with their mean (a line).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
    t : array_like, shape (n,)
        Times (increasing).
    values : array_like, shape (n,) or (runs, n)
        One curve or several (e.g. Monte Carlo runs): the band spans every curve in the bin,
        the line is the mean over the curves and the bin.
    bins : int
        Number of time bins (about the panel's width in pixels or fewer); a curve with fewer
        samples is drawn as it is, its band the range over the curves.
    label : str, optional
        Legend label of the line.
    **style
        Keyword arguments of the line (e.g. :func:`scheme_style`); the band takes its colour.

    Returns
    -------
    matplotlib.lines.Line2D
        The mean line.
    """
    import numpy as np

    t = np.asarray(t, dtype=float)
    v = np.atleast_2d(np.asarray(values, dtype=float))
    n = t.size
    if n > bins:
        edges = np.linspace(0, n, bins + 1).astype(int)
        tm = np.array([t[a:b].mean() for a, b in zip(edges[:-1], edges[1:])])
        lo = np.array([v[:, a:b].min() for a, b in zip(edges[:-1], edges[1:])])
        hi = np.array([v[:, a:b].max() for a, b in zip(edges[:-1], edges[1:])])
        mean = np.array([v[:, a:b].mean() for a, b in zip(edges[:-1], edges[1:])])
    else:
        tm, lo, hi, mean = t, v.min(axis=0), v.max(axis=0), v.mean(axis=0)
    style = {k: x for k, x in style.items() if k != "marker"}
    color = style.get("color", "C0")
    ax.fill_between(tm, lo, hi, color=color, alpha=0.25, lw=0)
    (line,) = ax.plot(tm, mean, label=label, **style)
    return line


def clip_noise(values, scale: float | None = None, rel: float = 1e-12):
    """Exact zeros shown as zeros: ``|x| < rel * scale`` set to 0.

    Parameters
    ----------
    values : array_like
        Values to plot.
    scale : float, optional
        Scale of the quantity (default the largest ``|x|`` of ``values``, at least 1).
    rel : float
        Relative threshold.

    Returns
    -------
    numpy.ndarray
        A copy of ``values`` with the numerical noise replaced by 0.
    """
    import numpy as np

    x = np.array(values, dtype=float)
    if scale is None:
        scale = max(1.0, float(np.abs(x).max()) if x.size else 1.0)
    x[np.abs(x) < rel * scale] = 0.0
    return x


_TABLE_CSS = """<style>
table.rl-table {border-collapse: collapse; font-size: 0.8em; max-width: 100%;
                margin: 0.2em 0 0.8em 0;}
table.rl-table th, table.rl-table td {white-space: normal; overflow-wrap: break-word;
                padding: 0.15em 0.3em; text-align: right; vertical-align: top;
                border-bottom: 1px solid #ddd;}
table.rl-table thead th {vertical-align: bottom; border-bottom: 1px solid #888;}
table.rl-table td.rl-left, table.rl-table th.rl-left, table.rl-table tbody th,
    table.rl-table thead tr:nth-child(2) th {text-align: left;}
</style>"""


INDICATOR_SHORT_LABELS = {
    "lat_m": "latitude (m)", "lon_m": "longitude (m)", "ve_mps": "east vel. (m/s)",
    "vn_mps": "north vel. (m/s)", "roll_arcsec": "roll (arcsec)",
    "pitch_arcsec": "pitch (arcsec)", "yaw_arcsec": "yaw (arcsec)"}
"""Indicator name (:data:`rinslib.units.INDICATORS`) -> short label with its display unit
(table headers, figure axes)."""

_TABLE_CSS_EXTRA = """<style>
table.rl-table td.rl-mono {font-family: monospace;}
table.rl-table thead tr:nth-child(n) th.rl-right {text-align: right;}
</style>"""


def group_letters(sequence: str, n: int = 16) -> str:
    """A letter sequence without spaces, in groups of ``n`` moves.

    Parameters
    ----------
    sequence : str
        Letters, separated by spaces or not.
    n : int
        Group length (moves).

    Returns
    -------
    str
        The groups joined by single spaces (a table cell wraps between them).
    """
    s = sequence.replace(" ", "")
    return " ".join(s[i:i + n] for i in range(0, len(s), n))


def _sig(v: float, digits: int) -> str:
    """``v`` to ``digits`` significant digits, without an exponent below 1e5 (``2880``)."""
    if v == 0 or abs(v) >= 1e5:
        return f"{v:.{digits}g}"
    return f"{float(f'{v:.{digits}g}'):g}"


def _fmt_number(v, digits: int | None, decimals: int | None = None, fmt=None,
                na_rep: str = "—"):
    import math
    import numbers

    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        return v
    if fmt is not None:
        if isinstance(v, numbers.Real) and math.isnan(v):
            return na_rep
        return fmt(v) if callable(fmt) else fmt.format(v)
    if digits is None and decimals is None:
        return v
    if isinstance(v, numbers.Integral):
        return str(v)
    if math.isnan(v):
        return na_rep
    if math.isinf(v):
        return str(v)
    if decimals is not None:
        return f"{v + 0.0:.{decimals}f}".replace("-0." + "0" * decimals, "0." + "0" * decimals)
    if v == 0:
        return "0"
    if float(v).is_integer() and abs(v) < max(10 ** digits, 1e5):
        return f"{v:.0f}"
    return _sig(float(v), digits)


def book_table(df, index: bool = True, digits: int | None = 5, left=(),
               decimals: int | None = None, *, formats: dict | None = None,
               indicator_labels: bool = True, mono=(), group: int = 16,
               na_rep: str = "—", fold: bool | str = False):
    """A table for the book's column: complete, wrapping long text, numbers rounded.

    The one table renderer of the book (every chapter): deterministic HTML
    (``DataFrame.to_html``, no random ids) styled by the CSS class ``rl-table``.

    Parameters
    ----------
    df : pandas.DataFrame
        The table (its values are not changed, only formatted).
    index : bool
        Show the index (``False`` for a meaningless 0-based index).
    digits : int or None
        Significant digits of the floats (integral floats below ``max(10**digits, 1e5)``
        and integers shown exactly, no exponent below 1e5); ``None``: floats as pandas
        writes them.
    decimals : int, optional
        Fixed number of decimals for every float instead (columns of numbers that are
        compared line by line).
    left : iterable of str, or ``"text"``
        Text columns to align left (long text wraps inside the column); ``"text"``: every
        column whose dtype is not numeric. The index labels are always aligned left.
    formats : dict, optional
        ``{column: format string ("{:.0f}") or callable}`` for the numbers of a column,
        instead of ``digits``/``decimals``.
    indicator_labels : bool
        Header cells named after an indicator (``lat_m``, ...) show its short label and
        unit (:data:`INDICATOR_SHORT_LABELS`, e.g. ``latitude (m)``).
    mono : iterable of str
        Columns of letter sequences: monospace, aligned left, letters grouped by
        :func:`group_letters` (``group`` moves per group, so that the cell wraps).
    group : int
        Moves per group of the ``mono`` columns.
    na_rep : str
        Text of a missing value (NaN).
    fold : bool or str
        A table taller than a screen is folded: ``True`` (or the text of its button) puts it
        in a closed ``<details class="rl-fold">`` whose button names its size; the caption
        above it stays visible, the printed book shows it open.

    Returns
    -------
    IPython.display.HTML
        The rendered table, styled by the CSS class ``rl-table``.
    """
    import re

    import pandas as pd
    from IPython.display import HTML

    shown = df.copy()
    cols = list(shown.columns)
    if isinstance(left, str) and left == "text":
        left = [c for c in cols if not pd.api.types.is_numeric_dtype(shown[c])]
    formats = formats or {}
    for c in cols:
        vals = shown[c]
        if c in mono:
            vals = [group_letters(v, group) if isinstance(v, str) else v for v in vals]
        shown[c] = [_fmt_number(v, digits, decimals, formats.get(c), na_rep) for v in vals]
    body = shown.to_html(index=index, escape=True, classes="rl-table", border=0,
                         na_rep=na_rep, justify="right")
    if indicator_labels:
        body = re.sub(r"<th>(\w+)</th>", lambda m: "<th>{}</th>".format(
            INDICATOR_SHORT_LABELS.get(m.group(1), m.group(1))), body)

    def position(c):
        for j, x in enumerate(cols):
            if x == c or str(x) == str(c):
                return j
        return None

    marks = {}  # data-column position -> classes of its cells (cell kind "th"/"td"/"all")
    for c in list(left) + list(mono):
        j = position(c)
        if j is not None:
            marks.setdefault(j, []).append(("all", "rl-left"))
    for c in mono:
        j = position(c)
        if j is not None:
            marks[j].append(("td", "rl-mono"))
    if isinstance(shown.columns, pd.MultiIndex):  # header levels over numbers: right
        for j in range(len(cols)):
            if j not in marks:
                marks[j] = [("thead", "rl-right")]
    extra = any(k != "rl-left" for m in marks.values() for _, k in m)
    if marks:
        body = _mark(body, marks, len(cols))
    if fold:
        import html

        label = fold if isinstance(fold, str) else \
            f"Show the table ({len(df)} rows × {len(df.columns)} columns)"
        body = (f'<details class="rl-fold"><summary>{html.escape(label)}</summary>\n'
                f"{body}\n</details>")
    return HTML(_TABLE_CSS + (_TABLE_CSS_EXTRA if extra else "") + body)


def findings_box(lines, title: str = "What this chapter finds"):
    """The box at the top of a chapter: its computed findings, one line each.

    Parameters
    ----------
    lines : sequence of str
        The findings (3-5), each a sentence computed by the library (the caller formats the
        numbers; the text is escaped, so it shows as written).
    title : str
        The box's title.

    Returns
    -------
    IPython.display.HTML
        ``<div class="admonition rl-findings">`` with the title and a list of the lines
        (styled by the book's CSS; ``tools/check_book.py`` looks for it).
    """
    import html

    from IPython.display import HTML

    items = "".join(f"<li>{html.escape(str(line))}</li>" for line in lines)
    return HTML(f'<div class="admonition rl-findings"><p class="admonition-title">'
                f"{html.escape(title)}</p><ul>{items}</ul></div>")


def _mark(body: str, marks: dict, ncol: int) -> str:
    """Give the cells of the marked data columns their classes (``rl-left``, ...).

    The data columns are the last ``ncol`` column slots of every row (header rows too),
    counted from the end with the cells' colspans, so that the rows of a grouped (rowspan)
    index still line up; a cell spanning several columns is marked by what they share.
    """
    import re

    thead_end = body.find("</thead>")

    def row(m):
        s = m.group(0)
        in_head = m.start() < thead_end
        cells = list(re.finditer(r"<(t[hd])((?: [^>]*)?)>", s))
        out, last, slot = [], 0, 0  # slot: column slots covered from the end
        spans = []
        for c in reversed(cells):
            span = re.search(r'colspan="(\d+)"', c.group(2))
            k = int(span.group(1)) if span else 1
            spans.append((c, [ncol - slot - i - 1 for i in range(k)]))
            slot += k
        for c, covered in reversed(spans):
            tag, attrs = c.group(1), c.group(2)
            if any(j < 0 for j in covered):
                continue
            found = [set(k for w, k in marks.get(j, ())
                         if w == "all" or w == tag or (w == "thead" and in_head))
                     for j in covered]
            classes = [k for k in ("rl-left", "rl-mono", "rl-right")
                       if all(k in f for f in found)]
            if classes:
                out.append(s[last:c.start()] + f'<{tag}{attrs} class="{" ".join(classes)}">')
                last = c.end()
        return "".join(out) + s[last:]

    return re.sub(r"<tr[^>]*>.*?</tr>", row, body, flags=re.S)
