"""Tables, claim checks and figures of the chapter "Navigation simulation".

Built on the nonlinear Monte Carlo simulation (:mod:`rinslib.montecarlo`) and on the
studies (:mod:`rinslib.studies`); the models compute in SI, the display units (m, m/s,
arcsec) are applied here with :func:`rinslib.units.indicator_factors`. The functions take
the dictionaries the chapter builds: ``configs`` ``{name: SimConfig}`` and ``results``
``{name: MonteCarloResult}``. Claim 6 is the claim of the conventions chapter
(book/conventions.md, "Claims tested").
"""
from __future__ import annotations

import math
import textwrap

import numpy as np
import pandas as pd

from ..montecarlo import MonteCarloResult, SimConfig, case_name, simulate_run
from .plotting import (INDICATOR_SHORT_LABELS, band_plot, book_table, scheme_color, scheme_label,
                       scheme_style)
from ..sensors import DEFAULT_PROVENANCE, SensorErrors
from .. import ties
from ..studies import cross_validate, error_source_breakdown
from ..units import INDICATOR_NAMES, INDICATORS, MC_CASE_DESCRIPTIONS, indicator_factors

__all__ = ["INDICATOR_LABELS", "wrap", "simulation_assumptions", "assumptions_table", "cycle_table",
           "perfect_imu_table", "cross_validation_table", "scheme_statuses", "run_line",
           "samples_total_line", "indicator_table",
           "paired_reduction", "claim6_table", "claim6_display", "claim6_verdict",
           "breakdown_table", "plot_error_curves", "table6_frame", "claim6_html",
           "plot_indicator_summary", "SHORT_LABELS", "log_axis_labels"]

INDICATOR_LABELS = {i.name: i.label for i in INDICATORS}
"""Indicator name -> plain-language label with its display unit (:data:`rinslib.units.
INDICATORS`)."""

def wrap(lines, width: int = 88) -> str:
    """Printed lines wrapped to ``width`` characters (continuations indented by 2).

    Parameters
    ----------
    lines : str or sequence of str
    width : int

    Returns
    -------
    str
    """
    if isinstance(lines, str):
        lines = [lines]
    return "\n".join(textwrap.fill(ln, width, subsequent_indent="  ") if ln else ""
                     for ln in lines)


_METRIC_TEXT = {"max": "max |x| over the run", "rms": "RMS over the run",
                "final": "final value"}


def simulation_assumptions(cfg: SimConfig, errors: SensorErrors, runs: int, seed: int,
                           metric: str = "max", case: str = "a") -> list:
    """Every parameter of a simulation with its value and provenance.

    Parameters
    ----------
    cfg : rinslib.montecarlo.SimConfig
        The simulation case (duration h, IMU rate Hz, turntable rad/s and rad/s^2 shown in
        deg/s and deg/s^2, dwell s, site rad shown in deg).
    errors : rinslib.sensors.SensorErrors
        The sensor errors; shown in the engineering units of the JSON file format.
    runs, seed : int
        Monte Carlo runs and random seed.
    metric : str
        Per-run indicator (:data:`rinslib.montecarlo.METRICS`).
    case : str
        Monte Carlo case, ``"a"`` or ``"b"`` (:data:`rinslib.units.MC_CASES`; the former
        names ``"fixed"``/``"drawn"`` are accepted as deprecated aliases).

    Returns
    -------
    list of tuple
        ``(parameter, value, provenance)`` rows; provenance is ``paper``, ``assumed``
        (with the reason) or ``project decision``; sensor rows ``user file`` unless the
        errors are the ``default`` preset.
    """
    case = case_name(case)
    tt = cfg.turntable
    is_default = errors == SensorErrors.from_preset("default")
    rows = [
        ("Monte Carlo runs", f"{runs}", "paper"),
        ("initial position, velocity, attitude errors", "0", "paper"),
        ("duration", f"{cfg.hours:g} h", "paper (24 h experiment; simulation length assumed equal)"),
        ("Monte Carlo case", MC_CASE_DESCRIPTIONS[case],
         "assumed (the paper's text suggests (a))"),
        ("random seed", f"{seed} (SeedSequence spawn per run; common random numbers across schemes)",
         "project decision"),
        ("indicator per run", _METRIC_TEXT[metric],
         "assumed (the paper's selection principle was lost)"),
        ("IMU rate", f"{cfg.imu_rate:g} Hz", "assumed"),
        ("turntable rate", f"{math.degrees(tt.rate):g} deg/s", "assumed"),
        ("turntable angular acceleration", f"{math.degrees(tt.accel):g} deg/s^2", "assumed"),
        ("dwell per position", f"{tt.dwell:g} s", "assumed"),
        ("site", f"{math.degrees(cfg.site.lat):.4g} N, {math.degrees(cfg.site.lon):.4g} E, "
                 f"{cfg.site.h:g} m", "assumed (Zhengzhou; the paper's coordinates were lost)"),
        ("Earth model", cfg.earth.name, "project decision"),
        ("vertical channel", "held (height and vertical velocity fixed)", "project decision"),
        ("output decimation", f"every {cfg.output_interval:g} s", "project decision"),
        ("IMU lever arm", "none (IMU at the centre of rotation)", "assumed"),
        ("encoder angles", "error free", "assumed"),
    ]
    for key, val in errors.to_dict().items():
        prov = DEFAULT_PROVENANCE[key] if is_default else "user file"
        if isinstance(val, list):
            text = ", ".join(f"{v:g}" for v in val)
        else:
            text = f"{val:g}"
        rows.append((f"sensor: {key}", text, prov))
    return rows


