"""Chapter 7 (the emulated laboratory experiment): its tables, figures and verdict.

Built on :mod:`rinslib.experiment` (the runs, their linear counterpart, the rankings) and
:mod:`rinslib.alignment`; no physics here. Every table and figure names the provenance of
the schemes (Option 1 recovered, Options 2-5 reconstructed) and of the values (assumed
unless the paper states them).
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..alignment import predicted_error
from ..earth import DEFAULT_SITE
from ..errormodel import ErrorModel, unit_responses
from ..experiment import (CLAIM_INDICATORS, linear_counterpart, rankings, run_campaign,
                          run_model, run_statistics)
from ..sensor_presets import lab_turntable
from ..sensors import SensorErrors, provenance
from ..terms import N_TERMS
from ..turntable import Turntable
from .. import ties
from ..units import ARCSEC, DPH, INDICATOR_NAMES, UG, indicator_factors
from .plotting import INDICATOR_SHORT_LABELS, scheme_color, scheme_label
from .progress import progress_bar  # noqa: F401 (the chapters' bar, re-exported)

__all__ = ["setup_table", "campaign", "alignment_frame", "table7_frame",
           "curves_figure", "setting_frame", "rankings_frame", "claim_line", "spread_figure",
           "timing_rankings", "timing_frame", "claim7_verdict", "PROVENANCE_NOTE",
           "progress_bar", "setting_summary", "rankings_reading"]

PROVENANCE_NOTE = ("Option 1 recovered, Options 2-5 reconstructed; lab sensor errors assumed "
                   "except the FOG / 50 µg class; assumed turntable timing and site.")
"""The provenance sentence of every caption of the chapter."""


def setup_table(errors="lab", turntable: Turntable | None = None, align_minutes: float = 15.0,
                hours: float = 24.0, imu_rate: float = 100.0, site=DEFAULT_SITE) -> pd.DataFrame:
    """What the paper states about its experiment, and what the emulation uses.

    Parameters
    ----------
    errors : rinslib.sensors.SensorErrors or str
        The emulated IMU (default the ``lab`` preset).
    turntable : rinslib.turntable.Turntable, optional
        Default :func:`rinslib.sensor_presets.lab_turntable`.
    align_minutes, hours : float
        Alignment (min) and navigation (h) per run.
    imu_rate : float
        IMU rate (Hz).
    site : rinslib.earth.Site

    Returns
    -------
    pandas.DataFrame
        Columns ``item``, ``the paper``, ``this emulation``, ``status`` (paper / assumed /
        not modelled).
    """
    e = SensorErrors.from_json(errors)
    turntable = turntable or lab_turntable()
    prov = provenance(e) or {}

    def status(key):
        return "paper" if prov.get(key, "assumed").startswith("paper") else "assumed"

    rows = [
        ("IMU", "three fibre-optic gyros, three quartz accelerometers", "the same model "
         "(gyro and accelerometer triads with the errors below)", "paper"),
        ("accelerometer bias", "50 µg class", f"{e.accel_bias[0] / UG:g} µg per axis, turn-on "
         f"spread {e.accel_bias_repeat / UG:g} µg (1σ), bias instability "
         f"{e.accel_gm_sigma / UG:g} µg / {e.accel_gm_tau:g} s", status("accel_bias_ug")),
        ("gyro accuracy", "stated, value lost", f"bias {e.gyro_bias[0] / DPH:g} °/h, turn-on "
         f"spread {e.gyro_bias_repeat / DPH:g} °/h (1σ), bias instability "
         f"{e.gyro_gm_sigma / DPH:g} °/h / {e.gyro_gm_tau:g} s, ARW {e.arw * 60 / np.radians(1):g}"
         " °/√h", "assumed"),
        ("scale factors, installation", "not stated", f"{e.gyro_sf[0] * 1e6:g} ppm, "
         f"{e.gyro_misalignment[0] / ARCSEC:g}″ (calibrated residuals)", "assumed"),
        ("initial alignment", f"{align_minutes:g} min before the rotation",
         f"{align_minutes:g} min at the first stop, turntable still: coarse (levelling and "
         "gyrocompassing) + zero-velocity Kalman filter", "paper (method assumed)"),
        ("navigation per scheme", f"{hours:g} h", f"{hours:g} h at {imu_rate:g} Hz from the "
         "aligned attitude", "paper (IMU rate assumed)"),
        ("runs per scheme", "one", "one (Table 7.3); many emulated for the rankings", "paper"),
        ("turntable rate resolution", "0.0001 °/s",
         f"{np.degrees(turntable.rate_resolution):g} °/s", "paper"),
        ("turntable positioning accuracy", "stated, value lost",
         f"{turntable.positioning_error / ARCSEC:g}″ (1σ per stop angle, one fixed pattern; "
         "the attitude is read through the encoder)", "assumed"),
        ("turntable rate, acceleration, dwell", "stated, values lost",
         f"{np.degrees(turntable.rate):g} °/s, {np.degrees(turntable.accel):g} °/s², "
         f"{turntable.dwell:g} s", "assumed"),
        ("site", "stated, coordinates lost", f"{np.degrees(site.lat):.1f}° N, "
         f"{np.degrees(site.lon):.1f}° E, {site.h:g} m", "assumed"),
        ("temperature", "20 °C", "held at 20 °C: no thermal model", "paper (not modelled)"),
        ("humidity", "stated, value lost", "not modelled", "not modelled"),
        ("error indicator", "selection principle lost", "max |x| over the 24 h", "assumed"),
    ]
    return pd.DataFrame(rows, columns=["item", "the paper", "this emulation", "status"])


def campaign(schemes, errors="lab", turntable: Turntable | None = None, seed: int = 0,
             align_minutes: float = 15.0, hours: float = 24.0, progress=None) -> dict:
    """The emulated experiment: each scheme once (:func:`rinslib.experiment.run_campaign`).

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors or str
    turntable : rinslib.turntable.Turntable, optional
        Default :func:`rinslib.sensor_presets.lab_turntable`.
    seed : int
        The campaign's seed.
    align_minutes, hours : float
    progress : callable, optional
        ``progress(done_schemes)``.

    Returns
    -------
    dict
        ``results`` (list of :class:`rinslib.experiment.ExperimentResult`), ``linear``
        (list of (n_out, 7) noise-free linear counterparts, SI), ``seed``.
    """
    tt = turntable or lab_turntable()
    res = run_campaign(schemes, errors, align_minutes, hours, seed, tt, progress=progress)
    return {"results": res, "linear": [linear_counterpart(r)[0] for r in res], "seed": seed}


def alignment_frame(schemes, camp: dict) -> pd.DataFrame:
    """The alignment of each run: its errors, the filter's sigma, and why.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    camp : dict
        :func:`campaign`.

    Returns
    -------
    pandas.DataFrame
        Per scheme: the run's turn-on-drawn east gyro bias (°/h) and east / north
        accelerometer biases (µg) at the first stop (p = b there: x east, y north), the roll,
        pitch and yaw errors after the alignment (arcsec), the filter's 1σ of the yaw, and
        the yaw the unobservable biases alone leave (``eps_E / (w_ie cos L) - tan L
        nabla_E / g``, :func:`rinslib.alignment.predicted_error`) and the rest (the noise
        and the bias instability during the alignment).
    """
    rows = []
    for s, r in zip(schemes, camp["results"]):
        e, al = r.run_errors[0], r.alignments[0]
        pred = predicted_error(s, e, turntable=r.navigation.config.turntable)
        err = al.attitude_error / ARCSEC
        rows.append([scheme_label(s), e.gyro_bias[0] / DPH, e.accel_bias[0] / UG,
                     e.accel_bias[1] / UG, err[0], err[1], err[2], al.sigma[2] / ARCSEC,
                     pred[2] / ARCSEC, err[2] - pred[2] / ARCSEC])
    return pd.DataFrame(rows, columns=[
        "scheme", "east gyro bias (°/h)", "east accel. bias (µg)", "north accel. bias (µg)",
        "roll (″)", "pitch (″)", "yaw (″)", "filter 1σ yaw (″)", "yaw from the biases (″)",
        "yaw, rest (″)"])


def table7_frame(schemes, camp: dict) -> pd.DataFrame:
    """The Table 7 analog: the seven indicators of each scheme's one run.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    camp : dict
        :func:`campaign`.

    Returns
    -------
    pandas.DataFrame
        Rows (scheme, ``simulation`` / ``linear, noise-free``): the nonlinear run's max |x|
        over the run and its noise-free linear counterpart's (m, m/s, arcsec); columns
        :data:`rinslib.units.INDICATOR_NAMES`.
    """
    f = indicator_factors()
    rows, index = [], []
    for s, r, lin in zip(schemes, camp["results"], camp["linear"]):
        rows.append(r.indicators("max")[0])
        rows.append(np.abs(lin).max(axis=0) * f)
        index += [(scheme_label(s), "simulation"), (scheme_label(s), "linear, noise-free")]
    return pd.DataFrame(rows, columns=list(INDICATOR_NAMES),
                        index=pd.MultiIndex.from_tuples(index, names=["scheme", "run"]))


def curves_figure(schemes, camp: dict, show=(0, 1, 2, 3, 6)):
    """The Figure 15/17 analog: each scheme's error curves over the run, small multiples.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    camp : dict
        :func:`campaign`.
    show : sequence of int
        Indicator columns (default latitude, longitude, east and north velocity, yaw).

    Returns
    -------
    matplotlib.figure.Figure
        ``len(show)`` rows x one column per scheme, shared y scale per row: the nonlinear
        run (option colour) and its linear counterpart (thin black dashes).
    """
    import matplotlib.pyplot as plt

    f = indicator_factors()
    fig, axes = plt.subplots(len(show), len(schemes), figsize=(7.0, 0.9 + 1.35 * len(show)),
                             sharex=True, sharey="row", squeeze=False)
    for c, (s, r, lin) in enumerate(zip(schemes, camp["results"], camp["linear"])):
        t = r.navigation.times / 3600.0
        out = r.navigation.outputs[0]
        for k, i in enumerate(show):
            ax = axes[k, c]
            ax.plot(t, out[:, i] * f[i], color=scheme_color(s), lw=1.0)
            ax.plot(t, lin[:, i] * f[i], color="k", lw=0.5, ls=(0, (3, 2)))
            ax.axhline(0.0, color="0.5", lw=0.5)
        axes[0, c].set_title(f"{scheme_label(s, short=True)}\n{s.status}")
    for k, i in enumerate(show):
        axes[k, 0].set_ylabel(INDICATOR_SHORT_LABELS[INDICATOR_NAMES[i]])
    t_end = float(t[-1])
    for ax in axes[-1]:
        ax.set_xlim(0.0, t_end)
        ax.set_xticks([t_end / 4, t_end / 2, 3 * t_end / 4])
        ax.set_xlabel("time (h)")
    fig.align_ylabels(axes[:, 0])
    fig.tight_layout(h_pad=0.3, w_pad=0.3)
    return fig


def setting_frame(schemes, errors="lab", turntable: Turntable | None = None,
                  align_minutes: float = 15.0, hours: float = 24.0) -> pd.DataFrame:
    """What the laboratory setting changes against Section 6 (exact, linear model).

    ``Section 6``: the IMU's errors fixed at their values, zero initial errors, white
    noise. ``laboratory``: turn-on biases drawn per run and the alignment, whose error is
    the initial attitude. Both: the maximum over the run of the exact RMS
    (:func:`rinslib.experiment.run_statistics`; the bias instability, not in the closed
    form, is left out of both).

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    errors : rinslib.sensors.SensorErrors or str
    turntable : rinslib.turntable.Turntable, optional
        Default :func:`rinslib.sensor_presets.lab_turntable`.
    align_minutes, hours : float

    Returns
    -------
    pandas.DataFrame
        Rows (scheme, setting); columns the seven indicators (m, m/s, arcsec).
    """
    f = indicator_factors()
    model = ErrorModel()
    turntable = turntable or lab_turntable()
    rows, index = [], []
    for s in schemes:
        resp = unit_responses(s, turntable, hours, model)
        for label, minutes, spread in (("Section 6", None, np.zeros(N_TERMS)),
                                       ("laboratory", align_minutes, None)):
            st = run_statistics(resp, run_model(errors, s, minutes, turntable, model, spread))
            rows.append(np.sqrt(st["mean"] ** 2 + st["var"]).max(axis=0) * f)
            index.append((scheme_label(s, short=True), label))
    return pd.DataFrame(rows, columns=list(INDICATOR_NAMES),
                        index=pd.MultiIndex.from_tuples(index, names=["scheme", "setting"]))


def setting_summary(frame: pd.DataFrame) -> str:
    """How far apart the schemes are in each setting of :func:`setting_frame`.

    Parameters
    ----------
    frame : pandas.DataFrame
        :func:`setting_frame`.

    Returns
    -------
    str
        Per setting, the ratio largest / smallest over the schemes of each indicator, and
        the range of the laboratory / Section 6 ratio over the schemes.
    """
    lines = []
    for setting in ("Section 6", "laboratory"):
        sub = frame.xs(setting, level="setting")
        ratio = sub.max(axis=0) / sub.min(axis=0)
        lines.append(f"{setting}: largest / smallest over the schemes: " + ", ".join(
            f"{INDICATOR_SHORT_LABELS[c].split(' (')[0]} {ratio[c]:.2f}" for c in frame.columns))
    lab = frame.xs("laboratory", level="setting") / frame.xs("Section 6", level="setting")
    lines.append("laboratory / Section 6 over the schemes: " + ", ".join(
        f"{INDICATOR_SHORT_LABELS[c].split(' (')[0]} {lab[c].min():.1f}-{lab[c].max():.1f}"
        for c in frame.columns))
    return "\n".join(lines)


def rankings_reading(r, variant: str = "reconstructed") -> str:
    """Which option is most often lowest in each claim indicator, and Option 5's chance.

    Parameters
    ----------
    r : rinslib.experiment.Rankings
    variant : str

    Returns
    -------
    str
        One clause per indicator of :data:`rinslib.experiment.CLAIM_INDICATORS`.
    """
    parts = []
    for name in CLAIM_INDICATORS:
        p = r.lowest[variant][INDICATOR_NAMES.index(name)]
        best = ties.argmax(p)
        parts.append(f"{INDICATOR_SHORT_LABELS[name].split(' (')[0]}: most often Option "
                     f"{best + 1} ({100 * p[best]:.1f} %), Option 5 {100 * p[4]:.1f} %")
    return f"Lowest ({variant}, {r.experiments} experiments) - " + "; ".join(parts) + "."


def rankings_frame(r, variant: str = "reconstructed") -> pd.DataFrame:
    """The ranking probabilities of one variant, in %.

    Parameters
    ----------
    r : rinslib.experiment.Rankings
    variant : str
        ``"reconstructed"`` or ``"null"``.

    Returns
    -------
    pandas.DataFrame
        Rows: the seven indicators and ``all four`` (lowest in every one of
        :data:`rinslib.experiment.CLAIM_INDICATORS`); columns Option 1..5; probabilities
        in % (binomial standard error ``sqrt(p (1 - p) / E)``).
    """
    low = r.lowest[variant] * 100
    rows = [INDICATOR_SHORT_LABELS[n] for n in INDICATOR_NAMES] + ["all four named"]
    data = np.vstack([low, r.joint[variant] * 100])
    return pd.DataFrame(data, index=rows, columns=[f"Option {j}" for j in range(1, 6)])


def claim_line(r) -> str:
    """One sentence: the claim probability per variant with its standard error.

    Parameters
    ----------
    r : rinslib.experiment.Rankings

    Returns
    -------
    str
    """
    parts = [f"{v}: {100 * p:.1f} % ± {100 * float(r.stderr(p)):.1f} %"
             for v, p in r.claim.items()]
    return (f"P(Option 5 lowest in longitude, east and north velocity and yaw), "
            f"{r.experiments} emulated experiments per variant: " + "; ".join(parts))


def spread_figure(r, schemes):
    """How far apart one run per scheme can land: the one-run indicators' distributions.

    Parameters
    ----------
    r : rinslib.experiment.Rankings
        With the ``reconstructed`` variant.
    schemes : sequence of rinslib.schemes.Scheme
        The five schemes of that variant.

    Returns
    -------
    matplotlib.figure.Figure
        One panel per claim indicator: a box (quartiles, whiskers 5-95 %) per option of the
        indicator of one run, over the emulated experiments.
    """
    import matplotlib.pyplot as plt

    f = indicator_factors()
    m = r.maxima["reconstructed"] * f
    fig, axes = plt.subplots(1, len(CLAIM_INDICATORS), figsize=(7.0, 2.8))
    for ax, name in zip(axes, CLAIM_INDICATORS):
        i = INDICATOR_NAMES.index(name)
        b = ax.boxplot([m[:, j, i] for j in range(5)], whis=(5, 95), showfliers=False,
                       patch_artist=True, widths=0.6)
        for patch, s in zip(b["boxes"], schemes):
            patch.set_facecolor(scheme_color(s))
            patch.set_alpha(0.6)
        for med in b["medians"]:
            med.set_color("k")
        ax.set_xticks(range(1, 6), [str(s.option or s.name) for s in schemes])
        ax.set_xlabel("option")
        ax.set_title(INDICATOR_SHORT_LABELS[name])
    fig.tight_layout(w_pad=0.5)
    return fig


def timing_rankings(dwells, errors="lab", experiments: int = 1000, seed: int = 0,
                    base: Turntable | None = None) -> dict:
    """The reconstructed rankings at other dwells (the paper's timing was lost).

    Parameters
    ----------
    dwells : sequence of float
        Dwell per stop (s).
    errors : rinslib.sensors.SensorErrors or str
    experiments : int
        Experiments per dwell.
    seed : int
    base : rinslib.turntable.Turntable, optional
        Rate, acceleration, rate resolution and positioning error (default
        :func:`rinslib.sensor_presets.lab_turntable`).

    Returns
    -------
    dict
        dwell (s) -> :class:`rinslib.experiment.Rankings` (``reconstructed`` only).
    """
    base = base or lab_turntable()
    out = {}
    for d in dwells:
        tt = Turntable(base.requested_rate, base.accel, float(d), base.rate_resolution,
                       base.positioning_error, base.positioning_seed)
        out[float(d)] = rankings(errors, experiments, seed, variants=("reconstructed",),
                                 turntable=tt)
    return out


def timing_frame(timed: dict, r_default=None, default_dwell: float = 60.0) -> pd.DataFrame:
    """Claim probability and each option's chance to be lowest in the four, per dwell.

    Parameters
    ----------
    timed : dict
        :func:`timing_rankings`.
    r_default : rinslib.experiment.Rankings, optional
        The rankings at ``default_dwell`` (added as a row).
    default_dwell : float
        Its dwell (s).

    Returns
    -------
    pandas.DataFrame
        Rows dwell (s); columns the probability (%) that each option is lowest in all four
        named indicators, and the experiments.
    """
    items = dict(timed)
    if r_default is not None:
        items[float(default_dwell)] = r_default
    rows = []
    for d in sorted(items):
        r = items[d]
        rows.append([d] + list(100 * r.joint["reconstructed"]) + [r.experiments])
    return pd.DataFrame(rows, columns=["dwell (s)"] + [f"Option {j}" for j in range(1, 6)]
                        + ["experiments"]).set_index("dwell (s)")


def claim7_verdict(r, timed: dict | None = None, dwell: float = 60.0) -> str:
    """Claim 7's verdict as what the emulation can and cannot say.

    Parameters
    ----------
    r : rinslib.experiment.Rankings
        Both variants.
    timed : dict, optional
        :func:`timing_rankings`.
    dwell : float
        The dwell per stop of ``r`` (s).

    Returns
    -------
    str
        The verdict sentence(s), with the probabilities of this build; an emulated chance
        is "within the sampling error of the null hypothesis" when it differs from the null
        variant's by at most two standard errors of the difference.
    """
    p, p0 = r.claim["reconstructed"], r.claim["null"]
    best = ties.argmax(r.joint["reconstructed"])

    def versus(q, n):
        se = math.sqrt(max(p0 * (1 - p0), 1e-12) * (1 / n + 1 / r.experiments))
        if abs(q - p0) <= 2 * se:
            return "within the sampling error of the null hypothesis"
        return "below the null hypothesis" if q < p0 else "above the null hypothesis"

    text = ("Claim 7 (Option 5 lowest in longitude, east and north velocity and yaw in the "
            "24 h experiment): untestable for the paper's own sequence and data (the "
            "measurements are not public).")
    text += (f" In {r.experiments} emulated one-run-per-scheme experiments with the "
             f"catalogue's schemes (Option 5 reconstructed), {dwell:g} s dwell, Option 5 comes "
             f"out lowest in all four in {100 * p:.1f} % of them, {versus(p, r.experiments)}; "
             f"the option most often lowest in all four is Option {best + 1} "
             f"({100 * r.joint['reconstructed'][best]:.1f} %).")
    if timed:
        text += " At other dwells per stop (assumed timings): " + ", ".join(
            f"{100 * t.claim['reconstructed']:.1f} % at {d:g} s "
            f"({versus(t.claim['reconstructed'], t.experiments)})"
            for d, t in sorted(timed.items())) + "."
    text += (f" If all five schemes performed alike (the same scheme five times), Option 5 "
             f"would come out lowest in all four in {100 * p0:.1f} % "
             f"± {100 * float(r.stderr(p0)):.1f} % of the experiments")
    text += (f": one run per scheme shows such a ranking by chance about once in "
             f"{1 / p0:.0f} experiments." if p0 > 0 else ".")
    return text
