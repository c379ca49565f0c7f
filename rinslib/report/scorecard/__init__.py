"""The claims scorecard for the book: its tables, the chapters' verdict cells, and the
introduction's answer and findings and each chapter's box of findings (written to
``book/_generated`` by ``make findings``).

The verdicts are computed by :func:`rinslib.studies.scorecard.scorecard` from the claim
objects of :mod:`rinslib.claims`; this package only renders them.
"""
from __future__ import annotations

from .present import (ANSWER_FIGURE, CHAPTER_FINDINGS, answer_figure, answer_markdown,
                      chapter_findings, chapter_findings_markdown, chapter_findings_path,
                      findings_markdown, generated_dir, generated_files, scorecard_frame,
                      scorecard_table, verdict_lines, write_generated)

__all__ = ["scorecard_frame", "scorecard_table", "verdict_lines", "findings_markdown",
           "answer_markdown", "answer_figure", "write_generated", "generated_dir",
           "generated_files", "ANSWER_FIGURE", "CHAPTER_FINDINGS", "chapter_findings",
           "chapter_findings_markdown", "chapter_findings_path"]
