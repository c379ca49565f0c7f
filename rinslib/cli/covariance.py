"""Commands ``covariance`` and ``budget``: the linear error model of one scheme.

``python -m rinslib covariance --scheme S [--start K|all] [--inner-axis y|x] [--hours 24]
[--imu errors.json | --preset NAME] [--rate-dps 10] [--accel-dps2 10] [--dwell-s 60]
[--imu-rate 100] [--case a|b] [--dt 10] [--force] [--quiet] [--json]``
prints the exact Monte Carlo statistics of the linear error model (:mod:`rinslib.errormodel`):
``rms_max``, the maximum over the run of the exact RMS of each indicator of the paper's
Table 6, plus the expected indicators (``expected``; see
:func:`rinslib.errormodel.table6_expected`).

``python -m rinslib budget --scheme S [...] [--json]`` prints the error budget: the share of
each sensor-error term in the expected mean square of each indicator, and the indicator
with that term alone.

``--start K`` starts the navigation at cyclic position K (1..N; 1 = the catalogued start)
and adds ``start`` to the record; ``--inner-axis`` adds ``inner_axis``. ``--start all`` runs
every start position: the record is ``{"scheme", "status", "hours", ["case",] "start":
"all", "starts": [record of start 1, ..., record of start N]}``, each entry the record of
that one start (with ``start``); the estimate of all N runs is checked against the budget
before the first. Without these options (and for a scheme at start 1 with inner axis y)
the records have no ``start`` / ``inner_axis`` fields.

Units at this edge: m, m/s, arcsec; deg/s, deg/s^2, s for the turntable. ``--imu-rate`` is
accepted for symmetry with ``simulate``: the linear model is continuous in time (no IMU
sampling), so it does not change the result. A given ``--dt`` is used exactly as given: a
step that does not divide the scheme's cycle (relative 1e-9) or a run shorter than one step is
refused with a message naming the nearest dividing steps; without ``--dt`` the step is the
one nearest 10 s that divides the cycle (:func:`rinslib.errormodel.output_step`; 10.0317 s for
the 1264 s cycle of options 1-3). ``--hours`` is used exactly: the output grid takes whole
steps and ends on the end of the run itself (:func:`output_times`), so ``final`` is the
value at ``--hours``. The run is
refused before the work when its estimate (:func:`rinslib.errormodel.estimate_linear_model`)
exceeds the budget (8 GiB, 1 h) unless ``--force``. A non-closed scheme gets a warning on
stderr and ``closed: false`` in the JSON (the records of closed schemes are unchanged). A
progress bar over the stages of the model (:data:`STAGES`) is shown on stderr when it is a
terminal (not with ``--quiet``); the tables are rendered by :mod:`rinslib.cli.tables`.
"""
from __future__ import annotations

from ..units import INDICATOR_NAMES, MC_CASE_DESCRIPTIONS, MC_CASES
from ..validation import positive_number
from .options import (Progress, add_case, add_force, add_json, add_quiet, blame_imu,
                      case_from_args, closed_fields, emit, imu_label, scheme_fields,
                      starts_from_args)
from .tables import INDICATOR_UNITS, cell, format_table, variant_label


def _cause(args) -> str:
    """The inputs blamed for a non-finite record."""
    return (f"{imu_label(args)}, --hours {args.hours:g} or --dwell-s {args.dwell_s:g} (the "
            "result overflows double precision)")

__all__ = ["covariance_report", "budget_report", "add_covariance_arguments", "run_covariance",
           "add_budget_arguments", "run_budget", "records_by_start"]


def _display(values) -> dict:
    """SI indicator values (7,) -> ``{name: value in display units, rounded to 1e-6}``."""
    from ..units import indicator_factors

    return {k: float(round(v * s, 6))
            for k, v, s in zip(INDICATOR_NAMES, values, indicator_factors())}


def _default_errors(errors):
    from ..sensors import SensorErrors

    return errors if errors is not None else SensorErrors.from_preset("default")


STAGES = ("unit responses", "statistics")
"""The stages of the linear model reported to ``progress`` (the progress bar of
``covariance`` and ``budget``)."""

DEFAULT_STEP_S = 10.0
"""The output step requested when ``--dt`` is not given (s); the model uses the divisor of
the cycle nearest to it."""


