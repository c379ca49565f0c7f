"""``scorecard [--sample N | --sample all] [--seed 0] [--experiments 500] [--findings FILE]
[--json] [--quiet]``: every sub-claim of the paper's seven claims with its verdict
(:func:`rinslib.report.scorecard.scorecard`): the paper's statement, the verdict, how often it
holds and out of what, one line of evidence and the book chapter with the details.
``--sample`` is the number of members drawn per reconstruction family (seeded by ``--seed``;
``all``: every member, minutes), ``--experiments`` the emulated experiments of claim 7.
``--json`` prints ``{"claims": [row, ...], "settings": {...}}``; ``--findings FILE`` also
writes the book introduction's summary (:func:`rinslib.report.scorecard.findings_markdown`).
"""
from __future__ import annotations

from .inputs import build
from .options import add_json, add_quiet, add_seed
from .output import Progress, check_out, emit, write_text
from .tables import format_table


def add_arguments(p) -> None:
    """The options of ``scorecard``."""
    from ..report.scorecard import EXPERIMENTS, SAMPLE

    p.add_argument("--sample", default=str(SAMPLE),
                   help=f"members drawn per reconstruction family (seeded), default {SAMPLE}; "
                        "'all' = every member (minutes)")
    add_seed(p)
    p.add_argument("--experiments", type=int, default=EXPERIMENTS,
                   help=f"emulated experiments per variant for claim 7, default {EXPERIMENTS}")
    p.add_argument("--findings", metavar="FILE",
                   help="also write the introduction's generated summary (markdown) to FILE, "
                        "e.g. book/_generated/findings.md (checked before the work, written "
                        "atomically; an existing file is kept unless --force)")
    p.add_argument("--force", action="store_true",
                   help="overwrite an existing --findings file")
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


def run(args) -> int:
    """Compute the scorecard and print it."""
    from ..report.scorecard import KEYS, STAGES, findings_markdown, scorecard

    from ..studies.envelopes import largest_family

    sample = _sample(args.sample)
    if sample is not None and sample > largest_family():
        raise ValueError(f"--sample {sample} is more than the {largest_family()} members of the "
                         "largest reconstruction family: give --sample all for every member")
    inputs = build(args)
    findings = check_out(args.findings, args.force, "--findings")
    from ..validation import ResourceLimitError

    with Progress(args, total=len(STAGES), unit="stage", desc="scorecard") as bar:
        try:
            rows = scorecard(sample=sample, seed=inputs.seed, experiments=inputs.runs,
                             progress=(lambda k, n: bar.to(k, n, STAGES[k] if k < n else "done"))
                             if bar.active else None)
        except ResourceLimitError as exc:  # the scorecard runs within the budget only
            raise ValueError(str(exc).replace(", or force it (force=True)", "")) from None
    if findings is not None:
        write_text(findings_markdown(rows), findings, args.force, ".md", "--findings")
    obj = {"claims": [{k: r[k] for k in (*KEYS, "share")} for r in rows],
           "settings": {"sample": "all" if sample is None else sample, "seed": inputs.seed,
                        "experiments": inputs.runs}}
    table = format_table([[r["claim"], r["verdict"], r["of"]] for r in rows],
                         ["claim", "verdict", "out of"])
    emit(obj, args.json, "\n".join(["The paper's claims, one row per sub-claim (details: "
                                    "--json; the book's chapter 'Claims scorecard')", "",
                                    table]))
    return 0
