"""The studies layer: analyses built on the models, one module per study. They return plain
results (dicts, arrays; SI unless stated) that :mod:`rinslib.report` turns into tables and
figures and :mod:`rinslib.cli` prints; presentation computes nothing of its own.

The models themselves are :mod:`rinslib.errormodel` (the exact linear error model) and
:mod:`rinslib.montecarlo` (the nonlinear Monte Carlo simulation). The nonlinear simulation is
imported inside the studies that run it, so that the linear studies do not load the numba
kernel. The curated names below are the studies' public entry points; the others are reached
through their module (``rinslib.studies.<module>``).
"""
from .budget import ERROR_GROUPS
from .budget import budgets
from .budget import cycle_residuals
from .budget import error_source_breakdown
from .crosscheck import cross_validate
from .crosscheck import cross_validations
from .crosscheck import indicator_estimates
from .linear import analyse
from .linear import linear_table6
from .sweeps import equal_cycle_turntable
from .sweeps import ranking
from .sweeps import sensitivity
from .sweeps import sweep
from .sweeps import sweep_verdicts
from .sweeps import timing_sweeps

__all__ = [
    "ERROR_GROUPS",
    "analyse",
    "budgets",
    "cross_validate",
    "cross_validations",
    "cycle_residuals",
    "equal_cycle_turntable",
    "error_source_breakdown",
    "indicator_estimates",
    "linear_table6",
    "ranking",
    "sensitivity",
    "sweep",
    "sweep_verdicts",
    "timing_sweeps",
]
