"""Tables, claim check, equations and figures of chapter 2 (attitude residuals), from
:mod:`rinslib.studies.residuals`. Residuals in rad at unit turntable rate (drift in
eps/omega), areas in rad times rad swept; turntable rates in deg/s and deg/s^2 at this edge.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..studies.residuals import (claim4, component_maxima, drift_matrix_entries, horizon_curves,
                                 increment_expressions, profile_effect_percent, profile_effects,
                                 reading_maxima, residual_metrics, swept_angles)
from ..units import DPS, DPS2
from .plotting import BOOK_FIG_WIDTH, clip_noise, scheme_color, scheme_label, scheme_style
from .schemes import catalogue_schemes

__all__ = ["PROFILE_ACCELS_DPS2", "swept_angle_lines", "residual_table", "component_table",
           "readings_closed_form_table", "profile_effect_table", "claim4_table",
           "EQUATION_WIDTH", "split_equation", "increment_equations", "drift_matrix_equations",
           "residual_grid_figure", "profile_effect_figure"]

PROFILE_ACCELS_DPS2 = (1, 2, 5, 10, 20, 50, 100)
"""Angular accelerations of the profile-effect table and figure (deg/s^2)."""


def _pi3(v, digits=3):
    return " / ".join(f"{abs(x) / math.pi:.{digits}f}π" if abs(x) > 5e-13 else "0" for x in v)


def swept_angle_lines(schemes=None) -> str:
    """One line per scheme: its label, positions and the angle its cycle sweeps (deg)."""
    schemes = catalogue_schemes(schemes)
    return "\n".join(f"{scheme_label(s)}: {s.positions} positions, {math.degrees(a):.0f} deg/cycle"
                     for s, a in zip(schemes, swept_angles(schemes)))


def residual_table(error: str, schemes=None, dwell=0.0, combine: str = "sum") -> pd.DataFrame:
    """Max, mean and duration-matched area of ``|phi|`` per ENU axis and scheme (4 decimals)
    for a unit ``error``, ``dwell`` = omega T_dwell (rad)."""
    schemes = catalogue_schemes(schemes)
    rows = []
    for s, m in zip(schemes, residual_metrics(schemes, error, dwell, combine)["metrics"]):
        row = {"scheme": scheme_label(s), "positions": s.positions}
        for key in ("max", "mean", "area"):
            for a, v in zip("xyz", m[key]):
                row[f"{key} {a}"] = round(float(v), 4)
        row["area cycles"] = round(m["repeats"], 3)
        rows.append(row)
    return pd.DataFrame(rows).set_index("scheme")


def component_table(schemes=None, dwell=0.0) -> pd.DataFrame:
    """Max ``|phi|`` (rad, 4 decimals) of every single gyro error component (rows) per scheme."""
    schemes = catalogue_schemes(schemes)
    c = component_maxima(schemes, dwell)
    return pd.DataFrame({scheme_label(s): np.round(m, 4) for s, m in zip(schemes, c["maxima"])},
                        index=c["components"])


def readings_closed_form_table(sequences=None) -> pd.DataFrame:
    """The max scale-factor residual (x, y, z; units of pi) of letter strings or schemes under
    the three readings, from the closed forms; default the catalogue's options 1 and 2."""
    rows = []
    for r in reading_maxima(sequences):
        row = {"string": r["string"] + (" (inner x)" if r["inner"] == "x" else "")}
        for rd in ("imu", "base", "gimbal"):
            row[rd] = (", ".join(f"{x / math.pi:.4g}" for x in np.round(r["max"][rd], 12))
                       if rd in r["max"] else f"not realisable ({r['unrealisable'][rd]})")
        rows.append(row)
    return pd.DataFrame(rows).set_index("string")