def assumptions_table(cfg: SimConfig, errors: SensorErrors, runs: int, seed: int,
                      metric: str = "max", case: str = "a") -> pd.DataFrame:
    """:func:`simulation_assumptions` as a DataFrame indexed by parameter.

    Parameters
    ----------
    cfg, errors, runs, seed, metric, case
        As for :func:`simulation_assumptions`.

    Returns
    -------
    pandas.DataFrame
        Index ``parameter``, columns ``value`` and ``provenance``.
    """
    return pd.DataFrame(simulation_assumptions(cfg, errors, runs, seed, metric, case),
                        columns=["parameter", "value", "provenance"]).set_index("parameter")


def cycle_table(configs: dict) -> pd.DataFrame:
    """Positions and cycle duration of each simulated scheme.

    Parameters
    ----------
    configs : dict
        ``{name: SimConfig}`` (each with a scheme).

    Returns
    -------
    pandas.DataFrame
        One row per scheme (labelled with its status): ``positions`` and ``cycle (min)``
        (one cycle of the turntable trajectory, rounded to 0.01 min).
    """
    return pd.DataFrame({"positions": [c.scheme.positions for c in configs.values()],
                         "cycle (min)": [round(c.trajectory().cycle_time / 60, 2)
                                         for c in configs.values()]},
                        index=[scheme_label(c.scheme) for c in configs.values()])


def perfect_imu_table(configs: dict) -> pd.DataFrame:
    """The simulator's own error: one run of a perfect IMU (all errors zero) per scheme.

    Parameters
    ----------
    configs : dict
        ``{name: SimConfig}``.

    Returns
    -------
    pandas.DataFrame
        One row per scheme: the maximum over the run of the horizontal position error (mm),
        of the east/north velocity errors (m/s) and of the roll/pitch/yaw errors (arcsec),
        as text with two significant digits.
    """
    factors = indicator_factors()
    rows = {}
    for cfg in configs.values():
        x = simulate_run(cfg, SensorErrors.from_preset("perfect")) * factors
        rows[scheme_label(cfg.scheme)] = {
            "max horizontal position error (mm)": f"{1e3 * np.hypot(x[:, 0], x[:, 1]).max():.2g}",
            "max velocity error (m/s)": f"{np.abs(x[:, 2:4]).max():.2g}",
            "max attitude error (arcsec)": f"{np.abs(x[:, 4:]).max():.2g}"}
    return pd.DataFrame(rows).T


