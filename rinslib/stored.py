"""The repository's stored results: one entry per study of :mod:`rinslib.store`.

Each entry gives :func:`rinslib.store.register` its arguments: ``name``, ``producer``
(``"module:function"`` or ``"path/in/the/repository.py:function"``), ``params`` (JSON) and,
when not the defaults, ``outputs`` (default ``data/results/<name>.json``), ``command`` (how
the result was produced by hand, for the record), ``sources`` (the modules whose code makes
the digest; default the producer's module), ``inputs`` (the files it reads besides the
catalogue: stored results, which it then runs after, or data such as
``data/paper_facts.json``) and ``note`` (what is assumed). Add a study with one entry here
(CONTRIBUTING.md, "Stored results"); ``make results`` computes it and
``tests/test_freshness.py`` checks it.
"""
from __future__ import annotations

from .catalogue import OPTIONS

__all__ = ["STUDIES"]

_ASSUMED = ("default sensor errors (rinslib.sensors preset 'default': assumed values, except "
            "the paper's 50 ug accelerometer bias), turntable 10 deg/s, 10 deg/s^2, 60 s dwell, "
            "100 Hz, site 34.8 N 113.6 E (all assumed)")
_CHAPTERS = ("01_rotation_schemes", "02_attitude_residuals", "03_velocity_errors",
             "04_navigation_simulation", "05_error_budget", "06_scheme_design",
             "07_emulated_experiment", "08_robust_verdicts", "09_designing_for_navigation_error",
             "10_claims_scorecard")
"""The chapters whose box of findings the study ``findings`` writes (book/_generated/chapters/;
rinslib.report.scorecard.CHAPTER_FINDINGS says what each holds)."""
_CLI = (("simulate", "simulate", None,
         ["--hours", "24", "--runs", "50", "--seed", "0", "--quiet"]),
        ("covariance", "covariance", None, ["--hours", "24"]),
        ("velocity", "residuals", None, []),
        *(("residuals", "residuals", e, ["--error", e]) for e in ("drift", "scale", "install")))


def _cli_study(option: str, command: str, module: str, error, args: list) -> dict:
    """The study of one JSON file of ``data/results/regenerate.py`` (a command line result)."""
    argv = [command, "--scheme", option, *args, "--json"]
    return dict(name=f"{command}_{option}" + (f"_{error}" if error else ""),
                producer="rinslib.store:cli_json", params={"argv": argv},
                command="python -m rinslib " + " ".join(argv),
                sources=(f"rinslib.cli.{module}",), note=_ASSUMED)


