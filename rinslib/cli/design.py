"""``design --positions N [constraints] [--objective NAME] [--json]``: the constrained scheme
search (:func:`rinslib.studies.search.scheme_search`), e.g. ``design --positions 64 --moves 90
--max-angle 180 --block 16 --json``. JSON: ``found`` (sequences meeting the constraints;
``found_is`` ``exact`` or ``lower bound``), ``searched``, ``space``, ``seconds`` and ``best``
(``{"sequence", "metrics"}``). Infeasible constraints are one line naming the constraint that
fails (exit status 2).

Navigation objectives: ``mean-residual-worst``, ``mean-residual-rss`` (each worst over the
start stops with ``--nav-start all``, the default, or at stop 1), ``schuler-periodic`` and
``nav-24h`` (``mean-residual-rss``, its best ``--rerank`` re-ranked by the exact 24 h linear
model); ``--timing rate,accel,dwell`` (deg/s, deg/s^2, s; default 10,10,60) and ``--errors``
(a sensor-error preset) size them. An admissible set too large to enumerate within the budget
is sampled (``--sample N`` draws, ``--seed``; ``found_is: sampled``). The work is bounded: the
search is refused before each step whose estimate exceeds the budget (8 GiB, 1 h), or when it
would chain more than ``--max-candidates`` sequences; ``--force`` runs anyway. ``--limit``
bounds what is returned, not the work.
"""
from __future__ import annotations

from ..validation import finite_number, nonnegative_integer, positive_integer
from .inputs import renamed
from .options import add_force, add_json, add_quiet, add_reading
from .output import Progress, emit
from .tables import format_table

_NAV_CHOICES = ("mean-residual-worst", "mean-residual-rss", "schuler-periodic", "nav-24h")
"""The navigation objectives of ``--objective`` (the others are the residual objectives)."""
_NAV_DEFAULTS = (("--timing", "timing", None), ("--sample", "sample", None),
                 ("--nav-start", "nav_start", "all"), ("--errors", "errors", "default"),
                 ("--rerank", "rerank", 5), ("--seed", "seed", 0))
"""The options of the navigation objectives only, with their defaults."""
_TIMING = {"turntable rate (deg/s)": "--timing rate (deg/s)",
           "turntable acceleration (deg/s^2)": "--timing accel (deg/s^2)",
           "turntable dwell (s)": "--timing dwell (s)"}
"""The turntable's input names -> the parts of ``--timing``."""
_OPTION_WORDS = (("max_angle_deg", "--max-angle"), ("exclude_blocks_of", "--exclude"),
                 ("block length", "--block"), ("move set", "--moves"),
                 ("dwell_block", "--dwell-block"), ("max_run", "--max-run"),
                 ("positions must", "--positions must"), ("odd_min", "--odd-min"),
                 ("odd_max", "--odd-max"))
"""Constraint parameter -> option, in the messages of :class:`rinslib.design.Constraints`."""


