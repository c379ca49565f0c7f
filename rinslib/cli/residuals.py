"""Commands ``residuals`` and ``velocity``: per-cycle residuals of one scheme.

``python -m rinslib residuals --scheme S --error drift|scale|install [--json]`` prints the
maximum and mean cumulative attitude residual per axis of one cycle for a unit gyro error
(:func:`rinslib.modulation.scheme_metrics`); ``python -m rinslib velocity --scheme S
[--error SOURCE] [--json]`` the east and north velocity errors
(:func:`rinslib.velocity.velocity_metrics`). Both take ``--rate-dps`` (deg/s, default 10)
and ``--dwell-s`` (s, default 0: rotation phases only, the paper's idealisation); only the
product omega * dwell matters, as the numbers are normalised (the ``unit`` field of the
JSON says by what). ``--start K`` (cyclic start position 1..N) and ``--inner-axis y|x``
give the same scheme started elsewhere or with the other axis assignment
(:mod:`rinslib.cli.options`); the record then has ``start`` / ``inner_axis``. ``--rate``
and ``--dwell`` are still accepted for one release. A
non-closed scheme gets a one-line warning on stderr and ``closed: false`` in the JSON; a
result that is not finite (e.g. ``--dwell-s 1e300``) is refused naming the options.
"""
from __future__ import annotations

import math

from .options import (add_inner_axis, add_json, add_scheme, add_start, add_turntable,
                      check_choice, closed_fields, emit, rate_dwell_from_args, scheme_fields,
                      variant_from_args)
from .tables import format_table, variant_label



def _cause(args) -> str:
    """The inputs blamed for a non-finite record."""
    return (f"--dwell-s {args.dwell_s:g} with --rate-dps {args.rate_dps:g} (omega * dwell too "
            "large for double precision)")

__all__ = ["ERROR_UNITS", "residuals_report", "velocity_report", "add_residuals_arguments",
           "run_residuals", "add_velocity_arguments", "run_velocity"]

ERROR_UNITS = {
    "drift": "eps/omega: rad of attitude per (rad/s of drift on each gyro / rad/s turntable rate)",
    "scale": "rad of attitude per unit gyro scale factor (dKg = I)",
    "install": "rad of attitude per rad of gyro installation error (all six dAg angles = 1)",
}
"""The gyro error types of ``residuals --error`` and the normalisation of their residuals."""


def _round12(values, keys) -> dict:
    return {k: float(round(x, 12)) for k, x in zip(keys, values)}


def _omega_dwell(rate_dps: float, dwell_s: float) -> float:
    return math.radians(rate_dps) * dwell_s


def residuals_report(scheme, error: str, dwell_s: float = 0.0, rate_dps: float = 10.0,
                     combine: str = "sum") -> dict:
    """The JSON record of the ``residuals`` command.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme (resolve names with :func:`rinslib.catalogue.resolve_scheme` first).
    error : str
        ``"drift"``, ``"scale"`` or ``"install"`` (a unit gyro error, see
        :data:`ERROR_UNITS`).
    dwell_s : float
        Dwell per stop, s.
    rate_dps : float
        Turntable rate, deg/s (only omega * dwell matters).
    combine : str
        ``"sum"`` (every component equal to 1, the paper) or ``"rss"``.

    Returns
    -------
    dict
        ``scheme``, ``status``, ``positions``, ``reading``, ``error``, ``unit``,
        ``combine``, ``dwell_s``, ``rate_dps``, ``omega_dwell_rad``, ``max``, ``mean`` and
        ``area`` (per axis x, y, z of the platform frame, in the ``unit``),
        ``area_repeats``, ``area_note`` and ``rotation_deg``.
    """
    from ..catalogue import paper_options
    from ..modulation import rotation_angle, scheme_metrics

    wd = _omega_dwell(rate_dps, dwell_s)
    horizon = max(rotation_angle(s) for s in paper_options())
    m = scheme_metrics(scheme, errors=(error,), rate=1.0, dwell=wd, horizon=horizon,
                       combine=combine)[error]
    return {
        "scheme": scheme.name, "status": scheme.status, "positions": scheme.positions,
        "reading": scheme.reading, "error": error, "unit": ERROR_UNITS[error],
        "combine": combine, "dwell_s": dwell_s, "rate_dps": rate_dps, "omega_dwell_rad": wd,
        "max": _round12(m["max"], "xyz"), "mean": _round12(m["mean"], "xyz"),
        "area": _round12(m["area"], "xyz"), "area_repeats": m["repeats"],
        "area_note": ("time integral of |phi| (units of the residual times 1/omega) over the "
                      "cycle replicated to the longest rotation of the paper's options "
                      f"({math.degrees(horizon):.0f} deg swept; the paper doubles the "
                      "16-position curve)"),
        "rotation_deg": math.degrees(rotation_angle(scheme)),
    }


