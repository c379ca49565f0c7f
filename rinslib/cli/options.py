"""The options shared by the commands, each defined once (parsing only; the values are checked
and turned into inputs by :mod:`rinslib.cli.inputs`).

Every command that takes a quantity spells it the same way: ``--scheme`` / ``--reading``,
``--start`` and ``--inner-axis``, the simulation case (``--hours``, ``--imu-rate``,
``--rate-dps``, ``--accel-dps2``, ``--dwell-s``), the sensor errors (``--imu`` or
``--preset``), ``--json``, ``--out``, ``--seed``, ``--force`` and ``--quiet``. Degrees,
degrees per second and seconds exist at this edge only. Nothing heavy is imported here.
"""
from __future__ import annotations

import argparse

READINGS = ("base", "imu", "gimbal")
"""The readings of a listed sequence (see :mod:`rinslib.schemes`)."""
INNER_AXES = ("y", "x")
"""The values of ``--inner-axis`` (:attr:`rinslib.schemes.Scheme.inner_axis`)."""
_SCHEME_HELP = "catalogue name or alias, CSV file, or inline sequence ('E G F H ...')"


def add_reading(p, help: str = "reading of an inline sequence (default: base)") -> None:
    """``--reading {base,imu,gimbal}``."""
    p.add_argument("--reading", default="base", choices=READINGS, help=help)


def add_scheme(p, required: bool = True, repeatable: bool = False) -> None:
    """``--scheme`` (once, or repeatable into a list) and ``--reading``."""
    if repeatable:
        p.add_argument("--scheme", action="append", required=required,
                       help=_SCHEME_HELP + "; repeatable (default: the whole catalogue)")
    else:
        p.add_argument("--scheme", required=required, help=_SCHEME_HELP)
    add_reading(p)


def add_turntable(p, dwell_default: float = 60.0,
                  dwell_help: str = "dwell per position (s), default 60 (assumed)",
                  rate_help: str = "turntable rate (deg/s), default 10 (assumed)",
                  accel: bool = True, legacy_aliases: bool = False) -> None:
    """``--rate-dps``, ``--accel-dps2`` (if ``accel``) and ``--dwell-s``; with
    ``legacy_aliases`` also the hidden old spellings ``--rate`` and ``--dwell``."""
    p.add_argument("--rate-dps", dest="rate_dps", type=float, default=10.0, help=rate_help)
    if accel:
        p.add_argument("--accel-dps2", dest="accel_dps2", type=float, default=10.0,
                       help="turntable angular acceleration (deg/s^2), default 10 (assumed)")
    p.add_argument("--dwell-s", dest="dwell_s", type=float, default=dwell_default,
                   help=dwell_help)
    if legacy_aliases:
        p.add_argument("--rate", dest="rate_dps", type=float, default=argparse.SUPPRESS,
                       help=argparse.SUPPRESS)
        p.add_argument("--dwell", dest="dwell_s", type=float, default=argparse.SUPPRESS,
                       help=argparse.SUPPRESS)


def add_imu(p) -> None:
    """``--imu SOURCE`` (JSON file, JSON text or preset) or ``--preset NAME``, not both."""
    group = p.add_mutually_exclusive_group()
    group.add_argument("--imu", default=None,
                       help="sensor errors: JSON file, JSON text or preset name; "
                            "default: default")
    group.add_argument("--preset", default=None, metavar="NAME",
                       help="sensor-error preset (default, calibrated, perfect, ...; "
                            "assumed values, see the conventions chapter); not with --imu")


def add_start(p, allow_all: bool = True) -> None:
    """``--start K`` (or ``K|all``): the cyclic position at which navigation starts."""
    what = "K|all" if allow_all else "K"
    p.add_argument("--start", default=None, metavar=what,
                   help="cyclic start position 1..N (1 = catalogued: before move 1; K: just "
                        "before move K, the same trajectory shifted in time)"
                        + ("; all: one result per start position" if allow_all else "")
                        + "; default: the scheme's own (1)")


def add_inner_axis(p) -> None:
    """``--inner-axis {y,x}``: the base axis of the inner turntable axis at outer angle 0."""
    p.add_argument("--inner-axis", dest="inner_axis", default=None, choices=INNER_AXES,
                   help="inner turntable axis along base y or x when the outer angle is 0 "
                        "(the inner-axis moves C/D/G/H turn about it); default: the "
                        "scheme's own (y unless its CSV says x)")


def add_hours(p, help: str = "duration (h), default 24") -> None:
    """``--hours`` (h, default 24)."""
    p.add_argument("--hours", type=float, default=24.0, help=help)


def add_case(p, imu_rate_help: str = "IMU rate (Hz), default 100",
             start_all: bool = False) -> None:
    """The simulation case: scheme, start, inner axis, hours, IMU rate, turntable, sensors."""
    add_scheme(p)
    add_start(p, allow_all=start_all)
    add_inner_axis(p)
    add_hours(p)
    p.add_argument("--imu-rate", dest="imu_rate", type=float, default=100.0, help=imu_rate_help)
    add_turntable(p)
    add_imu(p)


def add_align_min(p, help: str) -> None:
    """``--align-min`` (min, default 15)."""
    p.add_argument("--align-min", dest="align_min", type=float, default=None, help=help)


def add_metric(p) -> None:
    """``--metric`` (the per-run indicator)."""
    p.add_argument("--metric", default="max",
                   help="per-run indicator: max |x| (default), rms or final value")


def add_json(p, help: str = "print JSON") -> None:
    """``--json``."""
    p.add_argument("--json", action="store_true", help=help)


def add_out(p) -> None:
    """``--out FILE`` (also write the JSON record there)."""
    p.add_argument("--out", help="also write the JSON to this file (checked before the work, "
                                 "written atomically; an existing file is kept unless --force)")


def add_seed(p, help: str = "random seed, a non-negative integer, default 0") -> None:
    """``--seed N``."""
    p.add_argument("--seed", type=int, default=0, help=help)


def add_force(p, out: bool = False) -> None:
    """``--force``: run beyond the resource budget (and overwrite ``--out`` if ``out``)."""
    what = ("run even if the estimated memory or time exceeds the budget (8 GiB, 1 h); "
            "refused runs print the estimate")
    if out:
        what += "; also overwrite an existing --out file"
    p.add_argument("--force", action="store_true", help=what)


def add_quiet(p) -> None:
    """``--quiet`` (no progress bar)."""
    p.add_argument("--quiet", action="store_true",
                   help="no progress bar (it is shown only when stderr is a terminal)")
