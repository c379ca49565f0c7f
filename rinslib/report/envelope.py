"""Tables and figures of the chapter "Robust verdicts" (the envelope of the indicators).

Presentation of :mod:`rinslib.envelope` results, of the paper's setting
(:func:`rinslib.studies.envelope.paper_setting`) and of claim 6's scorecard rows; the models
compute in SI, the display units (m, m/s, arcsec) are applied here.
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..studies.envelope import setting_extremes
from ..units import INDICATOR_NAMES, indicator_factors
from .budget import sig_text
from .plotting import INDICATOR_SHORT_LABELS, scheme_style

__all__ = ["CASE_LABELS", "families_frame", "identity_frame", "start_frame", "start_figure",
           "start_lines", "envelope_frame", "timing_frame", "shares_frame", "spot_frame",
           "range_text", "share_lines", "claim6_frame"]

CASE_LABELS = {"a": "a, given signs", "a-worst": "a, worst signs", "a-best": "a, best signs",
               "b": "b"}
"""Row labels of the case columns of the envelope."""
_SHORT_CASE = {"a": "a given", "a-worst": "a worst", "a-best": "a best", "b": "b"}
_F = np.asarray(indicator_factors())  # SI -> display units (multiply)
_OPT = {f"option{i}": f"Option {i}" for i in range(1, 6)}


def range_text(lo, med, hi, n: int = 3) -> str:
    """``"median [min – max]"`` to ``n`` significant digits (display units)."""
    if np.isclose(lo, hi, rtol=1e-9, atol=0):
        return sig_text(med, n)
    return f"{sig_text(med, n)} [{sig_text(lo, n)} – {sig_text(hi, n)}]"


def families_frame(rows) -> pd.DataFrame:
    """The reconstruction families, one row each: option, reading, inner axis, admissible count,
    members.
    """
    return pd.DataFrame([{"option": _OPT[r["option"]], "reading": r["reading"] or "—",
                          "inner axis": r["inner_axis"], "admissible": r["size"],
                          "in the envelope": ", ".join(r["members"])} for r in rows])


def identity_frame(ident: dict, axis: str = "U") -> pd.DataFrame:
    """The start-phase identity per start K: t_K (s), the cycle-mean residual from K and ``rbar -
    r(t_K)`` of one ``axis`` (arcsec per arcsec of unit installation error), the case-b latitude
    (m) from the one integration and from the started scheme, and their largest relative
    difference (``"< 1e-9"`` below 1e-9: rounding, whose digits differ between machines).
    """
    a = "ENU".index(axis)
    rows = []
    for i in range(len(ident["starts"])):
        rows.append({"start K": int(ident["starts"][i]), "t_K (s)": float(ident["t_start"][i]),
                     f"mean from K ({axis})": float(ident["mean_from_start"][i, a]),
                     f"rbar - r(t_K) ({axis})": float(ident["rbar_minus_r"][i, a]),
                     "lat, one integration (m)": float(ident["lat_all_starts"][i]),
                     "lat, started scheme (m)": float(ident["lat_started"][i]),
                     "max rel. diff.": ("< 1e-9" if ident["max_rel_diff"][i] < 1e-9  # rounding
                                        else float(ident["max_rel_diff"][i]))})
    return pd.DataFrame(rows)


def start_frame(spans_by_preset: dict, schemes: dict, unit_factor: float = 1.0) -> pd.DataFrame:
    """Per preset and scheme the spread of an indicator over the start positions: the value at
    start 1, the lowest and highest and their starts (display units: divided by ``unit_factor``).
    """
    rows = []
    for preset, spans in spans_by_preset.items():
        for o, per in spans.items():
            for name, d in per.items():
                rows.append({"preset": preset, "option": _OPT[o], "scheme": name,
                             "status": schemes[o][name].status,
                             "start 1": d["catalogued"] / unit_factor,
                             "lowest": d["min"] / unit_factor, "lowest at K": d["argmin"],
                             "highest": d["max"] / unit_factor, "highest at K": d["argmax"]})
    return pd.DataFrame(rows)


def start_figure(spans: dict, schemes: dict, indicator: int = 0, title: str | None = None):
    """An indicator against the start phase (K - 1) / N, one line per catalogue scheme."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 3.9))
    for o, per in spans.items():
        for name, d in per.items():
            s = schemes[o][name]
            v = d["values"] * _F[indicator]
            k = np.arange(1, len(v) + 1)
            ax.plot((k - 1) / len(v), v, ms=3, lw=1.2, **scheme_style(s),
                    label=f"{_OPT[o]} ({len(v)} starts)")
    ax.set_xlabel("start phase (K - 1) / N of the cycle")
    ax.set_ylabel(INDICATOR_SHORT_LABELS[INDICATOR_NAMES[indicator]])
    ax.legend(ncol=3, frameon=False, loc="upper center",
              bbox_to_anchor=(0.5, -0.2))
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return fig


