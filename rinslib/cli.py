"""Command line: ``python -m rinslib COMMAND ...``.

Commands live in :data:`COMMANDS` (name -> (add_arguments, run, help)): ``schemes`` here,
the others in ``modulation_cli`` (residuals, velocity), ``simulation_cli`` (simulate),
``errormodel_cli`` (covariance, budget) and ``design_cli`` (design), which add themselves. Wherever a command takes ``--scheme`` it
accepts a catalogue name or alias, a CSV path, or an inline sequence string.
"""
from __future__ import annotations

import argparse
import json
import sys

from .catalogue import catalogue, resolve_scheme

__all__ = ["main", "COMMANDS", "add_scheme_argument", "add_case_arguments", "case_from_args",
           "emit"]


def add_scheme_argument(p: argparse.ArgumentParser, required: bool = True):
    p.add_argument("--scheme", required=required,
                   help="catalogue name or alias, CSV file, or inline sequence ('E G F H ...')")
    p.add_argument("--reading", default="base", choices=["base", "imu", "gimbal"],
                   help="reading of an inline sequence (default: base)")


def add_case_arguments(p: argparse.ArgumentParser, imu_rate_help: str = "IMU rate (Hz), default 100"):
    """The simulation case shared by ``simulate``, ``covariance`` and ``budget``: scheme,
    duration, IMU rate, turntable timing (assumed defaults) and sensor errors."""
    add_scheme_argument(p)
    p.add_argument("--hours", type=float, default=24.0, help="duration (h), default 24")
    p.add_argument("--imu-rate", type=float, default=100.0, help=imu_rate_help)
    p.add_argument("--rate-dps", type=float, default=10.0,
                   help="turntable rate (deg/s), default 10 (assumed)")
    p.add_argument("--accel-dps2", type=float, default=10.0,
                   help="turntable angular acceleration (deg/s^2), default 10 (assumed)")
    p.add_argument("--dwell-s", type=float, default=60.0,
                   help="dwell per position (s), default 60 (assumed)")
    p.add_argument("--imu", default="default",
                   help="sensor errors: JSON file or preset (default, perfect); default: default")


def case_from_args(args):
    """``(scheme, turntable, sensor_errors)`` from :func:`add_case_arguments`' options, after
    checking ``--hours`` and ``--imu-rate`` (``ValueError`` naming the option)."""
    from .sensors import SensorErrors
    from .turntable import Turntable
    from .validation import positive_number

    positive_number(args.hours, "--hours")
    positive_number(args.imu_rate, "--imu-rate")
    scheme = resolve_scheme(args.scheme, args.reading)
    tt = Turntable.from_degrees(args.rate_dps, args.accel_dps2, args.dwell_s)
    return scheme, tt, SensorErrors.from_json(args.imu)


def emit(obj, as_json: bool, text: str | None = None, out=None):
    """Print ``obj`` as JSON, or ``text`` (defaults to JSON too)."""
    out = out or sys.stdout
    if as_json or text is None:
        json.dump(obj, out, indent=2)
        out.write("\n")
    else:
        out.write(text.rstrip("\n") + "\n")


# -- schemes --------------------------------------------------------------------------------
def _schemes_args(p):
    p.add_argument("--json", action="store_true", help="print a JSON list")
    p.add_argument("--scheme", action="append",
                   help="show this scheme instead of the catalogue (repeatable)")
    p.add_argument("--reading", default="base", choices=["base", "imu", "gimbal"])


def _schemes_run(args):
    from .properties import scheme_properties

    schemes = ([resolve_scheme(s, args.reading) for s in args.scheme] if args.scheme
               else list(catalogue().values()))
    rows = [scheme_properties(s) for s in schemes]
    lines = [f"{'name':<9} {'positions':>9} {'max z/y deg':>12} {'closed':>6} {'period':>6} "
             f"{'odd':>4}  status"]
    for r in rows:
        mc = r["max_cumulative_deg"]
        lines.append(f"{r['name'][:9]:<9} {r['positions']:>9} {mc['z']:>5.0f}/{mc['y']:<6.0f} "
                     f"{str(r['closed']):>6} {str(r['compensation_period']):>6} "
                     f"{r['odd_symmetry']:>4}  {r['status']}  ({', '.join(r['aliases'][:1])})")
    emit(rows, args.json, "\n".join(lines))
    return 0


COMMANDS: dict[str, tuple] = {
    "schemes": (_schemes_args, _schemes_run, "the scheme catalogue and its properties"),
}


def _register_commands():
    """Import the modules that add their commands to :data:`COMMANDS` (imported here, not
    at module level, so that ``rinslib.cli`` itself stays light and free of import cycles)."""
    from . import design_cli, errormodel_cli, modulation_cli, simulation_cli  # noqa: F401


def main(argv=None) -> int:
    _register_commands()
    parser = argparse.ArgumentParser(
        prog="python -m rinslib",
        description="rinslib: dual-axis rotation modulation schemes for rotational INS, "
                    "the companion to Chen et al., Sensors 2026, 26(6), 1796.")
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (add, _, help_) in COMMANDS.items():
        add(sub.add_parser(name, help=help_, description=help_))
    args = parser.parse_args(argv)
    try:
        return COMMANDS[args.command][1](args)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
