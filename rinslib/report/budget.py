"""Tables, figures and claim verdicts of the chapter "Error budget and sensitivity", from the
studies :mod:`rinslib.studies.linear`, :mod:`~rinslib.studies.budget`,
:mod:`~rinslib.studies.crosscheck` and :mod:`~rinslib.studies.sweeps` (SI), shown in m, m/s and
arcsec (:func:`rinslib.units.indicator_factors`). Claim 6 is the claim of the conventions
chapter (book/conventions.md, "Claims tested"). Figures are returned, not shown.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..studies.budget import mean_tilts
from ..studies.linear import error_model_summary
from ..studies.sweeps import near_schuler
from ..units import ARCSEC, INDICATOR_NAMES, SCHULER_PERIOD_S, indicator_factors
from .plotting import (INDICATOR_SHORT_LABELS as _SHORT, book_table, scheme_color, scheme_label,
                       scheme_style)
from .simulation import log_axis_labels

__all__ = ["sig", "sig_text", "POSVEL", "ATTITUDE", "scheme_table", "system_matrix_frame",
           "mode_periods_line", "linear_table6_frame", "estimates_summary", "estimates_table",
           "mean_std_figure", "budget_frame", "budgets_figure", "budget_tables",
           "mean_tilt_table", "cross_validation_frame", "cross_validation_figure",
           "sweep_size_line", "sens_figure", "verdict_table", "beats_table"]

_IND = list(INDICATOR_NAMES)
POSVEL = _IND[:4]
"""The position and velocity indicators (a table's first half)."""
ATTITUDE = _IND[4:]
"""The attitude indicators (a table's second half)."""


def sig(x, n: int = 3) -> float:
    """``x`` rounded to ``n`` significant digits for display (NaN when not finite)."""
    return float(f"{x:.{n}g}") if np.isfinite(x) else float("nan")


def sig_text(x, n: int = 3) -> str:
    """``x`` as text to ``n`` significant digits, no exponent below 1e5 (``"—"`` if not finite)."""
    if not np.isfinite(x):
        return "—"
    if x == 0 or abs(x) >= 1e5:
        return f"{x:.{n}g}"
    return f"{float(f'{x:.{n}g}'):g}"


def scheme_table(schemes) -> pd.DataFrame:
    """The compared schemes: label, positions and provenance status."""
    return pd.DataFrame({"scheme": [scheme_label(s) for s in schemes],
                         "positions": [s.positions for s in schemes],
                         "status": [s.status for s in schemes]})


def system_matrix_frame(model) -> pd.DataFrame:
    """The system matrix ``F`` of the error model as text (SI, 4 digits, exact zeros ``0``)."""
    m = error_model_summary(model)
    return pd.DataFrame(m["F"], index=m["states"], columns=m["states"]).map(
        lambda v: f"{v:.4g}" if v else "0")


def mode_periods_line(model) -> str:
    """The site latitude and the mode periods of the error model, as one line."""
    m = error_model_summary(model)
    per = m["periods"]
    return (f"site latitude {math.degrees(m['lat']):.1f} deg; mode periods: "
            f"{per[0] / 60:.2f} min, {per[1] / 60:.2f} min, {per[2] / 3600:.3f} h; Schuler "
            f"(mean frequency of the pair): {2 / (1 / per[0] + 1 / per[1]) / 60:.2f} min")


def linear_table6_frame(schemes, stats: dict) -> pd.DataFrame:
    """The linear model's Table-6 analogue (:func:`rinslib.studies.linear_table6`): max over
    the run of the exact RMS per (scheme, case), display units, 3 significant digits."""
    sc = indicator_factors()
    return pd.DataFrame([{"scheme": scheme_label(s, short=True), "case": case,
                          **dict(zip(_IND, map(sig, stats[s.name, case]["expected"]["max_rms"] * sc)))}
                         for s in schemes for case in ("a", "b")]).set_index(["scheme", "case"])


def estimates_summary(schemes, est: dict) -> str:
    """The line comparing the linear and nonlinear runs of :func:`rinslib.studies.
    indicator_estimates`."""
    return (f"linear vs nonlinear runs: median |difference| {est['median']:.1f} standard "
            f"errors, largest {est['largest']:.1f} ({est['worst_indicator']}, "
            f"{scheme_label(schemes[est['worst_scheme']], short=True)})")


def estimates_table(schemes, stats: dict, est: dict) -> pd.DataFrame:
    """The three estimates of ``E[max_t |x|]`` per (scheme, estimate), ``"m ± se"`` strings in
    display units (:func:`rinslib.studies.indicator_estimates`)."""
    sc = indicator_factors()
    rows = []
    for s in schemes:
        lab = scheme_label(s, short=True)
        rows.append({"scheme": lab, "estimate": "exact max_t RMS",
                     **dict(zip(_IND, map(sig, stats[s.name, "a"]["expected"]["max_rms"] * sc)))})
        for name, runs in (("linear", est["linear_runs"]), ("nonlinear", est["mc_runs"])):
            m, e = est["estimates"][s.name][name]
            rows.append({"scheme": lab, "estimate": f"{name}, {runs} runs",
                         **{k: f"{sig_text(a)} ± {sig_text(b, 2)}" for k, a, b in zip(_IND, m, e)}})
    return pd.DataFrame(rows).set_index(["scheme", "estimate"])


def _column_titles(axes, schemes):
    """Option and status as the title of each column of a small-multiples grid."""
    for ax, s in zip(axes[0], schemes):
        ax.set_title(f"{scheme_label(s, short=True)}\n{s.status}")


def _time_axis(axes, t_end: float):
    """Time axis (h) of the bottom row: three ticks inside the run."""
    ticks = [t_end / 4, t_end / 2, 3 * t_end / 4]
    for ax in axes[-1]:
        ax.set_xlim(0.0, t_end)
        ax.set_xticks(ticks, [f"{v:.3g}" for v in ticks])
        ax.set_xlabel("time (h)")


def mean_std_figure(schemes, stats: dict, show=(0, 1, 3, 6)):
    """Exact mean and ±1 sigma (noise) of the indicators ``show`` against time, case a, one row
    per indicator and one column per scheme (shared y scale along a row)."""
    import matplotlib.pyplot as plt

    sc = indicator_factors()
    fig, axes = plt.subplots(len(show), len(schemes), figsize=(7.0, 0.9 + 1.45 * len(show)),
                             sharex=True, sharey="row", squeeze=False)
    for c, s in enumerate(schemes):
        st = stats[s.name, "a"]["stats"]
        t = st.times / 3600
        for r, i in enumerate(show):
            ax = axes[r, c]
            ax.plot(t, st.mean[:, i] * sc[i], color=scheme_color(s), lw=1.0)
            ax.fill_between(t, (st.mean[:, i] - st.std[:, i]) * sc[i],
                            (st.mean[:, i] + st.std[:, i]) * sc[i], color=scheme_color(s),
                            alpha=0.25, lw=0)
            ax.axhline(0.0, color="0.5", lw=0.5)
    _column_titles(axes, schemes)
    for r, i in enumerate(show):
        axes[r, 0].set_ylabel(_SHORT[_IND[i]])
    _time_axis(axes, float(t[-1]))
    fig.align_ylabels(axes[:, 0])
    fig.tight_layout(h_pad=0.4, w_pad=0.3)
    return fig


def budget_frame(b: dict) -> pd.DataFrame:
    """One budget: the share (%, one decimal) of each term per indicator and the total RMS
    (display units, 3 digits) as the last row."""
    df = pd.DataFrame(100 * b["share"], index=b["terms"], columns=_IND).round(1)
    df.loc["rms total"] = [sig(v) for v in b["rms_total"] * indicator_factors()]
    return df


def budgets_figure(schemes, budgets_: dict):
    """The error budgets ``{scheme name: budget}`` as one share (%) heatmap per scheme (terms
    along x, indicators along y, one colour scale 0-60 %)."""
    import matplotlib.pyplot as plt

    n = len(schemes)
    fig, axes = plt.subplots(n, 1, figsize=(7.0, 1.0 + 1.75 * n), sharex=True, squeeze=False)
    axes = axes[:, 0]
    for ax, s in zip(axes, schemes):
        im = ax.imshow(100 * budgets_[s.name]["share"].T, aspect="auto", cmap="viridis",
                       vmin=0, vmax=60)
        ax.set_yticks(range(7), [_SHORT[k].split(" (")[0] for k in _IND])
        ax.grid(False)
        ax.set_title(scheme_label(s), loc="left")
    terms = budgets_[schemes[0].name]["terms"]
    axes[-1].set_xticks(range(len(terms)), terms, rotation=90)
    fig.tight_layout(rect=(0, 0, 0.9, 1), h_pad=0.6)
    cax = fig.add_axes((0.915, 0.3, 0.02, 0.5))
    fig.colorbar(im, cax=cax, label="share (%)")
    return fig


def budget_tables(schemes, budgets_: dict) -> list:
    """Per scheme a heading with its label and its :func:`budget_frame` as book HTML."""
    from IPython.display import HTML

    out = []
    for s in schemes:
        out.append(HTML(f"<p><strong>{scheme_label(s)}</strong></p>"))
        out.append(book_table(budget_frame(budgets_[s.name]), digits=3))
    return out


def mean_tilt_table(schemes, errors, model=None) -> pd.DataFrame:
    """The cycle-mean attitude residual per scheme (:func:`rinslib.studies.budget.mean_tilts`):
    mean tilt E, N and yaw U (arcsec), the three largest terms and R |mean tilt| (m)."""
    return pd.DataFrame([{"scheme": scheme_label(s, short=True),
                          "mean tilt E (arcsec)": sig(t["tilt"][0] / ARCSEC),
                          "mean tilt N": sig(t["tilt"][1] / ARCSEC),
                          "mean yaw U": sig(t["tilt"][2] / ARCSEC),
                          "largest terms": ", ".join(t["largest_terms"]),
                          "R * |mean tilt| (m)": sig(t["schuler_amplitude"])}
                         for s, t in zip(schemes, mean_tilts(schemes, errors, model))]
                        ).set_index("scheme")


def cross_validation_frame(schemes, xval: dict) -> pd.DataFrame:
    """100 max |linear - nonlinear| / envelope (%, 2 digits) per scheme and indicator
    (:func:`rinslib.studies.cross_validations`)."""
    return pd.DataFrame({scheme_label(s, short=True): {k: sig(100 * v, 2) for k, v in
                                                       zip(_IND, xval[s.name]["rel"])}
                         for s in schemes}).T.rename_axis("max |linear - nonlinear| / envelope (%)")


def cross_validation_figure(schemes, xval: dict, show=(0, 1, 3, 6)):
    """The linear curves over the nonlinear ones, one row per scheme, display units."""
    import matplotlib.pyplot as plt

    sc = indicator_factors()
    fig, axes = plt.subplots(len(schemes), len(show), figsize=(7.0, 1.0 + 1.5 * len(schemes)),
                             sharex=True, squeeze=False)
    for r_, s in enumerate(schemes):
        x = xval[s.name]
        t = x["times"] / 3600
        for c_, i in enumerate(show):
            ax = axes[r_, c_]
            ax.plot(t, x["nonlinear"][:, i] * sc[i], color="0.6", lw=2.4, label="nonlinear")
            ax.plot(t, x["linear"][:, i] * sc[i], color=scheme_color(s), lw=0.9,
                    label="linear (option colour)")
            if r_ == 0:
                ax.set_title(_SHORT[_IND[i]])
            if c_ == 0:
                ax.set_ylabel(f"{scheme_label(s, short=True)}\n{s.status}")
    _time_axis(axes, float(t[-1]))
    fig.align_ylabels(axes[:, 0])
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, frameon=False)
    fig.tight_layout(rect=(0, 0.04, 1, 1), h_pad=0.4, w_pad=0.3)
    return fig


