"""The claims scorecard: every sub-claim of the paper's seven claims, judged from the library.

One row per sub-claim (:func:`scorecard`), each with the paper's statement, a verdict in the
fixed words of :data:`VERDICT_PATTERNS`, how often it holds and out of what, one line of
evidence and the chapter that holds the details. Nothing is entered by hand: every number
is computed when the scorecard is built, from

* claims 1-3: the scheme properties (:mod:`rinslib.properties`) of the members of the
  reconstruction families (:func:`rinslib.design.families.families`; Option 1 is the one
  recovered sequence), and whether the family's own constraint set
  (:func:`rinslib.design.families.family_constraints`) already imposes the property -- then
  its agreement says nothing about the paper's own sequence and the verdict is "untestable
  for the paper's own sequence";
* claims 4-5: the attitude residuals (:func:`rinslib.modulation.residual_components`, unit
  errors on all gyros, rotation phases only, rate 1: the paper's Section 4 idealisation)
  and velocity errors (:func:`rinslib.velocity.velocity_components`) of the family members,
  at the catalogued start (the paper: p and b coincide at the initial instant). A
  *reconstruction* of a statement that compares options is one member of each option it
  names, each under either axis assignment (the axis assignment is part of each option's
  reconstruction, :data:`rinslib.statements.AXIS_DECISIONS`); "N of M" counts these
  combinations exactly, and the evidence also counts those with the catalogue's
  assignments;
* claim 6: the shares of the envelope (:mod:`rinslib.envelope`,
  :func:`rinslib.envelope.claims.claim_shares`) in which each sub-claim of the simulation
  claim holds: the stored full envelope when it was computed for the current catalogue,
  otherwise a reduced envelope evaluated in seconds (:func:`envelope_shares`,
  :func:`scorecard_envelope`); the row's ``of`` says which;
* claim 7: the emulated one-run-per-scheme experiments
  (:func:`rinslib.experiment.rankings`): how often Option 5 comes out lowest in the four
  indicators the paper names, for the reconstructions and under the null hypothesis that
  the five schemes perform alike. The measured data are not public.

Large families are represented by a documented seeded sample (:data:`SAMPLE` members per
family, seed :data:`SEED`, :func:`rinslib.design.families.family`); every row's ``of``
says so. Results are cached for the process (:func:`clear_scorecard_cache`).

The generated summary of the book's introduction (:func:`findings_markdown`,
:func:`write_findings` -> ``book/_generated/findings.md``, included by ``book/intro.md``)
condenses the rows to one line per claim.
"""
from __future__ import annotations

from .claims import (ENVELOPE_DT, ENVELOPE_TIMINGS, clear_scorecard_cache, envelope_shares,
                     scorecard, scorecard_envelope)
from .present import (chapter_title, condensed_verdict, findings_frame, findings_markdown,
                      findings_path, scorecard_frame, scorecard_table, write_findings)
from .words import (CHAPTERS, CLAIM_TITLES, EXPERIMENTS, KEYS, SAMPLE, SCORECARD_CHAPTER, SEED,
                    STAGES, VERDICT_PATTERNS, verdict_ok)

__all__ = ["scorecard", "clear_scorecard_cache", "scorecard_envelope", "envelope_shares",
           "ENVELOPE_TIMINGS",
           "ENVELOPE_DT", "scorecard_frame", "scorecard_table",
           "findings_markdown", "findings_frame", "write_findings", "findings_path",
           "condensed_verdict", "chapter_title", "verdict_ok", "KEYS", "VERDICT_PATTERNS",
           "CHAPTERS", "SCORECARD_CHAPTER", "CLAIM_TITLES", "SAMPLE", "SEED", "EXPERIMENTS",
           "STAGES"]
