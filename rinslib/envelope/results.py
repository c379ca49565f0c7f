"""The stored envelope results (``data/results/envelope_shares.json`` and
``envelope_spot_checks.json``, written by ``data/results/envelope_results.py``).

:func:`shares_record` and :func:`spot_record` build the stored form; every indicator value
is written in its display unit (:data:`rinslib.units.INDICATORS`: m, m/s and arcsec, under
the keys ``lat_m`` ... ``yaw_arcsec``, :func:`indicator_record`), relative values under the
unit-free keys of :data:`RELATIVE_KEYS`, and the record says so (``units``).
:func:`load_results` reads a file; :class:`StoredEnvelope` gives the stored summary the
interface of :class:`rinslib.envelope.Envelope` that the chapter's tables use (``options``,
``presets``, ``timings``, ``cases``, :meth:`StoredEnvelope.summary`, SI); :func:`catalogue_differences`
lists the differences between the catalogue a file was computed for and the current one (a
file is stale when the list is not empty).
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..catalogue import OPTIONS, data_dir, get_scheme
from ..units import INDICATOR_NAMES, INDICATORS, indicator_factors

__all__ = ["SHARES_FILE", "SPOT_FILE", "load_results", "catalogue_differences", "StoredEnvelope", "UNITS",
           "RELATIVE_KEYS", "indicator_record", "relative_record", "catalogue_record",
           "shares_record", "spot_record"]

UNITS = {i.name: i.unit for i in INDICATORS}
"""The unit of every indicator key of the stored files (``roll_arcsec``: arcsec)."""
RELATIVE_KEYS = ("lat", "lon", "ve", "vn", "roll", "pitch", "yaw")
"""The keys of the relative (unit-free) values per indicator in the stored files."""
_F = indicator_factors()


def indicator_record(x) -> dict:
    """Seven SI indicators as ``{lat_m: m, ..., yaw_arcsec: arcsec}`` (display units)."""
    return {n: float(v) * float(f) for n, v, f in zip(INDICATOR_NAMES, np.asarray(x, float), _F)}


def relative_record(x) -> dict:
    """Seven relative (unit-free) values as ``{lat: ..., yaw: ...}``."""
    return {n: float(v) for n, v in zip(RELATIVE_KEYS, np.asarray(x, float))}


def catalogue_record() -> dict:
    """The catalogue's sequence, axis assignment and status of each option."""
    return {o: {"sequence": get_scheme(o).sequence, "inner_axis": get_scheme(o).inner_axis,
                "status": get_scheme(o).status} for o in OPTIONS}


def _shares_entries(env, shares, timing_keys) -> dict:
    return {k: {"text": v["text"], "families": v.get("families", "adopted"),
                "holds_everywhere": v["holds_everywhere"],
                "fails_everywhere": v["fails_everywhere"],
                "by_setting": {pr: {tk: {c: float(v["by_setting"][p, g, ci])
                                         for ci, c in enumerate(env.cases)}
                                    for g, tk in enumerate(timing_keys)}
                               for p, pr in enumerate(env.presets)}}
            for k, v in shares.items()}


def shares_record(env, shares, shares_all_families=None) -> dict:
    """The stored form of an envelope and its shares (indicators in display units).

    ``shares``: :func:`rinslib.envelope.claim_shares` over the adopted families (stored as
    ``"shares"``); ``shares_all_families``, if given, the same over every family (the
    sensitivity, stored as ``"shares_all_families"``).
    """
    summ = env.summary()
    timing_keys = [f"{m} {v:g}" for m, v in env.timings]
    out = {"units": dict(UNITS), "summary": {}, "best_gap_max": {}}
    for o in env.options:
        out["summary"][o] = {pr: {tk: {c: {k: indicator_record(summ[o][k][p, g, ci])
                                           for k in ("min", "median", "max")}
                                       for ci, c in enumerate(env.cases)}
                                  for g, tk in enumerate(timing_keys)}
                             for p, pr in enumerate(env.presets)}
        out["best_gap_max"][o] = {pr: {tk: indicator_record(np.nanmax(env.best_gap[o][:, p, g],
                                                                      axis=0))
                                       for g, tk in enumerate(timing_keys)}
                                  for p, pr in enumerate(env.presets)}
    out["shares"] = _shares_entries(env, shares, timing_keys)
    if shares_all_families is not None:
        out["shares_all_families"] = _shares_entries(env, shares_all_families, timing_keys)
    out["configuration"] = {"options": list(env.options), "presets": list(env.presets),
                            "timings": [[m, v] for m, v in env.timings],
                            "cases": list(env.cases), **env.settings}
    out["members"] = {o: {name: {"sequence": s.sequence, "inner_axis": s.inner_axis,
                                 "status": s.status} for name, s in env.schemes[o].items()}
                      for o in env.options}
    out["configs"] = env.n_configs
    out["seconds"] = round(env.seconds, 1)
    return out


