"""Tables, claim checks and figures of the chapter "Navigation simulation", from
:mod:`rinslib.studies.simulation`. They take the chapter's ``configs`` ``{name: SimConfig}``
and ``results`` ``{name: MonteCarloResult}``; display units m, m/s, arcsec. Claim 6 is the
claim of the conventions chapter (book/conventions.md, "Claims tested").
"""
from __future__ import annotations

import math
import textwrap

import numpy as np
import pandas as pd

from ..sensors import DEFAULT_PROVENANCE
from ..studies.crosscheck import cross_validations
from ..studies.simulation import (breakdowns, claim6, cycle_times, error_bands, indicator_ratios,
                                  perfect_imu_errors, run_summaries, simulation_settings)
from ..units import INDICATOR_NAMES, INDICATORS, MC_CASE_DESCRIPTIONS
from .plotting import (INDICATOR_SHORT_LABELS, band_plot, book_table, scheme_color, scheme_label,
                       scheme_style)

__all__ = ["INDICATOR_LABELS", "wrap", "simulation_assumptions", "assumptions_table",
           "cycle_table", "perfect_imu_table", "cross_validation_table", "scheme_statuses",
           "run_line", "samples_total_line", "indicator_table", "claim6_table",
           "claim6_display", "claim6_verdict", "breakdown_table", "table6_frame", "claim6_html",
           "plot_error_curves", "log_axis_labels", "plot_indicator_summary",
           "spot_check_line"]

INDICATOR_LABELS = {i.name: i.label for i in INDICATORS}
"""Indicator name -> plain-language label with its display unit (:data:`rinslib.units.
INDICATORS`)."""


def wrap(lines, width: int = 88) -> str:
    """Printed lines wrapped to ``width`` characters (continuations indented by 2)."""
    if isinstance(lines, str):
        lines = [lines]
    return "\n".join(textwrap.fill(ln, width, subsequent_indent="  ") if ln else ""
                     for ln in lines)


_METRIC_TEXT = {"max": "max |x| over the run", "rms": "RMS over the run",
                "final": "final value"}


def simulation_assumptions(cfg, errors, runs: int, seed: int, metric: str = "max",
                           case: str = "a") -> list:
    """``(parameter, value, provenance)`` of every setting of a simulation: ``paper``,
    ``assumed`` (with the reason) or ``project decision``; sensor rows ``user file`` unless
    the errors are the ``default`` preset."""
    st = simulation_settings(cfg, errors, case)
    lat, lon, h = st["site"]
    rows = [
        ("Monte Carlo runs", f"{runs}", "paper"),
        ("initial position, velocity, attitude errors", "0", "paper"),
        ("duration", f"{st['hours']:g} h", "paper (24 h experiment; simulation length assumed equal)"),
        ("Monte Carlo case", MC_CASE_DESCRIPTIONS[st["case"]],
         "assumed (the paper's text suggests (a))"),
        ("random seed", f"{seed} (SeedSequence spawn per run; common random numbers across schemes)",
         "project decision"),
        ("indicator per run", _METRIC_TEXT[metric],
         "assumed (the paper's selection principle was lost)"),
        ("IMU rate", f"{st['imu_rate']:g} Hz", "assumed"),
        ("turntable rate", f"{math.degrees(st['rate']):g} deg/s", "assumed"),
        ("turntable angular acceleration", f"{math.degrees(st['accel']):g} deg/s^2", "assumed"),
        ("dwell per position", f"{st['dwell']:g} s", "assumed"),
        ("site", f"{math.degrees(lat):.4g} N, {math.degrees(lon):.4g} E, {h:g} m",
         "assumed (Zhengzhou; the paper's coordinates were lost)"),
        ("Earth model", st["earth"], "project decision"),
        ("vertical channel", "held (height and vertical velocity fixed)", "project decision"),
        ("output decimation", f"every {st['output_interval']:g} s", "project decision"),
        ("IMU lever arm", "none (IMU at the centre of rotation)", "assumed"),
        ("encoder angles", "error free", "assumed"),
    ]
    for key, val in st["sensor"].items():
        text = ", ".join(f"{v:g}" for v in val) if isinstance(val, list) else f"{val:g}"
        rows.append((f"sensor: {key}", text,
                     DEFAULT_PROVENANCE[key] if st["default_preset"] else "user file"))
    return rows


