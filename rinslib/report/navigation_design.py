"""Tables and figures of the chapter "Designing for the navigation error".

Everything is computed here from :mod:`rinslib.design.navigation` (the closed-form
per-term cycle-mean residual), :mod:`rinslib.design.navsearch` (the search ranked by it and
re-ranked by the 24 h linear model) and :mod:`rinslib.errormodel`; the chapter only calls
these functions. SI inside; the frames show arcsec, m, m/s (:mod:`rinslib.units`).
"""
from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from ..catalogue import OPTIONS, catalogue, get_scheme
from ..design import Constraints
from ..design.navigation import (equivalent_tilt, mean_residual_response, nav_objectives,
                                 nav_table, scheme_codes, scheme_term_means, schuler_gain,
                                 term_tilts)
from ..design.navsearch import (DESIGN_SPACES, NAV_24H, designed_scheme, indicators_24h,
                                nav_search)
from ..errormodel import PARAMS, ErrorModel, noise_indicator_var, noise_levels, \
    parameter_vector, unit_responses
from ..sensors import MISALIGNMENT_ORDER, SensorErrors
from ..studies import equal_cycle_turntable
from .. import ties
from ..turntable import Turntable
from ..units import ARCSEC, INDICATOR_NAMES, indicator_factors
from .plotting import OTHER_COLORS, scheme_color, scheme_label

__all__ = ["SPACES", "SAMPLES", "INSTALL", "DESIGNED_COLORS", "PAIRS", "verification_frame", "pair_identity_frame",
           "run_spaces", "floor_frame", "best_frame", "designed_schemes", "compared_schemes",
           "indicator_frame", "preset_frame", "timing_sweep", "timing_figure",
           "experiment_frame"]

SPACES = (
    ("8, 90/180", Constraints(8, "both")),
    ("16, 90", Constraints(16, "90")),
    ("16, 180", Constraints(16, "180")),
    ("32, 90, 16-blocks", Constraints(32, "90", block=16)),
    ("32, 180, 16-blocks", Constraints(32, "180", block=16)),
    ("48, 90, 16-blocks", Constraints(48, "90", block=16)),
    ("64, 90, 16-blocks", Constraints(64, "90", block=16)),
    ("64, 180, 16-blocks", Constraints(64, "180", block=16)),
)
"""The search spaces of the chapter: (label: positions, move angles in deg, block
cancellation) and the constraint set (closed, cancelling over the cycle, |listed cumulative|
<= 180 deg on each axis besides)."""
SAMPLES = {"64, 180, 16-blocks": 4000}
"""Draws of the sampled spaces that are not designed-scheme spaces (the others: the default
:data:`rinslib.design.navsearch.SAMPLE_DRAWS` when the enumeration is refused)."""
INSTALL = slice(6, 12)
"""The gyro installation terms in :data:`rinslib.errormodel.PARAMS`."""
PAIRS = (("yz", "zy"), ("zx", "xz"), ("xy", "yx"))
"""The installation-angle pairs (i sees j, j sees i) of the pair identity."""
_ENU = ("E", "N", "U")
DESIGNED_COLORS = OTHER_COLORS  # colour-blind-safe, apart from the options' in grayscale
"""Figure colours of the schemes without an option number (designed), in order."""


def _gyro_mis(name: str) -> int:
    return 6 + MISALIGNMENT_ORDER.index(name)


