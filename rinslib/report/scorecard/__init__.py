"""The claims scorecard for the book: its tables, the introduction's answer and findings.

The verdicts are computed by :func:`rinslib.studies.scorecard.scorecard` from the claim
objects of :mod:`rinslib.claims`; this package only renders them:

* :func:`scorecard_frame` / :func:`scorecard_table`: one row per sub-claim (chapter 10);
* :func:`verdict_lines`: the verdict cells of a chapter (its claims' rows, in words);
* :func:`findings_markdown`: the introduction's "Findings at a glance", one plain sentence
  per claim (:func:`rinslib.claims.answer.finding_sentences`);
* :func:`answer_markdown` and :func:`answer_figure`: the introduction's first paragraph and
  its figure (:func:`rinslib.claims.answer.answer_sentences`);
* :func:`write_generated`: writes ``book/_generated/findings.md``, ``answer.md`` and
  ``answer.svg`` (``make findings``; a test fails when they are stale).
"""
from __future__ import annotations

from .present import (ANSWER_FIGURE, answer_figure, answer_markdown, findings_markdown,
                      generated_dir, generated_files, scorecard_frame, scorecard_table,
                      verdict_lines, write_generated)

__all__ = ["scorecard_frame", "scorecard_table", "verdict_lines", "findings_markdown",
           "answer_markdown", "answer_figure", "write_generated", "generated_dir",
           "generated_files", "ANSWER_FIGURE"]
