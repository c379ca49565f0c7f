"""The reconstructions of Options 3 and 5 and the catalogue entries of found schemes.

The paper's 64-position sequence (its Table 2) and the 16-position sequence of its ref [25]
(Option 3) are not public. :data:`OPTION3` and :data:`OPTION5` formalise the properties the
paper states (book/conventions.md, "Statements a reconstruction must meet"); the rank 1 of
each search is the catalogue's entry, status ``reconstructed``.
"""
from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..catalogue import catalogue as load_catalogue
from ..catalogue import data_dir
from ..schemes import Scheme, scheme_to_csv
from .constraints import Constraints, cancelling_offsets
from .objectives import OBJECTIVES
from .search import SearchResult, search

__all__ = ["OPTION3", "OPTION5", "OPTION5_DWELL", "EXCLUDED_16", "EXCLUDED_32", "FIG5_RELATIONS",
           "reconstruct", "reconstructed_scheme", "catalogue_csv", "save_to_catalogue"]


#: The sequences whose blocks :data:`OPTION3` excludes, frozen as letters (``base``):
#: Option 1 (recovered) and the project's first 16-position Option 2 candidate (the
#: catalogue's Option 2 until the reconstruction families replaced it), so that the
#: constraint set does not move with the catalogue.
EXCLUDED_16 = ("A D A D D A D A B C B C C B C B",
               "A C B D D B C A B D A C C A D B")

#: The sequence whose 16-blocks :data:`OPTION5` and :data:`OPTION5_DWELL` exclude, frozen
#: as letters: the project's first 32-position Option 4 candidate (that Option 2 candidate
#: with every half turn split into two quarter turns).
EXCLUDED_32 = ("E E G G F F H H H H F F G G E E F F H H E E G G G G E E H H F F",)

#: Option 3 (ref [25], 16 positions): "rotation-axis switching" = the axis changes at least
#: every second move (``max_run=2``; strict alternation, ``max_run=1``, is infeasible with
#: full cancellation, see the book); "reciprocating rotation" = each axis swings back and
#: forth between 0 and +-180 deg (the 180-deg bound with 180-deg moves from 0 enforces it;
#: strict sense alternation per axis is infeasible); 180-deg moves A-D like every 16-position
#: scheme of the paper; closed; drift, scale-factor and installation terms cancel over the
#: cycle; not Option 1 or the first Option 2 candidate (:data:`EXCLUDED_16`) or a mirror /
#: relabelling of them.
OPTION3 = Constraints(16, "180", max_run=2, block=16, exclude_blocks_of=EXCLUDED_16)

#: Option 5 (the paper's 64-position scheme): moves E-H; |listed cumulative| <= 180 deg;
#: closed; "full error compensation every 16 positions" = every 16 consecutive positions of
#: the repeated cycle, cut at some position, cancel drift (stops and moves), scale-factor
#: and installation terms (the aligned cut 0 only admits option4's blocks, which the
#: paper excludes); odd-symmetry count (rinslib.properties definition) = 12; "not merely a
#: permutation of the 16- or 32-position sequences" = neither the aligned 16-blocks nor the
#: cancelling ones are 16-blocks of the first Option 4 candidate (:data:`EXCLUDED_32`) or of
#: a mirror / z<->y relabelling of it. (The catalogue's Option 5 is now the representative
#: of the reconstruction families, rinslib.design.families, under the adopted reading.)
OPTION5 = Constraints(64, "90", block=16, block_offset="any", odd_min=12, odd_max=12,
                      exclude_blocks_of=EXCLUDED_32)

#: The alternative reading of Option 5 kept for comparison: aligned 16-blocks balance only
#: the dwell orientations, the whole 64-cycle cancels the rest.
OPTION5_DWELL = Constraints(64, "90", block=16, block_cancels="dwell", odd_min=12, odd_max=12,
                            exclude_blocks_of=EXCLUDED_32)

_RECONSTRUCTION_OBJECTIVE = "paper"
"""The ranking objective of the reconstructions."""

#: the four relations the paper quotes from its Fig. 5 (axis in, axis out, center)
FIG5_RELATIONS = (("z", "y", 18), ("z", "y", 17), ("y", "z", 18), ("y", "z", 17))


def reconstruct(option: int, objective: str = _RECONSTRUCTION_OBJECTIVE,
                **kw) -> SearchResult:
    """Run the documented search for Option 3 or 5.

    Parameters
    ----------
    option : int
        3 (:data:`OPTION3`) or 5 (:data:`OPTION5`).
    objective : str
        Ranking objective (a key of :data:`rinslib.design.OBJECTIVES`).
    **kw
        Further arguments of :func:`rinslib.design.search` (``limit``, ``symmetry``,
        ``source``, ``raise_empty``).

    Returns
    -------
    SearchResult
        The ranked admissible set; its rank 1 is the catalogue's option.
    """
    cons = {3: OPTION3, 5: OPTION5}.get(option)
    if cons is None:
        raise ValueError(f"only options 3 and 5 are reconstructed by search, got {option!r}")
    return search(cons, objective=objective, **kw)