def sweep_size_line(sens: dict, schemes, hours: float = 24.0) -> str:
    """A line giving the size of the sweeps of :func:`rinslib.studies.timing_sweeps`."""
    return (f"sweeps done: {({k: len(v['values']) for k, v in sens.items()})} settings x "
            f"{len(schemes)} schemes, {hours:g} h each")


def _sweep_x(values, mode: str):
    """The sweep values in display units (s, or deg/s for the rate)."""
    return values if mode != "rate" else np.degrees(values)


def sens_figure(sens: dict, schemes, mode: str, xlabel: str, xscale: str,
                title: str | None = None, key: str = "a_max_rms"):
    """The seven indicators (``key`` of :func:`rinslib.studies.sweep`) of every scheme along one
    timing sweep, log scale; dots mark cycles within ±10 % of k Schuler periods (k = 1..4), a
    grey band the Schuler period ± 15 % in the equal-cycle sweep."""
    import matplotlib.pyplot as plt

    sc = indicator_factors()
    sw = sens[mode]
    x = _sweep_x(sw["values"], mode)
    fig, axes = plt.subplots(4, 2, figsize=(7.0, 8.0), sharex=True)
    flat = axes.ravel()
    for j, s in enumerate(schemes):
        r = sw["results"][s.name]
        near = near_schuler(r["cycle_s"])
        for i, ax in enumerate(flat[:7]):
            ax.plot(x, r[key][:, i] * sc[i], color=scheme_color(s), lw=1.3,
                    ls=scheme_style(s, j)["linestyle"], label=scheme_label(s))
            ax.plot(x[near], r[key][near, i] * sc[i], "o", color=scheme_color(s), ms=4)
    for i, ax in enumerate(flat[:7]):
        ax.set_xscale(xscale)
        ax.set_yscale("log")
        ax.set_title(_SHORT[_IND[i]])
        if mode == "cycle":
            ax.axvspan(0.85 * SCHULER_PERIOD_S, 1.15 * SCHULER_PERIOD_S, color="0.85", lw=0)
    ax = flat[7]
    ax.axis("off")
    handles, labels = flat[0].get_legend_handles_labels()
    ax.legend(handles, labels, loc="center", handlelength=2.5)
    flat[6].set_xlabel(xlabel)
    flat[7].set_xlabel(xlabel)
    flat[5].tick_params(which="both", labelbottom=True)
    flat[5].set_xlabel(xlabel)
    for ax in flat[:7]:
        log_axis_labels(ax)
    if title:
        fig.suptitle(title)
    fig.tight_layout(h_pad=0.5)
    return fig