def output_step_from_args(args, scheme, turntable) -> float:
    """The output step for ``--dt``: exactly as given, or refused; the default if not given.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options (``args.dt`` in s, or None).
    scheme : rinslib.schemes.Scheme
        The scheme, whose cycle the step must divide.
    turntable : rinslib.turntable.Turntable
        The turntable timing of the cycle.

    Returns
    -------
    float
        The step to pass to the model (s): ``args.dt`` when it divides the cycle to a
        relative 1e-9, :data:`DEFAULT_STEP_S` when ``--dt`` is not given.

    Raises
    ------
    ValueError
        If ``--dt`` is not a positive finite number or does not divide the cycle (the message
        names the nearest dividing steps).
    """
    import math

    from ..turntable import Trajectory

    if args.dt is None:
        return DEFAULT_STEP_S
    dt = positive_number(args.dt, "--dt")
    cycle = Trajectory(scheme, turntable).cycle_time
    n = max(1, round(cycle / dt))
    if abs(cycle / n - dt) > 1e-9 * dt:
        k = cycle / dt
        near = sorted({cycle / max(1, math.ceil(k)), cycle / max(1, math.floor(k))})
        raise ValueError(f"--dt {dt:g} s does not divide the {cycle:g} s cycle of "
                         f"{scheme.name!r} (the output grid takes a whole number of steps per "
                         f"cycle): use {' or '.join(f'{x:.10g} s' for x in near)}")
    return dt


def output_times(scheme, turntable, hours: float, dt: float, force: bool = False):
    """The output times of ``covariance`` and ``budget``: the run as given, to its very end.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme, whose cycle the step divides.
    turntable : rinslib.turntable.Turntable or None
        Turntable timing (the library default if None).
    hours : float
        Duration of the run (h), used exactly.
    dt : float
        Requested output step (s); the step is the divisor of the cycle nearest to it
        (:func:`rinslib.errormodel.output_step`).
    force : bool
        Build the grid even beyond the resource budget.

    Returns
    -------
    numpy.ndarray
        ``0, step, 2 step, ...`` and, when the run does not end on a step, its end
        ``hours * 3600`` itself (s): the last output is the end of the run as given.

    Raises
    ------
    ValueError
        If the run is shorter than one step, or (``ResourceLimitError``) the grid exceeds the
        budget and not ``force``.
    """
    import math

    import numpy as np

    from ..errormodel import estimate_output_grid, output_step
    from ..turntable import Trajectory, Turntable
    from ..validation import check_budget

    step = output_step(Trajectory(scheme, turntable or Turntable()).cycle_time, dt)
    end = hours * 3600.0
    if end * (1 + 1e-12) < step:
        raise ValueError(f"--hours {hours:g} ({end:g} s) is shorter than one output step "
                         f"({step:.6g} s): lengthen --hours or shorten --dt")
    n_t = math.floor(end * (1 + 1e-12) / step) + 2
    check_budget(estimate_output_grid(n_t), "the linear model", "--hours or raise --dt", force)
    grid = np.arange(0.0, end * (1 + 1e-12), step)
    if end - grid[-1] > 1e-9 * step:
        grid = np.append(grid, end)
    return grid


def covariance_report(scheme, turntable=None, errors=None, hours: float = 24.0,
                      case: str = "a", dt: float = 10.0, force: bool = False,
                      progress=None) -> dict:
    """The JSON record of the ``covariance`` command.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme (resolve names with :func:`rinslib.catalogue.resolve_scheme` first).
    turntable : rinslib.turntable.Turntable, optional
        Turntable timing (rad/s, rad/s^2, s); the library default if None.
    errors : rinslib.sensors.SensorErrors, optional
        Sensor errors (SI); the ``default`` preset if None.
    hours : float
        Duration, h.
    case : str
        Monte Carlo case of :data:`rinslib.units.MC_CASES`: ``"a"`` (constant errors
        fixed, noise per run) or ``"b"`` (constant errors drawn per run).
    dt : float
        Output step, s.
    force : bool
        Run even if the estimate exceeds the budget.
    progress : callable, optional
        Called with the name of each stage as it starts (:data:`STAGES`); the record does
        not depend on it.

    Returns
    -------
    dict
        ``scheme``, ``status``, ``hours``, ``case``, ``cycle_s`` (s), ``rms_max`` and
        ``expected`` (``max_lower_bound``, ``max_abs_mean``, ``final``, ``rms``), each a
        dict of the seven indicators in m, m/s and arcsec, and ``note``.
    """
    from ..studies import analyse

    from ..errormodel import unit_responses

    step = progress or (lambda name: None)
    step(STAGES[0])
    times = output_times(scheme, turntable, hours, dt, force)
    resp = unit_responses(scheme, turntable, hours, times=times, force=force)
    step(STAGES[1])
    res = analyse(scheme, _default_errors(errors), turntable, hours, case=case,
                  responses=resp, force=force)
    exp = res["expected"]
    return {
        "scheme": scheme.name, "status": scheme.status, "hours": hours, "case": case,
        "cycle_s": round(res["responses"].period, 6),
        "rms_max": _display(exp["max_rms"]),
        "expected": {"max_lower_bound": _display(exp["max_lower"]),
                     "max_abs_mean": _display(exp["max_mean"]),
                     "final": _display(exp["final"]), "rms": _display(exp["rms"])},
        "note": "exact moments of the linear error model; E[max_t |x|] has no closed form: "
                "max_lower_bound = max_t E|x(t)| <= E[max_t |x|]",
    }