def reconstructed_scheme(result: SearchResult, option: int) -> Scheme:
    """Rank 1 of a :func:`reconstruct` result as the catalogue entry of ``option`` (status
    ``reconstructed``, the source naming the criterion and the number of alternatives).
    """
    names = {3: ("option3", ("redundant-16", "option-3", "o3"),
                 "Chen et al. 2026 ref [25] (Micromachines 2023 14(2) 351, "
                 "doi:10.3390/mi14020351); the sequence is not public."),
             5: ("option5", ("64-position", "option-5", "o5"),
                 "Chen et al. 2026 Table 2 (the paper own 64-position scheme); the sequence is "
                 "not public.")}
    name, aliases, ref = names[option]
    src = (f"{ref} RECONSTRUCTED by the rinslib.design search: {result.found} "
           f"sequences meet [{result.constraints.describe()}]; this is rank 1 by objective "
           f"{result.objective!r} ({OBJECTIVES[result.objective]}); the other "
           f"{result.found - 1} admissible alternatives are listed in the book chapter "
           "Designing a rotation scheme.")
    notes = ("RECONSTRUCTION, not the paper table: one of several sequences that meet every "
             "stated property; the choice among them is by the stated objective.")
    if option == 3:
        notes += (" It is also the representative of the Option 3 reconstruction family "
                  "(rinslib.design.families: rank 1 by the representative rule; the text "
                  "states no axis pattern for ref [25], so the rule's pattern clause is empty); "
                  "axis decision (reconstruction decision): inner axis y, the project default, "
                  "since no statement of the text concerns the axis of ref [25].")
    if result.constraints.block_offset == "any":
        off = cancelling_offsets(result.codes[:1], result.constraints.block, result.table)[0]
        cuts = ", ".join(str(int(o)) for o in np.nonzero(off)[0])
        notes += (f" Its {result.constraints.block}-position blocks cancel fully when the "
                  f"repeated cycle is cut after position(s) {cuts} (so the aligned "
                  "compensation period from position 1 is the whole cycle); the listed "
                  "cumulative angle stays within the bound from position 1.")
    return result.scheme(0, name=name, status="reconstructed", source=src, option=option,
                         aliases=aliases, notes=notes)


def catalogue_csv(scheme: Scheme, name: str | None = None, status: str | None = None,
                  source: str | None = None, option: int | None = None,
                  aliases: tuple[str, ...] | None = None, notes: str | None = None) -> str:
    """The catalogue CSV text of a scheme (:func:`rinslib.schemes.scheme_to_csv`), fields overridden where given.
    """
    kw = {k: v for k, v in dict(name=name, status=status, source=source, option=option,
                                aliases=aliases, notes=notes).items() if v is not None}
    return scheme_to_csv(replace(scheme, **kw))


def save_to_catalogue(scheme, name: str, folder: str | Path | None = None,
                      overwrite: bool = False, **fields) -> Path:
    """Write a scheme into the catalogue, so that ``rinslib.get_scheme(name)`` finds it.

    Parameters
    ----------
    scheme : Scheme or str
        A scheme, or a letter string (read as ``base``, status ``user``).
    name : str
        Catalogue name (letters, digits, ``-``, ``_``, ``.``); the file is ``<name>.csv``.
    folder : str or Path, optional
        Default ``data/schemes`` of :func:`rinslib.catalogue.data_dir`.
    overwrite : bool
        Replace an existing file (else ``ValueError``).
    **fields
        Overrides of ``status``, ``source``, ``option``, ``aliases``, ``notes``.

    Returns
    -------
    Path
        The written file; the catalogue cache is cleared.
    """
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_.-]*", name):
        raise ValueError(f"catalogue name must be letters, digits, '-', '_' or '.', got {name!r}")
    if not isinstance(scheme, Scheme):
        scheme = Scheme.from_sequence(str(scheme), name=name, status="user",
                                      source="rinslib.design.save_to_catalogue")
    folder = Path(folder) if folder is not None else data_dir() / "schemes"
    if not folder.is_dir():
        raise ValueError(f"the catalogue folder {folder} does not exist")
    path = folder / f"{name}.csv"
    if path.exists() and not overwrite:
        raise ValueError(f"{path} exists; pass overwrite=True to replace it")
    path.write_text(catalogue_csv(scheme, name=name, **fields), encoding="utf-8")
    load_catalogue.cache_clear()
    return path
