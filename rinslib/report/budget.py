"""Tables, figures and claim verdicts of the chapter "Error budget and sensitivity".

Built on the linear error model (:mod:`rinslib.errormodel`), the studies
(:mod:`rinslib.studies`) and, for the check of the Table-6 indicator, the nonlinear Monte
Carlo simulation (:mod:`rinslib.montecarlo`). The models compute in SI; the display units
(m, m/s, arcsec) are applied here with :func:`rinslib.units.indicator_factors`. Claim 6 is
the claim of the conventions chapter (book/conventions.md, "Claims tested"). Figures are
returned (``matplotlib.figure.Figure``), not shown.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from .. import errormodel as em, ties
from .plotting import INDICATOR_SHORT_LABELS as _SHORT, book_table, scheme_color, scheme_label, scheme_style
from .simulation import log_axis_labels
from ..studies import analyse, cross_validate, cycle_residuals, ranking, sensitivity
from ..units import ARCSEC, INDICATOR_NAMES, INDICATORS, SCHULER_PERIOD_S, indicator_factors

__all__ = ["sig", "sig_text", "POSVEL", "ATTITUDE", "scheme_table",
           "system_matrix_frame", "mode_periods_line", "budgets_figure", "budget_tables",
           "verdict_table", "beats_table", "linear_table6",
           "indicator_estimates", "mean_std_figure", "budgets", "budget_frame",
           "residual_table", "cross_validations", "cross_validation_frame",
           "cross_validation_figure", "DWELLS_S", "CYCLES_S", "RATES", "timing_sweeps",
           "sweep_summary", "sens_figure"]

_IND = list(INDICATOR_NAMES)
_UNITS = [i.unit for i in INDICATORS]
POSVEL = _IND[:4]
"""The position and velocity indicators (a table's first half)."""
ATTITUDE = _IND[4:]
"""The attitude indicators (a table's second half)."""
EARTH_RADIUS_M = 6.37e6  # round mean Earth radius of the R * |mean tilt| estimate (m)


def sig(x, n: int = 3) -> float:
    """A number rounded to ``n`` significant digits, for display (NaN stays NaN).

    Parameters
    ----------
    x : float
        The value (any unit).
    n : int
        Significant digits.

    Returns
    -------
    float
        ``float(f"{x:.{n}g}")``, or NaN when ``x`` is not finite.
    """
    return float(f"{x:.{n}g}") if np.isfinite(x) else float("nan")


def sig_text(x, n: int = 3) -> str:
    """A number as text to ``n`` significant digits, without an exponent below 1e5.

    Parameters
    ----------
    x : float
    n : int

    Returns
    -------
    str
        E.g. ``"2880"``, ``"0.3"``; ``"—"`` when ``x`` is not finite.
    """
    if not np.isfinite(x):
        return "—"
    if x == 0 or abs(x) >= 1e5:
        return f"{x:.{n}g}"
    return f"{float(f'{x:.{n}g}'):g}"


def scheme_table(schemes) -> pd.DataFrame:
    """The compared schemes with their number of positions and provenance status.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme

    Returns
    -------
    pandas.DataFrame
        Columns ``scheme`` (label), ``positions``, ``status``.
    """
    return pd.DataFrame({"scheme": [scheme_label(s) for s in schemes],
                         "positions": [s.positions for s in schemes],
                         "status": [s.status for s in schemes]})


def system_matrix_frame(model: em.ErrorModel) -> pd.DataFrame:
    """The system matrix ``F`` of the error model as a table of text (SI, 4 digits).

    Parameters
    ----------
    model : rinslib.errormodel.ErrorModel

    Returns
    -------
    pandas.DataFrame
        Rows and columns :data:`rinslib.errormodel.STATES`; exact zeros shown as ``0``.
    """
    F = pd.DataFrame(model.F, index=em.STATES, columns=em.STATES)
    return F.map(lambda v: f"{v:.4g}" if v else "0")


def mode_periods_line(model: em.ErrorModel) -> str:
    """The site latitude and the mode periods of the error model, as one line.

    Parameters
    ----------
    model : rinslib.errormodel.ErrorModel

    Returns
    -------
    str
        Site latitude (deg), the two Schuler-Foucault periods (min), the Earth-rate period
        (h) and the Schuler period of the pair (min).
    """
    per = model.periods()
    return (f"site latitude {math.degrees(model.site.lat):.1f} deg; mode periods: "
            f"{per[0] / 60:.2f} min, {per[1] / 60:.2f} min, {per[2] / 3600:.3f} h; Schuler "
            f"(mean frequency of the pair): {2 / (1 / per[0] + 1 / per[1]) / 60:.2f} min")


def linear_table6(schemes, errors, model: em.ErrorModel | None = None, hours: float = 24.0):
    """The Table-6 analogue of the linear model, both Monte Carlo cases.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors
        Case a: the fixed error values; case b: the standard deviations of the draws.
    model : rinslib.errormodel.ErrorModel, optional
    hours : float
        Duration (h).

    Returns
    -------
    stats : dict
        ``{(scheme name, case): analysis}`` of :func:`rinslib.studies.analyse` (SI).
    table : pandas.DataFrame
        Index (scheme, case); columns the seven indicators: max over the run of the exact
        RMS, in m, m, m/s, m/s, arcsec, 3 significant digits.
    """
    sc = indicator_factors()
    stats, rows = {}, []
    for s in schemes:
        for case in ("a", "b"):
            res = analyse(s, errors, hours=hours, case=case, model=model)
            stats[s.name, case] = res
            rows.append({"scheme": scheme_label(s, short=True), "case": case,
                         **{k: sig(v) for k, v in zip(_IND, res["expected"]["max_rms"] * sc)}})
    return stats, pd.DataFrame(rows).set_index(["scheme", "case"])


def indicator_estimates(schemes, stats: dict, errors, linear_runs: int = 1000,
                        linear_seed: int = 1, mc_runs: int = 50, mc_seed: int = 0,
                        hours: float = 24.0, imu_rate: float = 100.0) -> dict:
    """Three estimates of the paper's indicator ``E[max_t |x|]``, case a.

    The exact ``max_t`` RMS (:func:`linear_table6`), runs of the linear model
    (:func:`rinslib.errormodel.sampled_indicators`) and runs of the nonlinear simulation
    (:func:`rinslib.montecarlo.run_monte_carlo`), each sampled value with its standard error.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    stats : dict
        The ``stats`` of :func:`linear_table6` (its case-a responses are reused).
    errors : rinslib.sensors.SensorErrors
    linear_runs, linear_seed : int
        Runs and seed of the linear-model sample.
    mc_runs, mc_seed : int
        Runs and seed of the nonlinear Monte Carlo.
    hours, imu_rate : float
        Duration (h) and IMU rate (Hz) of the nonlinear runs.

    Returns
    -------
    dict
        ``zmax`` (schemes, 7): |nonlinear - linear| in combined standard errors;
        ``summary``: a line with the median and the largest of them; ``table``: a
        DataFrame indexed by (scheme, estimate), display units, ``"m ± se"`` strings.
    """
    from ..montecarlo import SimConfig, run_monte_carlo

    sc = indicator_factors()
    p = em.parameter_vector(errors)
    arw, vrw = em.noise_levels(errors)
    rows, zmax = [], []
    for s in schemes:
        r = stats[s.name, "a"]["responses"]
        lin = em.sampled_indicators(r, p, arw, vrw, "a", runs=linear_runs, seed=linear_seed)
        mc = run_monte_carlo(SimConfig(s, hours=hours, imu_rate=imu_rate), errors, runs=mc_runs,
                             seed=mc_seed)
        ind = mc.indicators("max")                        # reporting units (m, m/s, arcsec)
        nl_mean, nl_se = ind.mean(axis=0), ind.std(axis=0, ddof=1) / math.sqrt(mc_runs)
        li_mean, li_se = lin["max_mean"] * sc, lin["max_std"] * sc / math.sqrt(linear_runs)
        zmax.append(np.abs(nl_mean - li_mean) / np.hypot(nl_se, li_se))
        lab = scheme_label(s, short=True)
        rows.append({"scheme": lab, "estimate": "exact max_t RMS",
                     **{k: sig(v) for k, v in zip(_IND, stats[s.name, "a"]["expected"]["max_rms"] * sc)}})
        rows.append({"scheme": lab, "estimate": f"linear, {linear_runs} runs",
                     **{k: f"{sig_text(m)} ± {sig_text(e, 2)}"
                        for k, m, e in zip(_IND, li_mean, li_se)}})
        rows.append({"scheme": lab, "estimate": f"nonlinear, {mc_runs} runs",
                     **{k: f"{sig_text(m)} ± {sig_text(e, 2)}"
                        for k, m, e in zip(_IND, nl_mean, nl_se)}})
    zmax = np.array(zmax)
    summary = (f"linear vs nonlinear runs: median |difference| {np.median(zmax):.1f} standard "
               f"errors, largest {zmax.max():.1f} ({_IND[ties.argmax(zmax.max(axis=0))]}, "
               f"{scheme_label(schemes[ties.argmax(zmax.max(axis=1))], short=True)})")
    return {"zmax": zmax, "summary": summary,
            "table": pd.DataFrame(rows).set_index(["scheme", "estimate"])}


def _column_titles(axes, schemes):
    """Option and status as the title of each column of a small-multiples grid."""
    for ax, s in zip(axes[0], schemes):
        ax.set_title(f"{scheme_label(s, short=True)}\n{s.status}")


def mean_std_figure(schemes, stats: dict, show=(0, 1, 3, 6)):
    """Exact mean and ±1 sigma (noise) of four indicators against time, case a.

    Small multiples: one row per indicator, one column per scheme, a shared y scale along
    each row (schemes whose curves nearly coincide stay distinguishable).

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    stats : dict
        The ``stats`` of :func:`linear_table6`.
    show : sequence of int
        Indicator columns (default latitude, longitude, north velocity, yaw).

    Returns
    -------
    matplotlib.figure.Figure
        ``len(show) x len(schemes)`` panels, time in h, indicators in their display units.
    """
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


def _time_axis(axes, t_end: float):
    """Time axis (h) of the bottom row: three ticks inside the run."""
    ticks = [t_end / 4, t_end / 2, 3 * t_end / 4]
    for ax in axes[-1]:
        ax.set_xlim(0.0, t_end)
        ax.set_xticks(ticks, [f"{v:.3g}" for v in ticks])
        ax.set_xlabel("time (h)")


def budgets(schemes, stats: dict, errors) -> dict:
    """The error budget (:func:`rinslib.errormodel.budget`) of every scheme.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    stats : dict
        The ``stats`` of :func:`linear_table6` (case-a responses).
    errors : rinslib.sensors.SensorErrors
        Each constant term's standard deviation and the noise levels.

    Returns
    -------
    dict
        ``{scheme name: budget dict}`` (shares, SI ``rms_total``).
    """
    p = em.parameter_vector(errors)
    arw, vrw = em.noise_levels(errors)
    return {s.name: em.budget(stats[s.name, "a"]["responses"], p, arw, vrw, lab=errors)
            for s in schemes}


def budget_frame(b: dict) -> pd.DataFrame:
    """One budget as a table: share (%) of each term per indicator, and the total RMS.

    Parameters
    ----------
    b : dict
        A budget of :func:`rinslib.errormodel.budget`.

    Returns
    -------
    pandas.DataFrame
        Rows: the 26 terms (%, one decimal) and ``rms total`` (m, m/s, arcsec, 3 digits);
        columns: the seven indicators.
    """
    df = pd.DataFrame(100 * b["share"], index=b["terms"], columns=_IND).round(1)
    df.loc["rms total"] = [sig(v) for v in b["rms_total"] * indicator_factors()]
    return df


def _budget_image(ax, b: dict):
    """The share (%) image of one budget on ``ax`` (indicators as rows)."""
    im = ax.imshow(100 * b["share"].T, aspect="auto", cmap="viridis", vmin=0, vmax=60)
    ax.set_yticks(range(7), [_SHORT[k].split(" (")[0] for k in _IND])
    ax.grid(False)
    return im


def budgets_figure(schemes, budgets_: dict):
    """The error budgets of all schemes in one figure, one heatmap per scheme.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    budgets_ : dict
        ``{scheme name: budget}`` (:func:`budgets`).

    Returns
    -------
    matplotlib.figure.Figure
        One row per scheme (titled with its label and status): the share (%) of each of the
        26 terms (x, labelled on the bottom panel) in the expected mean square of each
        indicator (y); one shared colour scale (0-60 %).
    """
    import matplotlib.pyplot as plt

    n = len(schemes)
    fig, axes = plt.subplots(n, 1, figsize=(7.0, 1.0 + 1.75 * n), sharex=True, squeeze=False)
    axes = axes[:, 0]
    for ax, s in zip(axes, schemes):
        b = budgets_[s.name]
        im = _budget_image(ax, b)
        ax.set_title(scheme_label(s), loc="left")
    terms = budgets_[schemes[0].name]["terms"]
    axes[-1].set_xticks(range(len(terms)), terms, rotation=90)
    fig.tight_layout(rect=(0, 0, 0.9, 1), h_pad=0.6)
    cax = fig.add_axes((0.915, 0.3, 0.02, 0.5))
    fig.colorbar(im, cax=cax, label="share (%)")
    return fig


def budget_tables(schemes, budgets_: dict) -> list:
    """The budget tables of all schemes for the book (:func:`budget_frame`), one per scheme.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    budgets_ : dict
        ``{scheme name: budget}`` (:func:`budgets`).

    Returns
    -------
    list of IPython.display.HTML
        A heading with the scheme's label and status, then its table (shares in %, one
        decimal; last row the total RMS in m, m/s, arcsec), per scheme.
    """
    from IPython.display import HTML

    out = []
    for s in schemes:
        out.append(HTML(f"<p><strong>{scheme_label(s)}</strong></p>"))
        out.append(book_table(budget_frame(budgets_[s.name]), digits=3))
    return out


def residual_table(schemes, errors, model: em.ErrorModel | None = None) -> pd.DataFrame:
    """The cycle-mean attitude residual of each scheme (:func:`rinslib.studies.
    cycle_residuals`) for the given error values.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors
    model : rinslib.errormodel.ErrorModel, optional

    Returns
    -------
    pandas.DataFrame
        Per scheme: mean tilt E, N and mean yaw U (arcsec, sums over the terms), the three
        largest terms, and ``R * |mean tilt|`` (m, with R = 6.37e6 m), the amplitude of
        the Schuler oscillation it causes.
    """
    p = em.parameter_vector(errors)
    rows = []
    for s in schemes:
        c = cycle_residuals(s, model=model)
        mr = c["mean_residual"][:3] * p[None, :] / ARCSEC
        top = ties.order(np.abs(mr).max(axis=0), descending=True)[:3]
        rows.append({"scheme": scheme_label(s, short=True),
                     "mean tilt E (arcsec)": sig(mr[0].sum()), "mean tilt N": sig(mr[1].sum()),
                     "mean yaw U": sig(mr[2].sum()),
                     "largest terms": ", ".join(em.PARAMS[k] for k in top),
                     "R * |mean tilt| (m)": sig(EARTH_RADIUS_M * math.hypot(mr[0].sum(), mr[1].sum())
                                                * ARCSEC)})
    return pd.DataFrame(rows).set_index("scheme")


def cross_validations(schemes, errors, model: em.ErrorModel | None = None,
                      hours: float = 24.0, imu_rate: float = 100.0) -> dict:
    """:func:`rinslib.studies.cross_validate` of every scheme.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors
        The constant errors (noise off).
    model : rinslib.errormodel.ErrorModel, optional
    hours, imu_rate : float
        Duration (h) and IMU rate (Hz) of the nonlinear runs.

    Returns
    -------
    dict
        ``{scheme name: cross-validation dict}`` (SI curves, relative differences).
    """
    return {s.name: cross_validate(s, errors, hours=hours, imu_rate=imu_rate, model=model)
            for s in schemes}


def cross_validation_frame(schemes, xval: dict) -> pd.DataFrame:
    """The relative difference (%) of the linear model and the simulation per indicator.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    xval : dict
        The result of :func:`cross_validations`.

    Returns
    -------
    pandas.DataFrame
        Rows: schemes; columns: indicators; values ``100 * rel`` to 2 significant digits.
    """
    return pd.DataFrame({scheme_label(s, short=True): {k: sig(100 * v, 2) for k, v in
                                                       zip(_IND, xval[s.name]["rel"])}
                         for s in schemes}).T.rename_axis("max |linear - nonlinear| / envelope (%)")


def cross_validation_figure(schemes, xval: dict, show=(0, 1, 3, 6)):
    """The linear curves over the nonlinear ones, one row per scheme.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    xval : dict
        The result of :func:`cross_validations`.
    show : sequence of int
        Indicator columns shown.

    Returns
    -------
    matplotlib.figure.Figure
        Time in h, indicators in their display units; a shared legend below the grid.
    """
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


DWELLS_S = np.geomspace(10.0, 600.0, 30)
"""Dwells per stop of the equal-dwell sweep (s)."""
CYCLES_S = np.geomspace(700.0, 4 * 3600.0, 30)
"""Cycle durations of the equal-cycle sweep (s)."""
RATES = np.radians(np.geomspace(2.0, 40.0, 12))
"""Turntable rates of the rate sweep (rad/s)."""


def timing_sweeps(schemes, errors, model: em.ErrorModel | None = None, dwells=DWELLS_S,
                  cycles=CYCLES_S, rates=RATES, hours: float = 24.0) -> dict:
    """The three timing sweeps of the chapter (:func:`rinslib.studies.sensitivity`).

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors
    model : rinslib.errormodel.ErrorModel, optional
    dwells, cycles : array
        Dwell per stop and cycle duration (s).
    rates : array
        Turntable rates (rad/s).
    hours : float
        Duration of each setting (h).

    Returns
    -------
    dict
        ``{"dwell", "cycle", "rate": sensitivity dict}`` (SI).
    """
    return {"dwell": sensitivity(schemes, dwells, "dwell", errors, hours=hours, model=model),
            "cycle": sensitivity(schemes, cycles, "cycle", errors, hours=hours, model=model),
            "rate": sensitivity(schemes, rates, "rate", errors, hours=hours, model=model)}


def sweep_summary(sens: dict, schemes, hours: float = 24.0) -> str:
    """A line giving the size of the sweeps.

    Parameters
    ----------
    sens : dict
        The result of :func:`timing_sweeps`.
    schemes : sequence of rinslib.schemes.Scheme
    hours : float
        Duration of each setting (h), as passed to :func:`timing_sweeps`.

    Returns
    -------
    str
    """
    return (f"sweeps done: {({k: len(v['values']) for k, v in sens.items()})} settings x "
            f"{len(schemes)} schemes, {hours:g} h each")


def _sweep_x(sw: dict, mode: str):
    """The sweep values in display units (s, or deg/s for the rate)."""
    return sw["values"] if mode != "rate" else np.degrees(sw["values"])


def sens_figure(sens: dict, schemes, mode: str, xlabel: str, xscale: str,
                title: str | None = None, key: str = "a_max_rms"):
    """The seven indicators of every scheme along one timing sweep.

    Dots mark the settings at which a scheme's cycle lies within ±10 % of k times the
    Schuler period (:data:`rinslib.units.SCHULER_PERIOD_S`, k = 1..4); in the equal-cycle
    sweep a grey band marks the Schuler period ± 15 %.

    Parameters
    ----------
    sens : dict
        The result of :func:`timing_sweeps`.
    schemes : sequence of rinslib.schemes.Scheme
    mode : str
        ``"dwell"``, ``"cycle"`` or ``"rate"``.
    xlabel, xscale : str
        Axis label and axis scale.
    title : str, optional
        Figure title (default none: the book's caption says what is shown).
    key : str
        Sweep quantity (:func:`rinslib.studies.sweep`), default ``a_max_rms``.

    Returns
    -------
    matplotlib.figure.Figure
        A 4x2 grid, 7 in wide (the eighth panel holds the legend), log scale, display units.
    """
    import matplotlib.pyplot as plt

    sc = indicator_factors()
    sw = sens[mode]
    x = _sweep_x(sw, mode)
    fig, axes = plt.subplots(4, 2, figsize=(7.0, 8.0), sharex=True)
    flat = axes.ravel()
    for j, s in enumerate(schemes):
        r = sw["results"][s.name]
        ratio = r["cycle_s"][:, None] / (SCHULER_PERIOD_S * np.arange(1, 5)[None, :])
        near = np.any(np.abs(ratio - 1) < 0.1, axis=1)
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


_LINESTYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1, 1, 1)))


