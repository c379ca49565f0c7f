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
           "use_book_style", "clip_noise", "book_table"]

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


def _fmt_number(v, digits: int, decimals: int | None = None):
    import math
    import numbers

    if isinstance(v, bool) or not isinstance(v, numbers.Real):
        return v
    if isinstance(v, numbers.Integral):
        return str(v)
    if math.isnan(v):
        return ""
    if decimals is not None:
        return f"{v + 0.0:.{decimals}f}".replace("-0." + "0" * decimals, "0." + "0" * decimals)
    if v == 0:
        return "0"
    if float(v).is_integer() and abs(v) < 10 ** digits:
        return f"{v:.0f}"
    return f"{v:.{digits}g}"


def book_table(df, index: bool = True, digits: int = 5, left=(), decimals: int | None = None):
    """A table for the book's column: complete, wrapping long text, numbers rounded.

    Parameters
    ----------
    df : pandas.DataFrame
        The table (its values are not changed, only formatted).
    index : bool
        Show the index (``False`` for a meaningless 0-based index).
    digits : int
        Significant digits of the floats (integers and integral floats shown exactly).
    decimals : int, optional
        Fixed number of decimals for every float instead (columns of numbers that are
        compared line by line).
    left : iterable of str
        Text columns to align left (long text wraps inside the column); the index labels
        are always aligned left.

    Returns
    -------
    IPython.display.HTML
        The rendered table, styled by the CSS class ``rl-table``.
    """
    from IPython.display import HTML

    shown = df.copy()
    for c in shown.columns:
        shown[c] = [_fmt_number(v, digits, decimals) for v in shown[c]]
    body = shown.to_html(index=index, escape=True, classes="rl-table", border=0,
                         na_rep="", justify="right")
    names = [str(x) for x in shown.columns]
    for c in left:
        if str(c) in names:
            body = _mark_left(body, len(names) - names.index(str(c)))
    return HTML(_TABLE_CSS + body)


def _mark_left(body: str, k_from_end: int) -> str:
    """Give the k-th cell from the end of every row (header rows too) the class rl-left.

    Counted from the end, so that the rows of a grouped (rowspan) index still line up.
    """
    import re

    def row(m):
        s = m.group(0)
        cells = list(re.finditer(r"<(t[hd])((?: [^>]*)?)>", s))
        if k_from_end > len(cells):
            return s
        c = cells[-k_from_end]
        tag, attrs = c.group(1), c.group(2)
        new = f'<{tag}{attrs} class="rl-left">'
        return s[:c.start()] + new + s[c.end():]

    return re.sub(r"<tr[^>]*>.*?</tr>", row, body, flags=re.S)
