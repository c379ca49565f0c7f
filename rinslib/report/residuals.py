"""Tables, claim check and figures of chapter 2 (attitude residuals), from rinslib.modulation.

Names of schemes are resolved here (:func:`rinslib.report.schemes.catalogue_schemes`); the
model functions of :mod:`rinslib.modulation` take Scheme objects only. Units: residuals in
rad (drift in eps/omega, i.e. with a unit turntable rate), areas in rad times rad of swept
angle, turntable rates and accelerations in deg/s and deg/s^2 at this edge only.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from ..closed_forms import ERROR_COMPONENTS, ERRORS
from ..catalogue import get_scheme
from ..modulation import (profile_effect, profile_residual_curves, residual_components,
                          residual_curves, residual_over_horizon, rotation_angle,
                          scheme_metrics)
from ..schemes import READINGS, Scheme
from ..turntable import Turntable
from ..units import DPS, DPS2
from .plotting import scheme_color, scheme_label, scheme_style
from .schemes import catalogue_schemes, schemes_by_option

__all__ = ["catalogue_horizon", "residual_table", "component_table",
           "readings_closed_form_table", "profile_effect_table", "profile_effect_percent",
           "claim4_table", "residual_grid_figure", "profile_effect_figure", "split_equation",
           "increment_equations", "drift_matrix_equations"]

PROFILE_ACCELS_DPS2 = (1, 2, 5, 10, 20, 50, 100)


def _pi3(v, digits=3):
    return " / ".join(f"{abs(x) / math.pi:.{digits}f}π" if abs(x) > 5e-13 else "0" for x in v)


def catalogue_horizon(schemes=None) -> float:
    """The common rotation horizon for duration-matched areas and curves.

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme.

    Returns
    -------
    float
        The longest cycle among ``schemes`` (rad of swept angle,
        :func:`rinslib.modulation.rotation_angle`).
    """
    return max(rotation_angle(s) for s in catalogue_schemes(schemes))


def residual_table(error: str, schemes=None, dwell=0.0, combine: str = "sum") -> pd.DataFrame:
    """Max, mean and duration-matched area of ``|phi|`` per axis and scheme.

    Parameters
    ----------
    error : {"drift", "scale", "install"}
        The unit gyro error.
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme; the area horizon is their longest cycle.
    dwell : float
        ``omega T_dwell`` (rad) after every move (the models run at unit rate).
    combine : {"sum", "rss"}
        See :func:`rinslib.modulation.combine_components`.

    Returns
    -------
    pandas.DataFrame
        Index the scheme labels (with status); positions, ``max``/``mean``/``area`` per ENU
        axis x, y, z (rad; drift in eps/omega; area in rad times rad swept) rounded to 4
        decimals, and the number of cycles in the area.
    """
    schemes = catalogue_schemes(schemes)
    h = catalogue_horizon(schemes)
    rows = []
    for s in schemes:
        m = scheme_metrics(s, (error,), rate=1.0, dwell=dwell, horizon=h, combine=combine)[error]
        row = {"scheme": scheme_label(s), "positions": s.positions}
        for key in ("max", "mean", "area"):
            for a, v in zip("xyz", m[key]):
                row[f"{key} {a}"] = round(float(v), 4)
        row["area cycles"] = round(m["repeats"], 3)
        rows.append(row)
    return pd.DataFrame(rows).set_index("scheme")


def component_table(schemes=None, dwell=0.0) -> pd.DataFrame:
    """Largest residual of every single gyro error component, per scheme.

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme.
    dwell : float
        ``omega T_dwell`` (rad) after every move.

    Returns
    -------
    pandas.DataFrame
        Rows :data:`rinslib.closed_forms.ERROR_COMPONENTS`, columns the scheme labels: max
        ``|phi|`` over the cycle and the three ENU axes (rad; drift in eps/omega), 4 decimals.
    """
    data = {}
    for s in catalogue_schemes(schemes):
        R = residual_components(s, 1.0, dwell)
        data[scheme_label(s)] = np.round(np.abs(R).max(axis=(0, 1)), 4)
    return pd.DataFrame(data, index=list(ERROR_COMPONENTS))


def readings_closed_form_table(sequences=None) -> pd.DataFrame:
    """The maximum scale-factor residual of letter strings under the three readings.

    From the closed forms (:func:`rinslib.modulation.scheme_metrics`); the check of the
    conventions chapter (book/conventions.md, "Frames, letters and readings").

    Parameters
    ----------
    sequences : iterable of str or Scheme, optional
        Letter strings (inner axis y) or schemes (their letters and their axis assignment);
        default the catalogue's options 1 and 2.

    Returns
    -------
    pandas.DataFrame
        Index the strings (with ``" (inner x)"`` for an x-assigned scheme); per reading
        (imu, base, gimbal) the maximum scale-factor residual (x, y, z) in units of pi, or
        why the string is not realisable in that reading.
    """
    if sequences is None:
        sequences = [get_scheme("option1"), get_scheme("option2")]
    rows = []
    for item in sequences:
        seq, inner = (item.sequence, item.inner_axis) if isinstance(item, Scheme) else (item, "y")
        row = {"string": seq + (" (inner x)" if inner == "x" else "")}
        for rd in ("imu", "base", "gimbal"):
            assert rd in READINGS
            try:
                sch = Scheme.from_sequence(seq, reading=rd, inner_axis=inner)
                m = scheme_metrics(sch, ("scale",))["scale"]
                row[rd] = ", ".join(f"{x / math.pi:.4g}" for x in np.round(m["max"], 12))
            except ValueError as exc:
                row[rd] = f"not realisable ({exc})"
        rows.append(row)
    return pd.DataFrame(rows).set_index("string")


def profile_effect_percent(scheme, accels_dps2=PROFILE_ACCELS_DPS2, rate_dps: float = 10.0,
                           dwell=0.0) -> np.ndarray:
    """Change of the max drift residual with the trapezoidal profile, in percent.

    Parameters
    ----------
    scheme : Scheme or str
        The rotation scheme (names resolved here).
    accels_dps2 : sequence of float
        Angular accelerations (deg/s^2).
    rate_dps : float
        Turntable rate (deg/s).
    dwell : float
        Dwell after each move (s).

    Returns
    -------
    numpy.ndarray, shape (len(accels_dps2),)
        ``100 * max |phi_trapezoid - phi_constant| / max |phi_constant|`` for a unit drift
        (:func:`rinslib.modulation.profile_effect`).
    """
    s = catalogue_schemes([scheme])[0]
    d, ref = profile_effect(s, [a * DPS2 for a in accels_dps2], rate_dps * DPS, dwell)
    return 100 * d / ref


def profile_effect_table(accels_dps2=PROFILE_ACCELS_DPS2, schemes=None,
                         rate_dps: float = 10.0) -> pd.DataFrame:
    """Effect of the trapezoidal rate profile on the residuals, per scheme and acceleration.

    Parameters
    ----------
    accels_dps2 : sequence of float
        Angular accelerations (deg/s^2).
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme.
    rate_dps : float
        Turntable rate (deg/s).

    Returns
    -------
    pandas.DataFrame
        Index the scheme labels; the relative change of the max drift residual (percent of
        the constant-rate maximum, 3 decimals) per acceleration, and the largest profile
        change of the scale-factor and installation residuals (rad) at the smallest one.
    """
    rows = []
    for s in catalogue_schemes(schemes):
        d, ref = profile_effect(s, [a * DPS2 for a in accels_dps2], rate_dps * DPS)
        row = {"scheme": scheme_label(s)}
        for a, v in zip(accels_dps2, d):
            row[f"{a:g} deg/s²"] = round(100 * v / ref, 3)
        tt = Turntable.from_degrees(rate_dps, min(accels_dps2), 0.0)
        worst = max(np.abs(profile_residual_curves(s, tt, e) - residual_curves(s, e)).max()
                    for e in ("scale", "install"))
        row["scale/install change (rad)"] = "< 1e-10" if worst < 1e-10 else f"{worst:.2e}"
        rows.append(row)
    return pd.DataFrame(rows).set_index("scheme")


def claim4_table(schemes=None, dwell=0.0) -> pd.DataFrame:
    """Claim 4 of the paper (attitude residuals) against the computation.

    Claim 4 of the conventions chapter (book/conventions.md, "Claims tested"). Roles:
    16-position = Option 2 (Section 4's Scheme 1, ref [24]) and Option 1 (ref [20], Section
    4.4); 32-position = Option 4; 64-position = Option 5.

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme; options 1, 2, 4 and 5 must be among them.
    dwell : float
        ``omega T_dwell`` (rad) after every move.

    Returns
    -------
    pandas.DataFrame
        Per error and statement: what the code finds per option (x / y / z in units of pi,
        drift in eps/omega) and the verdict; ``attrs["status"]`` the status of each option.
    """
    schemes = catalogue_schemes(schemes)
    by = schemes_by_option(schemes)
    need = {1, 2, 4, 5}
    if not need <= set(by):
        raise ValueError("claim 4 needs options 1, 2, 4 and 5 in the catalogue")
    h = catalogue_horizon(schemes)
    met = {o: scheme_metrics(s, rate=1.0, dwell=dwell, horizon=h) for o, s in by.items()}
    opts = sorted(by)
    rows = []
    tol = 1e-9
    for err in ERRORS:
        mx = {o: met[o][err]["max"] for o in opts}
        mean = {o: met[o][err]["mean"] for o in opts}
        area = {o: met[o][err]["area"] for o in opts}
        same = np.allclose(mx[4], mx[5], rtol=1e-9, atol=tol)
        rows.append({"error": err, "statement": "max |phi| (x/y/z) of the 32- and 64-position "
                     "schemes are equal",
                     **{f"Option {o}": _pi3(mx[o]) for o in opts},
                     "verdict": "holds" if same else "does not hold"})
        parts = []
        for ref in (2, 1):
            smaller = [bool(mx[o][k] < mx[ref][k] - tol) for o in (4, 5) for k in (1, 2)]
            equal = [bool(abs(mx[o][k] - mx[ref][k]) <= tol) for o in (4, 5) for k in (1, 2)]
            word = ("smaller" if all(smaller) else "equal" if all(equal) else
                    "larger" if not any(smaller) and not any(equal) else "mixed")
            parts.append(f"vs Option {ref}: {word}")
        rows.append({"error": err, "statement": "their max on y and z is smaller than the "
                     "16-position scheme's", **{f"Option {o}": _pi3(mx[o]) for o in opts},
                     "verdict": "; ".join(parts)})
        for name, val in (("mean over positions", mean), ("duration-matched area", area)):
            best = []
            for k, a in enumerate("xyz"):
                lo = min(val[o][k] for o in opts)
                winners = [o for o in opts if val[o][k] <= lo + 1e-6 * max(1.0, lo)]
                best.append(f"{a}: " + ",".join(str(o) for o in winners))
            five_best = all(("5" in b.split(": ")[1].split(",")) for b in best)
            alone = all(b.split(": ")[1] == "5" for b in best)
            verdict = ("holds (Option 5 alone smallest on every axis)" if alone else
                       "partly (Option 5 ties for smallest on every axis)" if five_best else
                       "does not hold")
            rows.append({"error": err, "statement": f"64-position has the smallest average "
                         f"cumulative residual ({name})",
                         **{f"Option {o}": _pi3(val[o], 2) for o in opts},
                         "verdict": f"{verdict}; smallest: {'; '.join(best)}"})
    df = pd.DataFrame(rows)
    status = {f"Option {o}": by[o].status for o in opts}
    df.attrs["status"] = status
    return df


# -- equations ------------------------------------------------------------------------------
EQUATION_WIDTH = 150
"""Longest line of an equation, in characters of LaTeX source (about 330 px typeset)."""


def split_equation(lhs: str, expr, width: int = EQUATION_WIDTH) -> str:
    """LaTeX of ``lhs = expr``, broken into short aligned lines when it is long.

    A long expression ``c * (t_1 + t_2 + ...)`` is written as ``c (t_1 + ...`` on a first
    line and ``+ t_k ...)`` on the next ones, with at most ``width`` LaTeX characters of
    terms per line; the expression itself is not changed (only how it is typeset).

    Parameters
    ----------
    lhs : str
        LaTeX of the left-hand side.
    expr : sympy expression
        The right-hand side.
    width : int
        Longest line (characters of LaTeX source).

    Returns
    -------
    str
        LaTeX for :class:`IPython.display.Math` (an ``aligned`` block when split).
    """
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
    if outer == 1:
        head, tail = "", ""
    else:
        head, tail = sp.latex(outer) + r"\Bigl(", r"\Bigr)"
    body = (r" \\" + "\n" + r"&\qquad {} ").join(lines)
    return rf"\begin{{aligned}}{lhs} &= {head}{body}{tail}\end{{aligned}}"


def increment_equations(kind: str, error: str) -> list[str]:
    """The closed-form attitude increment of one move, one equation per ENU component.

    Parameters
    ----------
    kind : {"outer", "inner"}
        The moving gimbal.
    error : {"drift", "scale", "install"}
        The unit gyro error (:func:`rinslib.closed_forms.unit_increment`).

    Returns
    -------
    list of str
        Three LaTeX equations for the x, y and z components (split by
        :func:`split_equation` when long).
    """
    from ..closed_forms import unit_increment

    sym = {"drift": r"\varepsilon", "scale": r"\delta K", "install": r"\delta A"}[error]
    v = unit_increment(kind, error)
    return [split_equation(rf"\Delta\phi_{{{a},{sym}}}^{{\mathrm{{{kind}}}}}", v[k])
            for k, a in enumerate("xyz")]


def drift_matrix_equations(kind: str = "outer") -> list[str]:
    """The drift matrix ``J = int C_p^b dt`` of one move, one equation per entry.

    Parameters
    ----------
    kind : {"outer", "inner"}
        The moving gimbal.

    Returns
    -------
    list of str
        Nine LaTeX equations ``J_{ij}`` (rows and columns 1-3), simplified by sympy.
    """
    import sympy as sp

    from ..closed_forms import derive

    J = derive().forms[kind]["J"]
    J = sp.Matrix(J) if isinstance(J, list) else J
    return [split_equation(rf"J^{{\mathrm{{{kind}}}}}_{{{i + 1}{j + 1}}}",
                           sp.simplify(J[i, j])) for i in range(3) for j in range(3)]


# -- figures -------------------------------------------------------------------------------
def residual_grid_figure(error: str, unit: str, title: str | None = None, schemes=None):
    """The residual curves of one unit error over a common horizon (Figures 6-14 analogs).

    Rows are the schemes, columns the x, y and z residual divided by pi, against the swept
    angle / 90 deg over the longest cycle (:func:`catalogue_horizon`;
    :func:`rinslib.modulation.residual_over_horizon`). A component that cancels exactly
    (below 1e-12 of the figure's largest residual, numerical rounding) is drawn as 0.

    Parameters
    ----------
    error : {"drift", "scale", "install"}
        The unit gyro error.
    unit : str
        Unit of the residual for the y labels (e.g. ``"ε/ω"``).
    title : str, optional
        Figure title (default none: the book's caption says it).
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme.

    Returns
    -------
    matplotlib.figure.Figure
        One figure, 7 in wide, 1.6 in per scheme; ``fig.exact_zero_axes`` lists the axes
        (x, y, z) whose curves are zero for every scheme.
    """
    import matplotlib.pyplot as plt

    from .plotting import BOOK_FIG_WIDTH, clip_noise

    schemes = catalogue_schemes(schemes)
    h = catalogue_horizon(schemes)
    curves = [residual_over_horizon(s, error, h) for s in schemes]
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
    """Change of the drift residual with the trapezoidal profile against the acceleration.

    Parameters
    ----------
    accels_dps2 : sequence of float
        Angular accelerations (deg/s^2).
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme.
    rate_dps : float
        Turntable rate (deg/s).

    Returns
    -------
    matplotlib.figure.Figure
        Log-log plot of :func:`profile_effect_percent` per scheme (7 in wide, the legend
        beside the panel).
    """
    import matplotlib.pyplot as plt

    from .plotting import BOOK_FIG_WIDTH

    fig, ax = plt.subplots(figsize=(BOOK_FIG_WIDTH, 3.3))
    for s in catalogue_schemes(schemes):
        ax.loglog(accels_dps2, profile_effect_percent(s, accels_dps2, rate_dps),
                  **scheme_style(s), label=f"{scheme_label(s, short=True)}\n({s.status})")
    ax.set_xlabel(f"angular acceleration (deg/s²), rate {rate_dps:g} deg/s")
    ax.set_ylabel("change of drift residual (%)")
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5))
    fig.tight_layout()
    return fig
