"""``schemes [--scheme S ...] [--reading R] [--json]``: one row per scheme (the catalogue by
default) with its properties (:func:`rinslib.studies.catalogue.properties_records`): positions,
maximum cumulative listed angle per axis (deg), closure, compensation period, odd-symmetry
count and provenance status; the JSON is the list of those records. A non-closed scheme also
gets a one-line warning on stderr.
"""
from __future__ import annotations

from .inputs import scheme_of
from .options import add_json, add_scheme
from .output import emit
from .tables import format_table


def add_arguments(p) -> None:
    """The options of ``schemes``."""
    add_json(p, "print a JSON list")
    add_scheme(p, required=False, repeatable=True)


def run(args) -> int:
    """Print the catalogue, or the ``--scheme`` schemes."""
    from ..catalogue import catalogue
    from ..studies.catalogue import properties_records

    schemes = ([scheme_of(s, args.reading) for s in args.scheme] if args.scheme
               else list(catalogue().values()))
    rows = properties_records(schemes)
    open_ = [r["name"] for r in rows if r["closed"] is False]
    warning = (f"warning: not closed (one cycle does not return the IMU to its start "
               f"orientation): {', '.join(repr(n) for n in open_)}") if open_ else None
    table = format_table(
        [[r["name"], r["positions"], r["max_cumulative_deg"]["z"], r["max_cumulative_deg"]["y"],
          r["closed"], r["compensation_period"], r["odd_symmetry"], r["status"],
          ", ".join(r["aliases"][:1])] for r in rows],
        ["name", "positions", "max z deg", "max y deg", "closed", "period", "odd", "status",
         "alias"],
        [None, "count", "deg", "deg", None, "count", "count", None, None])
    emit(rows, args.json, table, warning=warning)
    return 0