def profile_effect_table(accels_dps2=PROFILE_ACCELS_DPS2, schemes=None,
                         rate_dps: float = 10.0) -> pd.DataFrame:
    """Change of the max drift residual with the trapezoidal profile (% of the constant-rate
    maximum) per acceleration, and the largest scale/installation change (rad), per scheme."""
    schemes = catalogue_schemes(schemes)
    rows = []
    for s, e in zip(schemes, profile_effects(schemes, [a * DPS2 for a in accels_dps2],
                                             rate_dps * DPS)):
        row = {"scheme": scheme_label(s)}
        for a, v in zip(accels_dps2, e["percent"]):
            row[f"{a:g} deg/s²"] = round(v, 3)
        w = e["scale_install"]
        row["scale/install change (rad)"] = "< 1e-10" if w < 1e-10 else f"{w:.2e}"
        rows.append(row)
    return pd.DataFrame(rows).set_index("scheme")


_SMALLEST = {"mean": "mean over positions", "area": "duration-matched area"}
_OPTION5 = {"alone": "holds (Option 5 alone smallest on every axis)",
            "ties": "partly (Option 5 ties for smallest on every axis)", "not": "does not hold"}


def claim4_table(schemes=None, dwell=0.0) -> pd.DataFrame:
    """Claim 4 of the paper (attitude residuals; the conventions chapter, "Claims tested")
    against the computation: per error and statement, options 1, 2, 4, 5 (x / y / z in units of
    pi) and the verdict; ``attrs["status"]`` the status of each option."""
    c = claim4(catalogue_schemes(schemes), dwell)
    opts = c["options"]
    rows = []
    for err in ("drift", "scale", "install"):
        r = c[err]
        mx = {f"Option {o}": _pi3(r["max"][o]) for o in opts}
        rows.append({"error": err, "statement": "max |phi| (x/y/z) of the 32- and 64-position "
                     "schemes are equal", **mx,
                     "verdict": "holds" if r["equal_32_64"] else "does not hold"})
        rows.append({"error": err, "statement": "their max on y and z is smaller than the "
                     "16-position scheme's", **mx,
                     "verdict": "; ".join(f"vs Option {ref}: {w}" for ref, w in r["vs"].items())})
        for key, name in _SMALLEST.items():
            best = "; ".join(f"{a}: " + ",".join(map(str, w))
                             for a, w in zip("xyz", r["smallest"][key]))
            rows.append({"error": err, "statement": f"64-position has the smallest average "
                         f"cumulative residual ({name})",
                         **{f"Option {o}": _pi3(r[key][o], 2) for o in opts},
                         "verdict": f"{_OPTION5[r['option5'][key]]}; smallest: {best}"})
    df = pd.DataFrame(rows)
    df.attrs["status"] = {f"Option {o}": c["status"][o] for o in opts}
    return df


EQUATION_WIDTH = 150
"""Longest line of an equation, in characters of LaTeX source (about 330 px typeset)."""


def split_equation(lhs: str, expr, width: int = EQUATION_WIDTH) -> str:
    """LaTeX of ``lhs = expr``; a long ``c * (t_1 + t_2 + ...)`` broken into aligned lines of at
    most ``width`` characters of terms (the expression itself unchanged)."""
    import sympy as sp

    expr = sp.sympify(expr)
    full = sp.latex(expr)
    if len(full) <= width:
        return f"{lhs} = {full}"
    outer, inner = sp.Integer(1), expr
    if expr.is_Mul:
        adds = [a for a in expr.args if a.is_Add]
        if adds:
            inner = max(adds, key=lambda a: len(a.args))
            outer = sp.Mul(*[a for a in expr.args if a is not inner])
    terms = inner.as_ordered_terms() if inner.is_Add else [inner]
    pieces = []
    for k, t in enumerate(terms):
        neg = t.could_extract_minus_sign()
        body = sp.latex(-t if neg else t)
        pieces.append(("- " if neg else ("" if k == 0 else "+ ")) + body)
    lines, cur = [], ""
    for p in pieces:
        if cur and len(cur) + len(p) > width:
            lines.append(cur)
            cur = ""
        cur = (cur + " " + p).strip()
    lines.append(cur)
    head, tail = ("", "") if outer == 1 else (sp.latex(outer) + r"\Bigl(", r"\Bigr)")
    body = (r" \\" + "\n" + r"&\qquad {} ").join(lines)
    return rf"\begin{{aligned}}{lhs} &= {head}{body}{tail}\end{{aligned}}"


