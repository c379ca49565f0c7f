"""The one renderer of the human-readable tables of ``python -m rinslib`` (not ``--json``).

Every command that prints a table builds it with :func:`format_table`: aligned columns, at
least :data:`_GAP` spaces between two columns whatever the values, numbers right-aligned and
text left-aligned, and one number format per unit (:data:`FORMATS`). A column has a unit (or
None for text); a single cell can carry its own with :func:`cell` (e.g. the ``rms total`` row
of ``budget`` under columns of shares in %). This module imports nothing heavy.
"""
from __future__ import annotations

import math
import numbers

_GAP = 2
"""Spaces between two columns (at least)."""

FORMATS: dict[str, tuple[int, bool]] = {
    "m": (2, True),
    "m/s": (5, True),
    "arcsec": (2, True),
    "%": (1, False),
    "deg": (1, True),
    "s": (2, True),
    "norm": (4, True),
    "count": (0, False),
}
"""Unit -> (decimals of the fixed format, scientific for tiny values). ``norm`` is the
normalised residual units of ``residuals``, ``velocity`` and ``design`` (the ``unit`` field of
their JSON says by what); ``count`` an integer. Fixed ``{x:.Nf}``; scientific ``{x:.3e}`` for
``|x| >= 1e7`` and, where the flag is set, for ``0 < |x| < 10**-N`` (a value the fixed
format would show as zero); shares in % stay fixed (0.0 is
"below 0.05 %")."""

INDICATOR_UNITS: dict[str, str] = {
    "lat_m": "m", "lon_m": "m", "ve_mps": "m/s", "vn_mps": "m/s", "roll_arcsec": "arcsec",
    "pitch_arcsec": "arcsec", "yaw_arcsec": "arcsec"}
"""The unit of each navigation indicator (the names of :data:`rinslib.units.INDICATOR_NAMES`,
listed here so that this module imports nothing heavy; a test checks they agree)."""

_LARGE = 1e7
"""From this magnitude on, numbers are printed in the scientific format."""


class cell:
    """A table cell with its own unit (a key of :data:`FORMATS`, or None for text)."""

    def __init__(self, value, unit):
        self.value = value
        self.unit = unit


def format_number(value, unit: str) -> str:
    """``value`` in the format of ``unit`` (:data:`FORMATS`; ``{:.3e}`` for huge and tiny)."""
    if unit not in FORMATS:
        raise KeyError(f"no number format for unit {unit!r}; known: {', '.join(FORMATS)}")
    decimals, tiny_sci = FORMATS[unit]
    x = float(value)
    if not math.isfinite(x):
        return str(x)
    ax = abs(x)
    if ax >= _LARGE or (tiny_sci and 0 < ax < 10.0 ** -decimals):
        return f"{x:.3e}"
    if unit == "count" and isinstance(value, numbers.Integral):
        return str(int(value))
    text = f"{x:.{decimals}f}"
    return text.lstrip("-") if float(text) == 0 else text  # no "-0.0"


def _render(value, unit) -> tuple[str, bool]:
    """(text, is_number) of one cell."""
    if isinstance(value, cell):
        value, unit = value.value, value.unit
    if value is None:  # a missing value: "-", aligned as its column
        return "-", unit is not None
    if unit is None or isinstance(value, str) or isinstance(value, bool):
        return " ".join(str(value).split()) or "-", False
    return format_number(value, unit), True


def format_table(rows, columns, units=None, indent: str = "") -> str:
    """A plain-text table: a header line and one line per row, columns aligned.

    A row holds one value per column: a number (formatted by its column's unit), a string, None
    (``-``) or a :class:`cell`; numbers right-aligned, text left-aligned, at least :data:`_GAP`
    spaces between columns, so that every line splits on runs of two spaces into the same
    number of fields as the header.
    """
    columns = [" ".join(str(c).split()) or "-" for c in columns]
    units = list(units) if units is not None else [None] * len(columns)
    if len(units) != len(columns):
        raise ValueError(f"format_table: {len(units)} units for {len(columns)} columns")
    body = []
    for row in rows:
        row = list(row)
        if len(row) != len(columns):
            raise ValueError(f"format_table: a row of {len(row)} values for {len(columns)} "
                             "columns")
        body.append([_render(v, u) for v, u in zip(row, units)])
    numeric = [u is not None or (bool(body) and all(r[j][1] for r in body))
               for j, u in enumerate(units)]  # header alignment
    widths = [max([len(h)] + [len(r[j][0]) for r in body]) for j, h in enumerate(columns)]

    def line(cells):
        parts = []
        for j, (text, is_num) in enumerate(cells):
            parts.append(text.rjust(widths[j]) if is_num else text.ljust(widths[j]))
        return (indent + (" " * _GAP).join(parts)).rstrip()

    head = line([(h, numeric[j]) for j, h in enumerate(columns)])
    return "\n".join([head] + [line(r) for r in body])


def variant_label(record: dict) -> str:
    """``", start K"`` and/or ``", inner axis x"`` for the fields a record has, else ``""``."""
    return "".join(f", {label} {record[key]}"
                   for key, label in (("start", "start"), ("inner_axis", "inner axis"))
                   if key in record)