def assumptions_table(cfg, errors, runs: int, seed: int, metric: str = "max",
                      case: str = "a") -> pd.DataFrame:
    """:func:`simulation_assumptions` indexed by parameter (columns value, provenance)."""
    return pd.DataFrame(simulation_assumptions(cfg, errors, runs, seed, metric, case),
                        columns=["parameter", "value", "provenance"]).set_index("parameter")


def cycle_table(configs: dict) -> pd.DataFrame:
    """Positions and cycle duration (min, 0.01) of each simulated scheme."""
    return pd.DataFrame({"positions": [c.scheme.positions for c in configs.values()],
                         "cycle (min)": [round(t / 60, 2) for t in cycle_times(configs)]},
                        index=[scheme_label(c.scheme) for c in configs.values()])


def perfect_imu_table(configs: dict) -> pd.DataFrame:
    """The simulator's own error: max horizontal position (mm), velocity (m/s) and attitude
    (arcsec) errors of one run of a perfect IMU per scheme, two significant digits."""
    return pd.DataFrame({scheme_label(c.scheme): {
        "max horizontal position error (mm)": f"{1e3 * e['horizontal']:.2g}",
        "max velocity error (m/s)": f"{e['velocity']:.2g}",
        "max attitude error (arcsec)": f"{e['attitude']:.2g}"}
        for c, e in zip(configs.values(), perfect_imu_errors(configs))}).T


def cross_validation_table(configs: dict, errors, names=("option1", "option5"),
                           hours: float = 24.0, imu_rate: float = 100.0,
                           turntable=None) -> pd.DataFrame:
    """max_t |linear - nonlinear| / max_t |nonlinear| (%, one digit) per scheme ``names`` and
    indicator, same constant errors, noise off (:func:`rinslib.studies.cross_validate`)."""
    schemes = [configs[n].scheme for n in names]
    xv = cross_validations(schemes, errors, hours=hours, imu_rate=imu_rate, turntable=turntable)
    return pd.DataFrame({scheme_label(s): {k: f"{100 * v:.1g} %" for k, v in
                                           zip(INDICATOR_NAMES, xv[s.name]["rel"])}
                         for s in schemes}).T


def spot_check_line(check: dict) -> str:
    """One line saying what a spot check of a stored study recomputed and whether it agrees
    (:func:`rinslib.store.compare`); differences below 1e-12 read ``< 1e-12``
    (rounding, which differs between machines)."""
    def power(v: float) -> str:
        return f"{v:.0e}".replace("e-0", "e-").replace("e+0", "e+")

    x = check["largest"]
    text = "< 1e-12" if x < 1e-12 else power(x)
    verdict = ("agrees" if check["agree"] else
               "DISAGREES with the stored study: regenerate it with make results")
    return (f"spot check: {check['subject']} recomputed live: largest relative difference "
            f"{text} (tolerance {power(check['tolerance'])}), {verdict}")


def scheme_statuses(configs: dict) -> str:
    """``"Option 1 recovered, Option 2 reconstructed, ..."`` for the simulated schemes."""
    return ", ".join(f"Option {c.scheme.option} {c.scheme.status}" for c in configs.values())


def run_line(result) -> str:
    """``"<scheme label>: <runs> runs x <hours> h x <rate> Hz = <n> samples"``."""
    cfg = result.config
    return (f"{scheme_label(cfg.scheme)}: {result.runs} runs x {cfg.hours:g} h x "
            f"{cfg.imu_rate:g} Hz = {result.samples:.3g} samples")


