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

The chapters read a stored study back through the one loader here, :func:`load_study`: the
stored payload when it is fresh, else one :class:`rinslib.store.StaleResultError` naming the
study and ``make results ONLY=<name>`` (computed live only when the caller says
``compute_if_stale=True``, which no chapter does). :func:`same_inputs` refuses a record
computed for other inputs than the reader's, and :func:`compare` is the one comparison of
a live spot check with the stored values. They live here, in the store's machinery, because
a study's digest does not follow this module (``rinslib.store``): a producer's module can
import them without its stored results going stale when the reading code changes.
"""
from __future__ import annotations

import json

import numpy as np

from .catalogue import OPTIONS

__all__ = ["STUDIES", "load_study", "same_inputs", "SPOT_RTOL", "relative_difference",
           "compare"]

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


# -- reading a stored study back -----------------------------------------------------------------
def load_study(name: str, *, compute_if_stale: bool = False, store=None) -> tuple:
    """A stored study read back: its payload when the stored files are fresh.

    Parameters
    ----------
    name : str
        The study (an entry of :data:`STUDIES`).
    compute_if_stale : bool
        When the stored files are absent or stale, compute the study here with its registered
        producer and parameters (the content ``make results`` would store, in its stored
        form) instead of raising.
        No chapter does: a chapter reads the store or says why it cannot.
    store : rinslib.store.Store, optional
        The store (default the repository's).

    Returns
    -------
    tuple
        ``(payload, source)``: what :meth:`rinslib.store.Store.load` returns (arrays bit for bit;
        ``{path: content}`` for a study of several files) and ``"stored"``, or ``"computed"``
        when computed here.

    Raises
    ------
    rinslib.store.StaleResultError
        One line naming the study, why its file is stale (absent, code or data changed) and
        ``make results ONLY=<name>``, unless ``compute_if_stale``.
    ValueError
        If no study ``name`` is registered.
    """
    from . import store as _store

    store = store or _store.DEFAULT
    try:
        return store.load(name), "stored"
    except _store.StaleResultError as exc:
        if not compute_if_stale:
            raise _store.StaleResultError(f"stored study {name!r}: {exc}") from None
    # in the stored form (what load would return once stored: JSON lists, arrays restored)
    out = {p: _store._deserialize(p, _store.serialize(p, obj))
           for p, obj in store.compute(name).items()}
    return (next(iter(out.values())) if len(out) == 1 else out), "computed"


def same_inputs(name: str, stored, given, what: str) -> None:
    """Refuse a stored record computed for other inputs than the reader's.

    Parameters
    ----------
    name : str
        The study.
    stored, given
        The inputs the record holds and those the reader gives, compared as JSON
        (:func:`rinslib.store.encode`: arrays by dtype, shape and every value).
    what : str
        What the inputs are, for the message (e.g. ``"schemes or cycles"``).

    Raises
    ------
    ValueError
        One line naming the study, ``what`` and ``make results ONLY=<name>``.
    """
    from .store import encode

    if json.dumps(encode(stored), sort_keys=True) != json.dumps(encode(given), sort_keys=True):
        raise ValueError(f"stored study {name!r} was computed for other {what} than the "
                         f"given ones: regenerate it with make results ONLY={name}")


# -- the spot check: live values against the stored ones -----------------------------------------
SPOT_RTOL = 1e-9
"""Largest relative difference between a stored value and its live recomputation that counts
as agreement (the rounding of another CPU or BLAS kernel is about 1e-15)."""


def relative_difference(stored, live) -> float:
    """Largest ``|stored - live| / max(|stored|, |live|)`` over the elements (0 where both are
    0 or both NaN; infinity where one is NaN or the shapes differ)."""
    a, b = np.asarray(stored, dtype=float), np.asarray(live, dtype=float)
    if a.shape != b.shape:
        return float("inf")
    nan_a, nan_b = np.isnan(a), np.isnan(b)
    if np.any(nan_a != nan_b):
        return float("inf")
    a, b = a[~nan_a], b[~nan_a]
    scale = np.maximum(np.abs(a), np.abs(b))
    rel = np.where(scale > 0, np.abs(a - b) / np.where(scale > 0, scale, 1.0), 0.0)
    return float(rel.max()) if rel.size else 0.0


def compare(pairs, subject: str, mismatched: int = 0, **details) -> dict:
    """The spot check of a stored study: its values against their live recomputation.

    Parameters
    ----------
    pairs : iterable of (stored, live)
        Array-likes of equal shape, one pair per recomputed quantity.
    subject : str
        What was recomputed, for the reader (e.g. ``"4 of the 250 stored runs (runs 1, 5,
        9, 30 of option2)"``).
    mismatched : int
        Discrete stored values (verdicts, periods, realisability) that differ from their live
        recomputation, counted by the caller.
    **details
        Further keys of the result (what was drawn, for the chapter's sentence).

    Returns
    -------
    dict
        ``subject``, ``largest`` (the largest :func:`relative_difference` over the pairs, 0
        without pairs), ``tolerance`` (:data:`SPOT_RTOL`), ``mismatched``, ``agree``
        (``largest <= tolerance`` and nothing mismatched) and ``details``.
    """
    largest = max((relative_difference(s, v) for s, v in pairs), default=0.0)
    return {"subject": subject, "largest": largest, "tolerance": SPOT_RTOL,
            "mismatched": int(mismatched),
            "agree": bool(largest <= SPOT_RTOL and mismatched == 0), **details}