def spot_record(env, results) -> list:
    """The stored form of the nonlinear spot checks (:func:`rinslib.envelope.spot.spot_checks`).

    Units: returns (m).
    """
    points = []
    for r in results:
        s = env.schemes[r["option"]][r["scheme"]]
        points.append({"option": r["option"], "which": r["which"], "family": r["family"],
                       "scheme": r["scheme"], "sequence": s.sequence, "inner_axis": s.inner_axis,
                       "start": r["start"], "preset": r["preset"], "timing": list(r["timing"]),
                       "case": r["case"], "signs": [int(x) for x in r["signs"]],
                       "envelope_value": float(r["value"]), "linear": indicator_record(r["linear"]),
                       "nonlinear": indicator_record(r["nonlinear"]),
                       "nonlinear_stderr": indicator_record(r["nonlinear_stderr"]),
                       "rel_indicator": relative_record(r["rel_indicator"]),
                       "rel_path": relative_record(r["rel_path"]),
                       "rel_beyond_noise": relative_record(r["rel_beyond_noise"]),
                       "confirmed": r["confirmed"], "wall_s": round(r["wall_s"], 1)})
    return points

SHARES_FILE = "envelope_shares.json"
"""The envelope summary and the shares of claim 6 (in ``data/results``)."""
SPOT_FILE = "envelope_spot_checks.json"
"""The nonlinear spot checks (in ``data/results``)."""


def load_results(name: str = SHARES_FILE, folder=None) -> dict:
    """A stored envelope result."""
    path = Path(folder) if folder is not None else data_dir() / "results"
    path = path / name
    if not path.is_file():
        raise FileNotFoundError(f"{path} does not exist: run data/results/envelope_results.py")
    rec = json.loads(path.read_text(encoding="utf-8"))
    if rec.get("units") != UNITS:
        raise ValueError(f"{path} does not state the units of its indicators (m, m/s, arcsec): "
                         "it was written by an older version; run "
                         "data/results/envelope_results.py")
    return rec


def catalogue_differences(record: dict) -> list:
    """The differences between a record's catalogue and the current catalogue."""
    out = []
    for option, stored in record.get("catalogue", {}).items():
        s = get_scheme(option)
        now = {"sequence": s.sequence, "inner_axis": s.inner_axis, "status": s.status}
        diff = [k for k in now if stored.get(k) != now[k]]
        if diff:
            out.append(f"{option}: {', '.join(diff)} changed")
    if not record.get("catalogue"):
        out.append("the record names no catalogue")
    return out


@dataclass
class StoredEnvelope:
    """The stored envelope summary with the interface of the chapter's tables.

    Parameters
    ----------
    record : dict
        The record of :data:`SHARES_FILE`.

    Attributes
    ----------
    options, presets, cases : tuple of str
    timings : tuple of (str, float)
    """

    record: dict

    def __post_init__(self):
        cfg = self.record["configuration"]
        self.options = tuple(cfg["options"])
        self.presets = tuple(cfg["presets"])
        self.timings = tuple((m, float(v)) for m, v in cfg["timings"])
        self.cases = tuple(cfg["cases"])

    def summary(self) -> dict:
        """Minimum, weighted median and maximum per option and setting."""
        out = {}
        keys = [f"{m} {v:g}" for m, v in self.timings]
        for o in self.options:
            s = self.record["summary"][o]
            out[o] = {k: np.array([[[[s[p][t][c][k][n] for n in INDICATOR_NAMES]
                                     for c in self.cases] for t in keys]
                                   for p in self.presets]) / _F for k in ("min", "median", "max")}
        return out
