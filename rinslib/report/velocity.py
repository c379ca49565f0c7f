"""Tables, claim check and figure of chapter 3 (velocity errors), from
:mod:`rinslib.studies.velocity`: g/omega per unit error at unit rate and g (``dwell`` is
omega T_dwell in rad).
"""
from __future__ import annotations

import numpy as np
import pandas as pd

from ..studies.velocity import (claim5, position_velocities, scheme_velocity_metrics,
                                velocity_horizon_curves)
from .plotting import BOOK_FIG_WIDTH, scheme_label, scheme_style
from .schemes import catalogue_schemes

__all__ = ["TABLE_SOURCES", "velocity_table", "velocity_position_table", "claim5_table",
           "velocity_horizon_figure"]

TABLE_SOURCES = ("gyro_scale", "gyro_install", "accel_scale", "accel_install", "all")
"""The error sources of the book's velocity tables (:data:`rinslib.velocity.SOURCES`)."""


def velocity_table(schemes=None, sources=TABLE_SOURCES, dwell=0.0,
                   combine: str = "sum") -> pd.DataFrame:
    """Max, mean and final east/north velocity error of one cycle per (scheme, source), 4 decimals."""
    schemes = catalogue_schemes(schemes)
    rows = []
    for s, m in zip(schemes, scheme_velocity_metrics(schemes, sources, dwell, combine)):
        for src in sources:
            r = {"scheme": scheme_label(s), "source": src}
            for key in ("max", "mean", "final"):
                for a, v in zip(("E", "N"), m[src][key]):
                    r[f"{key} {a}"] = round(float(v), 4) + 0.0
            rows.append(r)
    return pd.DataFrame(rows).set_index(["scheme", "source"])


def velocity_position_table(scheme, source: str = "all", dwell=0.0,
                            combine: str = "sum") -> pd.DataFrame:
    """The cumulative velocity error after every position of one cycle (Tables 3-5 layout)."""
    s = catalogue_schemes([scheme])[0]
    c = position_velocities(s, source, dwell, combine)
    df = pd.DataFrame({"position": np.arange(1, s.positions + 1),
                       "move": [m.letter or m.token for m in s.moves],
                       "east": np.round(c[1:, 0], 4) + 0.0, "north": np.round(c[1:, 1], 4) + 0.0})
    return df.set_index("position")


def claim5_table(schemes=None, dwell=0.0) -> pd.DataFrame:
    """Claim 5 of the paper (velocity errors; the conventions chapter, "Claims tested") per
    statement and option, with the verdict; ``attrs["status"]`` the status of each option.

    "Modulates the scale-factor error completely": the scale-factor velocity error returns to
    zero after one cycle; "average cumulative": the mean |dv| over the positions (source all).
    """
    c = claim5(catalogue_schemes(schemes), dwell)
    opts, complete = c["options"], c["complete"]
    cells = {f"Option {o}": (f"final 0 to rounding (peak {c['peak'][o]:.3g})" if complete[o] else
                             f"final {c['final'][o]:.3g} (peak {c['peak'][o]:.3g})") for o in opts}
    verdict = "holds" if complete[4] and complete[5] else "does not hold"
    others = [o for o in opts if complete[o] and o not in (4, 5)]
    if others and verdict == "holds":
        verdict += f", but Options {', '.join(map(str, others))} modulate it completely too"
    rows = [{"statement": "the 32- and 64-position schemes modulate the scale-factor "
             "error completely (velocity back to 0 after a cycle)", **cells, "verdict": verdict}]
    for k, axis in enumerate(("east", "north")):
        winners = c["smallest"][k]
        v = ("holds (Option 5 alone smallest)" if winners == [5] else
             "partly (Option 5 ties for smallest)" if 5 in winners else "does not hold")
        rows.append({"statement": f"the 64-position scheme has the smallest average cumulative "
                     f"{axis} velocity error",
                     **{f"Option {o}": f"{c['mean'][o][k]:.4g}" for o in opts},
                     "verdict": f"{v}; smallest: Option {', '.join(map(str, winners))}"})
    df = pd.DataFrame(rows)
    df.attrs["status"] = {f"Option {o}": c["status"][o] for o in opts}
    return df


def velocity_horizon_figure(source: str = "all", schemes=None):
    """East and north velocity error (g/omega per unit error) after every position over the
    schemes' longest cycle, two panels and one shared legend."""
    import matplotlib.pyplot as plt

    schemes = catalogue_schemes(schemes)
    fig, axes = plt.subplots(1, 2, figsize=(BOOK_FIG_WIDTH, 4.0), sharex=True)
    for s, (x, v) in zip(schemes, velocity_horizon_curves(schemes, source)):
        for k, ax in enumerate(axes):
            ax.plot(x, v[:, k], ms=3, lw=1, **scheme_style(s), label=scheme_label(s))
    for ax, name in zip(axes, ("east", "north")):
        ax.set_title(f"{name} velocity error")
        ax.set_xlabel("swept angle / 90°")
    axes[0].set_ylabel("δv (g/ω per unit error)")
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, bbox_to_anchor=(0.5, 0.0))
    fig.tight_layout(rect=(0, 0.2, 1, 1))
    return fig
