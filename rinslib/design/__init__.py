"""Scheme design: a constrained, exhaustive search over dual-axis rotation schemes.

The paper's 64-position sequence (its Table 2) and the 16-position sequence of its ref [25]
(Option 3) are not public. Instead of guessing one, this package enumerates **every** letter
sequence that meets a stated set of constraints, says how many there are, evaluates them on
the modulation metrics and ranks them by a stated objective.

Search space
------------
Sequences of ``positions`` moves taken from a move set (``"90"``: E/F/G/H, ``"180"``:
A/B/C/D, ``"both"``), in a reading (default ``base``: a y move is only possible at
alpha = 0 or 180 deg, the conventions chapter, book/conventions.md,
"Frames, letters and readings"), starting from alpha = beta = 0 with zero
listed sums. Every move is a multiple of a quarter turn, so the gimbal state is
``(a, b)`` = (alpha, beta) in quarter turns mod 4, and the paper's cumulative angle is the
pair of listed running sums ``(cz, cy)`` in quarter turns. The search state is
``(a, b, cz, cy)``.

Constraints (:class:`Constraints`, each optional)
-------------------------------------------------
* ``max_angle_deg``: |listed running sum| <= bound on both axes at every position (the
  paper's "maximum cumulative rotation angle").
* ``closed``: the cycle returns the IMU to its start orientation **and** the listed sums
  return to zero (so that the repeated cycle keeps the bound).
* ``block`` with ``block_cancels``: every aligned block of ``block`` positions cancels
  ``"full"`` (drift over stops and moves, scale-factor and installation terms, exactly
  :func:`rinslib.properties.compensation_period`) or ``"dwell"`` (the stop orientations
  only, :func:`rinslib.properties.dwell_balance_period`).
* ``cycle_cancels``: the whole cycle cancels the full set of terms.
* ``distinct_stops``: every block stops once at each of the 16 gimbal orientations.
* alternation rules: ``max_run`` (at most this many consecutive moves about one axis),
  ``reciprocating`` (consecutive moves about the same axis have opposite senses),
  ``no_reversal`` (a move never undoes the move just before it).
* ``odd_min`` / ``odd_max``: bounds on :func:`rinslib.properties.odd_symmetry_count`
  (``odd_cross_axis_only`` selects the cross-axis count).
* ``exclude_blocks_of``: reference schemes whose ``block``-blocks, and their mirror images
  (z sense reversed, y sense reversed, both, time reversed), compared as physical gimbal
  increments, may not appear as a block of the result (the paper's "not merely a
  permutation of the 16- or 32-position sequences").

Method
------
Each move's contribution depends only on the gimbal state and the move, so it is
tabulated once per ``(a, b, letter)`` (:class:`MoveTable`): the stop orientation, the drift
integral ``J``, the scale-factor/installation tensor ``K`` (from
:func:`rinslib.quadrature.move_integrals`, or from the closed forms
:func:`rinslib.closed_forms.move_integrals` when ``source="modulation"``) and the residual increments used by the metrics. For quarter-turn
moves every entry is exactly ``p + q pi/2`` with small integers ``p, q``; the tables store
these integers and reduce each term vector to a random 64-bit *linear* hash, so the hash of
a sequence is the (wrapping) sum of its moves' hashes and "the block cancels" is
"the block's hash is 0". Blocks are enumerated by **meet in the middle**: all half-blocks
from the block's start state, all half-blocks from every middle state, joined on
``h_first + h_second = 0`` (exactness is then re-checked on the integers). Blocks are chained
state by state (partial sequences that end in the same state are merged; with ``closed``
the last block must return to the start state). The space is symmetric under z-sense reversal (E<->F, A<->B)
and y-sense reversal (G<->H, C<->D): the search keeps only sequences whose first z move has
the positive sense and whose first y move has the positive sense (a quarter of the space)
and expands the orbits at the end, since the odd-symmetry count and the metrics are not
invariant under a single-axis flip. :class:`SearchResult` reports the size of the raw space
(number of sequences of the move set with the bound, from a dynamic programme), the number
of partial sequences generated, the number admitted and the time.

Work bound: :func:`estimate_search` counts the half-block paths by a dynamic programme
before anything is enumerated; :func:`search` refuses with
:class:`rinslib.validation.ResourceLimitError` (naming the estimate) when an enumeration,
a join or a chaining step would exceed the memory budget (8 GiB) or ``max_candidates``,
unless ``force=True``; ``progress`` reports the chaining; ``limit`` only cuts how many
of the ranked sequences are returned (``found`` counts them all).

Metrics (:func:`candidate_metrics`)
-----------------------------------
Per error type and IMU axis, the cumulative attitude residual of the rotation phases
(sign dropped, Earth rate ignored; unit errors on all three gyros):
``drift``: ``sum int C_p^b dtheta (1,1,1)`` (unit: eps / omega, rad per rad/s of rate);
``scale``: ``sum int C_p^b diag(omega) dt`` (unit: rad per unit scale factor);
``install``: ``sum int C_p^b A omega dt`` with all six misalignments 1
(``A = ones - I``; unit: rad per rad); ``dwell``: ``sum C_stop (1,1,1)`` over the stops
(unit: eps * T_dwell). ``max`` is over the whole curve (each move sampled
at the stop exactly and at 7 interior points in single precision: a quarter-turn
sinusoid is resolved to < 0.5 %), ``mean`` the average of |residual|
over the stops (positions), as in the paper's position-indexed figures.

Modules
-------
``movetable``    the per-``(a, b, letter)`` move table, codes, gimbal walk, listed sums
``constraints``  :class:`Constraints`, :func:`check_constraints`, forbidden blocks, local checks
``blocks``       block enumeration by meet in the middle, blocks cut at an offset
``search``       chaining, :func:`search`, :class:`SearchResult`, :class:`Infeasible`
``objectives``   metric arrays, objective values, velocity objectives, ranking
``reconstruct``  the reconstructions of Options 3 and 5, catalogue entries
``families``     every admissible reconstruction of each option per reading and axis
                 assignment (``rinslib.design.families.family``; import the module, the
                 package does not re-export it)

The chapter studies built on the search are in :mod:`rinslib.report.design`.
"""
from .blocks import (EnumerationStats, blocks_from, estimate_blocks, offset_block_sequences,
                     path_counts, state_key)
