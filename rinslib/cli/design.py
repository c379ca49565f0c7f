"""Command ``design``: the constrained scheme search of :mod:`rinslib.design`.

Example: ``python -m rinslib design --positions 64 --moves 90 --max-angle 180 --block 16
--json``. JSON: ``found`` (number of sequences meeting the constraints; ``found_is`` says
``exact`` or ``lower bound``), ``searched`` (partial sequences generated), ``space`` (raw
sequences within the bound), ``seconds``, ``best`` (a list of ``{"sequence", "metrics"}``).
Infeasible constraints exit with status 2 and a message naming the constraint that fails.

Navigation objectives (:mod:`rinslib.design.navigation`, :func:`rinslib.design.navsearch.
nav_search`): ``--objective mean-residual-worst`` (the largest per-term cycle-mean residual,
as equivalent tilt), ``mean-residual-rss`` (their root-sum-square, the case-b expectation),
``schuler-periodic`` (the periodic part's 24 h Schuler excitation), each worst over the
start stops (``--nav-start all``, default) or at stop 1 (``--nav-start 1``); ``nav-24h``
ranks by ``mean-residual-rss`` and re-ranks the best ``--rerank`` by the exact 24 h linear
model (case a with the worst sign pattern and case b, worst start). ``--timing
rate,accel,dwell`` (deg/s, deg/s^2, s; default 10,10,60) sets the turntable timing of these
objectives, ``--errors`` the sensor-error preset that sizes the terms. When the admissible
set is too large to enumerate within the budget it is sampled (``--sample N`` draws,
``--seed``; uniform over the chains of admissible blocks) and the JSON says so
(``found_is: sampled``, ``sampled``). Each listed candidate has ``objectives`` (arcsec of
equivalent tilt; the 24 h indicators in m, m/s, arcsec for the re-ranked ones).

The work is bounded: the search is refused before each enumeration, join and chaining step
whose estimate exceeds the budget (8 GiB, 1 h; :func:`rinslib.design.estimate_search`), or
when the chaining would form more than ``--max-candidates`` candidate sequences; ``--force``
runs anyway. ``--limit`` bounds what is returned (the ranked sequences), not the work:
``found`` still counts every admissible sequence. A progress bar of the chaining is
shown on stderr when it is a terminal (not with ``--quiet``).
"""
from __future__ import annotations

from .options import Progress, add_force, add_json, add_quiet, add_reading, check_choice, emit
from .tables import format_table
from ..validation import finite_number, positive_integer

__all__ = ["PRESETS", "NAV_CHOICES", "add_arguments", "constraints_from_args", "parse_timing",
           "run"]

PRESETS = ("option3", "option5")
"""The documented constraint sets of the reconstructed options (``--preset``)."""
NAV_CHOICES = ("mean-residual-worst", "mean-residual-rss", "schuler-periodic", "nav-24h")
"""The navigation objectives of ``--objective`` (the others are the residual objectives)."""


