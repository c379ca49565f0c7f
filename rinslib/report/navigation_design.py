"""Tables, figures and computed sentences of the chapter "Designing for the navigation
error", from the records of :mod:`rinslib.studies.navigation_design` (which computes every
number). SI in the records; the frames show arcsec, m, m/s (:mod:`rinslib.units`).
"""
from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..units import ARCSEC, INDICATOR_NAMES, indicator_factors
from .experiment import stored_line
from .plotting import OTHER_COLORS, scheme_label, scheme_style

__all__ = ["DESIGNED_COLORS", "verification_frame", "pair_identity_frame", "floor_frame",
           "structure", "best_frame", "indicator_frame", "preset_frame", "margin_frame",
           "margin_lines", "timing_figure", "experiment_frame", "findings",
           "start_phase_line", "sweep_lines", "objective_lines", "spaces_stored_line",
           "indicators_stored_line", "sweep_stored_line"]

DESIGNED_COLORS = OTHER_COLORS  # colour-blind-safe, apart from the options' in grayscale
"""Figure colours of the schemes without an option number (designed), in order."""


def _vector(v, zero: float) -> str:
    """A 3-vector as ``(+a, 0, +b)``: entries within ``zero`` of 0 shown as 0."""
    return "(" + ", ".join(f"{x:+.4g}" if abs(x) > zero else "0" for x in v) + ")"


def verification_frame(verif: list) -> pd.DataFrame:
    """Table of :func:`rinslib.studies.navigation_design.verification` (m per unit term)."""
    return pd.DataFrame([{
        "scheme": scheme_label(r["scheme"], short=True), "dwell (s)": r["dwell"],
        "term": r["term"].replace("gyro_", "gyro "),
        "mean (E, N, U)": _vector(r["mean"], 1e-9 * np.abs(r["mean"]).max()),
        "free response (m)": r["free"], "2R|mean| (m)": r["tilt_form"],
        "linear model (m)": r["linear"], "free vs model (%)": r["free_vs_model"],
        "2R|mean| vs model (%)": r["tilt_vs_model"]} for r in verif])


def pair_identity_frame(pairs: list) -> pd.DataFrame:
    """Table of :func:`rinslib.studies.navigation_design.pair_identity` (rad per rad)."""
    def vec(v):
        return "(" + ", ".join(f"{x:+.3f}" if abs(x) > 5e-13 else "0" for x in v) + ")"

    return pd.DataFrame([{"scheme": scheme_label(r["scheme"], short=True),
                          "pair (i/j)": " / ".join(r["pair"]), "mean of i": vec(r["mean_i"]),
                          "mean of j": vec(r["mean_j"]), "difference": vec(r["difference"])}
                         for r in pairs])


def floor_frame(floor: list) -> pd.DataFrame:
    """Table of :func:`rinslib.studies.navigation_design.floor` (rad per rad; arcsec)."""
    return pd.DataFrame([{
        "space": r["space"],
        "evaluated": f"{r['found']} (sampled)" if r["sampled"] else str(r["found"]),
        "worst install term, stop 1": r["install_stop1"], "set by": r["set_by"],
        "worst install term, worst start": r["install_starts"],
        "least worst term, stop 1 (\")": r["worst_stop1"] / ARCSEC,
        "least worst term, worst start (\")": r["worst_starts"] / ARCSEC,
        "least RSS, worst start (\")": r["rss_starts"] / ARCSEC} for r in floor])


def structure(block: str, repeats: int) -> str:
    """``"ADBCCBDA × 2"``: a repeated block in words (``"—"`` when the cycle is no repeat)."""
    if repeats == 1:
        return "—"
    moves = block.split()
    text = "".join(moves) if all(len(m) == 1 for m in moves) else block
    return f"{len(moves)}-position block {text} × {repeats}"


