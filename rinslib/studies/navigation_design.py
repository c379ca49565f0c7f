"""The study of the chapter "Designing for the navigation error": every number it shows.

Built on :mod:`rinslib.design.navigation` (the closed-form per-term cycle-mean residual),
:mod:`rinslib.design.navsearch` (the search ranked by it and re-ranked by the 24 h linear
model), :mod:`rinslib.errormodel` and the emulated experiment; plain records for
:mod:`rinslib.report.navigation_design`. Discrete outcomes (best and worst stop, term,
ranking) go through :mod:`rinslib.ties`. SI inside (rad, m, m/s, s).
"""
from __future__ import annotations

import math

import numpy as np

from .. import ties
from ..catalogue import OPTIONS, catalogue, get_scheme
from ..design import Constraints
from ..design.navigation import (NAV_OBJECTIVES, equivalent_tilt, mean_residual_response,
                                 nav_objectives, nav_table, scheme_codes, scheme_term_means,
                                 schuler_gain, term_tilts)
from ..design.navsearch import (DESIGN_SPACES, NAV_24H, designed_scheme, indicators_24h,
                                nav_search, repeated_block)
from ..errormodel import (ErrorModel, noise_indicator_var, noise_levels, parameter_vector,
                          unit_responses)
from ..sensors import SensorErrors
from ..store import compare
from ..terms import MISALIGNMENT_ORDER, PARAM_GROUPS, PARAMS
from ..turntable import Turntable
from ..units import DAY
from .sweeps import equal_cycle_turntable