def add_arguments(p) -> None:
    """Add the options of ``design``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Returns
    -------
    None
    """
    p.add_argument("--preset", choices=PRESETS,
                   help="the documented constraint set of a reconstruction (other options "
                        "are ignored except --objective, --limit, --top, --json)")
    p.add_argument("--positions", type=int, help="number of positions (moves) per cycle")
    p.add_argument("--moves", default="90", help="move set: 90 (E-H), 180 (A-D), both, or "
                                                 "letters (default 90)")
    add_reading(p, help="reading of the generated sequences (default: base)")
    p.add_argument("--max-angle", type=float, default=180.0,
                   help="bound on |listed cumulative angle| per axis, deg (default 180)")
    p.add_argument("--block", type=int, help="every aligned block of N positions cancels")
    p.add_argument("--block-cancels", default="full", choices=["full", "dwell"],
                   help="what each block cancels (default full)")
    p.add_argument("--block-offset", default="0", choices=["0", "any"],
                   help="blocks aligned with position 1 (0) or at some cut of the cycle (any)")
    p.add_argument("--dwell-block", type=int, help="every aligned N-block balances the dwell "
                                                   "orientations")
    p.add_argument("--no-closed", action="store_true", help="do not require a closed cycle")
    p.add_argument("--no-cycle-cancel", action="store_true",
                   help="do not require cancellation over the whole cycle")
    p.add_argument("--distinct-stops", action="store_true")
    p.add_argument("--max-run", type=int, help="at most N consecutive moves about one axis")
    p.add_argument("--reciprocating", action="store_true",
                   help="consecutive moves about one axis alternate in sense")
    p.add_argument("--no-reversal", action="store_true")
    p.add_argument("--odd", type=int, help="odd-symmetry count exactly N")
    p.add_argument("--odd-min", type=int)
    p.add_argument("--odd-max", type=int)
    p.add_argument("--cross-axis", action="store_true", help="count cross-axis relations only")
    p.add_argument("--exclude", action="append", default=[],
                   help="scheme whose blocks (and mirrors) may not appear (repeatable)")
    p.add_argument("--objective", default="paper",
                   help="ranking objective, a name of rinslib.design.OBJECTIVES (default "
                        "paper; a wrong name lists them)")
    p.add_argument("--timing", help="turntable timing of the navigation objectives: "
                                    "rate,accel,dwell in deg/s, deg/s^2, s (default 10,10,60)")
    p.add_argument("--nav-start", default="all", choices=["1", "all"],
                   help="navigation objectives at start stop 1 or worst over the starts "
                        "(default all)")
    p.add_argument("--errors", default="default",
                   help="sensor-error preset sizing the terms of the navigation objectives "
                        "and the 24 h model (default: default)")
    p.add_argument("--rerank", type=int, default=5,
                   help="how many of the best are re-ranked by the 24 h model (navigation "
                        "objectives; default 5)")
    p.add_argument("--sample", type=int, default=None,
                   help="sample N chains instead of enumerating (navigation objectives; by "
                        "default only when the enumeration exceeds the budget)")
    p.add_argument("--seed", type=int, default=0, help="seed of the sample (default 0)")
    p.add_argument("--limit", type=int, default=2_000_000,
                   help="maximum number of ranked sequences returned (default 2000000); "
                        "it limits the result, not the work (found still counts every "
                        "admissible sequence): see --max-candidates")
    p.add_argument("--max-candidates", dest="max_candidates", type=int, default=None,
                   help="refuse before chaining more than N candidate sequences (default: "
                        "only the memory and time budget, 8 GiB and 1 h)")
    p.add_argument("--top", type=int, default=5, help="how many best schemes to print")
    add_force(p)
    add_quiet(p)
    add_json(p)


def constraints_from_args(args):
    """The :class:`rinslib.design.Constraints` of the parsed options.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    rinslib.design.Constraints
        The ``--preset`` constraint set, or the one built from the options (angles in
        deg, as the option); ``ValueError`` without ``--positions`` or with contradictory
        odd-symmetry bounds.
    """
    from ..design import OPTION3, OPTION5, Constraints

    if args.preset:
        return {"option3": OPTION3, "option5": OPTION5}[args.preset]
    if args.positions is None:
        raise ValueError("--positions is required (or use --preset)")
    odd_min, odd_max = args.odd_min, args.odd_max
    if args.odd is not None:
        if (odd_min is not None and odd_min != args.odd) or (
                odd_max is not None and odd_max != args.odd):
            raise ValueError("contradictory constraints: --odd with a different --odd-min or "
                             "--odd-max")
        odd_min = odd_max = args.odd
    return Constraints(
        positions=args.positions, moves=args.moves, reading=args.reading,
        max_angle_deg=args.max_angle, closed=not args.no_closed, block=args.block,
        block_cancels=args.block_cancels,
        block_offset=0 if args.block_offset == "0" else "any", dwell_block=args.dwell_block,
        cycle_cancels=not args.no_cycle_cancel, distinct_stops=args.distinct_stops,
        max_run=args.max_run, reciprocating=args.reciprocating, no_reversal=args.no_reversal,
        odd_min=odd_min, odd_max=odd_max, odd_cross_axis_only=args.cross_axis,
        exclude_blocks_of=tuple(args.exclude))


