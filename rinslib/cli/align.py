"""Command ``align``: the static alignment at a scheme's first stop.

``python -m rinslib align [--minutes 15] [--imu errors.json | --preset NAME] [--scheme S]
[--reading R] [--start K] [--inner-axis y|x] [--imu-rate 100] [--seed 0] [--force] [--json]``

Runs :func:`rinslib.alignment.align`: analytic coarse alignment, then the zero-velocity
Kalman filter, the turntable still at the start orientation of ``--scheme`` (default
``option5``; every catalogued scheme starts with p = b, so only ``--start`` and
``--inner-axis`` change the orientation). The filter is designed for the datasheet of the
sensor class the user names (the preset of ``--preset`` or of ``--imu NAME``), else for the
``default`` preset's (:meth:`rinslib.alignment.AlignmentTuning.from_datasheet`), never for
the errors of a ``--imu`` file. The site is the assumed default (34.8 N, 113.6 E, 100 m), the
Earth WGS-84.

The JSON record: ``roll_arcsec``, ``pitch_arcsec``, ``yaw_arcsec`` (the errors after the
alignment), ``minutes``, ``sigma_arcsec`` (the filter's 1-sigma, ``{roll, pitch, yaw}``),
``coarse_arcsec`` (after the coarse phase), ``predicted_arcsec`` (the analytic errors of the
run's equivalent biases, :func:`rinslib.alignment.predicted_error`), ``coarse_seconds``,
``seed``, ``seconds`` (wall time of the alignment), ``tuning``, ``scheme``, ``status``,
``imu_rate_hz`` (and ``start`` / ``inner_axis`` when given). Bad input (a non-positive,
non-finite or too short ``--minutes``, a duration that is not whole seconds, an unknown
preset, a bad seed or IMU rate) is one line naming the option, exit status 2.
"""
from __future__ import annotations

from ..validation import positive_number
from .options import (add_force, add_imu, add_inner_axis, add_json, add_scheme, add_seed,
                      add_start, blame_imu, emit, errors_from_args, imu_label, scheme_fields,
                      scheme_from_args, seed_from_args, variant_from_args)
from .tables import format_table

__all__ = ["add_arguments", "build", "align_record", "run", "DEFAULT_SCHEME", "MAX_MINUTES"]

DEFAULT_SCHEME = "option5"
"""The scheme of ``align`` without ``--scheme``."""
MAX_MINUTES = 24 * 60.0
"""The longest alignment accepted (min): one day."""


def add_arguments(p) -> None:
    """Add the options of ``align``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    p.add_argument("--minutes", type=float, default=15.0,
                   help="alignment time (min), whole seconds, default 15 (the paper's)")
    add_imu(p)
    add_scheme(p, required=False)
    add_start(p, allow_all=False)
    add_inner_axis(p)
    p.add_argument("--imu-rate", dest="imu_rate", type=float, default=100.0,
                   help="IMU rate (Hz), default 100")
    add_seed(p)
    add_force(p)
    add_json(p)


def build(args):
    """The checked inputs of the parsed options.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    tuple
        (:class:`rinslib.schemes.Scheme`, :class:`rinslib.sensors.SensorErrors`, minutes,
        IMU rate (Hz), seed); ``ValueError`` naming the option on bad input.
    """
    minutes = positive_number(args.minutes, "--minutes")
    if minutes > MAX_MINUTES:
        raise ValueError(f"--minutes must be at most {MAX_MINUTES:g} (one day), got "
                         f"{args.minutes!r}")
    if abs(minutes * 60.0 - round(minutes * 60.0)) > 1e-9 * max(1.0, minutes * 60.0):
        raise ValueError(f"--minutes {args.minutes!r}: the alignment takes whole seconds (its "
                         "filter runs at 1 s), e.g. 15 or 0.5")
    if minutes * 60.0 < 2.0:
        raise ValueError(f"--minutes {args.minutes!r} is too short: at least 2 s (one coarse, "
                         "one filter second)")
    rate = positive_number(args.imu_rate, "--imu-rate")
    if rate > 1e5:
        raise ValueError(f"--imu-rate must be at most 1e5 Hz, got {args.imu_rate!r}")
    if abs(rate - 2 * round(rate / 2)) > 1e-9 * rate:
        raise ValueError(f"--imu-rate {args.imu_rate!r}: the 1 s filter step must be an even "
                         "number of IMU samples (an even rate in Hz, e.g. 100 or 200)")
    seed = seed_from_args(args)
    scheme = scheme_from_args(args.scheme or DEFAULT_SCHEME, args.reading)
    scheme = variant_from_args(args, scheme, allow_all=False)
    return scheme, errors_from_args(args), minutes, rate, seed


def align_record(result, scheme, imu_rate: float, predicted) -> dict:
    """The JSON record of ``align``.

    Parameters
    ----------
    result : rinslib.alignment.Alignment
        The alignment.
    scheme : rinslib.schemes.Scheme
        Its scheme.
    imu_rate : float
        IMU rate (Hz).
    predicted : numpy.ndarray
        (3,) the analytic errors of the run's equivalent biases (rad).

    Returns
    -------
    dict
        :meth:`rinslib.alignment.Alignment.to_dict` (arcsec, min, s) plus ``scheme``,
        ``status``, ``imu_rate_hz`` and ``predicted_arcsec``.
    """
    from ..units import ARCSEC

    rec = {"scheme": scheme.name, "status": scheme.status, **result.to_dict(),
           "imu_rate_hz": imu_rate}
    rec["predicted_arcsec"] = {n: float(v / ARCSEC)
                               for n, v in zip(("roll", "pitch", "yaw"), predicted)}
    return rec


def run(args) -> int:
    """Run the alignment and print its errors.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    from ..alignment import DEFAULT_DATASHEET, AlignmentTuning, align, predicted_error
    from ..sensors import PRESETS

    scheme, errors, minutes, rate, seed = build(args)
    named = args.preset or (args.imu if args.imu in PRESETS else None)
    tuning = AlignmentTuning.from_datasheet(named or DEFAULT_DATASHEET)
    with blame_imu(args):
        res = align(scheme, errors, minutes=minutes, seed=seed, imu_rate=rate,
                    tuning=tuning, history=False, force=args.force)
    obj = {**align_record(res, scheme, rate, predicted_error(scheme, res.errors)),
           **scheme_fields(args, scheme)}
    title = (f"{scheme.name} ({scheme.status}): alignment {minutes:g} min at {rate:g} Hz "
             f"(coarse {res.coarse_seconds:g} s, then the Kalman filter tuned for the "
             f"{tuning.datasheet!r} datasheet), {imu_label(args)}, seed {seed}, "
             f"{res.seconds:.2f} s")
    rows = [[name, obj[f"{name}_arcsec"], obj["sigma_arcsec"][name], obj["coarse_arcsec"][name],
             obj["predicted_arcsec"][name]] for name in ("roll", "pitch", "yaw")]
    table = format_table(rows, ["error", "after alignment", "filter sigma", "after coarse",
                                "predicted"], [None, "arcsec", "arcsec", "arcsec", "arcsec"],
                         indent="  ")
    note = ("  predicted: the errors the run's equivalent biases leave (unobservable on a "
            "static base); arcsec")
    emit(obj, args.json, "\n".join([title, table, note]),
         cause=f"{imu_label(args)} (sensor errors too large for the alignment)")
    return 0
