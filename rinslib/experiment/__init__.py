"""The emulated laboratory experiment (the paper's Section 7, Table 7, Figures 15/17).

The paper's last evidence is a laboratory test: a FOG IMU with quartz accelerometers on a
dual-axis turntable, a 15-minute initial alignment before the rotation starts, then 24 h of
navigation per scheme, one run per scheme. The measured data are not public; this package
emulates the experiment with everything a laboratory run has that the simulation of
Section 6 leaves out: a turn-on bias drawn per run, a bias instability, the alignment (whose
error is the navigation's initial attitude error) and the turntable's imperfections (through
the sensor-error preset ``lab`` and :class:`rinslib.turntable.Turntable`).

Modules
-------
model      the error model of one run in the linear model (:class:`RunModel`: fixed and
           turn-on errors, noise, Gauss-Markov bias instability, the alignment as a linear
           map) and its exact statistics
sampling   exact sample paths of runs of the linear model and the one-run-per-scheme
           rankings (:func:`rankings`): how often each option comes out lowest
runner     the nonlinear runs (:func:`run_experiment`: alignment, then navigation through
           the Monte Carlo machinery) and their linear counterpart
"""
from __future__ import annotations

from .model import (GaussMarkov, RunModel, attitude_to_phi, check_alignment,
                    gauss_markov, initial_response, run_alignment_map, run_model,
                    run_statistics)
from .runner import (ATTITUDE_NAMES, ExperimentResult, campaign_seed, estimate_experiment,
                     linear_counterpart, run_campaign, run_experiment)
from .sampling import (BLOCK_EXPERIMENTS, CLAIM_INDICATORS, STEPS_PER_S, VARIANTS, Rankings,
                       Sampler, candidate_rankings, estimate_rankings, rank_maxima, rankings)

__all__ = ["GaussMarkov", "RunModel", "attitude_to_phi", "check_alignment",
           "gauss_markov", "initial_response", "run_alignment_map", "run_model", "run_statistics", "BLOCK_EXPERIMENTS", "CLAIM_INDICATORS",
           "STEPS_PER_S", "VARIANTS", "Rankings", "Sampler", "estimate_rankings",
           "rank_maxima", "rankings", "ATTITUDE_NAMES", "ExperimentResult",
           "estimate_experiment", "linear_counterpart", "run_experiment", "run_campaign",
           "campaign_seed", "candidate_rankings"]
