"""The options shared by the commands of ``python -m rinslib``, each defined once.

Every command that takes a quantity spells it the same way: ``--scheme`` / ``--reading``
(the scheme and the reading of an inline sequence), the simulation case (``--hours``,
``--imu-rate``, ``--rate-dps``, ``--accel-dps2``, ``--dwell-s``, ``--imu``), ``--json``,
``--out`` and ``--seed``. Degrees, degrees per second and seconds exist at this edge only;
the library receives SI values (rad, rad/s, s). Bad values raise ``ValueError`` naming the
option, which :func:`rinslib.cli.main` turns into one ``error: ...`` line and exit status 2.

This module imports nothing heavy at module level (no numba, sympy or scipy): building a
parser must stay cheap.
"""
from __future__ import annotations

import argparse
import json
import sys

from ..validation import nonnegative_number, positive_number

__all__ = ["READINGS", "add_scheme", "add_reading", "add_turntable", "add_case", "add_json",
           "add_out", "add_seed", "check_choice", "rate_dwell_from_args", "turntable_from_args",
           "case_from_args", "write_json", "emit"]

READINGS = ("base", "imu", "gimbal")
"""The readings of a listed sequence (see :mod:`rinslib.schemes`)."""

RATE_WHAT = "--rate-dps (turntable rate, deg/s)"
ACCEL_WHAT = "--accel-dps2 (turntable acceleration, deg/s^2)"
DWELL_WHAT = "--dwell-s (dwell per position, s)"


def add_reading(p: argparse.ArgumentParser,
                help: str = "reading of an inline sequence (default: base)") -> None:
    """Add ``--reading {base,imu,gimbal}`` (default ``base``).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    help : str
        Help text (the design command reads its generated sequences this way).

    Returns
    -------
    None
    """
    p.add_argument("--reading", default="base", choices=READINGS, help=help)


def add_scheme(p: argparse.ArgumentParser, required: bool = True,
               repeatable: bool = False) -> None:
    """Add ``--scheme`` and ``--reading``.

    ``--scheme`` takes a catalogue name or alias, a CSV file or an inline sequence
    (``'E G F H ...'``); resolve it with :func:`rinslib.catalogue.resolve_scheme` and the
    ``--reading`` value.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    required : bool
        Whether ``--scheme`` must be given.
    repeatable : bool
        Accept ``--scheme`` several times (a list in ``args.scheme``).

    Returns
    -------
    None
    """
    what = "catalogue name or alias, CSV file, or inline sequence ('E G F H ...')"
    if repeatable:
        p.add_argument("--scheme", action="append", required=required,
                       help=what + "; repeatable (default: the whole catalogue)")
    else:
        p.add_argument("--scheme", required=required, help=what)
    add_reading(p)


def add_turntable(p: argparse.ArgumentParser, dwell_default: float = 60.0,
                  dwell_help: str = "dwell per position (s), default 60 (assumed)",
                  rate_help: str = "turntable rate (deg/s), default 10 (assumed)",
                  accel: bool = True, legacy_aliases: bool = False) -> None:
    """Add the turntable timing ``--rate-dps``, ``--accel-dps2`` (optional) and ``--dwell-s``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    dwell_default : float
        Default of ``--dwell-s``, s.
    dwell_help, rate_help : str
        Help texts of ``--dwell-s`` and ``--rate-dps``.
    accel : bool
        Add ``--accel-dps2`` (deg/s^2, default 10).
    legacy_aliases : bool
        Also accept ``--rate`` and ``--dwell`` (hidden from the help) for ``--rate-dps`` and
        ``--dwell-s``: the spelling of ``residuals`` and ``velocity`` before the options
        were unified, kept for one release.

    Returns
    -------
    None
    """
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


def add_case(p: argparse.ArgumentParser,
             imu_rate_help: str = "IMU rate (Hz), default 100") -> None:
    """Add the simulation case shared by ``simulate``, ``covariance`` and ``budget``.

    The case is the scheme (:func:`add_scheme`), ``--hours`` (h, default 24),
    ``--imu-rate`` (Hz, default 100), the turntable timing (:func:`add_turntable`: 10 deg/s,
    10 deg/s^2, 60 s dwell, assumed) and ``--imu`` (sensor errors: a JSON file or a preset,
    ``default`` or ``perfect``). Read it back with :func:`case_from_args`.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    imu_rate_help : str
        Help text of ``--imu-rate``.

    Returns
    -------
    None
    """
    add_scheme(p)
    p.add_argument("--hours", type=float, default=24.0, help="duration (h), default 24")
    p.add_argument("--imu-rate", dest="imu_rate", type=float, default=100.0, help=imu_rate_help)
    add_turntable(p)
    p.add_argument("--imu", default="default",
                   help="sensor errors: JSON file or preset (default, perfect); default: default")