def verdict_table(sens: dict, modes=(("dwell", "s", "{:.0f}"), ("cycle", "s", "{:.0f}"),
                                     ("rate", "deg/s", "{:.1f}"))) -> pd.DataFrame:
    """Where claim 6 holds along the timing sweeps, for both Monte Carlo cases.

    Claim 6 (book/conventions.md, "Claims tested"): Option 5 is lowest in every indicator,
    and its position and velocity errors are more than 60 % below Option 1's.

    Parameters
    ----------
    sens : dict
        The result of :func:`timing_sweeps`.
    modes : sequence of (mode, unit, fmt)
        The sweeps, the unit of their values and the format of one value.

    Returns
    -------
    pandas.DataFrame
        Index (sweep with its unit, case a: ``a_max_rms`` / b: ``b_max_rms``); columns: the
        count and the settings at which Option 5 is lowest in all seven indicators, the count
        with the > 60 % reduction vs Option 1 in position and velocity too, the best
        worst-case reduction over the four position/velocity indicators (% at a setting),
        and how often each scheme is lowest in them (:func:`rinslib.studies.ranking`).
    """
    rows = []
    for mode, unit, fmt in modes:
        sw = sens[mode]
        x = _sweep_x(sw, mode)
        for key, case in (("a_max_rms", "a"), ("b_max_rms", "b")):
            rk = ranking(sw, key)
            n = len(x)
            best_all = rk["candidate_best_all"]
            red = rk["reduction_ref"]
            claim60 = np.all(red[:, :4] > 0.6, axis=1) & best_all
            worst_pv = red[:, :4].min(axis=1)   # the smallest reduction over lat, lon, ve, vn
            jb = ties.argmax(np.where(np.isfinite(worst_pv), worst_pv, -np.inf))
            rows.append({
                "sweep": f"{mode} ({unit})", "case": case,
                "Option 5 lowest in all 7": f"{int(best_all.sum())}/{n}",
                "at": ", ".join(fmt.format(v) for v in x[best_all]) or "none",
                "and > 60 % below Option 1": f"{int(claim60.sum())}/{n}",
                "best reduction vs Option 1 (all four pos./vel.)":
                    f">= {100 * worst_pv[jb]:.0f} % at {fmt.format(x[jb])}",
                "lowest pos./vel. indicator (counts)":
                    ", ".join(f"{k} {int(np.sum(rk['best'][:, :4] == k))}" for k in rk["names"])})
    return pd.DataFrame(rows).set_index(["sweep", "case"])