def verification_frame(names=("option1", "option3"), dwells=(60.0, 10.0),
                       model: ErrorModel | None = None) -> pd.DataFrame:
    """The mean residual's 24 h position error against the linear model, single terms.

    For each scheme, timing and gyro term that cancels over the cycle and whose periodic
    part is small (its Schuler excitation below 10 % of the mean's), the 24 h maximum of
    the horizontal position error of the exact free response to the mean
    (:func:`rinslib.design.navigation.mean_residual_response`), of ``2 R |rbar_EN|`` (the
    Schuler form for a pure tilt) and of the full linear model (:func:`rinslib.errormodel.
    unit_responses`, zero errors at the start).

    Parameters
    ----------
    names : sequence of str
        Catalogue schemes.
    dwells : sequence of float
        Dwells (s) of the default turntable.
    model : rinslib.errormodel.ErrorModel, optional

    Returns
    -------
    pandas.DataFrame
        One row per (scheme, dwell, term): the mean residual (arcsec per arcsec or per
        deg/h), the three 24 h maxima (m per unit term) and the differences (%).
    """
    model = model or ErrorModel()
    R = float(model.earth.radii(model.site.lat)[0])
    rows = []
    for name in names:
        s = get_scheme(name)
        for dw in dwells:
            tt = Turntable(dwell=dw)
            tm = scheme_term_means(s, tt, earth_rate=True, model=model)
            tb = tm["table"]
            resp = unit_responses(s, tt, 24.0, keep_states=False, model=model)
            pred = mean_residual_response(tm["mean"], resp.times, model)
            e = np.linalg.norm(equivalent_tilt(tm["mean"], tb), axis=0)
            z = (tb.omega_s * schuler_gain(tm["cycle"], tb.omega_s) * np.linalg.norm(
                np.abs(equivalent_tilt(tm["Z"], tb, horizontal=True)), axis=0))
            emax = e[:12].max()
            for j in range(12):
                if not (e[j] > 1e-3 * emax and z[j] < 0.1 * e[j]
                        and np.abs(tm["end"][:, j]).max() < 1e-9 * emax):
                    continue
                ref = np.hypot(resp.Y[:, 0, j], resp.Y[:, 1, j]).max()
                got = np.hypot(pred[:, 0, j], pred[:, 1, j]).max()
                tilt = abs(tm["mean"][2, j]) < 1e-9 * np.abs(tm["mean"][:2, j]).max()
                approx = 2 * R * np.hypot(*tm["mean"][:2, j]) if tilt else np.nan
                mean = "(" + ", ".join(f"{x:+.4g}" if abs(x) > 1e-9 * np.abs(
                    tm["mean"][:3, j]).max() else "0" for x in tm["mean"][:3, j]) + ")"
                rows.append({"scheme": scheme_label(s, short=True), "dwell (s)": dw,
                             "term": PARAMS[j].replace("gyro_", "gyro "),
                             "mean (E, N, U)": mean,
                             "free response (m)": got, "2R|mean| (m)": approx,
                             "linear model (m)": ref,
                             "free vs model (%)": 100 * (got / ref - 1),
                             "2R|mean| vs model (%)": 100 * (approx / ref - 1)})
    return pd.DataFrame(rows)


def compared_schemes() -> list:
    """Options 1-5 and the designed catalogue schemes (recomputed when not catalogued).

    Returns
    -------
    list of rinslib.schemes.Scheme
    """
    cat = catalogue()
    return [get_scheme(o) for o in OPTIONS] + [
        cat[n] if n in cat else designed_scheme(n) for n in DESIGN_SPACES]


def pair_identity_frame(schemes, turntable: Turntable | None = None) -> pd.DataFrame:
    """The mean residual of the installation-angle pairs and their difference.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    turntable : rinslib.turntable.Turntable, optional

    Returns
    -------
    pandas.DataFrame
        Per scheme and pair ``(i, j)``: ``rbar`` of ``dA_ij = 1`` and of ``dA_ji = 1`` and
        ``rbar_ij - rbar_ji`` (ENU, rad per rad; Earth rate excluded), at stop 1.
    """
    rows = []
    for s in schemes:
        m = scheme_term_means(s.with_start(1) if getattr(s, "start", 1) != 1 else s,
                              turntable)["mean_stop1"]
        for a, b in PAIRS:
            ra, rb = m[:3, _gyro_mis(a)], m[:3, _gyro_mis(b)]
            row = {"scheme": scheme_label(s, short=True), "pair": f"{a} / {b}"}
            for lab, v in ((a, ra), (b, rb), (f"{a} - {b}", ra - rb)):
                row[lab.split(" ")[0] if lab in (a, b) else "difference"] = "(" + ", ".join(
                    f"{x:+.3f}" if abs(x) > 5e-13 else "0" for x in v) + ")"
            rows.append({"scheme": row["scheme"], "pair (i/j)": row["pair"],
                         "mean of i": row[a], "mean of j": row[b],
                         "difference": row["difference"]})
    return pd.DataFrame(rows)