def velocity_report(scheme, source: str = "all", dwell_s: float = 0.0, rate_dps: float = 10.0,
                    combine: str = "sum") -> dict:
    """The JSON record of the ``velocity`` command.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme (resolve names with :func:`rinslib.catalogue.resolve_scheme` first).
    source : str
        Error source, one of :data:`rinslib.velocity.SOURCES` (default ``"all"``: gyro and
        accelerometer scale factor and installation).
    dwell_s : float
        Dwell per stop, s.
    rate_dps : float
        Turntable rate, deg/s (only omega * dwell matters).
    combine : str
        ``"sum"`` or ``"rss"``.

    Returns
    -------
    dict
        ``scheme``, ``status``, ``positions``, ``reading``, ``error`` (the source),
        ``unit``, ``combine``, ``dwell_s``, ``rate_dps``, ``omega_dwell_rad``, ``max``,
        ``mean``, ``final`` (per axis east, north of the navigation frame, in the
        ``unit``), and ``east`` / ``north`` (``max``, ``mean``), Section 5 of the paper.
    """
    from ..velocity import velocity_metrics

    wd = _omega_dwell(rate_dps, dwell_s)
    m = velocity_metrics(scheme, sources=(source,), rate=1.0, dwell=wd, g=1.0,
                         combine=combine)[source]
    en = ("east", "north")
    unit = ("g/omega per unit error (scale factor 1, misalignment 1 rad)"
            if source not in ("gyro_drift", "accel_bias") else
            "g*eps/omega^2 per rad/s of drift" if source == "gyro_drift" else
            "bias/omega per m/s^2 of bias")
    return {
        "scheme": scheme.name, "status": scheme.status, "positions": scheme.positions,
        "reading": scheme.reading, "error": source, "unit": unit, "combine": combine,
        "dwell_s": dwell_s, "rate_dps": rate_dps, "omega_dwell_rad": wd,
        "max": _round12(m["max"], en), "mean": _round12(m["mean"], en),
        "final": _round12(m["final"], en),
        "east": {"max": float(round(m["max"][0], 12)), "mean": float(round(m["mean"][0], 12))},
        "north": {"max": float(round(m["max"][1], 12)), "mean": float(round(m["mean"][1], 12))},
    }


def _add_common(p) -> None:
    add_scheme(p)
    add_start(p, allow_all=False)
    add_inner_axis(p)
    add_turntable(p, dwell_default=0.0, accel=False, legacy_aliases=True,
                  dwell_help="dwell per stop in s (default 0: rotation phases only, the "
                             "paper's idealisation)",
                  rate_help="turntable rate in deg/s; only the ratio omega*dwell matters "
                            "(default 10)")
    p.add_argument("--combine", default="sum", choices=["sum", "rss"],
                   help="sum: all components equal to 1 (paper); rss: independent unit errors")
    add_json(p)


def _scheme_and_timing(args):
    from .options import scheme_from_args

    rate, dwell = rate_dwell_from_args(args)
    if not math.isfinite(_omega_dwell(rate, dwell)):
        raise ValueError(_cause(args) + ": omega * dwell is not finite")
    return variant_from_args(args, scheme_from_args(args.scheme, args.reading), allow_all=False)


def add_residuals_arguments(p) -> None:
    """Add the options of ``residuals``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    _add_common(p)
    p.add_argument("--error", required=True, choices=list(ERROR_UNITS), help="gyro error type")


def run_residuals(args) -> int:
    """Print the attitude residuals of ``--scheme`` (:func:`residuals_report`).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_residuals_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    scheme = _scheme_and_timing(args)
    r = residuals_report(scheme, args.error, args.dwell_s, args.rate_dps, args.combine)
    extra, warning = closed_fields(scheme)
    r.update({**scheme_fields(args, scheme), **extra})
    lines = [f"{r['scheme']} [{r['status']}, {r['positions']} positions{variant_label(r)}] "
             f"gyro {r['error']}, "
             f"{r['unit']}",
             format_table([[a, r["max"][a], r["max"][a] / math.pi, r["mean"][a],
                            r["mean"][a] / math.pi] for a in "xyz"],
                          ["axis", "max", "max/pi", "mean", "mean/pi"],
                          [None, "norm", "norm", "norm", "norm"])]
    emit(r, args.json, "\n".join(lines), cause=_cause(args), warning=warning)
    return 0


def add_velocity_arguments(p) -> None:
    """Add the options of ``velocity``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    _add_common(p)
    p.add_argument("--error", "--source", dest="source", default="all",
                   help="error source: gyro_drift, gyro_scale, gyro_install, accel_bias, "
                        "accel_scale, accel_install, scale, install or all (default all = "
                        "gyro and accelerometer scale factor and installation)")


def run_velocity(args) -> int:
    """Print the east/north velocity errors of ``--scheme`` (:func:`velocity_report`).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_velocity_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    from ..velocity import SOURCES

    check_choice(args.source, SOURCES, "--error")
    scheme = _scheme_and_timing(args)
    r = velocity_report(scheme, args.source, args.dwell_s, args.rate_dps, args.combine)
    extra, warning = closed_fields(scheme)
    r.update({**scheme_fields(args, scheme), **extra})
    lines = [f"{r['scheme']} [{r['status']}, {r['positions']} positions{variant_label(r)}] "
             "velocity error, "
             f"source {r['error']}, {r['unit']}",
             format_table([[a, r["max"][a], r["mean"][a], r["final"][a]]
                           for a in ("east", "north")],
                          ["axis", "max", "mean", "final"], [None, "norm", "norm", "norm"])]
    emit(r, args.json, "\n".join(lines), cause=_cause(args), warning=warning)
    return 0
