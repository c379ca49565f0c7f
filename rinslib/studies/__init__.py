"""The studies layer: analyses built on the models, one module per study. They return plain
results (dicts, arrays; SI unless stated) that :mod:`rinslib.report` turns into tables and
figures and :mod:`rinslib.cli` prints; presentation computes nothing of its own.

Modules
-------
linear       the exact linear error model in one call (Table-6 statistics of schemes)
sweeps       timing sweeps (dwell, equal cycle, rate) and the ranking of schemes along them
crosscheck   the linear model against the nonlinear simulation
budget       error budgets, why a scheme wins (cycle means of the forcing, mean tilt per
             term), the breakdown by error source
residuals    attitude residuals of schemes (Section 4)
velocity     velocity errors of schemes (Section 5)
catalogue    the catalogue's tables (orientations, readings, properties), claims 1-3
simulation   studies on Monte Carlo results: summaries, paired reductions, claim 6
design       the scheme-search studies of the design chapter
census       the reconstruction families and the evidence of the axis and period statements
grid         the output grid of the linear model (a given step used exactly, the run to its end)
starts       the linear model of one scheme at its own start or every start (statistics, budget)
cycle        one cycle of one scheme: attitude residuals and velocity errors at unit rate
runs         simulated runs: the Monte Carlo of one case, the first-stop alignment, the emulated
             experiment and its rankings
search       the constrained scheme search, by a residual or a navigation objective
envelopes    the envelope of one option (or all five) and the shares of claim 6
navigation_design
             designing for the navigation error: searches by the cycle-mean residual, the
             designed schemes against Options 1-5 and the model's agreement, start stops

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