def cross_validation_table(configs: dict, errors: SensorErrors, names=("option1", "option5"),
                           hours: float = 24.0, imu_rate: float = 100.0,
                           turntable=None) -> pd.DataFrame:
    """The linear error model against the nonlinear simulation (:func:`rinslib.studies.
    cross_validate`), same constant errors, noise off.

    Parameters
    ----------
    configs : dict
        ``{name: SimConfig}``; the schemes ``names`` are taken from it.
    errors : rinslib.sensors.SensorErrors
        The constant errors (the noise is ignored).
    names : sequence of str
        The schemes compared.
    hours, imu_rate : float
        Duration (h) and IMU rate (Hz) of the nonlinear runs.
    turntable : rinslib.turntable.Turntable, optional
        Turntable limits and dwell (default :class:`~rinslib.turntable.Turntable`).

    Returns
    -------
    pandas.DataFrame
        One row per scheme, one column per indicator name: max_t |linear - nonlinear| /
        max_t |nonlinear| as a percentage with one significant digit.
    """
    xv = {}
    for name in names:
        r = cross_validate(configs[name].scheme, errors, hours=hours, imu_rate=imu_rate,
                           turntable=turntable)
        xv[scheme_label(configs[name].scheme)] = {k: f"{100 * v:.1g} %"
                                                  for k, v in zip(INDICATOR_NAMES, r["rel"])}
    return pd.DataFrame(xv).T


def scheme_statuses(configs: dict) -> str:
    """The provenance status of every simulated scheme, as one line.

    Parameters
    ----------
    configs : dict
        ``{name: SimConfig}`` (each with a scheme).

    Returns
    -------
    str
        ``"Option 1 recovered, Option 2 reconstructed, ..."``.
    """
    return ", ".join(f"Option {c.scheme.option} {c.scheme.status}" for c in configs.values())


def run_line(result: MonteCarloResult) -> str:
    """The size of one Monte Carlo result.

    Parameters
    ----------
    result : rinslib.montecarlo.MonteCarloResult

    Returns
    -------
    str
        ``"<scheme label>: <runs> runs x <hours> h x <rate> Hz = <n> samples"``.
    """
    cfg = result.config
    return (f"{scheme_label(cfg.scheme)}: {result.runs} runs x {cfg.hours:g} h x "
            f"{cfg.imu_rate:g} Hz = {result.samples:.3g} samples")


def samples_total_line(results: dict, per_option: bool = False) -> str:
    """The number of IMU samples of several Monte Carlo results.

    Parameters
    ----------
    results : dict
        ``{name: MonteCarloResult}``.
    per_option : bool
        ``False``: ``"total: <n> IMU samples"``; ``True``: ``"<n> IMU samples (<runs> runs x
        <hours> h x <rate> Hz per option)"`` with the size of the first result.

    Returns
    -------
    str
    """
    total = f"{sum(r.samples for r in results.values()):.3g} IMU samples"
    if not per_option:
        return f"total: {total}"
    r = next(iter(results.values()))
    return (f"{total} ({r.runs} runs x {r.config.hours:g} h x {r.config.imu_rate:g} Hz "
            f"per option)")


def indicator_table(results: dict, metric: str | None = None,
                    fmt: str = "{:.3g} ± {:.2g}") -> pd.DataFrame:
    """The Table-6 analog: mean ± standard deviation over the runs of each indicator.

    Parameters
    ----------
    results : dict
        ``{name: MonteCarloResult}``.
    metric : str, optional
        Per-run indicator (:data:`rinslib.montecarlo.METRICS`); default each result's own.
    fmt : str
        Format of one cell from (mean, std).

    Returns
    -------
    pandas.DataFrame
        Rows: schemes (labelled with their status); columns: the seven indicators
        (:data:`INDICATOR_LABELS`, display units m, m/s, arcsec).
    """
    rows = {}
    for res in results.values():
        s = res.summary(metric)
        rows[scheme_label(res.config.scheme)] = {INDICATOR_LABELS[k]: fmt.format(v["mean"], v["std"])
                                                 for k, v in s.items()}
    return pd.DataFrame.from_dict(rows, orient="index")


def paired_reduction(res_a: MonteCarloResult, res_b: MonteCarloResult, metric: str | None = None):
    """Percentage reduction of the mean indicators of ``res_a`` relative to ``res_b``.

    Parameters
    ----------
    res_a, res_b : rinslib.montecarlo.MonteCarloResult
        Runs of two schemes with the same seed (common random numbers, so the runs pair).
    metric : str, optional
        Per-run indicator; default each result's own.

    Returns
    -------
    reduction, standard_error : numpy.ndarray
        ``100 (1 - mean_a / mean_b)`` per indicator (%, shape (7,)) and its paired standard
        error (%, from the run-by-run differences; zeros for a single run).
    """
    ia, ib = res_a.indicators(metric), res_b.indicators(metric)
    red = 100.0 * (1.0 - ia.mean(0) / ib.mean(0))
    d = ia - ib
    se = 100.0 * d.std(0, ddof=1) / math.sqrt(d.shape[0]) / ib.mean(0) if d.shape[0] > 1 \
        else np.zeros(d.shape[1])
    return red, se