def envelope_frame(env, preset: str, timing) -> pd.DataFrame:
    """Rows (option, case), columns the seven indicators: ``"median [min – max]"`` over the
    option's configurations at one preset and timing.
    """
    summ = env.summary()
    p, g = env.presets.index(preset), env.timings.index(tuple(timing))
    rows = []
    for o in env.options:
        for c, case in enumerate(env.cases):
            row = {"option": _OPT[o], "case": CASE_LABELS[case]}
            for i, name in enumerate(INDICATOR_NAMES):
                lo, med, hi = (summ[o][k][p, g, c, i] * _F[i] for k in ("min", "median", "max"))
                row[name] = range_text(lo, med, hi)
            rows.append(row)
    return pd.DataFrame(rows).set_index(["option", "case"])


def timing_frame(env, preset: str, indicator: int = 0) -> pd.DataFrame:
    """Rows (option, case), one column per timing: ``"median [min – max]"`` of one indicator."""
    summ = env.summary()
    p = env.presets.index(preset)
    rows = []
    for o in env.options:
        for c, case in enumerate(env.cases):
            row = {"option": _OPT[o], "case": CASE_LABELS[case]}
            for g, (mode, value) in enumerate(env.timings):
                lo, med, hi = (summ[o][k][p, g, c, indicator] * _F[indicator]
                               for k in ("min", "median", "max"))
                row[f"{mode} {value:g} s"] = range_text(lo, med, hi)
            rows.append(row)
    return pd.DataFrame(rows).set_index(["option", "case"])


def shares_frame(shares: dict, presets, timings, cases) -> pd.DataFrame:
    """The probability (%) that each sub-claim of claim 6 holds, rows (sub-claim, preset, timing),
    columns the case columns. Within one setting the probability is over one configuration of
    each option drawn independently from the stored configurations: of the adopted family for
    the stored ``shares``, of every family equally likely for ``shares_all_families``
    (uniform over a family's seeded sample and every start stop); settings are never
    averaged; the paper's setting comes first.
    """
    order = sorted(((p, t) for p in presets for t in timings),
                   key=lambda pt: (pt != ("default", ("dwell", 60.0)), presets.index(pt[0]),
                                   list(timings).index(pt[1])))
    rows = []
    for v in shares.values():
        for p, (mode, value) in order:
            row = {"sub-claim": v["text"], "preset": p, "timing": f"{mode} {value:g} s"}
            for c in cases:
                row[_SHORT_CASE[c]] = 100 * v["by_setting"][p][f"{mode} {value:g}"][c]
            rows.append(row)
    return pd.DataFrame(rows).set_index(["sub-claim", "preset", "timing"])


