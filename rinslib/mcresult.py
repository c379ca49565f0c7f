"""The results of the Monte Carlo runner: per-run indicators (:func:`compute_metrics`) and
:class:`MonteCarloResult` (re-exported by :mod:`rinslib.montecarlo`, the public entry).

Metrics (:data:`METRICS`): ``max`` = max |x| over the decimated series (default; the
paper's lost "selection principle" is not known), ``rms`` = root mean square over the
series, ``final`` = the value at the end; in the display units of
:func:`rinslib.units.indicator_factors` (m, m/s, arcsec).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .sensors import SensorErrors
from .units import INDICATOR_NAMES, indicator_factors

__all__ = ["METRICS", "compute_metrics", "MonteCarloResult"]

METRICS = ("max", "rms", "final")
"""The per-run indicators: max |x| over the run, root mean square over the run, final value."""


def compute_metrics(outputs: np.ndarray, metric: str = "max") -> np.ndarray:
    """Per-run indicators in the display units.

    Parameters
    ----------
    outputs : numpy.ndarray
        (runs, n_out, 7) navigation errors, SI.
    metric : str
        ``"max"`` (max |x| over the run), ``"rms"`` or ``"final"`` (:data:`METRICS`).

    Returns
    -------
    numpy.ndarray
        (runs, 7) in m, m, m/s, m/s, arcsec, arcsec, arcsec
        (:func:`rinslib.units.indicator_factors`).
    """
    if metric not in METRICS:
        raise ValueError(f"unknown metric {metric!r}; known: {', '.join(METRICS)}")
    x = outputs * indicator_factors()
    if metric == "max":
        return np.abs(x).max(axis=1)
    if metric == "rms":
        return np.sqrt((x * x).mean(axis=1))
    return x[:, -1, :]


@dataclass
class MonteCarloResult:
    """Outputs of a Monte Carlo run of one scheme.

    Parameters
    ----------
    config : rinslib.montecarlo.SimConfig
    errors : rinslib.sensors.SensorErrors
        The errors (case a) or their means (case b).
    case : str
        ``"a"`` or ``"b"``.
    seed : int
    outputs : numpy.ndarray
        (runs, n_out, 7) SI errors (columns :data:`rinslib.strapdown.OUTPUT_COLUMNS`).
    times : numpy.ndarray
        (n_out,) output times (s).
    metric : str
        The metric of :meth:`summary` by default.
    wall_s : float
        Wall time of the runs (s).

    Attributes
    ----------
    runs, samples : int
        Runs and IMU samples in total.
    samples_per_s : float
        Throughput (IMU samples per second of wall time).
    """

    config: object  # a rinslib.montecarlo.SimConfig (not imported: montecarlo imports this)
    errors: SensorErrors
    case: str
    seed: int
    outputs: np.ndarray
    times: np.ndarray
    metric: str = "max"
    wall_s: float = 0.0

    @property
    def runs(self) -> int:
        """Number of runs.

        Returns
        -------
        int
        """
        return self.outputs.shape[0]

    @property
    def samples(self) -> int:
        """IMU samples of all runs.

        Returns
        -------
        int
        """
        return self.runs * self.config.n_samples

    @property
    def samples_per_s(self) -> float:
        """Throughput.

        Returns
        -------
        float
            IMU samples per second of wall time (NaN without a timing).
        """
        return self.samples / self.wall_s if self.wall_s > 0 else float("nan")

    def indicators(self, metric: str | None = None) -> np.ndarray:
        """Per-run indicators (:func:`compute_metrics`).

        Parameters
        ----------
        metric : str, optional
            Default the result's own metric.

        Returns
        -------
        numpy.ndarray
            (runs, 7) in m, m/s, arcsec.
        """
        return compute_metrics(self.outputs, metric or self.metric)

    def summary(self, metric: str | None = None) -> dict:
        """Mean and standard deviation of each indicator over the runs.

        Parameters
        ----------
        metric : str, optional
            Default the result's own metric.

        Returns
        -------
        dict
            ``{indicator name: {"mean": .., "std": ..}}`` in m, m/s, arcsec (std with ddof=1
            when there is more than one run).
        """
        ind = self.indicators(metric)
        ddof = 1 if ind.shape[0] > 1 else 0
        return {name: {"mean": float(ind[:, i].mean()), "std": float(ind[:, i].std(ddof=ddof))}
                for i, name in enumerate(INDICATOR_NAMES)}