def beats_table(sens: dict, modes=(("dwell", "s", "{:.0f}"), ("cycle", "s", "{:.0f}"),
                                   ("rate", "deg/s", "{:.1f}"))) -> pd.DataFrame:
    """Where Option 5 is lower than each other scheme in all four position and velocity
    indicators, case a and case b.

    Parameters
    ----------
    sens : dict
        The result of :func:`timing_sweeps`.
    modes : sequence of (mode, unit, fmt)
        The sweeps, the unit of their values and the format of one value.

    Returns
    -------
    pandas.DataFrame
        Index (sweep with its unit, other scheme); columns ``case a`` and ``case b``: the
        settings (comma-separated, ``none``), ``case b`` ``"as case a"`` when equal.
    """
    rows = []
    for mode, unit, fmt in modes:
        sw = sens[mode]
        x = _sweep_x(sw, mode)
        ra, rb = ranking(sw, "a_max_rms"), ranking(sw, "b_max_rms")
        for other in ra["beats_pv"]:
            la = ", ".join(fmt.format(v) for v in x[ra["beats_pv"][other]]) or "none"
            lb = ", ".join(fmt.format(v) for v in x[rb["beats_pv"][other]]) or "none"
            rows.append({"sweep": f"{mode} ({unit})", "Option 5 below": other,
                         "case a": la, "case b": "as case a" if la == lb else lb})
    return pd.DataFrame(rows).set_index(["sweep", "Option 5 below"])