def increment_equations(kind: str, error: str) -> list[str]:
    """The closed-form attitude increment of one move (``kind`` outer or inner gimbal, unit
    ``error``), one LaTeX equation per ENU component."""
    sym = {"drift": r"\varepsilon", "scale": r"\delta K", "install": r"\delta A"}[error]
    return [split_equation(rf"\Delta\phi_{{{a},{sym}}}^{{\mathrm{{{kind}}}}}", v)
            for a, v in zip("xyz", increment_expressions(kind, error))]


def drift_matrix_equations(kind: str = "outer") -> list[str]:
    """The drift matrix ``J = int C_p^b dt`` of one move, one LaTeX equation per entry."""
    return [split_equation(rf"J^{{\mathrm{{{kind}}}}}_{{{k // 3 + 1}{k % 3 + 1}}}", v)
            for k, v in enumerate(drift_matrix_entries(kind))]


def residual_grid_figure(error: str, unit: str, title: str | None = None, schemes=None):
    """The residual curves (/ pi) of one unit error over the schemes' longest cycle (Figures
    6-14 analogs), one row per scheme and a column per axis; ``fig.exact_zero_axes`` lists the
    axes whose curves cancel exactly (below 1e-12 of the largest) for every scheme."""
    import matplotlib.pyplot as plt

    schemes = catalogue_schemes(schemes)
    curves = horizon_curves(schemes, error)
    scale = max(1.0, max(float(np.abs(phi).max()) for _, phi in curves))
    fig, axes = plt.subplots(len(schemes), 3, figsize=(BOOK_FIG_WIDTH, 1.6 * len(schemes) + 0.9),
                             sharex=True, sharey="col", squeeze=False, layout="constrained")
    zero = [True, True, True]
    for r, (s, (x, phi)) in enumerate(zip(schemes, curves)):
        phi = clip_noise(phi, scale)
        for c in range(3):
            ax = axes[r, c]
            zero[c] = zero[c] and not np.any(phi[:, c])
            ax.plot(x, phi[:, c] / math.pi, color=scheme_color(s), lw=1.2)
            if r == 0:
                ax.set_title(f"{'xyz'[c]} axis")
        axes[r, 0].set_ylabel(f"{scheme_label(s, short=True)}\n{s.status}\n"
                              f"{s.positions} pos.")
    for c in range(3):
        if zero[c]:
            axes[0, c].set_ylim(-1, 1)
            axes[0, c].set_yticks([0])
            for r in range(len(schemes)):
                axes[r, c].text(0.5, 0.5, "0 (cancels exactly)", transform=axes[r, c].transAxes,
                                ha="center", va="bottom", color="0.35")
    for ax in axes[-1]:
        ax.set_xlabel("swept angle / 90°")
    fig.supylabel(f"attitude residual / π ({unit})", fontsize=10)
    if title:
        fig.suptitle(title, fontsize=11)
    fig.exact_zero_axes = tuple(a for a, z in zip("xyz", zero) if z)
    return fig


def profile_effect_figure(accels_dps2=PROFILE_ACCELS_DPS2, schemes=None,
                          rate_dps: float = 10.0):
    """Log-log change of the drift residual with the trapezoidal profile (%) against the
    acceleration (deg/s^2), per scheme."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(BOOK_FIG_WIDTH, 3.3))
    for s in catalogue_schemes(schemes):
        ax.loglog(accels_dps2, profile_effect_percent(s, [a * DPS2 for a in accels_dps2],
                                                      rate_dps * DPS),
                  **scheme_style(s), label=f"{scheme_label(s, short=True)}\n({s.status})")
    ax.set_xlabel(f"angular acceleration (deg/s²), rate {rate_dps:g} deg/s")
    ax.set_ylabel("change of drift residual (%)")
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5))
    fig.tight_layout()
    return fig
