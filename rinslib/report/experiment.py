"""Chapter 7 (the emulated laboratory experiment): its tables, figures and verdict.

Presentation only: the runs, their alignment and linear counterpart, the settings and the
rankings are computed by :mod:`rinslib.studies.experiment`, the comparison with the null
hypothesis by :func:`rinslib.claims.experiment.null_comparison`. Every table and figure
names the provenance of the schemes (Option 1 recovered, Options 2-5 reconstructed) and of
the values (assumed unless the paper states them).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..claims import null_comparison
from ..earth import DEFAULT_SITE
from ..sensors import SensorErrors, provenance, require_errors
from ..studies.experiment import (claim_indicators, lab_setting, most_often_joint,
                                  most_often_lowest, setting_ratios)
from ..turntable import Turntable
from ..units import ARCSEC, DPH, INDICATOR_NAMES, UG, indicator_factors
from .plotting import INDICATOR_SHORT_LABELS, scheme_color, scheme_label

__all__ = ["setup_table", "alignment_frame", "table7_frame", "curves_figure", "setting_frame",
           "rankings_frame", "claim_line", "spread_figure", "dwell_frame", "claim7_verdict",
           "PROVENANCE_NOTE", "setting_summary", "rankings_reading", "stored_line",
           "rankings_stored_line"]

PROVENANCE_NOTE = ("Option 1 recovered, Options 2-5 reconstructed; lab sensor errors assumed "
                   "except the FOG / 50 µg class; assumed turntable timing and site.")
"""The provenance sentence of every caption of the chapter."""


def setup_table(errors="lab", turntable: Turntable | None = None, align_minutes: float = 15.0,
                hours: float = 24.0, imu_rate: float = 100.0, site=DEFAULT_SITE) -> pd.DataFrame:
    """What the paper states about its experiment and what the emulation uses: columns ``item``,
    ``the paper``, ``this emulation``, ``status`` (paper / assumed / not modelled).
    """
    e = require_errors(errors, "setup_table", names=True)
    turntable = lab_setting(turntable)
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


def alignment_frame(schemes, camp: dict) -> pd.DataFrame:
    """The alignment of each run: the turn-on-drawn east gyro bias (°/h) and east / north
    accelerometer biases (µg) at the first stop, the roll, pitch, yaw errors after it (arcsec), the
    filter's 1σ of the yaw, and the yaw the unobservable biases leave (``eps_E / (w_ie cos L) -
    tan L nabla_E / g``) against the rest (noise and bias instability).
    """
    rows = []
    for s, al in zip(schemes, camp["alignment"]):
        err, pred = al["error"] / ARCSEC, al["predicted"]
        rows.append([scheme_label(s), al["gyro_bias_e"] / DPH, al["accel_bias_e"] / UG,
                     al["accel_bias_n"] / UG, err[0], err[1], err[2], al["sigma_yaw"] / ARCSEC,
                     pred[2] / ARCSEC, err[2] - pred[2] / ARCSEC])
    return pd.DataFrame(rows, columns=[
        "scheme", "east gyro bias (°/h)", "east accel. bias (µg)", "north accel. bias (µg)",
        "roll (″)", "pitch (″)", "yaw (″)", "filter 1σ yaw (″)", "yaw from the biases (″)",
        "yaw, rest (″)"])


def table7_frame(schemes, camp: dict) -> pd.DataFrame:
    """The Table 7 analog: per scheme the one run's max |x| of the seven indicators and its
    noise-free linear counterpart's (m, m/s, arcsec).
    """
    f = indicator_factors()
    rows, index = [], []
    for s, m in zip(schemes, camp["maxima"]):
        rows += [m[0] * f, m[1] * f]
        index += [(scheme_label(s), "simulation"), (scheme_label(s), "linear, noise-free")]
    return pd.DataFrame(rows, columns=list(INDICATOR_NAMES),
                        index=pd.MultiIndex.from_tuples(index, names=["scheme", "run"]))


def curves_figure(schemes, camp: dict, show=(0, 1, 2, 3, 6)):
    """The Figure 15/17 analog: per scheme (columns) and indicator of ``show`` (rows, shared y
    scale) the nonlinear run and its linear counterpart (dashed).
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