def claim6_table(results: dict, metric: str | None = None) -> pd.DataFrame:
    """Claim 6 (book/conventions.md, "Claims tested") checked on the simulation.

    The 64-position scheme (option5) has the lowest value of every indicator; its position
    and velocity errors are > 60 % below option1's; its longitude, east velocity and yaw
    errors > 30 % below option2's and below option4's.

    Parameters
    ----------
    results : dict
        ``{name: MonteCarloResult}`` holding at least option1, option2, option4 and option5.
    metric : str, optional
        Per-run indicator; default each result's own.

    Returns
    -------
    pandas.DataFrame
        One row per sub-claim and indicator: ``sub-claim``, ``indicator``, ``reduction %``
        and ``± s.e. %`` (:func:`paired_reduction`, NaN for the "lowest" rows),
        ``threshold %``, ``value`` and ``verdict`` (``holds`` / ``does not hold``).
    """
    names = list(INDICATOR_NAMES)
    o = {r.config.scheme.name: r for r in results.values()}
    if not {"option1", "option2", "option4", "option5"} <= set(o):
        raise ValueError("claim 6 needs option1, option2, option4 and option5")
    rows = []
    means = {n: o[n].indicators(metric).mean(0) for n in o}
    for i, k in enumerate(names):
        best = list(means)[ties.argmin([means[n][i] for n in means])]
        rows.append({"sub-claim": "option5 lowest of all options", "indicator": k,
                     "reduction %": np.nan, "± s.e. %": np.nan, "threshold %": np.nan,
                     "value": f"lowest: {best}",
                     "verdict": "holds" if best == "option5" else "does not hold"})
    checks = [("option1", ["lat_m", "lon_m", "ve_mps", "vn_mps"], 60.0),
              ("option2", ["lon_m", "ve_mps", "yaw_arcsec"], 30.0),
              ("option4", ["lon_m", "ve_mps", "yaw_arcsec"], 0.0)]
    for ref, keys, thr in checks:
        red, se = paired_reduction(o["option5"], o[ref], metric)
        for k in keys:
            i = names.index(k)
            rows.append({"sub-claim": f"option5 > {thr:g} % below {ref}", "indicator": k,
                         "reduction %": round(float(red[i]), 1), "± s.e. %": round(float(se[i]), 1),
                         "threshold %": thr, "value": "",
                         "verdict": "holds" if red[i] > thr else "does not hold"})
    return pd.DataFrame(rows)


def claim6_display(claims: pd.DataFrame) -> pd.DataFrame:
    """The claim-6 table for display: ``"—"`` where a sub-claim has no reduction.

    Parameters
    ----------
    claims : pandas.DataFrame
        A table of :func:`claim6_table`.

    Returns
    -------
    pandas.DataFrame
        The same table as objects with the missing values shown as ``"—"``.
    """
    return claims.astype(object).fillna("—")


def claim6_verdict(claims: pd.DataFrame, statuses: str = "") -> tuple:
    """Count of the claim-6 sub-checks that hold and the overall verdict.

    Parameters
    ----------
    claims : pandas.DataFrame
        A table of :func:`claim6_table`.
    statuses : str
        The schemes' provenance statuses, appended to the verdict line.

    Returns
    -------
    n_hold : int
        Sub-checks that hold.
    lines : list of str
        ``"claim 6 sub-checks that hold: n of N"`` and the overall verdict (``supported``
        only if every sub-check holds) with ``statuses`` in brackets.
    """
    n_hold = int((claims["verdict"] == "holds").sum())
    return n_hold, [f"claim 6 sub-checks that hold: {n_hold} of {len(claims)}",
                    "overall verdict in this simulation: "
                    + ("supported" if n_hold == len(claims) else "not supported")
                    + f" ({statuses})"]


def breakdown_table(configs: dict, errors: SensorErrors, decimals: int = 1) -> pd.DataFrame:
    """Maximum horizontal position error (m) with one group of constant errors at a time
    (:func:`rinslib.studies.error_source_breakdown`, noise free), per scheme.

    Parameters
    ----------
    configs : dict
        ``{name: SimConfig}``.
    errors : rinslib.sensors.SensorErrors
        The error values of each group.
    decimals : int
        Rounding of the displayed values (m).

    Returns
    -------
    pandas.DataFrame
        Rows: schemes; columns: the groups of :data:`rinslib.studies.ERROR_GROUPS`.
    """
    return pd.DataFrame({scheme_label(c.scheme): error_source_breakdown(c, errors)
                         for c in configs.values()}).T.round(decimals)