def budget_report(scheme, turntable=None, errors=None, hours: float = 24.0,
                  dt: float = 10.0, force: bool = False, progress=None) -> dict:
    """The JSON record of the ``budget`` command.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme (resolve names with :func:`rinslib.catalogue.resolve_scheme` first).
    turntable : rinslib.turntable.Turntable, optional
        Turntable timing (rad/s, rad/s^2, s); the library default if None.
    errors : rinslib.sensors.SensorErrors, optional
        Sensor errors (SI); the ``default`` preset if None.
    hours : float
        Duration, h.
    dt : float
        Output step, s.
    force : bool
        Run even if the estimate exceeds the budget.
    progress : callable, optional
        Called with the name of each stage as it starts (:data:`STAGES`); the record does
        not depend on it.

    Returns
    -------
    dict
        ``scheme``, ``status``, ``hours``, ``share`` (indicator -> term -> share of the
        expected mean square, 1 in total), ``alone_max`` (term -> indicators with that term
        alone), ``rms_total`` (indicators, m, m/s, arcsec) and ``note``
        (:func:`rinslib.errormodel.budget`).
    """
    from ..errormodel import budget, noise_levels, parameter_vector, unit_responses

    step = progress or (lambda name: None)
    errors = _default_errors(errors)
    step(STAGES[0])
    resp = unit_responses(scheme, turntable, hours, keep_states=False, force=force,
                          times=output_times(scheme, turntable, hours, dt, force))
    step(STAGES[1])
    b = budget(resp, parameter_vector(errors), *noise_levels(errors), lab=errors)
    share = {ind: {t: float(round(b["share"][k, i], 6)) for k, t in enumerate(b["terms"])}
             for i, ind in enumerate(INDICATOR_NAMES)}
    alone = {t: _display(b["alone_max"][k]) for k, t in enumerate(b["terms"])}
    return {"scheme": scheme.name, "status": scheme.status, "hours": hours,
            "share": share, "alone_max": alone, "rms_total": _display(b["rms_total"]),
            "note": "share of each term in E[mean_t y^2] with every constant term an "
                    "independent zero-mean error of standard deviation |value|"}


def add_budget_arguments(p) -> None:
    """Add the options of ``budget`` (the simulation case and ``--dt``).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    add_case(p, imu_rate_help="IMU rate (Hz); accepted for symmetry with simulate, "
                              "unused (the linear model is continuous)", start_all=True)
    p.add_argument("--dt", type=float, default=None,
                   help="output step (s); a given step must divide the scheme's cycle exactly "
                        "(else the message names the nearest dividing steps); default: the "
                        "step nearest 10 s that divides the cycle")
    add_force(p)
    add_quiet(p)
    add_json(p)


def add_covariance_arguments(p) -> None:
    """Add the options of ``covariance`` (those of ``budget`` and ``--case``).

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    add_budget_arguments(p)
    p.add_argument("--case", default="a", choices=MC_CASES,
                   help="; ".join(MC_CASE_DESCRIPTIONS[c] for c in MC_CASES)
                   + " (default a; in b the values of --imu are the standard deviations)")