def add_json(p: argparse.ArgumentParser, help: str = "print JSON") -> None:
    """Add ``--json`` (print the command's JSON record instead of the text table).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    help : str
        Help text.

    Returns
    -------
    None
    """
    p.add_argument("--json", action="store_true", help=help)


def add_out(p: argparse.ArgumentParser) -> None:
    """Add ``--out FILE`` (also write the JSON record to ``FILE``; see :func:`write_json`).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    p.add_argument("--out", help="also write the JSON to this file")


def add_seed(p: argparse.ArgumentParser) -> None:
    """Add ``--seed N`` (integer random seed, default 0).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    p.add_argument("--seed", type=int, default=0, help="random seed, default 0")


def check_choice(value: str, choices, option: str) -> str:
    """``value`` if it is one of ``choices``, else ``ValueError`` naming ``option``.

    Used for choices owned by a heavy module (checked in ``run``, after its import, so
    that building the parser imports nothing heavy).

    Parameters
    ----------
    value : str
        The parsed value.
    choices : iterable of str
        The admissible values.
    option : str
        The option's name, e.g. ``"--metric"``.

    Returns
    -------
    str
        ``value``.
    """
    choices = tuple(choices)
    if value not in choices:
        raise ValueError(f"{option} must be one of {', '.join(choices)}; got {value!r}")
    return value


def rate_dwell_from_args(args) -> tuple[float, float]:
    """The checked ``--rate-dps`` and ``--dwell-s`` of :func:`add_turntable`.

    Parameters
    ----------
    args : argparse.Namespace
        With ``rate_dps`` (deg/s) and ``dwell_s`` (s).

    Returns
    -------
    tuple of float
        ``(rate_dps, dwell_s)``, deg/s and s; ``ValueError`` naming the option if the rate
        is not positive or the dwell is negative.
    """
    return (positive_number(args.rate_dps, RATE_WHAT),
            nonnegative_number(args.dwell_s, DWELL_WHAT))


def turntable_from_args(args):
    """The :class:`rinslib.turntable.Turntable` of :func:`add_turntable`'s options.

    Parameters
    ----------
    args : argparse.Namespace
        With ``rate_dps`` (deg/s), ``accel_dps2`` (deg/s^2) and ``dwell_s`` (s).

    Returns
    -------
    rinslib.turntable.Turntable
        Rate and acceleration in rad/s and rad/s^2, dwell in s; ``ValueError`` naming the
        option if the rate or acceleration is not positive or the dwell is negative.
    """
    from ..turntable import Turntable

    rate, dwell = rate_dwell_from_args(args)
    return Turntable.from_degrees(rate, positive_number(args.accel_dps2, ACCEL_WHAT), dwell)


def case_from_args(args):
    """``(scheme, turntable, sensor_errors)`` of :func:`add_case`'s options.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_case`.

    Returns
    -------
    tuple
        (:class:`rinslib.schemes.Scheme`, :class:`rinslib.turntable.Turntable`,
        :class:`rinslib.sensors.SensorErrors`), after checking ``--hours`` (h) and
        ``--imu-rate`` (Hz) are positive (``ValueError`` naming the option).
    """
    from ..catalogue import resolve_scheme
    from ..sensors import SensorErrors

    positive_number(args.hours, "--hours")
    positive_number(args.imu_rate, "--imu-rate")
    scheme = resolve_scheme(args.scheme, args.reading)
    tt = turntable_from_args(args)
    return scheme, tt, SensorErrors.from_json(args.imu)


def write_json(obj, path: str) -> None:
    """Write ``obj`` to ``path`` as indented JSON with a trailing newline (``--out``).

    Parameters
    ----------
    obj : JSON-serialisable
        The command's record.
    path : str
        File name.

    Returns
    -------
    None
    """
    with open(path, "w") as fh:
        json.dump(obj, fh, indent=2)
        fh.write("\n")


def emit(obj, as_json: bool, text: str | None = None, out=None) -> None:
    """Print ``obj`` as indented JSON, or ``text`` (JSON too when ``text`` is None).

    Parameters
    ----------
    obj : JSON-serialisable
        The command's record.
    as_json : bool
        The ``--json`` flag.
    text : str, optional
        The human-readable table.
    out : file, optional
        Stream (default ``sys.stdout``).

    Returns
    -------
    None
    """
    out = out or sys.stdout
    if as_json or text is None:
        json.dump(obj, out, indent=2)
        out.write("\n")
    else:
        out.write(text.rstrip("\n") + "\n")
