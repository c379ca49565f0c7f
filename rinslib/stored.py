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
         inputs=("data/results/envelope_shares.json", "data/paper_facts.json"),
         command="python -m rinslib scorecard --json",
         note="the verdict of every claim object (rinslib.claims); options 2-5 are "
              "reconstructions; assumed sensor errors, timing and site"),
    dict(name="findings", producer="rinslib.report.scorecard.present:generated_files",
         outputs=("book/_generated/findings.md", "book/_generated/answer.md",
                  "book/_generated/answer.svg"),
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
]
"""Every stored study of the repository (keyword arguments of :func:`rinslib.store.register`)."""