def _num(x: float, n: int) -> str:
    """``x`` to ``n`` significant digits, without an exponent below 1e5 (e.g. ``2880``)."""
    if not np.isfinite(x):
        return "—"
    if x == 0 or abs(x) >= 1e5:
        return f"{x:.{n}g}"
    return f"{float(f'{x:.{n}g}'):g}"


def table6_frame(results: dict, metric: str | None = None) -> pd.DataFrame:
    """The Table-6 analog for display: indicators as rows, schemes as columns.

    Parameters
    ----------
    results : dict
        ``{name: MonteCarloResult}``.
    metric : str, optional
        Per-run indicator (:data:`rinslib.montecarlo.METRICS`); default each result's own.

    Returns
    -------
    pandas.DataFrame
        Index: the seven indicator labels (:data:`INDICATOR_LABELS`, m, m/s, arcsec);
        columns: the schemes (labelled with their status); cells ``"mean ± std"`` over the
        runs, the mean to 3 and the standard deviation to 2 significant digits.
    """
    cols = {}
    for res in results.values():
        s = res.summary(metric)
        cols[scheme_label(res.config.scheme)] = {
            INDICATOR_LABELS[k]: f"{_num(v['mean'], 3)} ± {_num(v['std'], 2)}"
            for k, v in s.items()}
    return pd.DataFrame(cols)


def claim6_html(claims: pd.DataFrame):
    """The claim-6 table for the book: no 0-based index, ``"—"`` where there is no value.

    Parameters
    ----------
    claims : pandas.DataFrame
        A table of :func:`claim6_table`.

    Returns
    -------
    IPython.display.HTML
        :func:`claim6_display` rendered by :func:`~rinslib.report.plotting.book_table`
        without the index.
    """
    shown = claim6_display(claims)
    shown["threshold %"] = [t if t == "—" else f"{t:g}" for t in shown["threshold %"]]
    return book_table(shown, index=False, left=("sub-claim", "indicator", "value", "verdict"),
                      digits=None)


SHORT_LABELS = INDICATOR_SHORT_LABELS
"""Indicator name -> short label with its display unit (figure axes; owned by
:mod:`rinslib.report.plotting`)."""


def plot_error_curves(results: dict, indicators=INDICATOR_NAMES, band: str = "minmax",
                      figsize=None):
    """Figure 13 analog as small multiples: one row per indicator, one column per scheme.

    Each panel shows one scheme's errors over the runs in time bins of about a pixel: the
    mean over the runs and the bin (line, the scheme's colour) and the band from the smallest
    to the largest value of any run in the bin (``"minmax"``, so that oscillations faster
    than a bin show as their range, not as a solid block) or the mean ± 1 standard deviation
    of the runs (``"std"``); the panels of a row share the y scale, so the schemes are
    compared by reading along a row, and schemes whose curves nearly coincide (in this
    simulation Options 1, 2 and 4) stay distinguishable.

    Parameters
    ----------
    results : dict
        ``{name: MonteCarloResult}`` (the columns, in this order).
    indicators : sequence of str
        The indicator names of the rows (:data:`rinslib.units.INDICATOR_NAMES`).
    band : str
        What the band shows: ``"minmax"`` (every run's range within each time bin) or
        ``"std"`` (the mean ± 1 standard deviation of the runs, bin by bin).
    figsize : tuple, optional
        Figure size (inches); default 7 in wide, 1.45 in per row.

    Returns
    -------
    matplotlib.figure.Figure
        ``len(indicators) x len(results)`` panels against time (h), display units (m, m/s,
        arcsec); column titles name the option and its status, row labels the indicator.
    """
    import matplotlib.pyplot as plt

    factors = indicator_factors()
    rows = [INDICATOR_NAMES.index(k) for k in indicators]
    ncol = len(results)
    if figsize is None:
        figsize = (7.0, 0.9 + 1.45 * len(rows))
    fig, axes = plt.subplots(len(rows), ncol, figsize=figsize, sharex=True, sharey="row",
                             squeeze=False)
    for c, res in enumerate(results.values()):
        x = res.outputs * factors
        t = res.times / 3600.0
        mean = x.mean(axis=0)
        scheme = res.config.scheme
        style = {"color": scheme_color(scheme)}  # one scheme per panel: colour only
        axes[0, c].set_title(f"{scheme_label(scheme, short=True)}\n{scheme.status}")
        for r, i in enumerate(rows):
            ax = axes[r, c]
            if band == "std":
                sd = x[:, :, i].std(axis=0)
                band_plot(ax, t, np.stack([mean[:, i] - sd, mean[:, i] + sd]), lw=0.9,
                          label=scheme_label(scheme), **style)
            else:
                band_plot(ax, t, x[:, :, i], lw=0.9, label=scheme_label(scheme), **style)
            ax.axhline(0.0, color="0.5", lw=0.5)
            if c == 0:
                ax.set_ylabel(SHORT_LABELS[INDICATOR_NAMES[i]])
            t_end = float(t[-1])
    for ax in axes[-1]:
        ax.set_xlim(0.0, t_end)
        ticks = [t_end / 4, t_end / 2, 3 * t_end / 4]
        ax.set_xticks(ticks, [f"{v:.3g}" for v in ticks])
        ax.set_xlabel("time (h)")
    fig.align_ylabels(axes[:, 0])
    fig.tight_layout(h_pad=0.4, w_pad=0.3)
    return fig


