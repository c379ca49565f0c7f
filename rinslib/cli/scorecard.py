"""``scorecard [--sample N | --sample all] [--seed 0] [--experiments 2000] [--findings FILE]
[--json] [--quiet]``: one row per claim object of :mod:`rinslib.claims`
(:func:`rinslib.studies.scorecard.scorecard`): the paper's words and section, whether the
paper states it or the book extends it, the verdict, the count behind it (census or seeded
sample, with its interval), what was compared over what, and the book chapter with the
details. ``--sample`` is the number of members drawn per option for the velocity claims
(seeded by ``--seed``; ``all``: every member, minutes), ``--experiments`` the emulated
experiments of claim 7. ``--json`` prints ``{"claims": [row, ...], "settings": {...}}``;
``--findings FILE`` also writes the introduction's generated files into FILE's folder (FILE,
``answer.md`` and ``answer.svg``: :func:`rinslib.report.scorecard.write_generated`).
"""
from __future__ import annotations

from pathlib import Path

from .inputs import build
from .options import add_json, add_quiet, add_seed
from .output import Progress, emit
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
                        "e.g. book/_generated/findings.md (replaced)")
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


def _findings(path):
    """The ``--findings`` file (None if not given), its folder checked before the work."""
    if path is None:
        return None
    p = Path(path)
    if p.is_dir():
        raise ValueError(f"--findings {path}: is a folder, not a file")
    if not p.resolve().parent.is_dir():
        raise ValueError(f"--findings {path}: the folder {p.parent} does not exist")
    return p


def run(args) -> int:
    """Compute the scorecard and print it."""
    from ..report.scorecard import write_generated
    from ..studies.scorecard import KEYS, STAGES, scorecard

    sample = _sample(args.sample)
    inputs = build(args)
    findings = _findings(args.findings)
    with Progress(args, total=len(STAGES), unit="stage", desc="scorecard") as bar:
        rows = scorecard(sample=sample, seed=inputs.seed, experiments=inputs.runs,
                         progress=(lambda k, n: bar.to(k, n, STAGES[k] if k < n else "done"))
                         if bar.active else None)
    if findings is not None:
        try:
            write_generated(findings.parent, rows, findings.name)
        except OSError as exc:
            raise ValueError(f"--findings {args.findings}: cannot write: "
                             f"{exc.strerror or exc}") from None
    obj = {"claims": [{k: r[k] for k in (*KEYS, "share")} for r in rows],
           "settings": {"sample": "all" if sample is None else sample, "seed": inputs.seed,
                        "experiments": inputs.runs}}
    table = format_table([[r["claim"], r["status"], r["verdict"]] for r in rows],
                         ["claim", "status", "verdict"])
    emit(obj, args.json, "\n".join(["The paper's claims, one row per sub-claim (details: "
                                    "--json; the book's chapter 'Claims scorecard')", "",
                                    table]))
    return 0