def setting_frame(schemes, stats) -> pd.DataFrame:
    """Rows (scheme, ``Section 6`` / ``laboratory``), columns the seven indicators (m, m/s,
    arcsec): the maximum over the run of the exact RMS.
    """
    f = indicator_factors()
    rows, index = [], []
    for s, st in zip(schemes, stats):
        for label, row in zip(("Section 6", "laboratory"), st):
            rows.append(row * f)
            index.append((scheme_label(s, short=True), label))
    return pd.DataFrame(rows, columns=list(INDICATOR_NAMES),
                        index=pd.MultiIndex.from_tuples(index, names=["scheme", "setting"]))


def setting_summary(stats) -> str:
    """Per setting the ratio largest / smallest over the schemes of each indicator, and the
    range of the laboratory / Section 6 ratio.
    """
    r = setting_ratios(stats)
    names = [INDICATOR_SHORT_LABELS[c].split(" (")[0] for c in INDICATOR_NAMES]
    lines = [f"{setting}: largest / smallest over the schemes: " + ", ".join(
        f"{n} {v:.2f}" for n, v in zip(names, r["spread"][k]))
        for k, setting in enumerate(("Section 6", "laboratory"))]
    lo, hi = r["lab_over_section6"]
    lines.append("laboratory / Section 6 over the schemes: " + ", ".join(
        f"{n} {a:.1f}-{b:.1f}" for n, a, b in zip(names, lo, hi)))
    return "\n".join(lines)


def rankings_reading(r, variant: str = "reconstructed") -> str:
    """One clause per claim indicator: the option most often lowest, and Option 5's chance."""
    parts = [f"{INDICATOR_SHORT_LABELS[d['indicator']].split(' (')[0]}: most often Option "
             f"{d['option']} ({100 * d['p']:.1f} %), Option 5 {100 * d['p5']:.1f} %"
             for d in most_often_lowest(r, variant)]
    return f"Lowest ({variant}, {r.experiments} experiments) - " + "; ".join(parts) + "."


def rankings_frame(r, variant: str = "reconstructed") -> pd.DataFrame:
    """Ranking probabilities (%) of one variant: rows the seven indicators and ``all four``,
    columns Option 1..5 (binomial standard error ``sqrt(p (1 - p) / E)``).
    """
    low = r.lowest[variant] * 100
    rows = [INDICATOR_SHORT_LABELS[n] for n in INDICATOR_NAMES] + ["all four named"]
    data = np.vstack([low, r.joint[variant] * 100])
    return pd.DataFrame(data, index=rows, columns=[f"Option {j}" for j in range(1, 6)])


def claim_line(r) -> str:
    """One sentence: Option 5's chance to be lowest in the four and the null's per slot (pooled),
    each with its 95 % Wilson interval.
    """
    t = null_comparison(r)
    return (f"P(Option 5 lowest in longitude, east and north velocity and yaw), "
            f"{r.experiments} emulated experiments per variant: reconstructed "
            f"{100 * t['p']:.1f} % ({100 * t['p_interval'][0]:.1f}-"
            f"{100 * t['p_interval'][1]:.1f} %); null, per slot, pooled over the five slots, "
            f"{100 * t['p0']:.1f} % ({100 * t['p0_interval'][0]:.1f}-"
            f"{100 * t['p0_interval'][1]:.1f} %)")


def spread_figure(r, schemes):
    """Per claim indicator a box (quartiles, whiskers 5-95 %) per option of one run's value over
    the emulated experiments.
    """
    import matplotlib.pyplot as plt

    f = indicator_factors()
    m = r.maxima["reconstructed"] * f
    names = claim_indicators()
    fig, axes = plt.subplots(1, len(names), figsize=(7.0, 2.8))
    for ax, name in zip(axes, names):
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