def samples_total_line(results: dict, per_option: bool = False) -> str:
    """The IMU samples of several results: the total, or with the size of the first result."""
    total = f"{sum(r.samples for r in results.values()):.3g} IMU samples"
    if not per_option:
        return f"total: {total}"
    r = next(iter(results.values()))
    return (f"{total} ({r.runs} runs x {r.config.hours:g} h x {r.config.imu_rate:g} Hz "
            f"per option)")


def indicator_table(results: dict, metric: str | None = None,
                    fmt: str = "{:.3g} ± {:.2g}") -> pd.DataFrame:
    """The Table-6 analog with schemes as rows: mean ± std over the runs per indicator."""
    return pd.DataFrame.from_dict(
        {scheme_label(r.config.scheme): {INDICATOR_LABELS[k]: fmt.format(v["mean"], v["std"])
                                         for k, v in s.items()}
         for r, s in zip(results.values(), run_summaries(results, metric))}, orient="index")


def claim6_table(results: dict, metric: str | None = None) -> pd.DataFrame:
    """Claim 6 on the simulation (:func:`rinslib.studies.simulation.claim6`): one row per
    sub-claim and indicator with the paired reduction (%) and its s.e., threshold and verdict."""
    rows = []
    for r in claim6(results, metric):
        verdict = "holds" if r["holds"] else "does not hold"
        if "lowest" in r:
            rows.append({"sub-claim": "option5 lowest of all options", "indicator": r["indicator"],
                         "reduction %": np.nan, "± s.e. %": np.nan, "threshold %": np.nan,
                         "value": f"lowest: {r['lowest']}", "verdict": verdict})
        else:
            rows.append({"sub-claim": f"option5 > {r['threshold']:g} % below {r['other']}",
                         "indicator": r["indicator"], "reduction %": round(float(r["reduction"]), 1),
                         "± s.e. %": round(float(r["se"]), 1), "threshold %": r["threshold"],
                         "value": "", "verdict": verdict})
    return pd.DataFrame(rows)


def claim6_display(claims: pd.DataFrame) -> pd.DataFrame:
    """A :func:`claim6_table` as objects, ``"—"`` where a sub-claim has no reduction."""
    return claims.astype(object).fillna("—")


def claim6_verdict(claims: pd.DataFrame, statuses: str = "") -> tuple:
    """``(n_hold, lines)``: the sub-checks of a :func:`claim6_table` that hold, and the lines
    with that count and the overall verdict (``supported`` only if all hold) with ``statuses``."""
    n_hold = int((claims["verdict"] == "holds").sum())
    return n_hold, [f"claim 6 sub-checks that hold: {n_hold} of {len(claims)}",
                    "overall verdict in this simulation: "
                    + ("supported" if n_hold == len(claims) else "not supported")
                    + f" ({statuses})"]


def breakdown_table(configs: dict, errors, decimals: int = 1) -> pd.DataFrame:
    """Max horizontal position error (m) with one group of constant errors at a time, noise
    free (:func:`rinslib.studies.error_source_breakdown`), schemes as rows."""
    return pd.DataFrame({scheme_label(c.scheme): b for c, b in
                         zip(configs.values(), breakdowns(configs, errors))}).T.round(decimals)


def _num(x: float, n: int) -> str:
    """``x`` to ``n`` significant digits, without an exponent below 1e5 (e.g. ``2880``)."""
    if not np.isfinite(x):
        return "—"
    if x == 0 or abs(x) >= 1e5:
        return f"{x:.{n}g}"
    return f"{float(f'{x:.{n}g}'):g}"


def table6_frame(results: dict, metric: str | None = None) -> pd.DataFrame:
    """The Table-6 analog with indicators as rows and schemes as columns: ``"mean ± std"``
    over the runs, 3 and 2 significant digits."""
    return pd.DataFrame({scheme_label(r.config.scheme): {
        INDICATOR_LABELS[k]: f"{_num(v['mean'], 3)} ± {_num(v['std'], 2)}" for k, v in s.items()}
        for r, s in zip(results.values(), run_summaries(results, metric))})


