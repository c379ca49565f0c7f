"""Commands ``covariance`` and ``budget`` (registered in :data:`rinslib.cli.COMMANDS`).

``python -m rinslib covariance --scheme S [--hours 24] [--imu errors.json] [--rate-dps 10]
[--accel-dps2 10] [--dwell-s 60] [--imu-rate 100] [--case a|b] [--json]`` prints the exact
Monte Carlo statistics of the linear error model (:mod:`rinslib.errormodel`): ``rms_max``,
the maximum over the run of the exact RMS of each Table-6 indicator, plus the expected
indicators (``expected``; see :func:`rinslib.errormodel.table6_expected`).

``python -m rinslib budget --scheme S [...] [--json]`` prints the error budget: the share of
each sensor-error term in the expected mean square of each indicator, and the indicator
with that term alone.

Units at this edge: m, m/s, arcsec; deg/s, deg/s^2, s for the turntable. ``--imu-rate`` is
accepted for symmetry with ``simulate``: the linear model is continuous in time (no IMU
sampling), so it does not change the result.
"""
from __future__ import annotations


from .cli import COMMANDS, add_case_arguments, case_from_args, emit

__all__ = ["covariance_report", "budget_report"]


def _common(p):
    add_case_arguments(p, imu_rate_help="IMU rate (Hz); accepted for symmetry with simulate, "
                                        "unused (the linear model is continuous)")
    p.add_argument("--dt", type=float, default=10.0, help="output step (s), default 10")
    p.add_argument("--json", action="store_true", help="print JSON")


def _setup(args):
    return case_from_args(args)


def _indicators(values) -> dict:
    from .errormodel import INDICATORS, indicator_scale

    sc = indicator_scale()
    return {k: float(round(v * s, 6)) for k, v, s in zip(INDICATORS, values, sc)}


def covariance_report(scheme, turntable=None, errors=None, hours: float = 24.0,
                      case: str = "a", dt: float = 10.0) -> dict:
    """The JSON record of the ``covariance`` command."""
    from .catalogue import resolve_scheme
    from .errormodel import analyse
    from .sensors import SensorErrors

    scheme = resolve_scheme(scheme)
    errors = errors if errors is not None else SensorErrors.from_preset("default")
    res = analyse(scheme, errors, turntable, hours, case=case, dt=dt)
    exp = res["expected"]
    return {
        "scheme": scheme.name, "status": scheme.status, "hours": hours, "case": case,
        "cycle_s": round(res["responses"].period, 6),
        "rms_max": _indicators(exp["max_rms"]),
        "expected": {"max_lower_bound": _indicators(exp["max_lower"]),
                     "max_abs_mean": _indicators(exp["max_mean"]),
                     "final": _indicators(exp["final"]), "rms": _indicators(exp["rms"])},
        "note": "exact moments of the linear error model; E[max_t |x|] has no closed form: "
                "max_lower_bound = max_t E|x(t)| <= E[max_t |x|]",
    }


def budget_report(scheme, turntable=None, errors=None, hours: float = 24.0,
                  dt: float = 10.0) -> dict:
    """The JSON record of the ``budget`` command."""
    from .catalogue import resolve_scheme
    from .errormodel import INDICATORS, budget, noise_levels, parameter_vector, unit_responses
    from .sensors import SensorErrors

    scheme = resolve_scheme(scheme)
    errors = errors if errors is not None else SensorErrors.from_preset("default")
    resp = unit_responses(scheme, turntable, hours, dt=dt, keep_states=False)
    b = budget(resp, parameter_vector(errors), *noise_levels(errors))
    share = {ind: {t: float(round(b["share"][k, i], 6)) for k, t in enumerate(b["terms"])}
             for i, ind in enumerate(INDICATORS)}
    alone = {t: _indicators(b["alone_max"][k]) for k, t in enumerate(b["terms"])}
    return {"scheme": scheme.name, "status": scheme.status, "hours": hours,
            "share": share, "alone_max": alone, "rms_total": _indicators(b["rms_total"]),
            "note": "share of each term in E[mean_t y^2] with every constant term an "
                    "independent zero-mean error of standard deviation |value|"}


def _cov_args(p):
    _common(p)
    p.add_argument("--case", default="a", choices=["a", "b"],
                   help="a: fixed errors + noise per run (default); b: errors drawn per run "
                        "with these standard deviations")


def _cov_run(args):
    scheme, tt, errors = _setup(args)
    rep = covariance_report(scheme, tt, errors, args.hours, args.case, args.dt)
    lines = [f"{rep['scheme']} ({rep['status']}), {rep['hours']:g} h, case {rep['case']}, "
             f"cycle {rep['cycle_s']:.0f} s: max over the run of the exact RMS"]
    for k, v in rep["rms_max"].items():
        lines.append(f"  {k:<13} {v:12.4g}   (E|x| max >= {rep['expected']['max_lower_bound'][k]:.4g})")
    emit(rep, args.json, "\n".join(lines))
    return 0


def _budget_run(args):
    from .errormodel import INDICATORS

    scheme, tt, errors = _setup(args)
    rep = budget_report(scheme, tt, errors, args.hours, args.dt)
    terms = list(rep["alone_max"])
    head = f"{'term':<15}" + "".join(f"{k.split('_')[0]:>8}" for k in INDICATORS)
    lines = [f"{rep['scheme']} ({rep['status']}), {rep['hours']:g} h: share of E[mean y^2] (%)",
             head]
    for t in terms:
        lines.append(f"{t:<15}" + "".join(f"{100 * rep['share'][k][t]:8.1f}" for k in INDICATORS))
    lines.append(f"{'rms total':<15}" + "".join(f"{rep['rms_total'][k]:8.3g}" for k in INDICATORS))
    emit(rep, args.json, "\n".join(lines))
    return 0


COMMANDS["covariance"] = (_cov_args, _cov_run,
                          "exact Monte Carlo statistics of the linear error model")
COMMANDS["budget"] = (_common, _budget_run, "error budget: share of each sensor error term")
