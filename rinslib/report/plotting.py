"""Shared plotting style for the book's figures (matplotlib).

``scheme_label(s)`` names a scheme with its option number, alias and provenance status, so
that no figure can show a reconstruction without saying so; ``OPTION_COLORS`` gives every
option the same colour in every chapter; ``use_book_style()`` sets the figure style (150
dpi, 7 in wide, fonts >= 9 pt) and the pandas display options (no truncated table);
``book_table(df)`` renders a table that fits the content column; ``clip_noise`` shows exact
zeros as zeros.
"""
from __future__ import annotations

import matplotlib

from ..schemes import Scheme

__all__ = ["OPTION_COLORS", "BOOK_DPI", "BOOK_FIG_WIDTH", "scheme_label", "scheme_color",
           "use_book_style", "clip_noise", "book_table", "group_letters",
           "INDICATOR_SHORT_LABELS"]

OPTION_COLORS = {1: "#1f77b4", 2: "#ff7f0e", 3: "#2ca02c", 4: "#9467bd", 5: "#d62728"}
"""The colour of each option (1-5) in every figure of the book."""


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


def scheme_color(scheme: Scheme) -> str:
    """The figure colour of a scheme.

    Parameters
    ----------
    scheme : Scheme
        A catalogue or user scheme.

    Returns
    -------
    str
        Hex colour of its option (:data:`OPTION_COLORS`), grey for user schemes.
    """
    return OPTION_COLORS.get(scheme.option, "#7f7f7f")


BOOK_DPI = 150
"""Resolution of the book's figures (``figure.dpi`` and ``savefig.dpi``)."""

BOOK_FIG_WIDTH = 7.0
"""Width (in) of a full-column figure: the content column is about 750 px wide."""


def use_book_style() -> None:
    """Set the book's figure and table style (matplotlib and pandas).

    Matplotlib: 150 dpi, a 7 in wide default figure, fonts of at least 9 pt, light grid.
    Pandas: tables are never truncated (``display.max_rows``, ``display.max_columns`` and
    ``display.max_colwidth`` set to ``None``).

    Returns
    -------
    None
        ``matplotlib.rcParams`` and the pandas display options are updated in place.
    """
    import pandas as pd

    matplotlib.rcParams.update({
        "figure.dpi": BOOK_DPI, "savefig.dpi": BOOK_DPI,
        "figure.figsize": (BOOK_FIG_WIDTH, 3.5),
        "axes.grid": True, "grid.alpha": 0.3, "axes.spines.top": False,
        "axes.spines.right": False, "legend.frameon": False, "font.size": 10,
        "axes.titlesize": 10, "axes.labelsize": 10, "xtick.labelsize": 9,
        "ytick.labelsize": 9, "legend.fontsize": 9, "figure.titlesize": 11,
    })
    pd.set_option("display.max_rows", None, "display.max_columns", None,
                  "display.max_colwidth", None)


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
               na_rep: str = "—"):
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
    return HTML(_TABLE_CSS + (_TABLE_CSS_EXTRA if extra else "") + body)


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