def log_axis_labels(ax, decades: float = 1.5) -> None:
    """Plain-number labels on the log axes of ``ax`` (``2000``, not ``2 x 10^3``).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes with final limits.
    decades : float
        An axis spanning fewer decades also labels the minor ticks at 2 and 5.
    """
    from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter

    plain = FuncFormatter(lambda v, _: f"{v:g}")
    for axis, (lo, hi) in ((ax.xaxis, ax.get_xlim()), (ax.yaxis, ax.get_ylim())):
        if axis.get_scale() != "log":
            continue
        axis.set_major_formatter(plain)
        if lo > 0 and math.log10(hi / lo) < decades:
            axis.set_minor_locator(LogLocator(subs=(2.0, 5.0)))
            axis.set_minor_formatter(plain)
        else:
            axis.set_minor_formatter(NullFormatter())


_MARKERS = ("o", "s", "^", "D", "v", "P", "X")


def plot_indicator_summary(results: dict, metric: str | None = None, ref: str = "option1",
                           figsize=(7.0, 3.4)):
    """Summary of the Table-6 analog: each scheme's mean indicator relative to a reference.

    Parameters
    ----------
    results : dict
        ``{name: MonteCarloResult}`` including ``ref``.
    metric : str, optional
        Per-run indicator; default each result's own.
    ref : str
        The reference scheme (ratio 1).
    figsize : tuple
        Figure size (inches).

    Returns
    -------
    matplotlib.figure.Figure
        One panel: for each of the seven indicators (x) the ratio of each scheme's mean over
        the runs to the reference's (y), with ±1 standard deviation of the runs scaled the same
        way; one colour and marker per scheme, side by side within an indicator; shared legend
        below the panel.
    """
    import matplotlib.pyplot as plt

    base = results[ref].indicators(metric).mean(axis=0)
    n = len(results)
    fig, ax = plt.subplots(figsize=figsize)
    xs = np.arange(len(INDICATOR_NAMES))
    for j, res in enumerate(results.values()):
        ind = res.indicators(metric)
        off = (j - (n - 1) / 2) * 0.13
        ax.errorbar(xs + off, ind.mean(axis=0) / base, yerr=ind.std(axis=0, ddof=1) / base
                    if ind.shape[0] > 1 else None, fmt=scheme_style(res.config.scheme)["marker"], ms=5,
                    color=scheme_color(res.config.scheme), capsize=2, lw=1,
                    label=scheme_label(res.config.scheme))
    ax.axhline(1.0, color="0.4", lw=0.8, ls="--")
    ax.set_xticks(xs, [SHORT_LABELS[k].split(" (")[0] for k in INDICATOR_NAMES])
    ax.set_ylabel(f"mean / mean of {scheme_label(results[ref].config.scheme, short=True)}")
    ax.set_ylim(bottom=0)
    ax.grid(axis="x", visible=False)
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=2,
               frameon=False)
    fig.tight_layout(rect=(0, 0.2, 1, 1))
    return fig