def best_frame(best: list) -> pd.DataFrame:
    """Table of :func:`rinslib.studies.navigation_design.best` (arcsec; ``nav_24h`` in m)."""
    rows = []
    for r in best:
        o = r["objectives"]
        rows.append({"space": r["space"], "catalogue": r["designed"],
                     "structure": structure(r["block"], r["repeats"]),
                     "sequence": r["sequence"],
                     "worst term, worst start (\")": o["mean_residual_worst_starts"],
                     "RSS, worst start (\")": o["mean_residual_rss_starts"],
                     "Schuler periodic (\")": o["schuler_periodic"],
                     "nav_24h (m)": o.get("nav_24h_m", np.nan)})
    return pd.DataFrame(rows)


def indicator_frame(raw: dict) -> dict:
    """``{preset: DataFrame}``: rows scheme x case (a worst signs, b), the seven 24 h indicators
    (m, m/s, arcsec) at the worst start, then the latitude from stop 1 and from the best start, and
    that stop.
    """
    f = indicator_factors()
    out = {}
    for p in [k for k in raw if k not in ("schemes", "setting")]:
        rows = []
        for s in raw["schemes"]:
            r = raw[p][s.name]
            for case, c in (("a, worst signs", "a"), ("b", "b")):
                key = "a_worst" if c == "a" else "b"
                row = {"scheme": scheme_label(s, short=True), "case": case}
                row.update({n: v for n, v in zip(INDICATOR_NAMES, r[key] * f)})
                row["latitude, start 1 (m)"] = r[f"{key}_start1" if c == "a" else "b_start1"][0]
                row["latitude, best start (m)"] = r[f"{key}_min_start"][0]
                row["best stop"] = int(r[f"best_start_{c}"][0])
                rows.append(row)
        out[p] = pd.DataFrame(rows)
    return out


def preset_frame(raw: dict) -> pd.DataFrame:
    """Latitude and longitude (m, worst start) of case a (worst signs) and b, per preset."""
    rows = []
    for p in [k for k in raw if k not in ("schemes", "setting")]:
        for s in raw["schemes"]:
            r = raw[p][s.name]
            rows.append({"preset": p, "scheme": scheme_label(s, short=True),
                         "a lat (m)": r["a_worst"][0], "a lon (m)": r["a_worst"][1],
                         "b lat (m)": r["b"][0], "b lon (m)": r["b"][1]})
    return pd.DataFrame(rows)


def timing_figure(sweep: dict, schemes):
    """Two panels against the cycle time in Schuler periods: the periodic part's 24 h Schuler
    excitation and the 24 h case-b latitude error.
    """
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 6.0), sharex=True)
    x = sweep["cycles"] / sweep["schuler_period"]
    others = iter(range(len(schemes)))     # the place of each designed scheme
    for s in schemes:
        d = sweep[s.name]
        st = scheme_style(s, 0 if s.option else next(others))   # the book's line of the scheme
        kw = dict(color=st["color"], ls=st["linestyle"], lw=1.6, label=scheme_label(s, short=True))
        axes[0].plot(x, d["periodic"] / ARCSEC, **kw)
        axes[1].plot(x, d["b_lat"] / 1000.0, **kw)
    for ax in axes:
        for m in range(1, int(np.nanmax(x)) + 1):
            ax.axvline(m, color="0.7", lw=0.8, zorder=0)
        ax.grid(alpha=0.3)
    axes[0].set_yscale("log")
    axes[0].set_ylabel("periodic part, 24 h Schuler\nexcitation (arcsec of tilt)")
    axes[1].set_ylabel("24 h latitude error,\ncase b, start 1 (km)")
    axes[1].set_xlabel("cycle time / Schuler period (84.4 min); grey lines: whole multiples")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, ncol=len(labels), loc="lower center",
               frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    return fig


_START = {"worst": "worst start", "start 1": "stop 1", "best": "best start"}
_SETTING = {"dwell": "equal dwell", "cycle": "equal cycle"}


