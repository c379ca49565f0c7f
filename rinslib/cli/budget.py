"""``budget --scheme S [...] [--json]``: the error budget of the linear model
(:func:`rinslib.studies.starts.error_budget`): the share of each sensor-error term in the
expected mean square of each indicator, and each indicator with that term alone; the options,
``--start K|all`` and the record of every start as ``covariance`` (:mod:`rinslib.cli.covariance`).
"""
from __future__ import annotations

from ..units import INDICATOR_NAMES
from .covariance import add_linear_options, display, linear_study, render
from .tables import INDICATOR_UNITS, cell, format_table, variant_label


def add_arguments(p) -> None:
    """The options of ``budget``."""
    add_linear_options(p)


def _single(rec) -> str:
    rows = [[t, *(cell(100 * rec["share"][k][t], "%") for k in INDICATOR_NAMES)]
            for t in rec["alone_max"]]
    rows.append(["rms total", *(rec["rms_total"][k] for k in INDICATOR_NAMES)])
    return "\n".join([f"{rec['scheme']} ({rec['status']}{variant_label(rec)}), {rec['hours']:g} "
                      "h: share of E[mean y^2] (%) per term; last row: the total RMS (m, m/s, "
                      "arcsec)",
                      format_table(rows, ["term", *INDICATOR_NAMES],
                                   [None, *(INDICATOR_UNITS[k] for k in INDICATOR_NAMES)])])


def run(args) -> int:
    """Print the error budget."""
    from ..studies.starts import error_budget

    inputs, results = linear_study(args, error_budget)
    pairs = []
    for r in results:
        b, s = r["budget"], r["scheme"]
        pairs.append((s, {
            "scheme": s.name, "status": s.status, "hours": inputs.hours,
            "share": {ind: {t: float(round(b["share"][k, i], 6)) for k, t in enumerate(b["terms"])}
                      for i, ind in enumerate(INDICATOR_NAMES)},
            "alone_max": {t: display(b["alone_max"][k]) for k, t in enumerate(b["terms"])},
            "rms_total": display(b["rms_total"]),
            "note": "share of each term in E[mean_t y^2] with every constant term an "
                    "independent zero-mean error of standard deviation |value|"}))
    render(args, inputs, pairs, "rms_total",
           "{scheme} ({status}), {hours:g} h: the total RMS per start position (m, m/s, arcsec); "
           "the shares per start with --json", _single)
    return 0