def claim6_html(claims: pd.DataFrame):
    """A :func:`claim6_table` for the book: no index, ``"—"`` where there is no value."""
    shown = claim6_display(claims)
    shown["threshold %"] = [t if t == "—" else f"{t:g}" for t in shown["threshold %"]]
    return book_table(shown, index=False, left=("sub-claim", "indicator", "value", "verdict"),
                      digits=None)


def plot_error_curves(results: dict, indicators=INDICATOR_NAMES, band: str = "minmax",
                      figsize=None):
    """Figure 13 analog as small multiples: one row per indicator, one column per scheme, the
    errors over the runs in time bins of about a pixel (:func:`~rinslib.report.plotting.
    band_plot`): the mean line and the band of every run's range in the bin (``"minmax"``) or
    of the mean ± 1 std of the runs (``"std"``), against time (h); rows share the y scale."""
    import matplotlib.pyplot as plt

    rows = [INDICATOR_NAMES.index(k) for k in indicators]
    ncol = len(results)
    if figsize is None:
        figsize = (7.0, 0.9 + 1.45 * len(rows))
    fig, axes = plt.subplots(len(rows), ncol, figsize=figsize, sharex=True, sharey="row",
                             squeeze=False)
    for c, (res, b) in enumerate(zip(results.values(), error_bands(results, band))):
        t, curves = b["t"], b["curves"]
        scheme = res.config.scheme
        style = {"color": scheme_color(scheme)}  # one scheme per panel: colour only
        axes[0, c].set_title(f"{scheme_label(scheme, short=True)}\n{scheme.status}")
        for r, i in enumerate(rows):
            ax = axes[r, c]
            band_plot(ax, t, curves[:, :, i], lw=0.9, label=scheme_label(scheme), **style)
            ax.axhline(0.0, color="0.5", lw=0.5)
            if c == 0:
                ax.set_ylabel(INDICATOR_SHORT_LABELS[INDICATOR_NAMES[i]])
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
    """Plain-number labels on the log axes of ``ax`` (``2000``, not ``2 x 10^3``), with the
    minor ticks at 2 and 5 labelled too on an axis spanning fewer than ``decades``."""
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


def plot_indicator_summary(results: dict, metric: str | None = None, ref: str = "option1",
                           figsize=(7.0, 3.4)):
    """Each scheme's mean indicator over the runs relative to the reference ``ref``, with ±1
    std scaled the same way, one marker per scheme side by side within an indicator."""
    import matplotlib.pyplot as plt

    n = len(results)
    fig, ax = plt.subplots(figsize=figsize)
    xs = np.arange(len(INDICATOR_NAMES))
    for j, (res, (mean, std)) in enumerate(zip(results.values(),
                                               indicator_ratios(results, metric, ref))):
        off = (j - (n - 1) / 2) * 0.13
        ax.errorbar(xs + off, mean, yerr=std, fmt=scheme_style(res.config.scheme)["marker"], ms=5,
                    color=scheme_color(res.config.scheme), capsize=2, lw=1,
                    label=scheme_label(res.config.scheme))
    ax.axhline(1.0, color="0.4", lw=0.8, ls="--")
    ax.set_xticks(xs, [INDICATOR_SHORT_LABELS[k].split(" (")[0] for k in INDICATOR_NAMES])
    ax.set_ylabel(f"mean / mean of {scheme_label(results[ref].config.scheme, short=True)}")
    ax.set_ylim(bottom=0)
    ax.grid(axis="x", visible=False)
    fig.legend(*ax.get_legend_handles_labels(), loc="lower center", ncol=2, frameon=False)
    fig.tight_layout(rect=(0, 0.2, 1, 1))
    return fig
