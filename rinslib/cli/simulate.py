"""Command ``simulate``: Monte Carlo navigation simulation of one scheme.

``python -m rinslib simulate --scheme SCHEME [--hours 24] [--runs 50] [--imu-rate 100]
[--rate-dps 10] [--accel-dps2 10] [--dwell-s 60] [--imu errors.json | --preset NAME]
[--start K] [--inner-axis y|x] [--seed 0] [--metric max|rms|final] [--json] [--out FILE]
[--force] [--quiet]``

Monte Carlo case (a): the constant errors of ``--imu`` (a JSON file or a preset) or
``--preset`` (a preset of :data:`rinslib.sensors.PRESETS`) in every run, independent noise
per run. ``--start K`` starts the navigation at cyclic position K of the scheme and
``--inner-axis`` sets its axis assignment (:mod:`rinslib.cli.options`); the record then has
``start`` (and ``inner_axis``); ``--start all`` is refused (one Monte Carlo per start: run
them one K at a time). The site is the assumed default (34.8 N, 113.6 E, 100 m), the Earth
WGS-84, outputs every 10 s. The JSON has ``scheme``, ``hours``, ``runs``, ``metric``,
``samples_per_s`` and ``errors``: ``{lat_m, lon_m, ve_mps, vn_mps, roll_arcsec,
pitch_arcsec, yaw_arcsec}``, each ``{"mean": .., "std": ..}`` over the runs of the chosen
metric (plus ``closed: false`` for a non-closed scheme, with a warning on stderr). A
progress bar is shown on a terminal (stderr) only, and not with ``--quiet``. Before any
work: the options are checked (``--runs`` and ``--seed`` integers, ``--out`` writable and
not an existing file unless ``--force``), and the Monte Carlo is refused when its estimate
(:func:`rinslib.montecarlo.estimate_monte_carlo`) exceeds the budget (8 GiB or 1 h) unless
``--force``. Ctrl-C stops the run (status 130).
"""
from __future__ import annotations


from .options import (add_case, blame_imu, add_force, add_json, add_out, add_quiet, add_seed,
                      case_from_args, check_choice, check_finite, check_out, closed_fields,
                      emit, imu_label, Progress, scheme_fields, seed_from_args,
                      write_json)
from .tables import INDICATOR_UNITS, cell, format_table, variant_label
from ..validation import positive_integer

__all__ = ["add_arguments", "build", "simulate_record", "run"]


def add_arguments(p) -> None:
    """Add the options of ``simulate``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    add_case(p)
    p.add_argument("--runs", type=int, default=50, help="Monte Carlo runs, default 50")
    add_seed(p)
    p.add_argument("--metric", default="max",
                   help="per-run indicator: max |x| (default), rms or final value")
    add_json(p)
    add_out(p)
    add_force(p, out=True)
    add_quiet(p)


def build(args):
    """The simulation configuration of the parsed options.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    tuple
        (:class:`rinslib.montecarlo.SimConfig`, :class:`rinslib.sensors.SensorErrors`);
        ``ValueError`` naming the option on bad input.
    """
    from ..montecarlo import METRICS, SimConfig

    check_choice(args.metric, METRICS, "--metric")
    positive_integer(args.runs, "--runs")
    seed_from_args(args)
    check_out(args.out, args.force)
    scheme, tt, errors = case_from_args(args, allow_all=False)
    cfg = SimConfig(scheme, hours=args.hours, imu_rate=args.imu_rate, turntable=tt)
    return cfg, errors


def simulate_record(cfg, res, metric: str) -> dict:
    """The JSON record of ``simulate``.

    Parameters
    ----------
    cfg : rinslib.montecarlo.SimConfig
        The simulated case.
    res : rinslib.montecarlo.MonteCarloResult
        Its Monte Carlo result.
    metric : str
        The per-run metric (``max``, ``rms`` or ``final``).

    Returns
    -------
    dict
        ``scheme``, ``hours`` (h), ``runs``, ``metric``, ``samples_per_s`` (IMU samples
        per second of wall time) and ``errors`` (``res.summary()``: mean and standard
        deviation over the runs per indicator, m, m/s, arcsec).
    """
    return {"scheme": cfg.scheme.name, "hours": cfg.hours, "runs": res.runs,
            "metric": metric, "samples_per_s": res.samples_per_s, "errors": res.summary()}


def run(args) -> int:
    """Run the Monte Carlo simulation and print its summary.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    from ..montecarlo import run_monte_carlo

    cfg, errors = build(args)
    with Progress(args, total=args.runs, unit="run", desc=cfg.scheme.name) as bar, \
            blame_imu(args):
        res = run_monte_carlo(cfg, errors, runs=args.runs, seed=args.seed,
                              metric=args.metric, progress=bar.to if bar.active else None,
                              force=args.force)
    extra, warning = closed_fields(cfg.scheme)
    obj = {**simulate_record(cfg, res, args.metric), **scheme_fields(args, cfg.scheme), **extra}
    cause = f"{imu_label(args)} (sensor errors too large for double precision)"
    if args.out:
        write_json(check_finite(obj, cause), args.out, args.force)
    title = (f"{cfg.scheme.name} ({cfg.scheme.status}{variant_label(obj)}): {res.runs} runs "
             f"x {cfg.hours:g} h at "
             f"{cfg.imu_rate:g} Hz, metric {args.metric}, "
             f"{res.samples_per_s / 1e6:.1f} M samples/s")
    unit = INDICATOR_UNITS
    table = format_table([[k, cell(v["mean"], unit[k]), cell(v["std"], unit[k])]
                          for k, v in obj["errors"].items()],
                         ["indicator", "mean", "std"], [None, "m", "m"], indent="  ")
    lines = [title, table]
    emit(obj, args.json, "\n".join(lines), cause=cause, warning=warning)
    return 0