def margin_frame(rows: list) -> pd.DataFrame:
    """Per setting, case and start: the best of Options 1-5 and each designed scheme's latitude
    (m) with its margin (%) and whether it exceeds the model's agreement.
    """
    out = []
    for r in rows:
        row = {"timing, preset": f"{_SETTING[r['timing']]}, {r['preset']}",
               "case": "a, worst signs" if r["case"] == "a" else "b",
               "start": _START[r["start"]],
               "best of Options 1-5": f"{scheme_label(r['best_option'], short=True)}, "
                                      f"{r['best_value']:.0f} m"}
        for s, v, m, verdict in r["designed"]:
            row[s.name] = f"{v:.0f} m, {m:+.1f} % ({verdict})"
        out.append(row)
    return pd.DataFrame(out)


def margin_lines(rows: list, agreement: float) -> list:
    """The comparison in sentences: which margins exceed the model's ``agreement`` (%)."""
    out = [f"Resolved means a margin larger than the model's own agreement, {agreement:.1f} %."]
    for r in rows:
        d = r["designed"]
        low = [f"{s.name} ({m:+.1f} %)" for s, _, m, v in d if v == "lower"]
        high = [f"{s.name} ({m:+.1f} %)" for s, _, m, v in d if v == "higher"]
        tie = [f"{s.name} ({m:+.1f} %)" for s, _, m, v in d if v == "within"]
        best = scheme_label(r["best_option"], short=True)
        parts = ([f"lower than {best}: " + ", ".join(low)] if low else []) + \
                ([f"higher than {best}: " + ", ".join(high)] if high else []) + \
                ([f"within the agreement of {best}: " + ", ".join(tie)] if tie else [])
        out.append(f"{_SETTING[r['timing']]}, {r['preset']} preset, case {r['case']}, "
                   f"{_START[r['start']]} ({best} {r['best_value']:.0f} m): "
                   + "; ".join(parts))
    return out


def experiment_frame(exp) -> pd.DataFrame | None:
    """Per scheme the share (%) of emulated experiments in which it is lowest in each indicator
    and the median of its 24 h maxima; None without the emulated experiment.
    """
    if exp is None:
        return None
    low, med = exp["lowest"], exp["median"] * indicator_factors()
    rows = []
    for k, s in enumerate(exp["schemes"]):
        row = {"scheme": scheme_label(s, short=True)}
        row.update({f"lowest {n}": 100 * low[i, k] for i, n in enumerate(INDICATOR_NAMES[:4])})
        row.update({f"median {n}": med[k, i] for i, n in enumerate(INDICATOR_NAMES[:4])})
        rows.append(row)
    return pd.DataFrame(rows)


def _ranked(pairs) -> str:
    return ", ".join(f"{scheme_label(s, short=True)} {v:.0f} m" for s, v in pairs)


_TIMING = {"dwell": "equal dwell", "cycle": "equal cycle"}
_CASE = {"a": "case a worst signs", "b": "case b"}


def findings(verif: list, floor: list, rankings: list) -> list:
    """The chapter's answers as computed sentences."""
    d = np.abs([r["free_vs_model"] for r in verif])
    tilt = np.nanmax(np.abs([r["tilt_vs_model"] for r in verif]))
    out = [f"Mean residual -> 24 h position error: the free response to the mean matches the "
           f"linear model within {d.max():.1f} % for all {len(verif)} single-term cases "
           f"(median {np.median(d):.2f} %); 2R|mean| within {tilt:.1f} % for the pure tilts."]
    for r in floor:
        ev = f"{r['found']} (sampled)" if r["sampled"] else str(r["found"])
        out.append(f"{r['space']}: least worst installation term {r['install_stop1']:.4g}"
                   f" rad/rad at stop 1 (set by {r['set_by']}), "
                   f"{r['install_starts']:.4g} over the starts [{ev} sequences]")
    for r in rankings:
        if r["across"] == "timings":
            head = (f"{_TIMING[r['timing']]}, {_CASE[r['case']]}, {_START[r['start']]}, "
                    "latitude (ascending)")
        else:
            head = f"{r['preset']} preset, {_CASE[r['case']]}, {_START[r['start']]}, latitude"
        out.append(f"{head}: " + _ranked(r["order"]))
    return out


