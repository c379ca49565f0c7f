"""``report --scheme S [--reading base] [--hours 24] [--rate-dps 10] [--accel-dps2 10]
[--dwell-s 60] [--imu FILE | --preset NAME] --out report.html [--force] [--quiet]``: a
self-contained offline HTML page of one scheme
(:func:`rinslib.report.scheme_report.scheme_report_html`), built from :func:`rinslib.evaluate`
of the scheme and of the catalogue's Options 1-5 in the same settings: sequence table, gimbal
path, properties, residual and velocity curves, the linear-model indicators of cases a and b
and the error budget. ``--out`` is checked before the work and written atomically; prints one
line, the file and its size.
"""
from __future__ import annotations

import sys

from .inputs import build
from .options import add_force, add_hours, add_imu, add_quiet, add_scheme, add_turntable
from .output import Progress, closed_fields, write_text

HOURS = (1e4, "--hours must be at most 1e4, got {value!r}")
"""The longest run of the report's indicators (h) and its message."""


def add_arguments(p) -> None:
    """The options of ``report``."""
    add_scheme(p)
    add_hours(p, "duration of the linear-model indicators (h), default 24")
    add_turntable(p)
    add_imu(p)
    p.add_argument("--out", required=True,
                   help="the HTML file to write (checked before the work, written atomically; "
                        "an existing file is kept unless --force)")
    add_force(p, out=True)
    add_quiet(p)


def run(args) -> int:
    """Build the report and write it to ``--out``."""
    import rinslib
    from ..report.scheme_report import scheme_report_html
    from ..studies.catalogue import option_evaluations

    inputs = build(args, hours_most=HOURS)
    s = inputs.scheme
    with inputs.blamed(), Progress(args, total=3, unit="stage", desc="report") as bar:
        bar.stage(f"evaluate {s.name}")
        ev = rinslib.evaluate(s, turntable=inputs.turntable, errors=inputs.errors, hours=inputs.hours,
                      force=inputs.force)
        bar.stage("evaluate options 1-5")
        options = option_evaluations(ev, force=inputs.force)
        bar.stage("figures and page")
        page = scheme_report_html(ev, options=options)
    write_text(page, args.out, inputs.force, suffix=".html")
    warning = closed_fields(s)[1]
    if warning:
        print(warning, file=sys.stderr)
    print(f"{args.out}: {len(page.encode('utf-8')) / 1e6:.2f} MB, report of {s.name}")
    return 0