def claim6_frame(rows) -> pd.DataFrame:
    """Claim 6's scorecard rows: the verdict at the paper's setting, case b and case a, the
    probability (%) over a uniform start stop, the sign bounds, and the calibrated sensors.
    """
    out = []
    for r in rows:
        d = r["data"]
        out.append({"sub-claim": r["statement"], "verdict": r["verdict"],
                    "case b": "holds" if d["holds"]["b"] else "does not hold",
                    "case a": "holds" if d["holds"]["a"] else "does not hold",
                    "uniform start, b (%)": 100 * d["start_probability"]["b"],
                    "uniform start, a (%)": 100 * d["start_probability"]["a"],
                    "worst / best signs": d["sign_bounds"],
                    "calibrated, b / a": " / ".join("holds" if d["calibrated"][c]
                                                    else "does not hold" for c in ("b", "a"))})
    return pd.DataFrame(out).set_index("sub-claim")


def _first(x) -> float:
    """The latitude entry of an indicator array (7,) or record {name: value}."""
    return float(x["lat_m"] if isinstance(x, dict) else x[0])


def _largest(x) -> float:
    return float(max(x.values()) if isinstance(x, dict) else np.max(x))


def spot_frame(results) -> pd.DataFrame:
    """The nonlinear spot checks, one row per point: linear and nonlinear latitude (m), the
    largest path difference beyond three noise standard errors (% of the linear envelope),
    confirmed.
    """
    rows = []
    for r in results:
        mode, value = r["timing"]
        rows.append({"option": _OPT[r["option"]], "point": r["which"], "scheme": r["scheme"],
                     "start": r["start"], "preset": r["preset"],
                     "timing": f"{mode} {float(value):g} s", "case": CASE_LABELS[r["case"]],
                     "linear lat (m)": _first(r["linear"]),
                     "nonlinear lat (m)": _first(r["nonlinear"]),
                     "max path diff. (%)": 100 * _largest(r["rel_beyond_noise"]),
                     "confirmed": "yes" if r["confirmed"] else "no"})
    return pd.DataFrame(rows)




def start_lines(spans: dict, schemes: dict, what: str = "latitude") -> list:
    """One sentence per catalogue scheme: the spread of an indicator (m) over its starts."""
    out = []
    for o, per in spans.items():
        for name, d in per.items():
            v = d["values"]
            rank = int(np.sum(v > d["catalogued"])) + 1
            where = ("the highest" if rank == 1 else "the lowest" if rank == len(v)
                     else f"rank {rank} of {len(v)} from the top")
            out.append(f"{_OPT[o]} ({schemes[o][name].status}): {what} {d['min']:,.0f}–"
                       f"{d['max']:,.0f} m over its {len(v)} starts (lowest at start "
                       f"{d['argmin']}, highest at start {d['argmax']}); the catalogued start "
                       f"{d['catalogued']:,.0f} m ({where})")
    return out


def _where(ext) -> str:
    value, where = ext
    if len(where) > 1:
        return f"{100 * value:.1f} % (in {len(where)} settings)"
    p, t, c = where[0]
    return f"{100 * value:.1f} % ({p}, {t} s, {_SHORT_CASE[c]})"


def share_lines(shares: dict, all_families: dict | None = None) -> list:
    """One sentence per sub-claim of claim 6: the probability at the paper's setting (cases b and
    a with given signs) and the lowest and highest over every setting, never a mean over settings;
    ``shares`` over the adopted families, ``all_families`` (stored ``shares_all_families``), if
    given, the same over every family, as the sensitivity.
    """
    def clause(v):
        by = v["by_setting"]
        here, ext = by["default"]["dwell 60"], setting_extremes(by)
        return (f"at the paper's setting {100 * here['b']:.1f} % in case b, "
                f"{100 * here['a']:.1f} % in case a with the given signs; over the "
                f"{ext['settings']} settings from {_where(ext['low'])} to {_where(ext['high'])}")

    out = []
    for key, v in shares.items():
        line = f"{v['text']}: {clause(v)}"
        if all_families is not None:
            line += f". Every family equally likely (sensitivity): {clause(all_families[key])}"
        out.append(line)
    return out