def run_spaces(spaces=SPACES, progress=None) -> list:
    """Rank every space of the chapter by the navigation objectives.

    The designed-scheme spaces (:data:`rinslib.design.navsearch.DESIGN_SPACES`) are ranked
    by ``nav_24h`` (re-ranking of the best 5 by the 24 h model, 60 s output step); the
    others by ``mean_residual_rss_starts``. Spaces beyond the enumeration budget are
    sampled (seed 0; :data:`SAMPLES` draws where given).

    Parameters
    ----------
    spaces : sequence of (str, Constraints)
    progress : callable, optional
        ``progress(label)`` after each space.

    Returns
    -------
    list of dict
        ``label``, ``result`` (:class:`rinslib.design.navsearch.NavSearchResult`), ``tilts``
        (:func:`rinslib.design.navigation.term_tilts` of every candidate), ``designed``
        (the catalogue name or None).
    """
    out = []
    design = {c: n for n, c in DESIGN_SPACES.items()}
    for label, cons in spaces:
        name = design.get(cons)
        r = nav_search(cons, NAV_24H if name else "mean_residual_rss_starts",
                       rerank=5 if name else 0, dt=60.0, sample=SAMPLES.get(label, "auto"))
        tilts = term_tilts(r.codes, nav_table(cons.moves, cons.reading))
        out.append({"label": label, "result": r, "tilts": tilts, "designed": name})
        if progress is not None:
            progress(label)
    return out


def floor_frame(results) -> pd.DataFrame:
    """The least achievable worst-case installation term per space.

    Parameters
    ----------
    results : list of dict
        :func:`run_spaces`.

    Returns
    -------
    pandas.DataFrame
        Per space: sequences evaluated (``sampled`` when sampled), the least over the space
        of the largest gyro-installation term's equivalent tilt (rad per rad; arcsec per
        arcsec) at stop 1 and worst over the starts, the term that sets it, and the least
        ``mean_residual_worst`` / ``mean_residual_rss`` over all 24 terms (arcsec, default
        preset) at stop 1 and worst over the starts.
    """
    rows = []
    for res in results:
        r, t = res["result"], res["tilts"]
        w1 = t["stop1"][:, INSTALL].max(axis=1)
        wk = t["starts"][:, INSTALL].max(axis=1)
        k = ties.argmin(w1)
        term = PARAMS[6 + ties.argmax(t["stop1"][k, INSTALL])].replace("gyro_mis_", "")
        v = r.values
        rows.append({
            "space": res["label"],
            "evaluated": f"{r.found} (sampled)" if r.sampled else str(r.found),
            "worst install term, stop 1": w1.min(), "set by": term,
            "worst install term, worst start": wk.min(),
            "least worst term, stop 1 (\")": v["mean_residual_worst"].min() / ARCSEC,
            "least worst term, worst start (\")": v["mean_residual_worst_starts"].min() / ARCSEC,
            "least RSS, worst start (\")": v["mean_residual_rss_starts"].min() / ARCSEC})
    return pd.DataFrame(rows)


def best_frame(results) -> pd.DataFrame:
    """The best sequence of each space and its objective values.

    Parameters
    ----------
    results : list of dict
        :func:`run_spaces`.

    Returns
    -------
    pandas.DataFrame
        Per space: the rank-1 sequence, its catalogue name when designed, and the
        objectives (arcsec of equivalent tilt; ``nav_24h`` in m where re-ranked).
    """
    rows = []
    for res in results:
        r = res["result"]
        o = r.objectives_of(0)
        rows.append({"space": res["label"], "catalogue": res["designed"] or "",
                     "sequence": r.sequences[0],
                     "worst term, worst start (\")": o["mean_residual_worst_starts"],
                     "RSS, worst start (\")": o["mean_residual_rss_starts"],
                     "Schuler periodic (\")": o["schuler_periodic"],
                     "nav_24h (m)": o.get("nav_24h_m", np.nan)})
    return pd.DataFrame(rows)


def designed_schemes(results) -> list:
    """The designed schemes of the searches (rank 1 of each designed space).

    Parameters
    ----------
    results : list of dict
        :func:`run_spaces`.

    Returns
    -------
    list of rinslib.schemes.Scheme
        In the order of :data:`rinslib.design.navsearch.DESIGN_SPACES`; each the catalogue's
        entry when it is there and equal (``ValueError`` when it differs), else the
        search's rank 1 with status ``designed``.
    """
    cat = catalogue()
    by = {res["designed"]: res["result"] for res in results if res["designed"]}
    out = []
    for name in DESIGN_SPACES:
        s = by[name].scheme(0, name=name, status="designed")
        if name in cat:
            if cat[name].moves != s.moves:
                raise ValueError(f"the catalogue's {name} is not rank 1 of its search")
            s = cat[name]
        out.append(s)
    return out


