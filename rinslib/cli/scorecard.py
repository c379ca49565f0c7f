"""Command ``scorecard``: every sub-claim of the paper's seven claims and its verdict.

``python -m rinslib scorecard [--sample N | --sample all] [--seed 0] [--experiments 500]
[--findings FILE] [--json] [--quiet]``

prints :func:`rinslib.studies.scorecard.scorecard`: one row per claim object of
:mod:`rinslib.claims` (``1a``, ``1b``, ...) with the paper's words and section, whether the
paper states it or the book extends it, the verdict (the words of
:data:`rinslib.claims.VOCABULARY`), the count behind it (census or seeded sample, with its
interval), what was compared over what, the numbers, the sensitivity and the book chapter
that holds the details. ``--sample`` is the number of members drawn per option for the
velocity claims (seeded by ``--seed``; ``all``: every member, which takes minutes),
``--experiments`` the emulated one-run-per-scheme experiments of claim 7. ``--json`` prints
``{"claims": [row, ...], "settings": {...}}``, each row with the keys of
:data:`rinslib.studies.scorecard.KEYS` and ``share``. ``--findings FILE`` also writes the
book introduction's generated files into FILE's folder: FILE itself (the findings, one
sentence per claim), ``answer.md`` and ``answer.svg`` beside it
(:func:`rinslib.report.scorecard.write_generated`; the book includes them from
``book/_generated/``, and a test fails when they and the scorecard disagree). Bad input (a
sample or count below 1, a
negative seed) is one line naming the option, exit status 2. A progress bar over the stages
on a terminal's stderr (not with ``--quiet``); ``--json`` output stays clean.
"""
from __future__ import annotations

from .options import Progress, add_json, add_quiet, add_seed, emit, seed_from_args
from .tables import format_table

__all__ = ["add_arguments", "run", "sample_from_args", "check_findings"]


def add_arguments(p) -> None:
    """Add the options of ``scorecard``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    """
    from ..studies.members import SAMPLE
    from ..studies.experiment import EXPERIMENTS

    p.add_argument("--sample", default=str(SAMPLE),
                   help=f"members drawn per option for the velocity claims (seeded), default {SAMPLE}; "
                        "'all' = every member (minutes)")
    add_seed(p)
    p.add_argument("--experiments", type=int, default=EXPERIMENTS,
                   help=f"emulated experiments per variant for claim 7, default {EXPERIMENTS}")
    p.add_argument("--findings", metavar="FILE",
                   help="also write the introduction's generated summary (markdown) to FILE, "
                        "e.g. book/_generated/findings.md (replaced)")
    add_json(p)
    add_quiet(p)


def sample_from_args(args) -> int | None:
    """The checked ``--sample``.

    Parameters
    ----------
    args : argparse.Namespace
        With ``sample`` (text: a positive integer or ``all``).

    Returns
    -------
    int or None
        Members per family; None for ``all``.

    Raises
    ------
    ValueError
        Naming ``--sample`` for anything else.
    """
    text = str(args.sample).strip().lower()
    if text == "all":
        return None
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1 or str(n) != text.lstrip("+"):
        raise ValueError(f"--sample must be a positive integer or 'all', got {args.sample!r}")
    return n


def check_findings(path):
    """The checked ``--findings`` file (before the work).

    Parameters
    ----------
    path : str or None

    Returns
    -------
    pathlib.Path or None
        The file; None when not given.

    Raises
    ------
    ValueError
        Naming ``--findings`` when its folder does not exist or it names a folder.
    """
    from pathlib import Path

    if path is None:
        return None
    p = Path(path)
    if p.is_dir():
        raise ValueError(f"--findings {path}: is a folder, not a file")
    if not p.resolve().parent.is_dir():
        raise ValueError(f"--findings {path}: the folder {p.parent} does not exist")
    return p


def run(args) -> int:
    """Compute the scorecard and print it.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    int
        Exit status 0 (bad input raises ``ValueError``).
    """
    from ..report.scorecard import write_generated
    from ..studies.scorecard import KEYS, STAGES, scorecard
    from ..validation import positive_integer

    sample = sample_from_args(args)
    seed = seed_from_args(args)
    experiments = positive_integer(args.experiments, "--experiments")
    findings = check_findings(args.findings)
    with Progress(args, total=len(STAGES), unit="stage", desc="scorecard") as bar:
        rows = scorecard(sample=sample, seed=seed, experiments=experiments,
                         progress=(lambda k, n: bar.to(k, n, STAGES[k] if k < n else "done"))
                         if bar.active else None)
    if findings is not None:
        try:
            write_generated(findings.parent, rows, findings.name)
        except OSError as exc:
            raise ValueError(f"--findings {args.findings}: cannot write: "
                             f"{exc.strerror or exc}") from None
    obj = {"claims": [{k: r[k] for k in (*KEYS, "share")} for r in rows],
           "settings": {"sample": "all" if sample is None else sample, "seed": seed,
                        "experiments": experiments}}
    table = format_table([[r["claim"], r["status"], r["verdict"]] for r in rows],
                         ["claim", "status", "verdict"])
    lines = ["The paper's claims, one row per sub-claim (details: --json; the book's "
             "chapter 'Claims scorecard')", "", table]
    emit(obj, args.json, "\n".join(lines))
    return 0
