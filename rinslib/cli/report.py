"""Command ``report``: a self-contained offline HTML report of one scheme.

``python -m rinslib report --scheme SCHEME [--reading base] [--hours 24] [--rate-dps 10]
[--accel-dps2 10] [--dwell-s 60] [--imu default | --preset NAME] --out report.html
[--force]``

The page (:func:`rinslib.report.scheme_report.scheme_report_html`) is built from
:func:`rinslib.evaluate` for the scheme and for the catalogue's Options 1-5 in the same
settings: sequence table, gimbal path, properties, residual and velocity curves, the
linear-model indicators of cases a and b and the error budget. Figures and style are
embedded: the file opens offline and makes no request. Before any work ``--out`` is checked
(writable directory, not an existing file unless ``--force``); the file is written
atomically (a temporary file, then a rename). Prints one line: the file and its size; a
progress bar over the three stages on a terminal stderr (not with ``--quiet``).
"""
from __future__ import annotations

import os
import tempfile

from .options import (Progress, add_force, add_imu, add_quiet, add_scheme, add_turntable,
                      check_out, scheme_from_args)

__all__ = ["add_arguments", "write_text", "run"]


def add_arguments(p) -> None:
    """Add the options of ``report``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    add_scheme(p)
    p.add_argument("--hours", type=float, default=24.0,
                   help="duration of the linear-model indicators (h), default 24")
    add_turntable(p)
    add_imu(p)
    p.add_argument("--out", required=True,
                   help="the HTML file to write (checked before the work, written atomically; "
                        "an existing file is kept unless --force)")
    add_force(p, out=True)
    add_quiet(p)


def write_text(text: str, path: str, force: bool = False) -> None:
    """Write ``text`` to ``path`` atomically (temporary file in the same directory, rename).

    Parameters
    ----------
    text : str
        The content (UTF-8).
    path : str
        File name, checked by :func:`rinslib.cli.options.check_out`.
    force : bool
        Overwrite an existing file.

    Returns
    -------
    None
        ``ValueError`` naming ``--out`` if the file cannot be written.
    """
    check_out(path, force)
    parent = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".rinslib-", suffix=".html.tmp", dir=parent)
    except OSError as exc:
        raise ValueError(f"--out {path}: cannot write: {exc.strerror or exc}") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException as exc:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        if isinstance(exc, OSError):
            raise ValueError(f"--out {path}: cannot write: {exc.strerror or exc}") from None
        raise


def run(args) -> int:
    """Build the report and write it to ``--out``.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    from ..validation import positive_number
    from .options import blame_imu, errors_from_args, turntable_from_args

    check_out(args.out, args.force)
    hours = positive_number(args.hours, "--hours")
    if hours > 1e4:
        raise ValueError(f"--hours must be at most 1e4, got {args.hours!r}")
    scheme = scheme_from_args(args.scheme, args.reading)
    tt = turntable_from_args(args)
    errors = errors_from_args(args)
    from ..evaluate import evaluate
    from ..report.scheme_report import option_evaluations, scheme_report_html

    with blame_imu(args), Progress(args, total=3, unit="stage", desc="report") as bar:
        bar.stage(f"evaluate {scheme.name}")
        ev = evaluate(scheme, turntable=tt, errors=errors, hours=hours, force=args.force)
        bar.stage("evaluate options 1-5")
        options = option_evaluations(ev, force=args.force)
        bar.stage("figures and page")
        page = scheme_report_html(ev, options=options)
    write_text(page, args.out, args.force)
    print(f"{args.out}: {len(page.encode('utf-8')) / 1e6:.2f} MB, report of {scheme.name}")
    return 0