from .constraints import (Constraints, cancelling_offsets, check_constraints, forbidden_blocks,
                          local_rules_ok, odd_counts)
from .movetable import (AXES3, ERROR_TYPES, MOVE_SETS, QUARTER, SAMPLES, MoveTable,
                        codes_to_sequences, gimbal_codes, letters_of, listed_sums, move_table,
                        quarter_turn_sign, sequences_to_codes, walk)
from .objectives import (OBJECTIVES, VELOCITY_OBJECTIVES, candidate_metrics, metrics_array,
                         metrics_dict, objective_value, rank_order, velocity_array)
from .reconstruct import (FIG5_RELATIONS, OPTION3, OPTION5, OPTION5_DWELL,
                          RECONSTRUCTION_OBJECTIVE, catalogue_csv, reconstruct,
                          reconstructed_scheme, save_to_catalogue)
from .search import (Infeasible, SearchResult, check_closed, clear_search_cache,
                     estimate_search, orbit, search, space_size)

__all__ = [
    "MOVE_SETS", "ERROR_TYPES", "AXES3", "QUARTER", "SAMPLES", "MoveTable", "move_table",
    "letters_of", "quarter_turn_sign", "sequences_to_codes", "codes_to_sequences", "walk",
    "listed_sums", "gimbal_codes",
    "Constraints", "check_constraints", "forbidden_blocks", "odd_counts", "local_rules_ok",
    "cancelling_offsets",
    "EnumerationStats", "state_key", "blocks_from", "offset_block_sequences",
    "path_counts", "estimate_blocks",
    "SearchResult", "Infeasible", "search", "clear_search_cache", "space_size", "orbit",
    "check_closed", "estimate_search",
    "OBJECTIVES", "VELOCITY_OBJECTIVES", "metrics_array", "metrics_dict", "candidate_metrics",
    "velocity_array", "objective_value", "rank_order",
    "OPTION3", "OPTION5", "OPTION5_DWELL", "RECONSTRUCTION_OBJECTIVE", "FIG5_RELATIONS",
    "reconstruct", "reconstructed_scheme", "catalogue_csv", "save_to_catalogue",
]
