"""Commands ``residuals`` and ``velocity`` (registered in :data:`rinslib.cli.COMMANDS`).

``python -m rinslib residuals --scheme S --error drift|scale|install [--json]`` prints the
maximum and mean cumulative attitude residual per axis of one cycle for a unit gyro error
(:mod:`rinslib.modulation`); ``python -m rinslib velocity --scheme S [--json]`` the east and
north velocity errors (:mod:`rinslib.velocity`). Degrees per second and seconds at this
edge only; the numbers are normalised (the ``unit`` field says by what).
"""
from __future__ import annotations

import math

from .cli import COMMANDS, add_scheme_argument, emit

__all__ = ["residuals_report", "velocity_report"]

_UNITS = {
    "drift": "eps/omega: rad of attitude per (rad/s of drift on each gyro / rad/s turntable rate)",
    "scale": "rad of attitude per unit gyro scale factor (dKg = I)",
    "install": "rad of attitude per rad of gyro installation error (all six dAg angles = 1)",
}


def _common(p):
    add_scheme_argument(p)
    p.add_argument("--dwell", type=float, default=0.0,
                   help="dwell per stop in s (default 0: rotation phases only, the paper's "
                        "idealisation)")
    p.add_argument("--rate", type=float, default=10.0,
                   help="turntable rate in deg/s; only the ratio omega*dwell matters "
                        "(default 10)")
    p.add_argument("--combine", default="sum", choices=["sum", "rss"],
                   help="sum: all components equal to 1 (paper); rss: independent unit errors")
    p.add_argument("--json", action="store_true", help="print JSON")


def _norm_dwell(args):
    if not math.isfinite(args.rate) or args.rate <= 0:
        raise ValueError(f"--rate must be a positive number of deg/s, got {args.rate}")
    if not math.isfinite(args.dwell) or args.dwell < 0:
        raise ValueError(f"--dwell must be >= 0 s, got {args.dwell}")
    return math.radians(args.rate) * args.dwell


def _horizon():
    from .catalogue import catalogue
    from .modulation import rotation_angle

    return max(rotation_angle(s) for s in catalogue().values())


def residuals_report(scheme, error: str, dwell_s: float = 0.0, rate_dps: float = 10.0,
                     combine: str = "sum") -> dict:
    """The JSON record of the ``residuals`` command (see the module docstring)."""
    from .catalogue import resolve_scheme
    from .modulation import rotation_angle, scheme_metrics

    scheme = resolve_scheme(scheme)
    wd = math.radians(rate_dps) * dwell_s
    horizon = _horizon()
    m = scheme_metrics(scheme, errors=(error,), rate=1.0, dwell=wd, horizon=horizon,
                       combine=combine)[error]
    xyz = lambda v: {a: float(round(x, 12)) for a, x in zip("xyz", v)}  # noqa: E731
    return {
        "scheme": scheme.name, "status": scheme.status, "positions": scheme.positions,
        "reading": scheme.reading, "error": error, "unit": _UNITS[error], "combine": combine,
        "dwell_s": dwell_s, "rate_dps": rate_dps, "omega_dwell_rad": wd,
        "max": xyz(m["max"]), "mean": xyz(m["mean"]),
        "area": xyz(m["area"]), "area_repeats": m["repeats"],
        "area_note": ("time integral of |phi| (units of the residual times 1/omega) over the "
                      "cycle replicated to the longest catalogue rotation "
                      f"({math.degrees(horizon):.0f} deg swept; the paper doubles the "
                      "16-position curve)"),
        "rotation_deg": math.degrees(rotation_angle(scheme)),
    }


def velocity_report(scheme, source: str = "all", dwell_s: float = 0.0, rate_dps: float = 10.0,
                    combine: str = "sum") -> dict:
    """The JSON record of the ``velocity`` command."""
    from .catalogue import resolve_scheme
    from .velocity import velocity_metrics

    scheme = resolve_scheme(scheme)
    wd = math.radians(rate_dps) * dwell_s
    m = velocity_metrics(scheme, sources=(source,), rate=1.0, dwell=wd, g=1.0,
                         combine=combine)[source]
    en = lambda v: {a: float(round(x, 12)) for a, x in zip(("east", "north"), v)}  # noqa: E731
    unit = ("g/omega per unit error (scale factor 1, misalignment 1 rad)"
            if source not in ("gyro_drift", "accel_bias") else
            "g*eps/omega^2 per rad/s of drift" if source == "gyro_drift" else
            "bias/omega per m/s^2 of bias")
    return {
        "scheme": scheme.name, "status": scheme.status, "positions": scheme.positions,
        "reading": scheme.reading, "error": source, "unit": unit, "combine": combine,
        "dwell_s": dwell_s, "rate_dps": rate_dps, "omega_dwell_rad": wd,
        "max": en(m["max"]), "mean": en(m["mean"]), "final": en(m["final"]),
        "east": {"max": float(round(m["max"][0], 12)), "mean": float(round(m["mean"][0], 12))},
        "north": {"max": float(round(m["max"][1], 12)), "mean": float(round(m["mean"][1], 12))},
    }


def _res_args(p):
    _common(p)
    p.add_argument("--error", required=True, choices=["drift", "scale", "install"],
                   help="gyro error type")


def _res_run(args):
    _norm_dwell(args)
    r = residuals_report(_scheme(args), args.error, args.dwell, args.rate, args.combine)
    lines = [f"{r['scheme']} [{r['status']}, {r['positions']} positions] gyro {r['error']}, "
             f"{r['unit']}", f"{'axis':<5} {'max':>12} {'max/pi':>8} {'mean':>12} {'mean/pi':>8}"]
    for a in "xyz":
        lines.append(f"{a:<5} {r['max'][a]:>12.6g} {r['max'][a] / math.pi:>8.4f} "
                     f"{r['mean'][a]:>12.6g} {r['mean'][a] / math.pi:>8.4f}")
    emit(r, args.json, "\n".join(lines))
    return 0


def _vel_args(p):
    from .velocity import SOURCES

    _common(p)
    p.add_argument("--error", "--source", dest="source", default="all", choices=list(SOURCES),
                   help="error source (default all = gyro and accelerometer scale factor and "
                        "installation)")


def _vel_run(args):
    _norm_dwell(args)
    r = velocity_report(_scheme(args), args.source, args.dwell, args.rate, args.combine)
    lines = [f"{r['scheme']} [{r['status']}, {r['positions']} positions] velocity error, "
             f"source {r['error']}, {r['unit']}",
             f"{'':<6} {'max':>12} {'mean':>12} {'final':>12}"]
    for a in ("east", "north"):
        lines.append(f"{a:<6} {r['max'][a]:>12.6g} {r['mean'][a]:>12.6g} {r['final'][a]:>12.6g}")
    emit(r, args.json, "\n".join(lines))
    return 0


def _scheme(args):
    from .catalogue import resolve_scheme

    return resolve_scheme(args.scheme, args.reading)


COMMANDS["residuals"] = (_res_args, _res_run,
                         "attitude residuals of a scheme for a unit gyro drift, scale factor "
                         "or installation error")
COMMANDS["velocity"] = (_vel_args, _vel_run,
                        "east/north velocity errors of a scheme (scale factor, installation)")