def indicator_frame(schemes, mode: str = "dwell", value: float = 60.0, presets=("default",),
                    dt: float = 60.0, progress=None) -> dict:
    """The seven 24 h indicators, worst sign pattern and worst start, per scheme.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    mode : {"dwell", "cycle"}
        Equal dwell per stop or equal cycle time (:func:`rinslib.studies.
        equal_cycle_turntable`).
    value : float
        The dwell or the cycle (s).
    presets : sequence of str
        Sensor presets evaluated on the same responses.
    dt : float
        Output step (s).
    progress : callable, optional
        ``progress(name)`` after each scheme.

    Returns
    -------
    dict
        ``{preset: DataFrame}``: rows scheme x case (``a, worst signs`` and ``b``), columns
        the seven indicators (m, m/s, arcsec) at the worst start, plus the latitude at the
        best start; ``"raw"``: ``{preset: {scheme name: indicators_24h dict}}``.
    """
    tables = {p: [] for p in presets}
    raw = {p: {} for p in presets}
    f = indicator_factors()
    for s in schemes:
        tt = Turntable(dwell=value) if mode == "dwell" else equal_cycle_turntable(s, value)
        res = indicators_24h(s, tt, list(presets), dt=dt)
        for p, r in zip(presets, res):
            raw[p][s.name] = r
            for case, key, best in (("a, worst signs", "a_worst", "a_worst_min_start"),
                                    ("b", "b", "b_min_start")):
                row = {"scheme": scheme_label(s, short=True), "case": case}
                row.update({n: v for n, v in zip(INDICATOR_NAMES, r[key] * f)})
                row["latitude, best start (m)"] = r[best][0]
                tables[p].append(row)
        if progress is not None:
            progress(s.name)
    out = {p: pd.DataFrame(v) for p, v in tables.items()}
    out["raw"] = raw
    return out


def preset_frame(raw: dict) -> pd.DataFrame:
    """Latitude and longitude of the worst case per sensor preset.

    Parameters
    ----------
    raw : dict
        ``indicator_frame(...)["raw"]``.

    Returns
    -------
    pandas.DataFrame
        Rows (preset, scheme); columns case a with the worst signs and case b, latitude and
        longitude (m), at the worst start.
    """
    presets = list(raw)
    names = list(raw[presets[0]])
    rows = []
    for p in presets:
        for n in names:
            s = get_scheme(n) if n in catalogue() else None
            r = raw[p][n]
            rows.append({"preset": p, "scheme": scheme_label(s, short=True) if s else n,
                         "a lat (m)": r["a_worst"][0], "a lon (m)": r["a_worst"][1],
                         "b lat (m)": r["b"][0], "b lon (m)": r["b"][1]})
    return pd.DataFrame(rows)


def timing_sweep(schemes, cycles, errors="default", model: ErrorModel | None = None) -> dict:
    """The Schuler resonance: objectives and the 24 h case-b error against the cycle time.

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    cycles : sequence of float
        Cycle times (s), reached by the uniform dwell of
        :func:`rinslib.studies.equal_cycle_turntable` (``NaN`` where the moves are longer).
    errors : str or rinslib.sensors.SensorErrors
    model : rinslib.errormodel.ErrorModel, optional

    Returns
    -------
    dict
        ``cycles`` (s), ``schuler_period`` (s), per scheme name ``periodic`` (arcsec of
        tilt, the ``schuler_periodic`` objective), ``mean`` (arcsec, ``mean_residual_rss``)
        and ``b_lat`` (m, the 24 h case-b latitude indicator at start 1).
    """
    model = model or ErrorModel()
    err = SensorErrors.from_preset(errors) if isinstance(errors, str) else errors
    p = parameter_vector(err)
    arw, vrw = noise_levels(err)
    cycles = np.asarray(cycles, float)
    out = {"cycles": cycles}
    vn_t = np.arange(0.0, 24 * 3600.0 + 10.0, 10.0)
    vn = noise_indicator_var(model, vn_t, arw, vrw)[:, 0]
    for s in schemes:
        per, mean, blat = (np.full(len(cycles), np.nan) for _ in range(3))
        for i, c in enumerate(cycles):
            tt = equal_cycle_turntable(s, float(c))
            if tt is None:
                continue
            moves, codes = scheme_codes(s)
            o = nav_objectives(codes, nav_table(moves, s.reading, tt, s.inner_axis, False,
                                                model), err)
            per[i] = o["schuler_periodic"][0] / ARCSEC
            mean[i] = o["mean_residual_rss"][0] / ARCSEC
            resp = unit_responses(s, tt, 24.0, keep_states=False, model=model,
                                  times=np.arange(0.0, 24 * 3600.0 + 1.0, 60.0))
            v = np.interp(resp.times, vn_t, vn)
            blat[i] = np.sqrt((resp.Y[:, 0] ** 2) @ (p * p) + v).max()
        out[s.name] = {"periodic": per, "mean": mean, "b_lat": blat}
    out["schuler_period"] = 2 * math.pi / nav_table().omega_s
    return out