_OPTION_WORDS = (("max_angle_deg", "--max-angle"), ("exclude_blocks_of", "--exclude"),
                 ("block length", "--block"), ("move set", "--moves"),
                 ("dwell_block", "--dwell-block"), ("max_run", "--max-run"),
                 ("positions must", "--positions must"), ("odd_min", "--odd-min"),
                 ("odd_max", "--odd-max"))
"""Constraint parameter -> option, in the messages of :class:`rinslib.design.Constraints`."""


def _option_words(message: str) -> str:
    for lib, cli in _OPTION_WORDS:
        message = message.replace(lib, cli)
    return message


def run(args) -> int:
    """Run the search and print the best schemes.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed options of :func:`add_arguments`.

    Returns
    -------
    int
        Exit status 0; bad input and infeasible constraints raise ``ValueError`` (the
        message names the constraint that fails).
    """
    from ..design import OBJECTIVES, Infeasible, search

    check_choice(args.objective, sorted(OBJECTIVES) + list(NAV_CHOICES), "--objective")
    nav = args.objective in NAV_CHOICES
    if not nav:
        for opt, val, default in (("--timing", args.timing, None), ("--sample", args.sample, None),
                                  ("--nav-start", args.nav_start, "all"),
                                  ("--errors", args.errors, "default"),
                                  ("--rerank", args.rerank, 5), ("--seed", args.seed, 0)):
            if val != default:
                raise ValueError(f"{opt} applies to the navigation objectives only "
                                 f"({', '.join(NAV_CHOICES)}), not to --objective "
                                 f"{args.objective}")
    positive_integer(args.top, "--top")
    positive_integer(args.limit, "--limit")
    if args.max_candidates is not None:
        positive_integer(args.max_candidates, "--max-candidates")
    finite_number(args.max_angle, "--max-angle")
    for opt in ("positions", "block", "dwell_block", "max_run"):
        if getattr(args, opt) is not None:
            positive_integer(getattr(args, opt), "--" + opt.replace("_", "-"))
    for opt in ("odd", "odd_min", "odd_max"):
        if getattr(args, opt) is not None:
            from ..validation import nonnegative_integer
            nonnegative_integer(getattr(args, opt), "--" + opt.replace("_", "-"))
    try:
        cons = constraints_from_args(args)
    except ValueError as exc:
        raise ValueError(_option_words(str(exc))) from None
    if nav:
        return _run_nav(args, cons)
    with Progress(args, unit="block", desc="design") as bar:
        def progress(info):
            bar.to(info["done"], info["total"], f"{info['candidates']} candidates")
        try:
            res = search(cons, objective=args.objective, limit=args.limit,
                         max_candidates=args.max_candidates, force=args.force,
                         progress=progress if bar.active else None)
        except Infeasible as exc:
            raise ValueError(str(exc)) from None
    out = res.to_json(args.top)
    lines = [f"constraints: {out['constraints']}",
             f"found {out['found']} ({out['found_is']}) of a raw space of {out['space']} "
             f"sequences; {out['searched']} partial sequences generated; "
             f"{out['seconds']:.2f} s",
             f"objective {args.objective}: {OBJECTIVES[args.objective]}"]
    keys = [f"{s}_drift_{a}" for s in ("max", "mean") for a in "xyz"]
    lines.append(format_table(
        [[k, *(b["metrics"][key] for key in keys), b["sequence"]]
         for k, b in enumerate(out["best"], start=1)],
        ["rank", *(key.replace("_drift_", " drift ") for key in keys), "sequence"],
        ["count"] + ["norm"] * len(keys) + [None]))
    emit(out, args.json, "\n".join(lines))
    return 0