STUDIES = [
    *(_cli_study(o, *c) for o in OPTIONS for c in _CLI),
    dict(name="envelope", producer="data/results/envelope_results.py:compute",
         params={"runs": 50},
         outputs=("data/results/envelope_shares.json", "data/results/envelope_spot_checks.json"),
         command="python data/results/envelope_results.py",
         note="sensor presets 'default' and 'calibrated' (assumed values), turntable 10 deg/s, "
              "10 deg/s^2, site 34.8 N 113.6 E (assumed); options 2-5 are reconstructions"),
    dict(name="scorecard", producer="rinslib.studies.scorecard:scorecard",
         inputs=("data/results/envelope_shares.json", "data/paper_facts.json",
                 "data/results/claim7_rankings.json"),
         command="python -m rinslib scorecard --json",
         note="the verdict of every claim object (rinslib.claims); options 2-5 are "
              "reconstructions; assumed sensor errors, timing and site"),
    dict(name="findings", producer="rinslib.report.scorecard.present:generated_files",
         outputs=("book/_generated/findings.md", "book/_generated/answer.md",
                  "book/_generated/answer.svg",
                  *(f"book/_generated/chapters/{n[:2]}.md" for n in _CHAPTERS)),
         inputs=("data/results/scorecard.json",),
         command="python -m rinslib scorecard --findings book/_generated/findings.md --quiet"),
    # chapters 4 and 5
    dict(name="simulation_biases_noise",
         producer="rinslib.studies.simulation:biases_noise_study",
         params={"runs": 50, "seed": 0, "hours": 24.0, "imu_rate": 100.0, "rate_dps": 10.0,
                 "accel_dps2": 10.0, "dwell_s": 60.0},
         note="the navigation-simulation chapter's full-scale Monte Carlo (case a) without "
              "installation and scale-factor errors: " + _ASSUMED + "; per-run indicators of "
              "every metric; options 2-5 are reconstructions"),
    dict(name="timing_sweeps", producer="rinslib.studies.sweeps:timing_sweeps_study",
         params={"hours": 24.0},
         note="the error-budget chapter's timing sweeps of the linear model (equal dwell, "
              "equal cycle, turntable rate): " + _ASSUMED + "; options 2-5 are "
              "reconstructions"),
    dict(name="indicator_estimates",
         producer="rinslib.studies.crosscheck:indicator_estimates_study",
         params={"linear_runs": 1000, "linear_seed": 1, "mc_runs": 50, "mc_seed": 0,
                 "hours": 24.0, "imu_rate": 100.0},
         note="the error-budget chapter's estimates of E[max_t |x|], case a: 1,000 runs of "
              "the linear model and 50 of the nonlinear simulation: " + _ASSUMED
              + "; options 2-5 are reconstructions"),
    # chapter 6
    dict(name="design_interpretations", producer="rinslib.studies.design:interpretation_record",
         params={"limit": 5_000_000, "spot": 8, "seed": 0},
         command="rinslib.studies.design.interpretation_record()",
         note="readings of Option 5's 'full error compensation every 16 positions' (64 E-H "
              "moves); Option 5 is a reconstruction"),
    dict(name="family_census", producer="rinslib.studies.census:census_record",
         command="rinslib.studies.census.census_record()",
         note="the reconstruction families of options 2-5 (reconstructions, not the paper's "
              "tables), maxima of the modulation model's residuals (unit errors, 1 rad/s, no "
              "dwell) per letter reading and axis assignment"),
    dict(name="design_candidate_indicators",
         producer="rinslib.studies.design:candidate_indicator_record",
         command="rinslib.studies.design.candidate_indicator_record()",
         note="24 h indicators of the linear error model, case b, " + _ASSUMED
              + "; the Option 5 candidates are reconstructions"),
    # chapters 7 to 9
    dict(name="claim7_rankings", producer="rinslib.studies.experiment:rankings_record",
         params={"experiments": 2000, "seed": 0, "dwells": [60.0], "errors": "lab"},
         note="emulated one-run-per-scheme experiments (linear model): sensor preset 'lab' "
              "(assumed values except the FOG / 50 ug class), laboratory turntable (assumed "
              "encoder error and timing), 15 min alignment, 24 h; options 2-5 are "
              "reconstructions"),
    dict(name="claim7_dwell_rankings", producer="rinslib.studies.experiment:rankings_record",
         params={"experiments": 1000, "seed": 0, "dwells": [10.0, 30.0], "errors": "lab"},
         note="as claim7_rankings at the other dwells per stop (10 s, 30 s; assumed)"),
    dict(name="design_spaces", producer="rinslib.studies.navigation_design:spaces_record",
         note="the navigation-design chapter's search spaces ranked by the navigation "
              "objectives (default sensor preset, 10 deg/s, 10 deg/s^2, 60 s dwell: assumed); "
              "the largest space sampled with seed 0"),
    dict(name="design_indicators",
         producer="rinslib.studies.navigation_design:indicators_record",
         note="the 24 h linear model of Options 1-5 (2-5 reconstructions) and the designed "
              "schemes, every start stop; sensor presets 'default', 'calibrated', 'lab' and "
              "timing assumed"),
    dict(name="design_sweep", producer="rinslib.studies.navigation_design:sweep_record",
         note="the Schuler resonance against the cycle time (uniform dwell), default sensor "
              "preset and turntable rates assumed; Options 1, 3, 5 (3 and 5 reconstructions) "
              "and two designed schemes"),
]
"""Every stored study of the repository (keyword arguments of :func:`rinslib.store.register`)."""
