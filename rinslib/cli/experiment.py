"""Command ``experiment``: the emulated laboratory experiment of one scheme.

``python -m rinslib experiment --scheme S [--start K] [--inner-axis y|x] [--align-min 15]
[--hours 24] [--imu errors.json | --preset NAME] [--seed 0] [--runs 1] [--imu-rate 100]
[--rate-dps 10] [--accel-dps2 10] [--dwell-s 60] [--metric max|rms|final] [--json]
[--out FILE] [--force] [--quiet]``

Each run (:func:`rinslib.experiment.run_experiment`): the IMU is switched on (its turn-on
biases drawn from the run's key), aligned for ``--align-min`` minutes at the scheme's first
stop with the turntable still (coarse alignment and a zero-velocity Kalman filter), then
navigates for ``--hours`` from the aligned attitude while the turntable runs the scheme
(the nonlinear simulation at ``--imu-rate``), on the laboratory turntable
(:func:`rinslib.sensor_presets.lab_turntable`: the paper's rate resolution, an assumed
encoder error, the timing of ``--rate-dps``, ``--accel-dps2``, ``--dwell-s``). The paper made one run per scheme (the
default ``--runs 1``). The sensor errors default to the ``lab`` preset. The JSON has the
shape of ``simulate`` (``scheme``, ``hours``, ``runs``, ``metric``, ``samples_per_s``,
``errors``: ``{indicator: {"mean", "std"}}`` over the runs, m, m/s, arcsec) plus
``status``, ``seed`` and ``alignment`` (``minutes``, the roll, pitch and yaw errors after
the alignment in arcsec as ``{"mean", "std"}``, the filter's ``sigma_arcsec`` and the
per-run errors). Bad input (a non-positive or NaN alignment time or duration, an alignment
longer than the run, a count < 1, a negative seed) is one line naming the option, exit
status 2. A progress bar on a terminal's stderr (not with ``--quiet``).
"""
from __future__ import annotations

from .options import (Progress, add_case, add_force, add_json, add_out, add_quiet, add_seed,
                      blame_imu, case_from_args, check_choice, check_out, closed_fields, emit,
                      scheme_fields, seed_from_args, write_json)
from .rankings import check_durations, imu_or_lab, lab_turntable_from_args
from .tables import INDICATOR_UNITS, cell, format_table

__all__ = ["add_arguments", "run"]


def add_arguments(p) -> None:
    """Add the options of ``experiment``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    add_case(p)
    p.add_argument("--align-min", dest="align_min", type=float, default=15.0,
                   help="alignment time before the run (min), default 15 (the paper's)")
    p.add_argument("--runs", type=int, default=1,
                   help="runs (each aligned on its own), default 1 (as in the paper)")
    add_seed(p)
    p.add_argument("--metric", default="max",
                   help="per-run indicator: max |x| (default), rms or final value")
    add_json(p)
    add_out(p)
    add_force(p, out=True)
    add_quiet(p)


def run(args) -> int:
    """Run the emulated experiment and print the indicators and the alignment errors.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    from ..experiment import run_experiment
    from ..mcresult import METRICS
    from ..validation import positive_integer

    check_choice(args.metric, METRICS, "--metric")
    runs = positive_integer(args.runs, "--runs")
    seed = seed_from_args(args)
    minutes, hours = check_durations(args)
    check_out(args.out, args.force)
    scheme, _, _ = case_from_args(args, allow_all=False)
    tt = lab_turntable_from_args(args)
    errors, label = imu_or_lab(args)
    with Progress(args, total=runs, unit="run", desc=scheme.name) as bar, blame_imu(args):
        res = run_experiment(scheme, errors, minutes, hours, runs, seed, tt,
                             imu_rate=args.imu_rate, progress=bar.to if bar.active else None,
                             force=args.force)
    extra, warning = closed_fields(scheme)
    obj = {**res.to_dict(args.metric), **scheme_fields(args, scheme), **extra,
           "sensor_errors": label}
    cause = "--imu (sensor errors too large for double precision)"
    if args.out:
        write_json(obj, args.out, args.force)
    al = obj["alignment"]
    title = (f"{scheme.name} ({scheme.status}): {runs} run(s), {minutes:g} min alignment "
             f"then {hours:g} h at {args.imu_rate:g} Hz, sensor errors {label}, metric "
             f"{args.metric}")
    unit = INDICATOR_UNITS
    table = format_table([[k, cell(v["mean"], unit[k]), cell(v["std"], unit[k])]
                          for k, v in obj["errors"].items()],
                         ["indicator", "mean", "std"], [None, "m", "m"], indent="  ")
    atab = format_table([[k, cell(al[k]["mean"], "arcsec"), cell(al[k]["std"], "arcsec"),
                          cell(al["sigma_arcsec"][k.split("_")[0]], "arcsec")]
                         for k in ("roll_arcsec", "pitch_arcsec", "yaw_arcsec")],
                        ["after alignment", "mean", "std", "filter sigma"],
                        [None, "arcsec", "arcsec", "arcsec"], indent="  ")
    emit(obj, args.json, "\n".join([title, table, "", atab]), cause=cause, warning=warning)
    return 0