def parse_timing(text: str | None):
    """The turntable of ``--timing rate,accel,dwell``.

    Parameters
    ----------
    text : str or None
        ``"rate,accel,dwell"`` in deg/s, deg/s^2 and s; ``None`` gives the default
        turntable (10 deg/s, 10 deg/s^2, 60 s).

    Returns
    -------
    rinslib.turntable.Turntable
        In SI (rad/s, rad/s^2, s); ``ValueError`` naming ``--timing`` for anything else.
    """
    from ..turntable import Turntable

    if text is None:
        return Turntable()
    parts = [t.strip() for t in str(text).split(",")]
    if len(parts) != 3:
        raise ValueError(f"--timing must be rate,accel,dwell (deg/s, deg/s^2, s), got {text!r}")
    try:
        rate, accel, dwell = (float(t) for t in parts)
    except ValueError:
        raise ValueError(f"--timing must be three numbers rate,accel,dwell, got {text!r}") from None
    finite_number(rate, "--timing rate (deg/s)")
    finite_number(accel, "--timing accel (deg/s^2)")
    finite_number(dwell, "--timing dwell (s)")
    if rate <= 0 or accel <= 0 or dwell < 0:
        raise ValueError(f"--timing needs rate > 0 deg/s, accel > 0 deg/s^2 and dwell >= 0 s, "
                         f"got {text!r}")
    return Turntable.from_degrees(rate, accel, dwell)


_NAV_NAMES = {"mean-residual-worst": "mean_residual_worst", "mean-residual-rss":
              "mean_residual_rss", "schuler-periodic": "schuler_periodic", "nav-24h": "nav_24h"}


def _run_nav(args, cons) -> int:
    """The navigation-objective search (``--objective`` in :data:`NAV_CHOICES`)."""
    from ..design import Infeasible
    from ..design.navsearch import nav_search
    from ..sensors import PRESETS as SENSOR_PRESETS

    tt = parse_timing(args.timing)
    check_choice(args.errors, sorted(SENSOR_PRESETS), "--errors")
    from ..validation import nonnegative_integer
    nonnegative_integer(args.rerank, "--rerank")
    nonnegative_integer(args.seed, "--seed")
    if args.sample is not None:
        positive_integer(args.sample, "--sample")
    obj = _NAV_NAMES[args.objective]
    if args.nav_start == "all" and obj in ("mean_residual_worst", "mean_residual_rss"):
        obj += "_starts"
    try:
        res = nav_search(cons, obj, tt, args.errors, rerank=args.rerank,
                         sample="auto" if args.sample is None else args.sample,
                         seed=args.seed, max_candidates=args.max_candidates, force=args.force)
    except Infeasible as exc:
        raise ValueError(str(exc)) from None
    out = res.to_json(args.top)
    lines = [f"constraints: {out['constraints']}",
             f"evaluated {out['found']} admissible sequences ({out['found_is']}"
             + (f": {out['sampled']['draws']} draws, seed {out['sampled']['seed']}, of "
                f"{out['sampled']['chains']} chains" if out["sampled"] else "")
             + f"); {out['seconds']:.2f} s",
             f"objective {obj} (arcsec of equivalent tilt; timing {out['timing']})"]
    keys = ["mean_residual_worst", "mean_residual_worst_starts", "mean_residual_rss",
            "mean_residual_rss_starts", "schuler_periodic"]
    rows = [[k, *(b["objectives"][key] for key in keys), b["objectives"].get("nav_24h_m"),
             b["sequence"]] for k, b in enumerate(out["best"], start=1)]
    lines.append(format_table(rows, ["rank", "worst", "worst (starts)", "rss", "rss (starts)",
                                     "Schuler", "24 h m", "sequence"],
                              ["count"] + ["arcsec"] * 5 + ["m", None]))
    emit(out, args.json, "\n".join(lines))
    return 0
