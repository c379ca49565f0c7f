"""Presentation for the book and the reports: tables, claim checks and figures.

Everything here turns the results of the studies (:mod:`rinslib.studies`) into frames, words
and figures and computes nothing of its own (``tests/test_architecture.py`` checks what it
imports); pandas and matplotlib are imported here, never by the models. The notebooks of the
book call these functions and hold no logic of their own. One module per chapter:

plotting     the shared figure style, scheme labels and colours, ``book_table`` (the one
             HTML table renderer of the book)
progress     the progress bar of the chapters' long cells (on a terminal only)
glossary     the words of art linked to the glossary at their first use in a chapter
schemes      chapter 1: catalogue, sequence tables, readings, odd symmetry, claims 1-3
residuals    chapter 2: attitude residual tables and figures, claim 4
velocity     chapter 3: velocity error tables and figures, claim 5
simulation   chapter 4: Monte Carlo assumptions, Table 6 and Figure 13 analogs, claim 6
budget       chapter 5: the linear model's budgets, sensitivities and verdicts
design       chapter 6: the tables of the scheme-search studies
families     chapter 6: the reconstruction families, the axis-assignment and period evidence
experiment   chapter 7: the emulated laboratory experiment, the one-run-per-scheme rankings,
             claim 7
envelope     chapter 8: claim 6 at the paper's setting, and the envelope over reconstructions,
             start positions, error signs, presets and timings, setting by setting
navigation_design
             chapter 9: designing schemes for the navigation error
scorecard    chapter 10: the claims scorecard, the verdict cells, the intro's answer and
             findings, each chapter's box of findings
scheme_report
             the one-page HTML report of a scheme (``python -m rinslib report``)
"""
