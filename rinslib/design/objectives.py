"""Metrics of candidate sequences, objective values and the ranking of the search.

Per error type and IMU axis, the cumulative attitude residual of the rotation phases (sign
dropped, Earth rate ignored; unit errors on all three gyros): ``drift``
``sum int C_p^b dtheta (1,1,1)`` (rad per rad/s of rate), ``scale``
``sum int C_p^b diag(omega) dt`` (rad per unit scale factor), ``install``
``sum int C_p^b A omega dt`` with all six misalignments 1 (``A = ones - I``, rad per rad),
``dwell`` ``sum C_stop (1,1,1)`` over the stops (unit: eps * T_dwell). ``max`` is over the
whole curve (each move sampled at the stop exactly and at 7 interior points in single
precision: a quarter-turn sinusoid is resolved to < 0.5 %), ``mean`` the average of
|residual| over the stops (positions), as in the paper's position-indexed figures.
These are the search's own metrics, not :func:`rinslib.modulation.scheme_metrics` (the
closed-form summaries of one scheme at a turntable rate), although the means agree (tested).
"""
from __future__ import annotations

import numpy as np

from .. import ties
from ..schemes import Scheme
from ..velocity import velocity_metrics
from .movetable import (AXES3, ERROR_TYPES, MoveTable, codes_to_sequences, move_table,
                        sequences_to_codes, walk)

__all__ = ["metrics_array", "metrics_dict", "candidate_metrics", "OBJECTIVES",
           "VELOCITY_OBJECTIVES", "velocity_array", "objective_value", "rank_order"]


def metrics_array(codes: np.ndarray, table: MoveTable, chunk: int = 20000) -> dict:
    """Vectorised residual metrics of many sequences.

    Parameters
    ----------
    codes : numpy.ndarray
        Letter codes (n, N) of ``table``.
    table : MoveTable
        The move table.
    chunk : int
        Sequences per vectorised batch (memory only).

    Returns
    -------
    dict
        ``{"max": (n, 4, 3), "mean": (n, 4, 3)}``: error types of :data:`ERROR_TYPES` x
        axes x, y, z; units in the module docstring.
    """
    codes = np.asarray(codes, dtype=np.int64)
    n, N = codes.shape
    mx = np.zeros((n, 4, 3))
    mn = np.zeros((n, 4, 3))
    for s in range(0, n, chunk):
        c = codes[s:s + chunk]
        A, Bb, _, _ = walk(table, c)
        end = table.resid[A, Bb, c, -1]                # (k, N, 4, 3)
        cum_end = np.cumsum(end, axis=1)
        before = np.concatenate([np.zeros_like(cum_end[:, :1]), cum_end[:, :-1]], axis=1)
        mx[s:s + chunk, 3] = np.abs(cum_end[:, :, 3]).max(axis=1)
        inner = table.resid[:, :, :, :-1, :3].astype(np.float32)[A, Bb, c]  # (k, N, S-1, 3, 3)
        curve = np.abs(before[:, :, None, :3].astype(np.float32) + inner).max(axis=(1, 2))
        mx[s:s + chunk, :3] = np.maximum(curve, np.abs(cum_end[:, :, :3]).max(axis=1))
        mn[s:s + chunk] = np.abs(cum_end).mean(axis=1)
    return {"max": mx, "mean": mn}


def metrics_dict(mx: np.ndarray, mn: np.ndarray) -> dict:
    """The metrics of one sequence as a flat dictionary.

    Parameters
    ----------
    mx, mn : numpy.ndarray
        ``max`` and ``mean`` rows (4, 3) of :func:`metrics_array`.

    Returns
    -------
    dict
        ``max_<type>_<axis>`` and ``mean_<type>_<axis>``, rounded to 1e-6 (units in the
        module docstring).
    """
    out = {}
    for t, et in enumerate(ERROR_TYPES):
        for i, ax in enumerate(AXES3):
            out[f"max_{et}_{ax}"] = round(float(mx[t, i]), 6)
            out[f"mean_{et}_{ax}"] = round(float(mn[t, i]), 6)
    return out


def candidate_metrics(scheme: Scheme, table: MoveTable | None = None) -> dict:
    """The search's residual metrics of one scheme.

    Parameters
    ----------
    scheme : Scheme
        A scheme whose moves are multiples of 90 deg (resolve catalogue names with
        :func:`rinslib.catalogue.resolve_scheme` first).
    table : MoveTable, optional
        Default: the table of the scheme's letters (E-H, A-D or both) in its reading.

    Returns
    -------
    dict
        ``max_<type>_<axis>`` and ``mean_<type>_<axis>`` (:func:`metrics_dict`).
    """
    if not isinstance(scheme, Scheme):
        raise TypeError(f"candidate_metrics takes a Scheme, got {type(scheme).__name__}; "
                        "resolve names with rinslib.catalogue.resolve_scheme")
    if scheme.letters is None:
        raise ValueError(f"scheme {scheme.name!r} has moves without a letter (not a multiple "
                         "of 90)")
    letters = set(scheme.letters.replace(" ", ""))
    if table is None:
        moves = ("both" if letters - set("EFGH") and letters - set("ABCD")
                 else ("90" if letters <= set("EFGH") else "180"))
        table = move_table(moves, scheme.reading)
    codes = sequences_to_codes([scheme.letters], table.letters)
    m = metrics_array(codes, table)
    return metrics_dict(m["max"][0], m["mean"][0])


