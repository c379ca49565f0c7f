"""Shared plotting style for the book's figures (matplotlib).

``scheme_label(s)`` names a scheme with its option number, alias and provenance status, so
that no figure can show a reconstruction without saying so; ``OPTION_COLORS`` gives every
option the same colour in every chapter.
"""
from __future__ import annotations

import matplotlib

from ..schemes import Scheme

__all__ = ["OPTION_COLORS", "scheme_label", "scheme_color", "use_book_style"]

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


def use_book_style() -> None:
    """Set a compact, readable matplotlib default style for the book's figures.

    Returns
    -------
    None
        ``matplotlib.rcParams`` is updated in place.
    """
    matplotlib.rcParams.update({
        "figure.dpi": 100, "savefig.dpi": 100, "figure.figsize": (9, 4),
        "axes.grid": True, "grid.alpha": 0.3, "axes.spines.top": False,
        "axes.spines.right": False, "legend.frameon": False, "font.size": 10,
    })