def timing_figure(sweep: dict, schemes):
    """Two panels against the cycle time in Schuler periods: the periodic part's 24 h
    Schuler excitation and the 24 h case-b latitude error.

    Parameters
    ----------
    sweep : dict
        :func:`timing_sweep`.
    schemes : sequence of rinslib.schemes.Scheme

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, axes = plt.subplots(2, 1, figsize=(7.0, 6.0), sharex=True)
    x = sweep["cycles"] / sweep["schuler_period"]
    styles = ("-", "--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1)))
    others = iter(DESIGNED_COLORS)
    for k, s in enumerate(schemes):
        d = sweep[s.name]
        kw = dict(color=scheme_color(s) if s.option else next(others),  # options: OPTION_STYLES
                  ls=styles[k % len(styles)], lw=1.6, label=scheme_label(s, short=True))
        axes[0].plot(x, d["periodic"], **kw)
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


def experiment_frame(schemes, experiments: int = 200, seed: int = 0, progress=None):
    """The emulated experiment (lab IMU, 15 min alignment, one run per scheme).

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
        Exactly five schemes (one experiment runs each once).
    experiments : int
        Emulated experiments.
    seed : int
    progress : callable, optional
        ``progress(done, total)``.

    Returns
    -------
    pandas.DataFrame or None
        Per scheme: the share of experiments in which it is lowest in each indicator and
        the median of its 24 h maxima (m, m/s, arcsec); ``None`` when the emulated
        experiment is not available.
    """
    try:
        from ..experiment import rankings
    except ImportError:
        return None
    rk = rankings("lab", experiments, seed, schemes=list(schemes), variants=("reconstructed",),
                  progress=progress)
    low = np.asarray(rk.lowest["reconstructed"])                      # (7, 5)
    med = np.median(np.asarray(rk.maxima["reconstructed"]), axis=0) * indicator_factors()
    rows = []
    for k, s in enumerate(schemes):
        row = {"scheme": scheme_label(s, short=True)}
        row.update({f"lowest {n}": 100 * low[i, k] for i, n in enumerate(INDICATOR_NAMES[:4])})
        row.update({f"median {n}": med[k, i] for i, n in enumerate(INDICATOR_NAMES[:4])})
        rows.append(row)
    return pd.DataFrame(rows)


def findings(verif: pd.DataFrame, floor: pd.DataFrame, dwell: pd.DataFrame,
             cycle: pd.DataFrame, presets: pd.DataFrame) -> list:
    """The chapter's answers as computed sentences (numbers from the tables).

    Parameters
    ----------
    verif, floor : pandas.DataFrame
        :func:`verification_frame`, :func:`floor_frame`.
    dwell, cycle : pandas.DataFrame
        ``indicator_frame(...)["default"]`` at equal dwell and at equal cycle.
    presets : pandas.DataFrame
        :func:`preset_frame`.

    Returns
    -------
    list of str
    """
    out = []
    d = verif["free vs model (%)"].abs()
    out.append(f"Mean residual -> 24 h position error: the free response to the mean matches the "
               f"linear model within {d.max():.1f} % for all {len(verif)} single-term cases "
               f"(median {d.median():.2f} %); 2R|mean| within "
               f"{verif['2R|mean| vs model (%)'].abs().max():.1f} % for the pure tilts.")
    for _, r in floor.iterrows():
        out.append(f"{r['space']}: least worst installation term {r['worst install term, stop 1']:.4g}"
                   f" rad/rad at stop 1 (set by {r['set by']}), "
                   f"{r['worst install term, worst start']:.4g} over the starts "
                   f"[{r['evaluated']} sequences]")

    def ranked(df, case):
        sub = df[df["case"] == case]
        sub = sub.iloc[ties.order(sub["lat_m"])]
        return ", ".join(f"{s} {v:.0f} m" for s, v in zip(sub["scheme"], sub["lat_m"]))

    for name, df in (("equal dwell", dwell), ("equal cycle", cycle)):
        out.append(f"{name}, case a worst signs, worst start, latitude (ascending): "
                   + ranked(df, "a, worst signs"))
        out.append(f"{name}, case b, worst start, latitude (ascending): " + ranked(df, "b"))
    for p in dict.fromkeys(presets["preset"]):
        sub = presets[presets["preset"] == p]
        sub = sub.iloc[ties.order(sub["a lat (m)"])]
        out.append(f"{p} preset, case a worst signs, latitude: " + ", ".join(
            f"{s} {v:.0f} m" for s, v in zip(sub["scheme"], sub["a lat (m)"])))
    return out


def start_phase_line(dwell: pd.DataFrame) -> str:
    """How much the start stop changes case b's latitude (computed sentence).

    Parameters
    ----------
    dwell : pandas.DataFrame
        ``indicator_frame(...)["default"]``.

    Returns
    -------
    str
    """
    b = dwell[dwell["case"] == "b"]
    ratio = b["latitude, best start (m)"] / b["lat_m"]
    return (f"Case b latitude, best start / worst start: {ratio.min():.2f} to {ratio.max():.2f} "
            f"over the {len(b)} schemes (worst start {b['lat_m'].min():.0f} to "
            f"{b['lat_m'].max():.0f} m, best start {b['latitude, best start (m)'].min():.0f} "
            f"to {b['latitude, best start (m)'].max():.0f} m).")


def sweep_lines(sweep: dict, schemes) -> list:
    """The timing sweep in numbers: range of each quantity per scheme (computed sentences).

    Parameters
    ----------
    sweep : dict
        :func:`timing_sweep`.
    schemes : sequence of rinslib.schemes.Scheme

    Returns
    -------
    list of str
    """
    out = []
    x = sweep["cycles"] / sweep["schuler_period"]
    for s in schemes:
        d = sweep[s.name]
        ok = np.isfinite(d["mean"])
        k = ties.argmax(np.where(np.isfinite(d["b_lat"]), d["b_lat"], -np.inf))
        out.append(f"{scheme_label(s, short=True)}: mean_residual_rss {np.nanmin(d['mean']):.1f}"
                   f"-{np.nanmax(d['mean']):.1f}\", schuler_periodic "
                   f"{np.nanmin(d['periodic']):.2g}-{np.nanmax(d['periodic']):.2g}\", case-b "
                   f"latitude {np.nanmin(d['b_lat']):.0f}-{np.nanmax(d['b_lat']):.0f} m "
                   f"(largest at {x[k]:.2f} Schuler periods; {int(ok.sum())} cycle times)")
    return out


def objective_lines(schemes, turntable: Turntable | None = None, errors="default") -> list:
    """The navigation objectives of each compared scheme (computed sentences).

    Parameters
    ----------
    schemes : sequence of rinslib.schemes.Scheme
    turntable : rinslib.turntable.Turntable, optional
        Timing (default 10 deg/s, 10 deg/s^2, 60 s).
    errors : str or rinslib.sensors.SensorErrors
        Term sizes.

    Returns
    -------
    list of str
        Per scheme: ``mean_residual_worst`` and ``mean_residual_rss`` at stop 1 and worst over
        the starts, and the term and start of the worst (arcsec of equivalent tilt).
    """
    tt = turntable or Turntable()
    out = []
    for s in schemes:
        moves, codes = scheme_codes(s)
        o = nav_objectives(codes, nav_table(moves, s.reading, tt, s.inner_axis), errors)
        v = {k: o[k][0] / ARCSEC for k in ("mean_residual_worst", "mean_residual_rss",
                                           "mean_residual_worst_starts",
                                           "mean_residual_rss_starts")}
        out.append(f"{scheme_label(s, short=True)}: worst term {v['mean_residual_worst']:.1f}\" "
                   f"at stop 1 ({PARAMS[int(o['worst_term'][0])]}), "
                   f"{v['mean_residual_worst_starts']:.1f}\" at the worst start (stop "
                   f"{int(o['worst_start'][0])}); RSS {v['mean_residual_rss']:.1f}\" at stop 1, "
                   f"{v['mean_residual_rss_starts']:.1f}\" at the worst start")
    return out
