"""Scheme design: a constrained, exhaustive search over dual-axis rotation schemes.

The paper's 64-position sequence (its Table 2) and the 16-position sequence of its ref [25]
(Option 3) are not public. Instead of guessing one, this package enumerates **every** letter
sequence that meets a stated set of constraints (:class:`Constraints`), says how many there
are, evaluates them on the modulation metrics (:mod:`rinslib.design.objectives`) and ranks
them by a stated objective.

Search space: sequences of ``positions`` moves of a move set (``"90"``: E/F/G/H, ``"180"``:
A/B/C/D, ``"both"``) in a reading (default ``base``: a y move only at alpha = 0 or 180 deg;
book/conventions.md, "Frames, letters and readings"), from alpha = beta = 0 with zero listed
sums. Every move is a multiple of a quarter turn, so the state is ``(a, b, cz, cy)``: gimbal
alpha, beta in quarter turns mod 4 and the pair of listed running sums (the paper's cumulative
angle) in quarter turns. A block "cancels" ``"full"`` (drift over stops and moves,
scale-factor and installation terms: :func:`rinslib.properties.compensation_period`) or
``"dwell"`` (the stop orientations: :func:`rinslib.properties.dwell_balance_period`).

Method: each move's contribution depends only on ``(a, b, letter)`` and is tabulated once
(:class:`MoveTable`); every entry is exactly ``p + q pi/2`` with small integers, reduced to a
random 64-bit *linear* hash, so a sequence's hash is the wrapping sum of its moves' hashes and
"the block cancels" is "its hash is 0" (re-checked on the integers). Blocks are enumerated by
meet in the middle (half-blocks joined on ``h_first + h_second = 0``) and chained state by
state; the sign symmetries (E<->F, A<->B; G<->H, C<->D) cut the space to a quarter, expanded
at the end. :func:`estimate_search` counts the work by a dynamic programme before anything is
enumerated; :func:`search` refuses with :class:`rinslib.validation.ResourceLimitError` beyond
the memory budget or ``max_candidates`` unless ``force=True``.

The reconstruction families (every admissible sequence per reading and axis assignment) are in
:mod:`rinslib.design.families`, the navigation objectives in :mod:`rinslib.design.navigation`
and :mod:`rinslib.design.navsearch`.
"""
from .blocks import offset_block_sequences
from .constraints import Constraints, cancelling_offsets, check_constraints, odd_counts
from .movetable import (AXES3, ERROR_TYPES, MoveTable, codes_to_sequences, listed_sums,
                        move_table, sequences_to_codes, walk)
from .objectives import (OBJECTIVES, candidate_metrics, metrics_array, metrics_dict,
                         objective_value, rank_order)
from .reconstruct import (FIG5_RELATIONS, OPTION3, OPTION5, OPTION5_DWELL, reconstruct,
                          save_to_catalogue)
from .search import Infeasible, SearchResult, clear_search_cache, estimate_search, search

__all__ = [
    "ERROR_TYPES", "AXES3", "MoveTable", "move_table", "sequences_to_codes",
    "codes_to_sequences", "walk", "listed_sums",
    "Constraints", "check_constraints", "odd_counts", "cancelling_offsets",
    "offset_block_sequences",
    "SearchResult", "Infeasible", "search", "clear_search_cache", "estimate_search",
    "OBJECTIVES", "metrics_array", "metrics_dict", "candidate_metrics", "objective_value",
    "rank_order",
    "OPTION3", "OPTION5", "OPTION5_DWELL", "FIG5_RELATIONS", "reconstruct", "save_to_catalogue",
]
