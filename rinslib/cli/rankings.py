"""Command ``rankings``: how much one run per scheme can show (the emulated experiments).

``python -m rinslib rankings [--experiments 2000] [--seed 0] [--imu errors.json | --preset
NAME] [--align-min 15] [--hours 24] [--null-scheme option1] [--rate-dps 10] [--accel-dps2 10]
[--dwell-s 60] [--json] [--out FILE] [--force] [--quiet]``

Emulates many laboratory experiments with the linear model (:func:`rinslib.experiment.
rankings`): each experiment is five runs, one per option, each with its own turn-on biases,
bias instability, noise and alignment (``--align-min`` minutes at the first stop, then
``--hours`` of navigation), and reports per indicator (the 24 h maximum of ``|x|``, the
Table 6/7 indicator) and option the probability of being lowest, for ``reconstructed`` (the
catalogue's Options 1-5) and ``null`` (``--null-scheme`` five times, where every
probability is 1/5 by exchangeability), on the laboratory turntable
(:func:`rinslib.sensor_presets.lab_turntable`: the paper's rate resolution, an assumed
encoder error, the timing of ``--rate-dps``, ``--accel-dps2``, ``--dwell-s``), plus the probability that Option 5 is lowest in the
four indicators the paper's Section 7 names (longitude, east and north velocity, yaw). The
sensor errors default to the ``lab`` preset (assumed values but the FOG / 50 ug class). The
JSON is :meth:`rinslib.experiment.Rankings.to_dict` (probabilities in 0..1); the table shows
them in %. Bad input (a count < 1, a negative seed, a non-positive or NaN duration, an
alignment longer than the run) is one line naming the option, exit status 2. A progress bar
on a terminal's stderr (not with ``--quiet``); ``--json`` output stays clean.
"""
from __future__ import annotations

from .options import (Progress, add_force, add_imu, add_json, add_out, add_quiet, add_seed,
                      add_turntable, blame_imu, check_out, emit, seed_from_args,
                      turntable_from_args, write_json)
from .tables import format_table

__all__ = ["add_arguments", "imu_or_lab", "check_durations", "lab_turntable_from_args", "run"]


