"""Command ``scorecard``: every sub-claim of the paper's seven claims and its verdict.

``python -m rinslib scorecard [--sample N | --sample all] [--seed 0] [--experiments 500]
[--findings FILE] [--json] [--quiet]``

prints :func:`rinslib.report.scorecard.scorecard`: one row per sub-claim (``1a``, ``1b``,
...) with the paper's statement, the verdict (the fixed words of
:data:`rinslib.report.scorecard.VERDICT_PATTERNS`), how often it holds and out of what, one
line of evidence and the book chapter that holds the details. ``--sample`` is the number of
members drawn per reconstruction family (seeded by ``--seed``; ``all``: every member, which
takes minutes), ``--experiments`` the emulated one-run-per-scheme experiments of claim 7.
``--json`` prints ``{"claims": [row, ...], "settings": {...}}``, each row with the keys
``claim``, ``paper``, ``verdict``, ``holds_in``, ``of``, ``evidence``, ``chapter`` and
``share`` (``holds_in`` as a fraction, or null). ``--findings FILE`` also writes the book
introduction's summary (:func:`rinslib.report.scorecard.findings_markdown`; the book
includes ``book/_generated/findings.md``, and a test fails when that file and the scorecard
disagree). Bad input (a sample or count below 1, a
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
    from ..report.scorecard import EXPERIMENTS, SAMPLE

    p.add_argument("--sample", default=str(SAMPLE),
                   help=f"members drawn per reconstruction family (seeded), default {SAMPLE}; "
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
    from ..report.scorecard import KEYS, STAGES, scorecard, write_findings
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
            write_findings(findings, rows)
        except OSError as exc:
            raise ValueError(f"--findings {args.findings}: cannot write: "
                             f"{exc.strerror or exc}") from None
    obj = {"claims": [{k: r[k] for k in (*KEYS, "share")} for r in rows],
           "settings": {"sample": "all" if sample is None else sample, "seed": seed,
                        "experiments": experiments}}
    table = format_table([[r["claim"], r["verdict"], r["of"]] for r in rows],
                         ["claim", "verdict", "out of"])
    lines = ["The paper's claims, one row per sub-claim (details: --json; the book's "
             "chapter 'Claims scorecard')", "", table]
    emit(obj, args.json, "\n".join(lines))
    return 0
