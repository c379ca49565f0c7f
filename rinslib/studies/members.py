"""The census of the reconstruction families: the Section 4 and 5 numbers of every member.

The families (:mod:`rinslib.design.families`) hold every admissible sequence of each option
per reading of its stated properties and per axis assignment. The claims that compare
options (claims 4 and 5) are counted here over the members, **in their own frames**: each
member is computed with the inner axis along y, i.e. with the axes and the IMU's errors
referred to the turntable's own axes. The x family holds the y family's letters, so in its
own frame it is the y family: the two assignments differ by a quarter turn of the whole
turntable about z. For the attitude residuals this is the same as relabelling x and y of the
x-assigned results (:func:`rinslib.claims.verdicts.own_frame`; tested).

* Residuals (:meth:`MemberCensus.residuals`, a census): the maximum and the mean over the
  positions 0..N (1..N for the mean) of |cumulative attitude residual| per axis for unit
  errors on all gyros (drift in eps/omega, scale factor per unit, installation with all six
  misalignments 1), rotation phases only, rate 1: the paper's Section 4 idealisation, as
  :func:`rinslib.modulation.residual_components` computes it. Evaluated for every member at
  once from the move table of the design search (:func:`rinslib.design.movetable.
  move_table`: the end increment of each move, exact to rounding at the stops).
* Velocity (:meth:`MemberCensus.velocity`): the mean over the positions of |east| and |north|
  velocity error for all scale-factor and installation sources summed (unit errors, g = 1,
  rate 1) and whether every scale-factor column is back to zero after a cycle
  (:func:`rinslib.velocity.velocity_components`, about 15 ms per member): a census when
  ``sample`` is None or covers the family, otherwise a seeded sample of ``sample`` members
  drawn uniformly without replacement (``numpy.random.default_rng(seed)``) from the
  readings selected.

Readings: ``"adopted"`` is the reading the project adopted from the text
(:data:`rinslib.design.families.ADOPTED`: Option 4 ``"twice"``, Option 5 ``"A"``); ``"all"``
every reading (the whole family, the sensitivity).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..design.constraints import Constraints, check_constraints
from ..design.families import ADOPTED, family, readings_of
from ..design.movetable import move_table, sequences_to_codes, walk
from ..properties import compensation_period, cyclic_compensation_period
from ..validation import nonnegative_integer, positive_integer

__all__ = ["MemberCensus", "SAMPLE", "SEED"]

SAMPLE = 128
"""Members per option drawn for the velocity numbers (seeded); ``None``: every member."""
SEED = 0
"""Seed of the velocity samples."""
_MOVES_OF = {1: "180", 2: "180", 3: "180", 4: "90", 5: "90"}
"""The move set of each option's letters (half turns A-D or quarter turns E-H)."""


def _select_readings(option: int, readings="adopted") -> tuple:
    """The readings of an option selected by ``"adopted"``, ``"all"`` or a tuple."""
    known = readings_of(option)
    if readings == "adopted":
        return (ADOPTED[option],)
    if readings == "all":
        return known
    out = tuple(readings)
    bad = [r for r in out if r not in known]
    if bad or not out:
        raise ValueError(f"option {option}: readings must be among {known}, got {readings!r}")
    return out


@lru_cache(maxsize=32)
def _members(option: int, reading) -> tuple:
    """The members (inner axis y: the own frame) of one reading, in rank order."""
    return family(option, reading, inner_axis="y").schemes


@lru_cache(maxsize=32)
def _residuals(option: int, reading) -> tuple:
    seqs = [s.letters for s in _members(option, reading)]
    table = move_table(_MOVES_OF[option], "base")
    codes = sequences_to_codes(seqs, table.letters).astype(np.int64)
    a, b, _, _ = walk(table, codes)
    end = table.resid[a, b, codes, -1][:, :, :3]          # (n, N, 3 errors, 3 axes)
    r = np.abs(np.cumsum(end, axis=1))
    mx = np.maximum(r.max(axis=1), 0.0)                     # row 0 of the curve is 0
    return mx, r.mean(axis=1)


@lru_cache(maxsize=4096)
def _velocity_of(scheme) -> tuple:
    from ..modulation import combine_components, metric_summary
    from ..velocity import source_vector, velocity_components

    V, _ = velocity_components(scheme, 1.0, 0.0, 1.0)
    mean = metric_summary(combine_components(V, source_vector("all")))["mean"]
    cols = (source_vector("gyro_scale") != 0) | (source_vector("accel_scale") != 0)
    peak = float(np.abs(V[:, :, cols]).max())
    final = float(np.abs(V[-1][:, cols]).max())
    return tuple(float(x) for x in mean), bool(final <= 1e-9 * max(1.0, peak))


