"""The static alignment study: the filter designed from a datasheet, the alignment at the
scheme's first stop, and the errors the run's unobservable biases predict.

:func:`rinslib.alignment.align` does the work; this module chooses the filter's datasheet
(the sensor class the user names, else :data:`rinslib.alignment.DEFAULT_DATASHEET`, never the
run's own errors) and pairs the result with :func:`rinslib.alignment.predicted_error`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..alignment import DEFAULT_DATASHEET, Alignment, AlignmentTuning, align, predicted_error
from ..schemes import Scheme
from ..sensors import SensorErrors

__all__ = ["AlignmentStudy", "static_alignment"]


@dataclass(frozen=True)
class AlignmentStudy:
    """An alignment and what the run's equivalent biases predict for it.

    Parameters
    ----------
    alignment : rinslib.alignment.Alignment
        The result (its ``tuning`` names the datasheet).
    predicted : numpy.ndarray
        (3,) roll, pitch, yaw errors (rad) of the run's equivalent biases
        (:func:`rinslib.alignment.predicted_error`).
    """

    alignment: Alignment
    predicted: np.ndarray


def static_alignment(scheme: Scheme, errors: SensorErrors, datasheet=None,
                     minutes: float = 15.0, seed: int = 0, imu_rate: float = 100.0,
                     force: bool = False) -> AlignmentStudy:
    """Align an IMU with a filter designed for its class's datasheet.

    Parameters
    ----------
    scheme : rinslib.schemes.Scheme
        The scheme whose start orientation the IMU holds.
    errors : rinslib.sensors.SensorErrors
        What this IMU has (SI).
    datasheet : str or rinslib.sensors.SensorErrors, optional
        The sensor class the user names (a preset name or its values); default
        :data:`rinslib.alignment.DEFAULT_DATASHEET`.
    minutes : float
        Alignment duration (min).
    seed : int
        Seed of the noise.
    imu_rate : float
        IMU rate (Hz).
    force : bool
        Run even beyond the resource budget.

    Returns
    -------
    AlignmentStudy
    """
    tuning = AlignmentTuning.from_datasheet(DEFAULT_DATASHEET if datasheet is None
                                            else datasheet)
    res = align(scheme, errors, minutes=minutes, seed=seed, imu_rate=imu_rate, tuning=tuning,
                history=False, force=force)
    return AlignmentStudy(res, predicted_error(scheme, res.errors))