def start_phase_line(phase: dict) -> str:
    """Sentence of :func:`rinslib.studies.navigation_design.start_phase`."""
    (r0, r1), (w0, w1), (b0, b1) = phase["ratio"], phase["worst"], phase["best"]
    return (f"Case b latitude, best start / worst start: {r0:.2f} to {r1:.2f} "
            f"over the {phase['schemes']} schemes (worst start {w0:.0f} to "
            f"{w1:.0f} m, best start {b0:.0f} to {b1:.0f} m).")


def sweep_lines(summary: list) -> list:
    """Sentences of :func:`rinslib.studies.navigation_design.sweep_summary`."""
    out = []
    for r in summary:
        (m0, m1), (p0, p1), (b0, b1) = r["mean"], r["periodic"], r["b_lat"]
        out.append(f"{scheme_label(r['scheme'], short=True)}: mean_residual_rss "
                   f"{m0 / ARCSEC:.1f}-{m1 / ARCSEC:.1f}\", schuler_periodic "
                   f"{p0 / ARCSEC:.2g}-{p1 / ARCSEC:.2g}\", case-b latitude {b0:.0f}-{b1:.0f} m "
                   f"(largest at {r['peak']:.2f} Schuler periods; {r['count']} cycle times)")
    return out


def objective_lines(summary: list) -> list:
    """Sentences of :func:`rinslib.studies.navigation_design.objective_summary` (arcsec)."""
    out = []
    for r in summary:
        v = {k: r[k] / ARCSEC for k in ("mean_residual_worst", "mean_residual_rss",
                                        "mean_residual_worst_starts",
                                        "mean_residual_rss_starts")}
        out.append(f"{scheme_label(r['scheme'], short=True)}: worst term "
                   f"{v['mean_residual_worst']:.1f}\" at stop 1 ({r['worst_term']}), "
                   f"{v['mean_residual_worst_starts']:.1f}\" at the worst start (stop "
                   f"{r['worst_start']}); RSS {v['mean_residual_rss']:.1f}\" at stop 1, "
                   f"{v['mean_residual_rss_starts']:.1f}\" at the worst start")
    return out


def spaces_stored_line(source: str, check: dict) -> str:
    """Where the searched spaces come from and the spot check of their rank-1 objectives
    (:func:`rinslib.studies.navigation_design.spaces_spot_check`)."""
    from ..studies.navigation_design import SPACES_STUDY

    return stored_line("The searched spaces", SPACES_STUDY, source, check,
                       "the navigation objectives of rank 1 of the spaces "
                       + "; ".join(check["spaces"]))


def indicators_stored_line(source: str, check: dict) -> str:
    """Where the 24 h indicators come from and their spot check from stop 1
    (:func:`rinslib.studies.navigation_design.indicators_spot_check`)."""
    from ..studies.navigation_design import INDICATORS_STUDY

    names = "; ".join(f"{n} ({m})" for m, n in check["checked"])
    return stored_line("The 24 h indicators", INDICATORS_STUDY, source, check,
                       f"stop 1 of {names}, cases a and b, every preset")


def sweep_stored_line(source: str, check: dict) -> str:
    """Where the timing sweep comes from and its spot check
    (:func:`rinslib.studies.navigation_design.sweep_spot_check`)."""
    from ..studies.navigation_design import SWEEP_STUDY

    pts = "; ".join(f"{n} at {c:.0f} s" for n, c in check["checked"])
    return stored_line("The timing sweep", SWEEP_STUDY, source, check,
                       f"the points {pts} (cycle time)")

