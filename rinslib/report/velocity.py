"""Tables, claim check and figure of chapter 3 (velocity errors), from rinslib.velocity.

Names of schemes are resolved here (:func:`rinslib.report.schemes.catalogue_schemes`); the
model functions of :mod:`rinslib.velocity` take Scheme objects only. Units: velocity errors
in g/omega per unit error (unit rate and g; ``dwell`` is ``omega T_dwell`` in rad).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..velocity import (source_vector, velocity_components, velocity_curves, velocity_metrics,
                        velocity_over_horizon)
from .plotting import scheme_label, scheme_style
from .residuals import catalogue_horizon
from .schemes import catalogue_schemes, schemes_by_option

__all__ = ["TABLE_SOURCES", "velocity_table", "velocity_position_table", "claim5_table",
           "velocity_horizon_figure"]

TABLE_SOURCES = ("gyro_scale", "gyro_install", "accel_scale", "accel_install", "all")
"""The error sources of the book's velocity tables (:data:`rinslib.velocity.SOURCES`)."""


def velocity_table(schemes=None, sources=TABLE_SOURCES, dwell=0.0,
                   combine: str = "sum") -> pd.DataFrame:
    """Max, mean and final east/north velocity error of one cycle per scheme and source.

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme.
    sources : tuple of str
        Sources among :data:`rinslib.velocity.SOURCES`.
    dwell : float
        ``omega T_dwell`` (rad) after every move.
    combine : {"sum", "rss"}
        See :func:`rinslib.velocity.velocity_curves`.

    Returns
    -------
    pandas.DataFrame
        Index (scheme label, source); ``max``/``mean``/``final`` east (E) and north (N)
        velocity errors in g/omega per unit error, 4 decimals.
    """
    rows = []
    for s in catalogue_schemes(schemes):
        m = velocity_metrics(s, sources, rate=1.0, dwell=dwell, g=1.0, combine=combine)
        for src in sources:
            r = {"scheme": scheme_label(s), "source": src}
            for key in ("max", "mean", "final"):
                for a, v in zip(("E", "N"), m[src][key]):
                    r[f"{key} {a}"] = round(float(v), 4) + 0.0
            rows.append(r)
    return pd.DataFrame(rows).set_index(["scheme", "source"])


def velocity_position_table(scheme, source: str = "all", dwell=0.0,
                            combine: str = "sum") -> pd.DataFrame:
    """The cumulative velocity error after every position of one cycle (Tables 3-5 layout).

    Parameters
    ----------
    scheme : Scheme or str
        The rotation scheme (names resolved here).
    source : str
        One of :data:`rinslib.velocity.SOURCES`.
    dwell : float
        ``omega T_dwell`` (rad) after every move.
    combine : {"sum", "rss"}
        See :func:`rinslib.velocity.velocity_curves`.

    Returns
    -------
    pandas.DataFrame
        Index position 1..N; the move leading to it, east and north velocity error
        (g/omega per unit error, 4 decimals).
    """
    s = catalogue_schemes([scheme])[0]
    c = velocity_curves(s, source, rate=1.0, dwell=dwell, g=1.0, combine=combine)
    moves = [m.letter or m.token for m in s.moves]
    df = pd.DataFrame({"position": np.arange(1, s.positions + 1), "move": moves,
                       "east": np.round(c[1:, 0], 4) + 0.0, "north": np.round(c[1:, 1], 4) + 0.0})
    return df.set_index("position")