def add_arguments(p) -> None:
    """Add the options of ``rankings``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    p.add_argument("--experiments", type=int, default=2000,
                   help="emulated experiments per variant, default 2000")
    add_seed(p)
    add_imu(p)
    p.add_argument("--align-min", dest="align_min", type=float, default=15.0,
                   help="alignment time before each run (min), default 15 (the paper's)")
    p.add_argument("--hours", type=float, default=24.0,
                   help="navigation time per run (h), default 24 (the paper's)")
    p.add_argument("--null-scheme", dest="null_scheme", default="option1",
                   help="the scheme run five times in the null variant, default option1")
    add_turntable(p)
    add_json(p)
    add_out(p)
    add_force(p, out=True)
    add_quiet(p)


def imu_or_lab(args):
    """The sensor errors of ``--imu`` / ``--preset``, the ``lab`` preset if neither is given.

    Parameters
    ----------
    args : argparse.Namespace
        With ``imu`` and ``preset``.

    Returns
    -------
    tuple
        (:class:`rinslib.sensors.SensorErrors`, label): the errors and their name for the
        record (the preset's name, or ``"custom"``).
    """
    from ..sensors import PRESETS, SensorErrors
    from .options import errors_from_args

    if args.imu is None and args.preset is None:
        return SensorErrors.from_preset("lab"), "lab"
    name = args.preset or args.imu
    return errors_from_args(args), (name if name in PRESETS else "custom")


def lab_turntable_from_args(args):
    """The laboratory turntable with the timing of ``--rate-dps``, ``--accel-dps2``,
    ``--dwell-s``.

    Parameters
    ----------
    args : argparse.Namespace
        With ``rate_dps`` (deg/s), ``accel_dps2`` (deg/s^2) and ``dwell_s`` (s).

    Returns
    -------
    rinslib.turntable.Turntable
        :func:`rinslib.sensor_presets.lab_turntable` (the paper's rate resolution 0.0001
        deg/s, an assumed 2 arcsec encoder error) with that timing; ``ValueError`` naming the
        option for a bad value.
    """
    from ..sensor_presets import lab_turntable

    turntable_from_args(args)  # the checks, naming the options
    return lab_turntable(rate_dps=args.rate_dps, accel_dps2=args.accel_dps2,
                         dwell_s=args.dwell_s)


def check_durations(args) -> tuple[float, float]:
    """The checked ``--align-min`` and ``--hours``.

    Parameters
    ----------
    args : argparse.Namespace
        With ``align_min`` (min) and ``hours`` (h).

    Returns
    -------
    tuple of float
        ``(align_min, hours)``; ``ValueError`` naming the option for a non-positive or
        non-finite value, more than 1e5 h, or an alignment longer than the run.
    """
    from ..validation import positive_number

    hours = positive_number(args.hours, "--hours")
    if hours > 1e5:
        raise ValueError(f"--hours must be at most 1e5 (about 11 years), got {args.hours!r}")
    minutes = positive_number(args.align_min, "--align-min")
    if minutes > 60.0 * hours:
        raise ValueError(f"--align-min {minutes:g}: the alignment is longer than the run "
                         f"(--hours {hours:g})")
    return minutes, hours


def run(args) -> int:
    """Emulate the experiments and print the ranking probabilities.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    from ..catalogue import OPTIONS
    from ..experiment import CLAIM_INDICATORS, VARIANTS, rankings
    from ..units import INDICATOR_NAMES
    from ..validation import positive_integer
    from .options import scheme_from_args

    n = positive_integer(args.experiments, "--experiments")
    seed = seed_from_args(args)
    minutes, hours = check_durations(args)
    check_out(args.out, args.force)
    errors, label = imu_or_lab(args)
    try:
        null = scheme_from_args(args.null_scheme)
    except ValueError as exc:
        raise ValueError(str(exc).replace("--scheme", "--null-scheme", 1)) from None
    tt = lab_turntable_from_args(args)
    from ..validation import ResourceLimitError

    with Progress(args, total=5 * n * len(VARIANTS), unit="run", desc="rankings") as bar, \
            blame_imu(args):
        try:
            res = rankings(errors, experiments=n, seed=seed, null_scheme=null,
                           align_minutes=minutes, hours=hours, turntable=tt,
                           progress=bar.to if bar.active else None, force=args.force)
        except ResourceLimitError as exc:
            raise ValueError(str(exc).replace("reduce the experiments or hours",
                                              "reduce --experiments or --hours")) from None
    res.settings["errors"] = label
    obj = res.to_dict()
    if args.out:
        write_json(obj, args.out, args.force)
    lines = [f"{n} emulated experiments per variant (five runs each, one per option; "
             f"{minutes:g} min alignment, {hours:g} h; sensor errors: {label}), seed {seed}: "
             "probability (%) that each option is lowest"]
    for v in VARIANTS:
        rows = [[name] + [100 * res.lowest[v][i, j] for j in range(5)]
                for i, name in enumerate(INDICATOR_NAMES)]
        rows.append(["all four*"] + [100 * x for x in res.joint[v]])
        lines += ["", f"{v}: " + ", ".join(res.schemes[v]),
                  format_table(rows, ["indicator"] + list(OPTIONS), [None] + ["%"] * 5,
                               indent="  ")]
    se = {v: float(res.stderr(res.claim[v])) for v in VARIANTS}
    lines += ["", "* lowest in all of " + ", ".join(CLAIM_INDICATORS) + " (the paper's "
              "Section 7): Option 5 " + "; ".join(
                  f"{v} {100 * res.claim[v]:.1f} % +- {100 * se[v]:.1f}" for v in VARIANTS)]
    emit(obj, args.json, "\n".join(lines), cause="--imu (the result overflows)")
    return 0