class MemberCensus:
    """The Section 4 and 5 numbers of the family members (module docstring); ``sample`` members
    per option (seeded by ``seed``) for the velocity numbers, None for every member.
    """

    def __init__(self, sample: int | None = SAMPLE, seed: int = SEED):
        self.sample = None if sample is None else positive_integer(sample, "sample")
        self.seed = nonnegative_integer(seed, "seed")

    def members(self, option: int, readings="adopted") -> list:
        """``(reading, scheme)`` of every member of the readings (own frame)."""
        return [(r, s) for r in _select_readings(option, readings) for s in _members(option, r)]

    def size(self, option: int, readings="adopted") -> int:
        """The admissible count of the readings."""
        return sum(len(_members(option, r)) for r in _select_readings(option, readings))

    def residuals(self, option: int, readings="adopted") -> dict:
        """Residual maxima and means of every member (a census): ``max``, ``mean`` (n, 3, 3)
        error types drift, scale, install x axes x, y, z (rad; drift per rad/s at rate 1).
        """
        mx, mn, rd = [], [], []
        for r in _select_readings(option, readings):
            a, b = _residuals(option, r)
            mx.append(a)
            mn.append(b)
            rd += [r] * len(a)
        mx, mn = np.concatenate(mx), np.concatenate(mn)
        return {"max": mx, "mean": mn, "readings": np.array(rd, dtype=object),
                "count": "census", "n": len(mx)}

    def velocity(self, option: int, readings="adopted") -> dict:
        """Velocity means ``mean`` (n, 2) east, north (m/s per unit error, g = 1, rate 1) and
        scale-factor completeness ``sf_complete`` of the members (census or seeded sample).
        """
        mem = self.members(option, readings)
        size = len(mem)
        if self.sample is not None and self.sample < size:
            rng = np.random.default_rng(self.seed)
            idx = np.sort(rng.choice(size, size=self.sample, replace=False))
            mem, count = [mem[i] for i in idx], "seeded sample"
        else:
            count = "census"
        vals = [_velocity_of(s) for _, s in mem]
        return {"mean": np.array([v[0] for v in vals]).reshape(-1, 2),
                "sf_complete": np.array([v[1] for v in vals], bool),
                "readings": np.array([r for r, _ in mem], dtype=object), "count": count,
                "n": len(mem), "size": size, "seed": self.seed}

    def largest_angle_deg(self, option: int, readings="adopted") -> float:
        """The largest |listed cumulative angle| (deg) over the members and both axes."""
        from ..design.movetable import listed_sums

        mem = self.members(option, readings)
        table = move_table(_MOVES_OF[option], "base")
        codes = sequences_to_codes([s.letters for _, s in mem], table.letters)
        return 90.0 * float(np.abs(listed_sums(table, codes)).max())

    def cyclic_periods(self, option: int, readings="adopted") -> np.ndarray:
        """Smallest compensation period over every cut of each member (a census; None: none)."""
        return np.array([cyclic_compensation_period(s)[0] for _, s in
                         self.members(option, readings)], dtype=object)

    def aligned_periods(self, option: int, readings="adopted") -> np.ndarray:
        """Compensation period counted from position 1 of each member (a census)."""
        return np.array([compensation_period(s) for _, s in self.members(option, readings)],
                        dtype=object)

    def relations(self, option: int, relations, readings="adopted") -> np.ndarray:
        """Whether each member (n,) has every listed odd-symmetric relation ``(axis in, axis out,
        center)`` (half-width N/8, the point reading; a census).
        """
        mem = self.members(option, readings)
        table = move_table(_MOVES_OF[option], "base")
        codes = sequences_to_codes([s.letters for _, s in mem], table.letters)
        cons = Constraints(mem[0][1].positions, _MOVES_OF[option],
                           odd_relations=tuple(relations))
        return np.asarray(check_constraints(codes, cons, table), bool)

    def cross_axis_counts(self, option: int, readings="adopted") -> np.ndarray:
        """Odd-symmetric relations across the axes of each member (a census)."""
        from ..design.constraints import odd_counts
        from ..design.movetable import listed_sums

        mem = self.members(option, readings)
        table = move_table(_MOVES_OF[option], "base")
        codes = sequences_to_codes([s.letters for _, s in mem], table.letters)
        n = codes.shape[1]
        return np.asarray(odd_counts(listed_sums(table, codes), max(1, n // 8), True))