_MODES = (("dwell", "s", "{:.0f}"), ("cycle", "s", "{:.0f}"), ("rate", "deg/s", "{:.1f}"))


def _settings(fmt: str, x, mask) -> str:
    return ", ".join(fmt.format(v) for v in x[mask]) or "none"


def verdict_table(verdicts: dict, modes=_MODES) -> pd.DataFrame:
    """Where claim 6 holds along the timing sweeps, cases a and b
    (:func:`rinslib.studies.sweep_verdicts`), per (sweep with its unit, case); ``modes`` are
    ``(mode, unit, format of one value)``."""
    rows = []
    for mode, unit, fmt in modes:
        x = _sweep_x(verdicts[mode]["values"], mode)
        n = len(x)
        for case in ("a", "b"):
            v = verdicts[mode][case]
            jb = v["best_setting"]
            rows.append({
                "sweep": f"{mode} ({unit})", "case": case,
                "Option 5 lowest in all 7": f"{int(v['best_all'].sum())}/{n}",
                "at": _settings(fmt, x, v["best_all"]),
                "and > 60 % below Option 1": f"{int(v['claim60'].sum())}/{n}",
                "best reduction vs Option 1 (all four pos./vel.)":
                    f">= {100 * v['worst_pv_reduction'][jb]:.0f} % at {fmt.format(x[jb])}",
                "lowest pos./vel. indicator (counts)":
                    ", ".join(f"{k} {c}" for k, c in v["lowest_pv_counts"].items())})
    return pd.DataFrame(rows).set_index(["sweep", "case"])


def beats_table(verdicts: dict, modes=_MODES) -> pd.DataFrame:
    """Where Option 5 is lower than each other scheme in all four position and velocity
    indicators, case a and case b (``"as case a"`` when equal), per (sweep, other scheme)."""
    rows = []
    for mode, unit, fmt in modes:
        x = _sweep_x(verdicts[mode]["values"], mode)
        ba, bb = verdicts[mode]["a"]["beats_pv"], verdicts[mode]["b"]["beats_pv"]
        for other in ba:
            la, lb = _settings(fmt, x, ba[other]), _settings(fmt, x, bb[other])
            rows.append({"sweep": f"{mode} ({unit})", "Option 5 below": other,
                         "case a": la, "case b": "as case a" if la == lb else lb})
    return pd.DataFrame(rows).set_index(["sweep", "Option 5 below"])