def dwell_frame(timed: dict) -> pd.DataFrame:
    """Rows dwell (s): each option's probability (%) to be lowest in all four named indicators,
    the null's chance per slot at the same dwell, the p-value of Option 5 against it, experiments.
    """
    rows = []
    for d in sorted(timed):
        r = timed[d]
        t = null_comparison(r)
        rows.append([d] + list(100 * r.joint["reconstructed"]) + [100 * t["p0"], t["p_value"],
                                                                  r.experiments])
    return pd.DataFrame(rows, columns=["dwell (s)"] + [f"Option {j}" for j in range(1, 6)]
                        + ["null, per slot", "p (Option 5 vs null)", "experiments"]
                        ).set_index("dwell (s)")


def claim7_verdict(timed: dict, dwell: float = 60.0) -> str:
    """Claim 7's verdict: the measured data cannot be checked; at each dwell, the emulated chance
    that Option 5 is lowest in the four against the null of the same dwell, with the p-value and
    the likelihood ratio (the verdict at ``dwell``, the other dwells after it).
    """
    r = timed[dwell]
    t = null_comparison(r)
    best = most_often_joint(r)

    def clause(tt):
        lr = tt["likelihood_ratio"]
        return (f"{100 * tt['p']:.1f} % (95 % interval {100 * tt['p_interval'][0]:.1f}-"
                f"{100 * tt['p_interval'][1]:.1f} %), {tt['relation']} under the null hypothesis "
                f"({100 * tt['p0']:.1f} %, p = {tt['p_value']:.2g}"
                + ("" if lr is None else f", likelihood ratio {lr:.2f}") + ")")

    text = ("Claim 7 (Option 5 lowest in longitude, east and north velocity and yaw in the "
            "24 h experiment): cannot be checked, the measured data are not public.")
    text += (f" In {r.experiments} emulated one-run-per-scheme experiments with the "
             f"catalogue's schemes (Options 2-5 reconstructed), {dwell:g} s dwell, Option 5 "
             f"comes out lowest in all four in {clause(t)}; the option most often lowest in "
             f"all four is Option {best + 1} ({100 * r.joint['reconstructed'][best]:.1f} %).")
    others = [d for d in sorted(timed) if d != dwell]
    if others:
        text += " At other dwells per stop (assumed timings), each against its own null: " + \
            "; ".join(f"{d:g} s: {clause(null_comparison(timed[d]))}" for d in others) + "."
    return text


def stored_line(what: str, study: str, source: str, check: dict, sample: str) -> str:
    """One sentence: where ``what`` comes from (``source`` ``"stored"``: the stored study
    ``study``; else computed here because it is stale) and whether the live recomputation of
    ``sample`` (the spot check's ``check``: ``agree``, ``largest``, ``tolerance``) agrees.
    """
    where = (f"read from data/results/{study}.json (make results ONLY={study})"
             if source == "stored" else
             f"computed here (data/results/{study}.json is absent or stale)")
    verdict = (f"agree within a relative {check['tolerance']:.0e}" if check["agree"] else
               f"DISAGREE: largest relative difference {check['largest']:.3g} > "
               f"{check['tolerance']:.0e}")
    return f"{what}: {where}; spot check, {sample} recomputed live: {verdict}."


def rankings_stored_line(stored, check: dict) -> str:
    """:func:`stored_line` of stored rankings (:func:`rinslib.studies.experiment.stored_rankings`)
    and their spot check (:func:`rinslib.studies.experiment.rankings_spot_check`)."""
    n = len(check["runs"])
    dwells = ", ".join(f"{d:g}" for d in sorted({r[0] for r in check["runs"]}))
    return stored_line(f"The rankings at {dwells} s dwell", stored.study, stored.source, check,
                       f"{n} seed-drawn runs (experiment, slot) of both variants")