def claim5_table(schemes=None, dwell=0.0) -> pd.DataFrame:
    """Claim 5 of the paper (velocity errors) against the computation.

    Claim 5 of the conventions chapter (book/conventions.md, "Claims tested"). "Modulates
    the scale-factor error completely" is read as: the scale-factor velocity error (gyro and
    accelerometer, each component separately) returns to zero after one cycle, so it does
    not grow cycle after cycle. "Average cumulative" = mean |dv| over the positions (source
    ``all``).

    Parameters
    ----------
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme; options 4 and 5 must be among them.
    dwell : float
        ``omega T_dwell`` (rad) after every move.

    Returns
    -------
    pandas.DataFrame
        Per statement: what the code finds per option (g/omega per unit error) and the
        verdict; ``attrs["status"]`` the status of each option.
    """
    schemes = catalogue_schemes(schemes)
    by = schemes_by_option(schemes)
    if not {4, 5} <= set(by):
        raise ValueError("claim 5 needs options 4 and 5 in the catalogue")
    opts = sorted(by)
    rows = []
    complete = {}
    cells = {}
    for o in opts:
        V, _ = velocity_components(by[o], 1.0, dwell, 1.0)
        e = source_vector("scale")
        final = np.abs(V[-1][:, e != 0]).max()
        peak = np.abs(V[:, :, e != 0]).max()
        complete[o] = bool(final <= 1e-9 * max(1.0, peak))
        cells[f"Option {o}"] = (f"final 0 to rounding (peak {peak:.3g})" if complete[o] else
                                f"final {final:.3g} (peak {peak:.3g})")
    yes = [o for o in opts if complete[o]]
    verdict = ("holds" if complete[4] and complete[5] else "does not hold")
    others = [o for o in yes if o not in (4, 5)]
    if others and verdict == "holds":
        verdict += f", but Options {', '.join(map(str, others))} modulate it completely too"
    rows.append({"statement": "the 32- and 64-position schemes modulate the scale-factor "
                 "error completely (velocity back to 0 after a cycle)", **cells,
                 "verdict": verdict})
    m = {o: velocity_metrics(by[o], ("all",), 1.0, dwell, 1.0)["all"] for o in opts}
    for k, axis in enumerate(("east", "north")):
        vals = {o: m[o]["mean"][k] for o in opts}
        lo = min(vals.values())
        winners = [o for o in opts if vals[o] <= lo + 1e-9 * max(1.0, lo)]
        v = ("holds (Option 5 alone smallest)" if winners == [5] else
             "partly (Option 5 ties for smallest)" if 5 in winners else "does not hold")
        rows.append({"statement": f"the 64-position scheme has the smallest average cumulative "
                     f"{axis} velocity error",
                     **{f"Option {o}": f"{vals[o]:.4g}" for o in opts},
                     "verdict": f"{v}; smallest: Option {', '.join(map(str, winners))}"})
    df = pd.DataFrame(rows)
    df.attrs["status"] = {f"Option {o}": by[o].status for o in opts}
    return df


def velocity_horizon_figure(source: str = "all", schemes=None):
    """East and north velocity error after every position over a common rotation horizon.

    Parameters
    ----------
    source : str
        One of :data:`rinslib.velocity.SOURCES`.
    schemes : iterable of Scheme or str, optional
        Default every catalogue scheme; the horizon is their longest cycle
        (:func:`rinslib.report.residuals.catalogue_horizon`).

    Returns
    -------
    matplotlib.figure.Figure
        One figure, 7 in wide: two panels (east, north), g/omega per unit error against
        swept angle / 90 deg, one shared legend below them.
    """
    import matplotlib.pyplot as plt

    from .plotting import BOOK_FIG_WIDTH

    schemes = catalogue_schemes(schemes)
    h = catalogue_horizon(schemes)
    fig, axes = plt.subplots(1, 2, figsize=(BOOK_FIG_WIDTH, 4.0), sharex=True)
    for s in schemes:
        x, v = velocity_over_horizon(s, source, h)
        for k, ax in enumerate(axes):
            ax.plot(x, v[:, k], ms=3, lw=1, **scheme_style(s), label=scheme_label(s))
    for ax, name in zip(axes, ("east", "north")):
        ax.set_title(f"{name} velocity error")
        ax.set_xlabel("swept angle / 90°")
    axes[0].set_ylabel("δv (g/ω per unit error)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2,
               bbox_to_anchor=(0.5, 0.0))
    fig.tight_layout(rect=(0, 0.2, 1, 1))
    return fig