def add_arguments(p) -> None:
    """The options of ``design``."""
    p.add_argument("--preset", choices=("option3", "option5"),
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


def _constraints(args):
    """The :class:`rinslib.design.Constraints` of the options (``--preset`` or built)."""
    from ..studies.search import constraints

    if args.preset:
        return constraints(args.preset)
    if args.positions is None:
        raise ValueError("--positions is required (or use --preset)")
    odd_min, odd_max = args.odd_min, args.odd_max
    if args.odd is not None:
        if (odd_min is not None and odd_min != args.odd) or (
                odd_max is not None and odd_max != args.odd):
            raise ValueError("contradictory constraints: --odd with a different --odd-min or "
                             "--odd-max")
        odd_min = odd_max = args.odd
    try:
        return constraints(
            positions=args.positions, moves=args.moves, reading=args.reading,
            max_angle_deg=args.max_angle, closed=not args.no_closed, block=args.block,
            block_cancels=args.block_cancels,
            block_offset=0 if args.block_offset == "0" else "any", dwell_block=args.dwell_block,
            cycle_cancels=not args.no_cycle_cancel, distinct_stops=args.distinct_stops,
            max_run=args.max_run, reciprocating=args.reciprocating, no_reversal=args.no_reversal,
            odd_min=odd_min, odd_max=odd_max, odd_cross_axis_only=args.cross_axis,
            exclude_blocks_of=tuple(args.exclude))
    except ValueError as exc:
        message = str(exc)
        for lib, cli in _OPTION_WORDS:
            message = message.replace(lib, cli)
        raise ValueError(message) from None


def _timing(text: str | None):
    """The turntable of ``--timing rate,accel,dwell`` (deg/s, deg/s^2, s), default if None."""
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
    with renamed(_TIMING):
        return Turntable.from_degrees(rate, accel, dwell)


def _checked(args, nav: bool) -> None:
    """The checks of the counts and bounds (the constraints check the rest)."""
    if not nav:
        for opt, name, default in _NAV_DEFAULTS:
            if getattr(args, name) != default:
                raise ValueError(f"{opt} applies to the navigation objectives only "
                                 f"({', '.join(_NAV_CHOICES)}), not to --objective "
                                 f"{args.objective}")
    positive_integer(args.top, "--top")
    positive_integer(args.limit, "--limit")
    finite_number(args.max_angle, "--max-angle")
    for name in ("max_candidates", "positions", "block", "dwell_block", "max_run", "sample"):
        if getattr(args, name) is not None:
            positive_integer(getattr(args, name), "--" + name.replace("_", "-"))
    for name in ("odd", "odd_min", "odd_max", "rerank", "seed"):
        if getattr(args, name) is not None:
            nonnegative_integer(getattr(args, name), "--" + name.replace("_", "-"))
    if args.objective == "nav-24h" and args.rerank == 0:
        raise ValueError("--rerank must be at least 1 with --objective nav-24h (it ranks the "
                         "best candidates by the 24 h model), got 0")


def run(args) -> int:
    """Run the search and print the best schemes."""
    from ..sensors import PRESETS
    from ..studies.search import residual_objectives, scheme_search

    objectives = residual_objectives()
    if args.objective not in objectives and args.objective not in _NAV_CHOICES:
        raise ValueError(f"--objective must be one of "
                         f"{', '.join(sorted(objectives) + list(_NAV_CHOICES))}; got "
                         f"{args.objective!r}")
    nav = args.objective in _NAV_CHOICES
    _checked(args, nav)
    cons = _constraints(args)
    if nav:
        turntable = _timing(args.timing)
        if args.errors not in PRESETS:
            raise ValueError(f"--errors must be one of {', '.join(sorted(PRESETS))}; got "
                             f"{args.errors!r}")
    with Progress(args, unit="block", desc="design") as bar:
        def progress(info):
            bar.to(info["done"], info["total"], f"{info['candidates']} candidates")
        res, objective = scheme_search(
            cons, args.objective.replace("-", "_"), limit=args.limit,
            max_candidates=args.max_candidates, force=args.force,
            progress=progress if bar.active and not nav else None,
            **(dict(turntable=turntable, errors=args.errors, rerank=args.rerank,
                    sample=args.sample, seed=args.seed, every_start=args.nav_start == "all")
               if nav else {}))
    out = res.to_json(args.top)
    head = [f"constraints: {out['constraints']}"]
    if not nav:
        head += [f"found {out['found']} ({out['found_is']}) of a raw space of {out['space']} "
                 f"sequences; {out['searched']} partial sequences generated; "
                 f"{out['seconds']:.2f} s",
                 f"objective {args.objective}: {objectives[args.objective]}"]
        keys = [f"{s}_drift_{a}" for s in ("max", "mean") for a in "xyz"]
        table = format_table(
            [[k, *(b["metrics"][key] for key in keys), b["sequence"]]
             for k, b in enumerate(out["best"], start=1)],
            ["rank", *(key.replace("_drift_", " drift ") for key in keys), "sequence"],
            ["count"] + ["norm"] * len(keys) + [None])
    else:
        sampled = out["sampled"]
        head += [f"evaluated {out['found']} admissible sequences ({out['found_is']}"
                 + (f": {sampled['draws']} draws, seed {sampled['seed']}, of "
                    f"{sampled['chains']} chains" if sampled else "")
                 + f"); {out['seconds']:.2f} s",
                 f"objective {objective} (arcsec of equivalent tilt; timing {out['timing']})"]
        keys = ["mean_residual_worst", "mean_residual_worst_starts", "mean_residual_rss",
                "mean_residual_rss_starts", "schuler_periodic"]
        table = format_table(
            [[k, *(b["objectives"][key] for key in keys), b["objectives"].get("nav_24h_m"),
              b["sequence"]] for k, b in enumerate(out["best"], start=1)],
            ["rank", "worst", "worst (starts)", "rss", "rss (starts)", "Schuler", "24 h m",
             "sequence"], ["count"] + ["arcsec"] * 5 + ["m", None])
    emit(out, args.json, "\n".join(head + [table]))
    return 0
