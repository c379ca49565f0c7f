"""``scorecard [--sample N | --sample all] [--seed 0] [--experiments 2000] [--findings FILE]
[--json] [--quiet]``: one row per claim object of :mod:`rinslib.claims`
(:func:`rinslib.studies.scorecard.scorecard`): the paper's words and section, whether the
paper states it or the book extends it, the verdict, the count behind it (census or seeded
sample, with its interval), what was compared over what, and the book chapter with the
details. ``--sample`` is the number of members drawn per option for the velocity claims
(seeded by ``--seed``; ``all``: every member, minutes), ``--experiments`` the emulated
experiments of claim 7. ``--json`` prints ``{"claims": [row, ...], "settings": {...}}``, each
row with the keys of :data:`rinslib.studies.scorecard.KEYS`, ``kind`` (:data:`rinslib.claims.
VOCABULARY`), ``in_paper_verdict`` (False for the book's extensions) and ``share``: the count
as a fraction only where the verdict is a count over a stated set (the admissible
reconstructions, the emulated experiments), else null (a tie, what holds by construction, a
verdict at the paper's setting is not a share);
``--findings FILE`` also writes the introduction's generated files into FILE's folder (FILE,
``answer.md`` and the figure: :func:`rinslib.report.scorecard.generated_files`), each checked
before the work, written atomically, and an existing one kept unless ``--force``.
"""
from __future__ import annotations

import os

from ..claims import SHARE_KINDS
from .inputs import build
from .options import add_json, add_quiet, add_seed
from .output import Progress, check_out, emit, write_text
from .tables import format_table


def add_arguments(p) -> None:
    """The options of ``scorecard``."""
    from ..studies.experiment import EXPERIMENTS
    from ..studies.members import SAMPLE

    p.add_argument("--sample", default=str(SAMPLE),
                   help=f"members drawn per option for the velocity claims (seeded), default "
                        f"{SAMPLE}; 'all' = every member (minutes)")
    add_seed(p)
    p.add_argument("--experiments", type=int, default=EXPERIMENTS,
                   help=f"emulated experiments per variant for claim 7, default {EXPERIMENTS}")
    p.add_argument("--findings", metavar="FILE",
                   help="also write the introduction's generated summary (markdown) to FILE, "
                        "e.g. book/_generated/findings.md, and its answer files beside it")
    p.add_argument("--force", action="store_true",
                   help="overwrite existing --findings files")
    add_json(p)
    add_quiet(p)


def _sample(value) -> int | None:
    """``--sample``: a positive integer, or None for ``all``."""
    text = str(value).strip().lower()
    if text == "all":
        return None
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1 or str(n) != text.lstrip("+"):
        raise ValueError(f"--sample must be a positive integer or 'all', got {value!r}")
    return n


def _findings(path, force: bool) -> list:
    """The files of ``--findings`` (FILE and the answer files beside it), checked before the
    work; empty when not given."""
    from ..report.scorecard import ANSWER_FIGURE

    if path is None:
        return []
    check_out(path, force, "--findings")
    folder = os.path.dirname(path)
    return [path] + [check_out(os.path.join(folder, name), force, "--findings")
                     for name in ("answer.md", ANSWER_FIGURE)]


def _count(r) -> str:
    """The count behind a verdict, in words (the table's last column)."""
    if r["kind"] == "tie":
        return f"tied in all {r['of']:,} (census)" if r["of"] else "tied"
    if r["kind"] not in SHARE_KINDS or r["share"] is None:
        return f"{r['holds_in']:,} of {r['of']:,} ({r['count']})" if r["of"] else \
            (r["count"] or "-")
    n = f"{r['holds_in']:,} of {r['of']:,}, " if r["of"] else ""
    ci = "" if r["interval"] is None else \
        f", 95 % interval {100 * r['interval'][0]:.1f}-{100 * r['interval'][1]:.1f} %"
    return f"{n}{100 * r['share']:.1f} % ({r['count']}{ci})"


def _status(r) -> str:
    return "stated" if r["in_paper_verdict"] else f"{r['status']}: outside the paper's verdict"


def run(args) -> int:
    """Compute the scorecard and print it."""
    from ..report.scorecard import generated_files
    from ..studies.scorecard import KEYS, STAGES, scorecard

    from ..studies.runs import rankings_estimate
    from ..validation import ResourceLimitError, check_budget

    sample = _sample(args.sample)
    inputs = build(args)
    try:  # the scorecard runs within the budget only: no --force for the work
        check_budget(rankings_estimate(inputs.runs), f"the rankings of claim 7 ({inputs.runs} "
                     "experiments x 2 variants)", "--experiments")
    except ResourceLimitError as exc:
        raise ValueError(str(exc).replace(", or force it (force=True)", "")) from None
    findings = _findings(args.findings, args.force)
    with Progress(args, total=len(STAGES), unit="stage", desc="scorecard") as bar:
        try:
            rows = scorecard(sample=sample, seed=inputs.seed, experiments=inputs.runs,
                             progress=(lambda k, n: bar.to(k, n, STAGES[k] if k < n else "done"))
                             if bar.active else None)
        except ResourceLimitError as exc:  # the scorecard runs within the budget only
            raise ValueError(str(exc).replace(", or force it (force=True)", "")) from None
    for path, text in zip(findings, generated_files(rows).values()):
        write_text(text, path, args.force, os.path.splitext(path)[1], "--findings")
    obj = {"claims": [{**{k: r[k] for k in (*KEYS, "kind", "in_paper_verdict")},
                       "share": r["share"] if r["kind"] in SHARE_KINDS else None}
                      for r in rows],
           "settings": {"sample": "all" if sample is None else sample, "seed": inputs.seed,
                        "experiments": inputs.runs}}
    table = format_table([[r["claim"], _status(r), r["verdict"], _count(r)] for r in rows],
                         ["claim", "status", "verdict", "count"])
    emit(obj, args.json, "\n".join(["The paper's claims, one row per sub-claim; simulation "
                                    "verdicts judged first at the paper's setting, ties are "
                                    "ties, extensions outside the paper's verdict (details: "
                                    "--json; the book's chapter 'Claims scorecard')", "",
                                    table]))
    return 0