OBJECTIVES = {
    "mean": "sum over drift, scale, install and axes of the mean |residual|",
    "max": "sum over drift, scale, install and axes of the max |residual|",
    "mean_drift": "sum over axes of the mean |drift residual|",
    "max_drift": "sum over axes of the max |drift residual|",
    "mean_scale": "sum over axes of the mean |scale-factor residual|",
    "mean_install": "sum over axes of the mean |installation residual|",
    "paper": "lexicographic: the max over (drift, scale, install) first, then the mean (the "
             "paper's Section 4 argument: equal maxima, smallest average)",
    "dwell": "sum over axes of the mean |dwell residual| (stop-orientation balance)",
    "mean_velocity": "sum over east and north of the mean |velocity error| of Section 5 "
                     "(rinslib.velocity, all sources, unit errors, g = 1, rate 1)",
    "max_velocity": "sum over east and north of the max |velocity error| of Section 5",
}
"""The objectives of the search (lower is better) and what each sums."""
VELOCITY_OBJECTIVES = ("mean_velocity", "max_velocity")
"""The objectives that need :func:`velocity_array`."""


def velocity_array(codes: np.ndarray, table: MoveTable, reading: str) -> dict:
    """Section-5 velocity metrics ``{"vmax", "vmean"}`` (n, 2) east/north of each sequence
    (:func:`rinslib.velocity.velocity_metrics`, source ``all``, unit errors, g = 1, unit rate;
    m/s per unit error); a loop of about 5 ms per sequence.
    """
    vmax, vmean = np.zeros((len(codes), 2)), np.zeros((len(codes), 2))
    for k, seq in enumerate(codes_to_sequences(codes, table.letters)):
        m = velocity_metrics(Scheme.from_sequence(seq, reading=reading))["all"]
        vmax[k], vmean[k] = np.abs(m["max"]), np.abs(m["mean"])
    return {"vmax": vmax, "vmean": vmean}


def objective_value(metrics: dict, objective: str = "paper") -> np.ndarray:
    """Objective values of many sequences (lower is better).

    Parameters
    ----------
    metrics : dict
        :func:`metrics_array` output, with :func:`velocity_array` keys for the velocity
        objectives.
    objective : str
        A key of :data:`OBJECTIVES`.

    Returns
    -------
    numpy.ndarray
        (n,), or (n, 2) for the lexicographic ``paper`` objective; units of the summed
        metrics.
    """
    if objective not in OBJECTIVES:
        raise ValueError(f"unknown objective {objective!r}; known: {', '.join(OBJECTIVES)}")
    mx, mn = metrics["max"], metrics["mean"]
    if objective == "mean":
        return mn[:, :3].sum(axis=(1, 2))
    if objective == "max":
        return mx[:, :3].sum(axis=(1, 2))
    if objective == "paper":
        return np.stack([np.round(mx[:, :3].sum(axis=(1, 2)), 9), mn[:, :3].sum(axis=(1, 2))],
                        axis=1)
    if objective == "dwell":
        return mn[:, 3].sum(axis=1)
    if objective in VELOCITY_OBJECTIVES:
        key = "vmean" if objective == "mean_velocity" else "vmax"
        if key not in metrics:
            raise ValueError(f"objective {objective!r} needs the velocity metrics "
                             "(design.velocity_array)")
        return metrics[key].sum(axis=1)
    kind, et = objective.split("_")
    t = ERROR_TYPES.index(et)
    return (mx if kind == "max" else mn)[:, t].sum(axis=1)


def rank_order(values: np.ndarray, codes: np.ndarray | None = None) -> np.ndarray:
    """The ranking of the search: a total order independent of the input order.

    Parameters
    ----------
    values : numpy.ndarray
        Objective values (n,) or (n, k) (:func:`objective_value`), column 0 first; values
        within 1e-9 (absolute, in their unit) or :data:`rinslib.ties.TIE_RTOL` (relative) of
        each other are a tie (:func:`rinslib.ties.classes`), so that rounding cannot reorder
        them.
    codes : numpy.ndarray, optional
        Letter codes (n, N): ties broken lexicographically on them.

    Returns
    -------
    numpy.ndarray
        Indices (n,), best first.
    """
    v = np.asarray(values)
    v = v[:, None] if v.ndim == 1 else v
    keys = []
    if codes is not None:
        c = np.asarray(codes)
        keys += [c[:, k] for k in reversed(range(c.shape[1]))]
    keys += [ties.classes(v[:, k], atol=1e-9) for k in reversed(range(v.shape[1]))]
    return np.lexsort(tuple(keys))