def records_by_start(args, report, keep_states: bool = True):
    """The record of ``covariance`` or ``budget`` for the options, one start or every start.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_budget_arguments` (and ``--case``).
    report : callable
        ``report(scheme, turntable, errors, dt, progress) -> dict``: one start's record
        (:func:`covariance_report` or :func:`budget_report` with the other options bound).
    keep_states : bool
        Whether ``report`` keeps the states (for the estimate of ``--start all``).

    Returns
    -------
    tuple
        ``(record, scheme, starts)``: the single record (with the ``start`` and
        ``inner_axis`` fields of :func:`rinslib.cli.options.scheme_fields`) when ``--start``
        is absent or one K, ``starts`` None; for ``--start all`` the record
        ``{"scheme", "status", "hours", "start": "all", "starts": [...]}`` and the tuple of
        start positions. ``ValueError`` naming the option on bad input, and
        ``ResourceLimitError`` if the N runs together exceed the budget (not ``--force``).
    """
    from ..errormodel import estimate_linear_model
    from ..validation import check_budget

    scheme, tt, errors = case_from_args(args)
    dt = output_step_from_args(args, scheme, tt)
    starts = starts_from_args(args, scheme)
    if starts is not None and len(starts) == 1:
        starts = None
    n = 1 if starts is None else len(starts)
    if starts is not None:
        est = estimate_linear_model(scheme, tt, keep_states=keep_states,
                                    times=output_times(scheme, tt, args.hours, dt, args.force))
        est["seconds"] *= n
        check_budget(est, f"the linear model at {n} start positions",
                     "--hours, raise --dt or give one --start K", args.force)
    with Progress(args, total=len(STAGES) * n, unit="stage", desc=scheme.name) as bar, \
            blame_imu(args):
        if starts is None:
            rec = report(scheme, tt, errors, dt, bar.stage)
            return {**rec, **scheme_fields(args, scheme)}, scheme, None
        entries = []
        for k in starts:
            sk = scheme.with_start(k)
            rec = report(sk, tt, errors, dt, lambda name, k=k: bar.stage(f"start {k}: {name}"))
            entries.append({**rec, **scheme_fields(args, sk)})
    head = {key: entries[0][key] for key in ("scheme", "status", "hours", "case")
            if key in entries[0]}
    axis = {"inner_axis": entries[0]["inner_axis"]} if "inner_axis" in entries[0] else {}
    return {**head, **axis, "start": "all", "starts": entries}, scheme, starts


def _rms_by_start(rec: dict, key: str, title: str) -> str:
    """The text table of ``--start all``: one row per start, the seven indicators of ``key``."""
    from ..units import INDICATOR_NAMES as names

    rows = [[e["start"], *(e[key][k] for k in names)] for e in rec["starts"]]
    return "\n".join([title, format_table(rows, ["start", *names],
                                          ["count", *(INDICATOR_UNITS[k] for k in names)])])


def run_covariance(args) -> int:
    """Print the exact statistics of the linear error model (:func:`covariance_report`).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_covariance_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    rep, scheme, starts = records_by_start(
        args, lambda sc, tt, errors, dt, progress: covariance_report(
            sc, tt, errors, args.hours, args.case, dt, args.force, progress=progress))
    extra, warning = closed_fields(scheme)
    rep.update(extra)
    if starts is not None:
        text = _rms_by_start(rep, "rms_max", f"{rep['scheme']} ({rep['status']}), "
                             f"{rep['hours']:g} h, case {rep['case']}: max over the run of "
                             "the exact RMS, per start position (m, m/s, arcsec)")
        emit(rep, args.json, text, cause=_cause(args), warning=warning)
        return 0
    low = rep["expected"]["max_lower_bound"]
    lines = [f"{rep['scheme']} ({rep['status']}{variant_label(rep)}), {rep['hours']:g} h, "
             f"case {rep['case']}, "
             f"cycle {rep['cycle_s']:.0f} s: max over the run of the exact RMS",
             format_table([[k, cell(v, INDICATOR_UNITS[k]), cell(low[k], INDICATOR_UNITS[k])]
                           for k, v in rep["rms_max"].items()],
                          ["indicator", "rms max", "E|x| max >="], [None, "m", "m"],
                          indent="  ")]
    emit(rep, args.json, "\n".join(lines), cause=_cause(args), warning=warning)
    return 0


def run_budget(args) -> int:
    """Print the error budget (:func:`budget_report`).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_budget_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    rep, scheme, starts = records_by_start(
        args, lambda sc, tt, errors, dt, progress: budget_report(
            sc, tt, errors, args.hours, dt, args.force, progress=progress),
        keep_states=False)
    extra, warning = closed_fields(scheme)
    rep.update(extra)
    if starts is not None:
        text = _rms_by_start(rep, "rms_total", f"{rep['scheme']} ({rep['status']}), "
                             f"{rep['hours']:g} h: the total RMS per start position (m, m/s, "
                             "arcsec); the shares per start with --json")
        emit(rep, args.json, text, cause=_cause(args), warning=warning)
        return 0
    rows = [[t, *(cell(100 * rep["share"][k][t], "%") for k in INDICATOR_NAMES)]
            for t in rep["alone_max"]]
    rows.append(["rms total", *(rep["rms_total"][k] for k in INDICATOR_NAMES)])
    lines = [f"{rep['scheme']} ({rep['status']}{variant_label(rep)}), {rep['hours']:g} h: "
             "share of E[mean y^2] "
             "(%) per term; last row: the total RMS (m, m/s, arcsec)",
             format_table(rows, ["term", *INDICATOR_NAMES],
                          [None, *(INDICATOR_UNITS[k] for k in INDICATOR_NAMES)])]
    emit(rep, args.json, "\n".join(lines), cause=_cause(args), warning=warning)
    return 0
