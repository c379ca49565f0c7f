"""Transitional re-export of :mod:`rinslib.report.plotting` (import from there)."""
from .report.plotting import (OPTION_COLORS, scheme_color, scheme_label,  # noqa: F401
                              use_book_style)