__all__ = ["SPACES", "verification", "model_agreement", "compared_schemes", "pair_identity",
           "run_spaces", "spaces_record", "spaces_spot_check", "SPACES_STUDY",
           "INDICATOR_SETTINGS", "INDICATORS_STUDY", "indicators_record",
           "indicators_spot_check", "SWEEP_STUDY", "SWEEP_SCHEMES", "SWEEP_CYCLES",
           "sweep_record", "sweep_spot_check",
           "floor", "best", "designed_schemes", "indicators", "rank_by",
           "latitude_rankings", "margins", "comparison", "start_phase", "timing_sweep",
           "sweep_summary", "objective_summary", "design_experiment"]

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
cancellation) and the constraint set (besides: closed, cancelling over the cycle, |listed
cumulative| <= 180 deg on each axis).
"""
_SAMPLES = {"64, 180, 16-blocks": 4000}
"""Draws of the sampled spaces that are not designed-scheme spaces."""
_PAIRS = (("yz", "zy"), ("zx", "xz"), ("xy", "yx"))
"""The installation-angle pairs (i sees j, j sees i) of the pair identity."""
_INSTALL = PARAM_GROUPS["gyro installation"]
_GYRO = PARAM_GROUPS["gyro installation"].stop   # the gyro terms are PARAMS[:_GYRO]


def _gyro_mis(name: str) -> int:
    return _INSTALL.start + MISALIGNMENT_ORDER.index(name)


def verification(names=("option1", "option3"), dwells=(60.0, 10.0),
                 model: ErrorModel | None = None) -> list:
    """The mean residual's 24 h position error against the linear model, one term at a time.

    For each scheme, dwell and gyro term that cancels over the cycle and whose periodic part is
    small (Schuler excitation below 10 % of the mean's): the 24 h maximum horizontal position
    error of the exact free response to the mean (``free``), of ``2 R |rbar_EN|``
    (``tilt_form``, pure tilts) and of the full linear model (``linear``, m per SI unit), and
    the differences ``free_vs_model``, ``tilt_vs_model`` (%).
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
            emax = e[:_GYRO].max()
            for j in range(_GYRO):
                if not (e[j] > 1e-3 * emax and z[j] < 0.1 * e[j]
                        and np.abs(tm["end"][:, j]).max() < 1e-9 * emax):
                    continue
                ref = np.hypot(resp.Y[:, 0, j], resp.Y[:, 1, j]).max()
                got = np.hypot(pred[:, 0, j], pred[:, 1, j]).max()
                tilt = abs(tm["mean"][2, j]) < 1e-9 * np.abs(tm["mean"][:2, j]).max()
                approx = 2 * R * np.hypot(*tm["mean"][:2, j]) if tilt else np.nan
                rows.append({"scheme": s, "dwell": dw, "term": PARAMS[j],
                             "mean": tm["mean"][:3, j], "free": got, "tilt_form": approx,
                             "linear": ref, "free_vs_model": 100 * (got / ref - 1),
                             "tilt_vs_model": 100 * (approx / ref - 1)})
    return rows


def model_agreement(verif: list) -> float:
    """The largest ``|free_vs_model|`` (%) of :func:`verification`: a margin between two schemes
    below it is not resolved by the model the designed schemes were chosen with.
    """
    return float(max(abs(r["free_vs_model"]) for r in verif))


def compared_schemes() -> list:
    """Options 1-5 and the designed catalogue schemes (recomputed when not catalogued)."""
    cat = catalogue()
    return [get_scheme(o) for o in OPTIONS] + [
        cat[n] if n in cat else designed_scheme(n) for n in DESIGN_SPACES]


def pair_identity(schemes, turntable: Turntable | None = None) -> list:
    """Per scheme and installation pair ``(i, j)`` (yz/zy, zx/xz, xy/yx) the cycle-mean residuals
    ``mean_i``, ``mean_j`` and their ``difference`` (3,) ENU (rad per rad), at stop 1.
    """
    rows = []
    for s in schemes:
        m = scheme_term_means(s.with_start(1) if getattr(s, "start", 1) != 1 else s,
                              turntable)["mean_stop1"]
        for a, b in _PAIRS:
            ra, rb = m[:3, _gyro_mis(a)], m[:3, _gyro_mis(b)]
            rows.append({"scheme": s, "pair": (a, b), "mean_i": ra, "mean_j": rb,
                         "difference": ra - rb})
    return rows


def _space_summary(label: str, cons: Constraints, name: str | None) -> dict:
    """One space searched (:func:`run_spaces`) as plain values: ``label``, ``designed``, the
    ``floor`` and ``best`` rows and the rank-1 ``objectives_rad`` (unrounded, rad)."""
    r = nav_search(cons, NAV_24H if name else "mean_residual_rss_starts",
                   rerank=5 if name else 0, dt=60.0, sample=_SAMPLES.get(label, "auto"))
    t = term_tilts(r.codes, nav_table(cons.moves, cons.reading))
    w1 = t["stop1"][:, _INSTALL].max(axis=1)
    wk = t["starts"][:, _INSTALL].max(axis=1)
    k = ties.argmin(w1)
    term = PARAMS[_INSTALL.start + ties.argmax(t["stop1"][k, _INSTALL])].replace("gyro_mis_", "")
    v = r.values
    floor_row = {"space": label, "found": int(r.found), "sampled": bool(r.sampled),
                 "install_stop1": float(w1.min()), "set_by": term,
                 "install_starts": float(wk.min()),
                 "worst_stop1": float(v["mean_residual_worst"].min()),
                 "worst_starts": float(v["mean_residual_worst_starts"].min()),
                 "rss_starts": float(v["mean_residual_rss_starts"].min())}
    seq = r.sequences[0]
    block, reps = repeated_block(seq)
    best_row = {"space": label, "designed": name or "", "sequence": seq, "block": block,
                "repeats": int(reps), "objectives": r.objectives_of(0)}
    return {"label": label, "designed": name, "floor": floor_row, "best": best_row,
            "objective": r.objective,
            "objectives_rad": {key: float(v[key][0]) for key in NAV_OBJECTIVES}}


def run_spaces(spaces=SPACES, progress=None, executor=None) -> list:
    """Rank every space by the navigation objectives: the designed-scheme spaces by ``nav_24h``
    (best 5 re-ranked, 60 s step), the others by ``mean_residual_rss_starts``; spaces beyond the
    enumeration budget are sampled (seed 0). Per space ``label``, ``designed``, the rows of
    :func:`floor` and :func:`best`, the ``objective`` ranked by and the rank-1 objectives
    ``objectives_rad`` (rad); one task per space on ``executor`` (default here, in order;
    ``progress(label)`` per space done).
    """
    design = {c: n for n, c in DESIGN_SPACES.items()}
    jobs = [(label, cons, design.get(cons)) for label, cons in spaces]
    if executor is None:
        out = []
        for job in jobs:
            out.append(_space_summary(*job))
            if progress is not None:
                progress(job[0])
        return out
    futures = [executor.submit(_space_summary, *job) for job in jobs]
    out = []
    for job, fut in zip(jobs, futures):
        out.append(fut.result())
        if progress is not None:
            progress(job[0])
    return out


def spaces_record(executor=None) -> dict:
    """The stored form of :func:`run_spaces` over :data:`SPACES` (``spaces``: its list)."""
    return {"spaces": run_spaces(executor=executor)}


SPACES_STUDY = "design_spaces"
"""The stored study of :func:`spaces_record` (``data/results/design_spaces.json``)."""


def spaces_spot_check(spaces: list, count: int = 3, spot_seed: int = 0) -> dict:
    """Recompute the navigation objectives of the rank-1 sequence of ``count`` spaces drawn
    without replacement (``numpy`` generator seeded by ``spot_seed``) from ``spaces`` (e.g. the
    stored ones) with :func:`rinslib.design.navigation.nav_objectives`, and compare them with
    the given ``objectives_rad``. Returns :func:`rinslib.store.compare` of the objectives,
    with ``spaces`` (labels checked).
    """
    from ..design.movetable import move_table, sequences_to_codes

    by_label = dict(SPACES)
    rng = np.random.default_rng(spot_seed)
    picks = sorted(rng.choice(len(spaces), size=min(count, len(spaces)), replace=False))
    pairs, labels = [], []
    for i in picks:
        sp = spaces[int(i)]
        cons = by_label[sp["label"]]
        codes = sequences_to_codes([sp["best"]["sequence"]],
                                   move_table(cons.moves, cons.reading).letters)
        o = nav_objectives(codes, nav_table(cons.moves, cons.reading))
        pairs += [(ref, float(o[key][0])) for key, ref in sp["objectives_rad"].items()]
        labels.append(sp["label"])
    return compare(pairs, f"the navigation objectives of rank 1 of {len(labels)} spaces",
                   spaces=labels)


def floor(results) -> list:
    """The least achievable worst-case terms per space (rows of :func:`run_spaces`): the least
    largest gyro-installation equivalent tilt (rad per rad) at stop 1 and over the starts, the
    pair that sets it, and the least of the three mean-residual objectives (rad; default preset).
    """
    return [dict(res["floor"]) for res in results]


def best(results) -> list:
    """The best sequence of each space (rows of :func:`run_spaces`), its repeated block and its
    objectives (arcsec; ``nav_24h_m`` where re-ranked).
    """
    return [dict(res["best"]) for res in results]


def designed_schemes(results) -> list:
    """The designed schemes (rank 1 of each designed space): the catalogue's entry when equal
    (``ValueError`` when it differs), else the search's rank 1.
    """
    from ..schemes import Scheme

    cat = catalogue()
    by = {res["designed"]: res for res in results if res["designed"]}
    out = []
    for name, cons in DESIGN_SPACES.items():
        res = by[name]
        s = Scheme.from_sequence(
            res["best"]["sequence"], name=name, reading=cons.reading, status="designed",
            source=f"rinslib.design nav_search: {cons.describe()}; rank 1 of "
                   f"{res['floor']['found']} by objective {res['objective']!r}")
        if name in cat:
            if cat[name].moves != s.moves:
                raise ValueError(f"the catalogue's {name} is not rank 1 of its search")
            s = cat[name]
        out.append(s)
    return out


def _scheme_indicators(scheme, mode: str, value: float, presets, dt: float) -> list:
    tt = Turntable(dwell=value) if mode == "dwell" else equal_cycle_turntable(scheme, value)
    return indicators_24h(scheme, tt, list(presets), dt=dt)


def indicators(schemes, mode: str = "dwell", value: float = 60.0, presets=("default",),
               dt: float = 60.0, progress=None, executor=None) -> dict:
    """The seven 24 h indicators of every scheme at the worst, the first and the best start, per
    preset on the same responses: ``{preset: {name: indicators_24h dict}}`` (SI), ``schemes``,
    ``setting`` (``mode`` "dwell" or "cycle", ``value`` s); one task per scheme on ``executor``
    (default here, in order; ``progress(name)`` per scheme done).
    """
    schemes = list(schemes)
    raw = {p: {} for p in presets}
    futures = (None if executor is None else
               [executor.submit(_scheme_indicators, s, mode, value, presets, dt) for s in schemes])
    for i, s in enumerate(schemes):
        res = (_scheme_indicators(s, mode, value, presets, dt) if futures is None
               else futures[i].result())
        for p, r in zip(presets, res):
            raw[p][s.name] = r
        if progress is not None:
            progress(s.name)
    raw["schemes"] = schemes
    raw["setting"] = (mode, value)
    return raw


INDICATOR_SETTINGS = (("dwell", 60.0, ("default", "calibrated", "lab")),
                      ("cycle", 4480.0, ("default",)))
"""The chapter's two timings of :func:`indicators`: (mode, value s, presets)."""
INDICATORS_STUDY = "design_indicators"
"""The stored study of :func:`indicators_record` (``data/results/design_indicators.json``)."""


def indicators_record(executor=None) -> dict:
    """The stored form of :func:`indicators` of :func:`compared_schemes` at each timing of
    :data:`INDICATOR_SETTINGS`: ``names`` and per mode ``setting`` and ``presets``
    (``{preset: {name: indicators_24h dict}}``).
    """
    schemes = compared_schemes()
    out = {"names": [s.name for s in schemes]}
    for mode, value, presets in INDICATOR_SETTINGS:
        raw = indicators(schemes, mode, value, presets=presets, executor=executor)
        out[mode] = {"setting": [mode, value], "presets": {p: raw[p] for p in presets}}
    return out


def indicators_spot_check(raws, count: int = 2, spot_seed: int = 0) -> dict:
    """Recompute ``count`` schemes drawn from each of ``raws`` (results of :func:`indicators`,
    e.g. the stored ones; ``numpy`` generator seeded by ``spot_seed``) from stop 1 only with
    :func:`rinslib.design.navsearch.indicators_24h` (``starts=[1]``) and compare case a (worst
    signs) and case b at stop 1 for every preset. Returns :func:`rinslib.store.compare` of
    them, with ``checked`` (``(mode, scheme)``).
    """
    rng = np.random.default_rng(spot_seed)
    pairs, checked = [], []
    for raw in raws:
        mode, value = raw["setting"]
        presets = _presets(raw)
        picks = sorted(rng.choice(len(raw["schemes"]), size=min(count, len(raw["schemes"])),
                                  replace=False))
        for i in picks:
            s = raw["schemes"][int(i)]
            tt = Turntable(dwell=value) if mode == "dwell" else equal_cycle_turntable(s, value)
            got = indicators_24h(s, tt, list(presets), dt=60.0, starts=[1])
            pairs += [(raw[p][s.name][ref_key], g[key]) for p, g in zip(presets, got)
                      for key, ref_key in (("a_worst", "a_worst_start1"), ("b", "b_start1"))]
            checked.append((mode, s.name))
    return compare(pairs, f"stop 1 of {len(checked)} schemes' 24 h indicators", checked=checked)


_START_KEYS = {"worst": ("a_worst", "b"), "start 1": ("a_worst_start1", "b_start1"),
               "best": ("a_worst_min_start", "b_min_start")}
"""The indicator keys of case a (worst signs) and case b at each start criterion."""


def _values(raw: dict, preset: str, case: str, start: str, column: int = 0) -> np.ndarray:
    key = _START_KEYS[start][0 if case == "a" else 1]
    return np.array([raw[preset][s.name][key][column] for s in raw["schemes"]])


def rank_by(raw: dict, preset: str = "default", case: str = "a", start: str = "worst",
            column: int = 0) -> list:
    """The schemes in ascending order (SI) of one 24 h indicator for a preset, case and start
    criterion (``"worst"``, ``"start 1"``, ``"best"``), ties by :func:`rinslib.ties.order`.
    """
    v = _values(raw, preset, case, start, column)
    return [(raw["schemes"][i], float(v[i])) for i in ties.order(v)]


def latitude_rankings(dwell: dict, cycle: dict) -> list:
    """The chapter's latitude rankings: both timings for the default preset (cases a and b, worst
    and best start), then every preset of the equal-dwell run.
    """
    out = [{"across": "timings", "timing": raw["setting"][0], "preset": "default",
            "case": case, "start": start, "order": rank_by(raw, "default", case, start)}
           for raw in (dwell, cycle) for start in ("worst", "best") for case in ("a", "b")]
    out += [{"across": "presets", "timing": "dwell", "preset": p, "case": case,
             "start": "worst", "order": rank_by(dwell, p, case)}
            for p in _presets(dwell) for case in ("a", "b")]
    return out


def _presets(raw: dict) -> list:
    return [k for k in raw if k not in ("schemes", "setting")]


def margins(raw: dict, agreement: float, preset: str = "default", column: int = 0) -> list:
    """The designed schemes against the best of Options 1-5, per case and start criterion.

    A margin is ``100 (designed / best option - 1)`` (%); it is resolved only when its size
    exceeds the model's ``agreement``: ``"lower"`` or ``"higher"`` beyond it, ``"within"``
    otherwise (equal at the model's resolution).
    """
    schemes = raw["schemes"]
    opt = [i for i, s in enumerate(schemes) if s.option]
    des = [i for i, s in enumerate(schemes) if not s.option]
    rows = []
    for case in ("a", "b"):
        for start in _START_KEYS:
            v = _values(raw, preset, case, start, column)
            k = opt[ties.argmin(v[opt])]
            out = []
            for i in des:
                m = 100 * (v[i] / v[k] - 1)
                verdict = "within" if abs(m) <= agreement else ("lower" if m < 0 else "higher")
                out.append((schemes[i], float(v[i]), float(m), verdict))
            rows.append({"timing": raw["setting"][0], "preset": preset, "case": case,
                         "start": start, "best_option": schemes[k], "best_value": float(v[k]),
                         "designed": out})
    return rows


def comparison(dwell: dict, cycle: dict, agreement: float) -> list:
    """:func:`margins` of the chapter: default preset at equal dwell and at equal cycle, then the
    calibrated preset at equal dwell.
    """
    return (margins(dwell, agreement) + margins(cycle, agreement)
            + margins(dwell, agreement, "calibrated"))


def start_phase(raw: dict, preset: str = "default") -> dict:
    """How much the start stop changes case b's latitude: the range of the best-start over
    worst-start ratio, the worst and best latitudes (m), the number of schemes.
    """
    worst, bst = _values(raw, preset, "b", "worst"), _values(raw, preset, "b", "best")
    ratio = bst / worst
    return {"ratio": (ratio.min(), ratio.max()), "worst": (worst.min(), worst.max()),
            "best": (bst.min(), bst.max()), "schemes": len(worst)}


def timing_sweep(schemes, cycles, errors="default", model: ErrorModel | None = None) -> dict:
    """The Schuler resonance against the cycle time (s, reached by a uniform dwell): per scheme
    ``periodic`` (rad of tilt), ``mean`` (rad) and ``b_lat`` (m, 24 h case b at start 1).
    """
    model = model or ErrorModel()
    err = SensorErrors.from_preset(errors) if isinstance(errors, str) else errors
    p = parameter_vector(err)
    arw, vrw = noise_levels(err)
    cycles = np.asarray(cycles, float)
    out = {"cycles": cycles}
    vn_t = np.arange(0.0, DAY + 10.0, 10.0)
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
            per[i] = o["schuler_periodic"][0]
            mean[i] = o["mean_residual_rss"][0]
            resp = unit_responses(s, tt, 24.0, keep_states=False, model=model,
                                  times=np.arange(0.0, DAY + 1.0, 60.0))
            v = np.interp(resp.times, vn_t, vn)
            blat[i] = np.sqrt((resp.Y[:, 0] ** 2) @ (p * p) + v).max()
        out[s.name] = {"periodic": per, "mean": mean, "b_lat": blat}
    out["schuler_period"] = 2 * math.pi / nav_table().omega_s
    return out


SWEEP_STUDY = "design_sweep"
"""The stored study of :func:`sweep_record` (``data/results/design_sweep.json``)."""
SWEEP_SCHEMES = ("option1", "option3", "option5", "designed-16", "designed-64")
"""The schemes of the chapter's timing sweep."""
SWEEP_CYCLES = (1300.0, 11000.0, 25)
"""The chapter's sweep of the cycle time: ``numpy.linspace`` arguments (s, s, count)."""
_SWEPT = ("periodic", "mean", "b_lat")


def sweep_record(executor=None) -> dict:
    """The stored form of :func:`timing_sweep` of :data:`SWEEP_SCHEMES` over
    :data:`SWEEP_CYCLES`: ``cycles``, ``schuler_period``, ``names`` and per scheme the swept
    quantities with NaN (no such timing) stored as 0 beside the mask ``valid``; one task per
    scheme on ``executor`` (default here).
    """
    schemes = [get_scheme(n) for n in SWEEP_SCHEMES]
    cycles = np.linspace(*SWEEP_CYCLES)
    if executor is None:
        parts = [timing_sweep([s], cycles) for s in schemes]
    else:
        parts = [f.result() for f in [executor.submit(timing_sweep, [s], cycles)
                                      for s in schemes]]
    out = {"cycles": cycles, "schuler_period": parts[0]["schuler_period"],
           "names": list(SWEEP_SCHEMES)}
    for s, part in zip(schemes, parts):
        d = part[s.name]
        valid = np.isfinite(d["mean"])
        out[s.name] = {"valid": valid, **{k: np.where(valid, d[k], 0.0) for k in _SWEPT}}
    return out


def sweep_spot_check(sweep: dict, schemes, count: int = 3, spot_seed: int = 0) -> dict:
    """Recompute ``count`` points (scheme, cycle) of ``sweep`` (e.g. the stored one) drawn
    uniformly among its valid points (``numpy`` generator seeded by ``spot_seed``) with
    :func:`timing_sweep` on that scheme and cycle alone, and compare every swept quantity.
    Returns :func:`rinslib.store.compare` of them, with ``checked`` (``(scheme, cycle s)``).
    """
    schemes = list(schemes)
    points = [(s, i) for s in schemes for i in np.flatnonzero(np.isfinite(sweep[s.name]["mean"]))]
    rng = np.random.default_rng(spot_seed)
    picks = sorted(rng.choice(len(points), size=min(count, len(points)), replace=False))
    pairs, checked = [], []
    for k in picks:
        s, i = points[int(k)]
        c = float(sweep["cycles"][i])
        got = timing_sweep([s], [c])[s.name]
        pairs += [(sweep[s.name][key][i], got[key][0]) for key in _SWEPT]
        checked.append((s.name, c))
    return compare(pairs, f"{len(checked)} points of the timing sweep", checked=checked)


def sweep_summary(sweep: dict, schemes) -> list:
    """Per scheme the range of each swept quantity and the cycle of the largest latitude (in
    Schuler periods).
    """
    out = []
    x = sweep["cycles"] / sweep["schuler_period"]
    for s in schemes:
        d = sweep[s.name]
        ok = np.isfinite(d["mean"])
        lat = d["b_lat"]
        k = np.flatnonzero(np.isfinite(lat))[ties.argmax(lat[np.isfinite(lat)])]
        out.append({"scheme": s, "mean": (np.nanmin(d["mean"]), np.nanmax(d["mean"])),
                    "periodic": (np.nanmin(d["periodic"]), np.nanmax(d["periodic"])),
                    "b_lat": (np.nanmin(lat), np.nanmax(lat)), "peak": x[k],
                    "count": int(ok.sum())})
    return out


def objective_summary(schemes, turntable: Turntable | None = None, errors="default") -> list:
    """The navigation objectives (rad of equivalent tilt), ``worst_term`` and ``worst_start``
    of each scheme.
    """
    tt = turntable or Turntable()
    out = []
    for s in schemes:
        moves, codes = scheme_codes(s)
        o = nav_objectives(codes, nav_table(moves, s.reading, tt, s.inner_axis), errors)
        row = {k: o[k][0] for k in ("mean_residual_worst", "mean_residual_rss",
                                    "mean_residual_worst_starts", "mean_residual_rss_starts")}
        row.update(scheme=s, worst_term=PARAMS[int(o["worst_term"][0])],
                   worst_start=int(o["worst_start"][0]))
        out.append(row)
    return out


def design_experiment(schemes, experiments: int = 200, seed: int = 0, progress=None):
    """The emulated experiment of five schemes (lab IMU, 15 min alignment, one run each):
    ``lowest`` (7, 5) the share of experiments in which each is lowest per indicator, ``median``
    (5, 7) of its 24 h maxima (SI); None when the emulation is not available.
    """
    try:
        from ..experiment import rankings
    except ImportError:
        return None
    rk = rankings("lab", experiments, seed, schemes=list(schemes), variants=("reconstructed",),
                  progress=progress)
    return {"schemes": list(schemes), "lowest": np.asarray(rk.lowest["reconstructed"]),
            "median": np.median(np.asarray(rk.maxima["reconstructed"]), axis=0)}
