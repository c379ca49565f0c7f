"""The paper's axis-pattern and period statements, tested on every reconstruction.

The paper (Chen et al. 2026) gives its residual figures as curves only, but its Section 4
prose states *which axes* have equal maxima, and Section 5 states a period ratio. They
decide questions the letters leave open, above all the axis assignment
(:attr:`rinslib.schemes.Scheme.inner_axis`: the turntable's inner axis along base y or
base x at alpha = 0). This module formalises them (:data:`AXIS_STATEMENTS`,
:data:`PERIOD_STATEMENT`) and states the axis decisions taken from them
(:data:`AXIS_DECISIONS`); :mod:`rinslib.studies.census` evaluates them on the
reconstruction families (:mod:`rinslib.design.families`) under both axis assignments and
the three letter readings ``base``, ``imu`` and ``gimbal``.

The maxima (:func:`axis_maxima`) are those of :func:`rinslib.modulation.residual_curves`
for a unit error on all three gyros (drift in units of eps/omega, scale factor per unit,
installation with all six misalignments 1), rate 1, no dwell, sampled after every position
(the paper's figures are indexed by position), per ENU axis x, y, z (frame n = b at rest).
"Equal" is equal to 1e-6 relative (the maxima are exact multiples of 1 and pi, so a
difference is never small); "0" is below 1e-9.

Statements (Section 4; "[24]" = Option 2, "32" = Option 4, "64" = Option 5)
--------------------------------------------------------------------------
* 4.1 drift: for [24] the y maximum differs from x and z, which are equal; for 32 and 64
  x differs, y equals z; and both schemes have the same maxima on all three axes.
* 4.2 scale factor: for [24] the y maximum is 0 and x equals z; for 32 and 64 y equals z,
  with the same value for both.
* 4.3 installation: for [24] x equals z and y differs; for 32 and 64 x differs, y equals z,
  with the same maxima for both.
The pattern statements of one scheme are *decisive* for its axis assignment; the
"same maxima for 32 and 64" statements are the paper's claim 4 (tested by the claims, not
used to choose a reconstruction).

Section 5: "the rotation period for the 32-position scheme is twice that of the
64-position scheme": the smallest compensation period over every cut of the repeated cycle
(:func:`rinslib.properties.cyclic_compensation_period`) of Option 4 is twice that of
Option 5. It does not depend on the axis assignment (the cancellation sums transform with
``T = Rz(-90 deg)`` and vanish together).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from .closed_forms import ERRORS, unit_error_vector
from .modulation import combine_components, residual_components
from .schemes import READINGS, Scheme

__all__ = ["AXIS_STATEMENTS", "PERIOD_STATEMENT", "AXIS_DECISIONS", "axis_maxima",
           "statement_holds", "letter_maxima", "meets_patterns"]

_RELATIVE_TOLERANCE = 1e-6
"""Relative tolerance of "equal" between two maxima."""


def _eq(a: float, b: float) -> bool:
    return abs(a - b) <= _RELATIVE_TOLERANCE * max(1.0, abs(a), abs(b))


def _pattern_24_drift(m):
    x, y, z = m
    return _eq(x, z) and not _eq(y, x)


def _pattern_3264_xdiff(m):
    x, y, z = m
    return _eq(y, z) and not _eq(x, y)


def _pattern_24_scale(m):
    x, y, z = m
    return abs(y) < 1e-9 and _eq(x, z)


def _pattern_3264_scale(m):
    return _eq(m[1], m[2])


#: The Section 4 statements: ``id``, ``section``, ``error``, ``options`` (one option: a
#: pattern of that scheme; two: the same maxima for both on ``axes``), ``text``,
#: ``decisive`` (used for the axis decision) and ``test`` (of the (3,) maxima x, y, z).
AXIS_STATEMENTS = (
    dict(id="4.1-[24]", section="4.1", error="drift", options=(2,), decisive=True,
         text="[24]: the maximum drift residual on y differs from x and z, which are equal",
         test=_pattern_24_drift),
    dict(id="4.1-32", section="4.1", error="drift", options=(4,), decisive=True,
         text="32-position: the maximum drift residual on x differs, y equals z",
         test=_pattern_3264_xdiff),
    dict(id="4.1-64", section="4.1", error="drift", options=(5,), decisive=True,
         text="64-position: the maximum drift residual on x differs, y equals z",
         test=_pattern_3264_xdiff),
    dict(id="4.1-same", section="4.1", error="drift", options=(4, 5), axes=(0, 1, 2),
         decisive=False,
         text="32 and 64: the same maximum drift residual on all three axes"),
    dict(id="4.2-[24]", section="4.2", error="scale", options=(2,), decisive=True,
         text="[24]: the maximum scale-factor residual on y is 0, x equals z",
         test=_pattern_24_scale),
    dict(id="4.2-32", section="4.2", error="scale", options=(4,), decisive=True,
         text="32-position: the maximum scale-factor residual on y equals z",
         test=_pattern_3264_scale),
    dict(id="4.2-64", section="4.2", error="scale", options=(5,), decisive=True,
         text="64-position: the maximum scale-factor residual on y equals z",
         test=_pattern_3264_scale),
    dict(id="4.2-same", section="4.2", error="scale", options=(4, 5), axes=(1, 2),
         decisive=False,
         text="32 and 64: the same maximum scale-factor residual on y and z"),
    dict(id="4.3-[24]", section="4.3", error="install", options=(2,), decisive=True,
         text="[24]: the maximum installation residual on x equals z, y differs",
         test=_pattern_24_drift),
    dict(id="4.3-32", section="4.3", error="install", options=(4,), decisive=True,
         text="32-position: the maximum installation residual on x differs, y equals z",
         test=_pattern_3264_xdiff),
    dict(id="4.3-64", section="4.3", error="install", options=(5,), decisive=True,
         text="64-position: the maximum installation residual on x differs, y equals z",
         test=_pattern_3264_xdiff),
    dict(id="4.3-same", section="4.3", error="install", options=(4, 5), axes=(0, 1, 2),
         decisive=False,
         text="32 and 64: the same maximum installation residual on all three axes"),
)

PERIOD_STATEMENT = ("5: the rotation period of the 32-position scheme is twice that of the "
                    "64-position scheme (smallest compensation period over all cuts of the "
                    "repeated cycle: Option 4 = 2 x Option 5)")
"""The Section 5 statement as formalised here."""

#: The axis assignment adopted per option, with the reason (a reconstruction decision).
AXIS_DECISIONS = {
    1: ("y", "recovered sequence; no axis statement concerns ref [20]"),
    2: ("x", "the three Section 4 patterns of [24] (drift: y differs, x = z; scale factor: "
             "y = 0, x = z; installation: x = z, y differs) hold with the inner axis along x "
             "for the representative, and the scale-factor and installation patterns for "
             "every member of the Option 2 family; with it along y no member meets them "
             "(letters read as base rotations)"),
    3: ("y", "the text states no axis pattern for ref [25]: the project default is kept"),
    4: ("y", "the Section 4 patterns of the 32-position scheme (drift and installation: x "
             "differs, y = z; scale factor: y = z) hold with the inner axis along y for the "
             "representative, and the scale-factor and installation patterns for every "
             "member; with it along x no member meets them (letters read as base rotations)"),
    5: ("y", "the Section 4 patterns of the 64-position scheme (drift and installation: x "
             "differs, y = z; scale factor: y = z) hold with the inner axis along y for "
             "every member of the adopted reading A; with it along x no member of any "
             "reading meets them (letters read as base rotations)"),
}


@lru_cache(maxsize=65536)
def _maxima_of(letters: str, reading: str, axis: str):
    try:
        s = Scheme.from_sequence(letters, reading=reading, inner_axis=axis)
    except ValueError:
        return None     # not realisable by the gimbal in this reading
    R = residual_components(s)
    return tuple(tuple(float(v) for v in
                       np.abs(combine_components(R, unit_error_vector(e))).max(axis=0))
                 for e in ERRORS)


def letter_maxima(letters: str, reading: str = "base", inner_axis: str = "y") -> dict | None:
    """:func:`axis_maxima` of a letter string in ``reading`` and ``inner_axis`` (cached; None when
    not realisable in the reading).
    """
    if reading not in READINGS:
        raise ValueError(f"unknown reading {reading!r}; known: {', '.join(READINGS)}")
    m = _maxima_of(" ".join(str(letters).split()), reading, inner_axis)
    return None if m is None else {e: np.array(v) for e, v in zip(ERRORS, m)}


def axis_maxima(scheme: Scheme, reading: str | None = None,
                inner_axis: str | None = None) -> dict | None:
    """Maximum |cumulative attitude residual| per ENU axis for the three unit errors.

    ``{"drift", "scale", "install"}`` -> (3,) maxima x, y, z over positions 0..N of
    :func:`rinslib.modulation.residual_curves` (rate 1 rad/s, no dwell; drift in eps/omega,
    scale factor per unit, installation per rad) of the scheme's letters re-read in ``reading``
    with ``inner_axis`` (defaults the scheme's); None when the gimbal cannot perform them.
    """
    if scheme.letters is None:
        raise ValueError(f"scheme {scheme.name!r} has moves without a letter")
    reading = scheme.reading if reading is None else reading
    if reading not in READINGS:
        raise ValueError(f"unknown reading {reading!r}; known: {', '.join(READINGS)}")
    return letter_maxima(scheme.letters, reading, inner_axis or scheme.inner_axis)


def statement_holds(statement: dict, maxima, other=None) -> bool:
    """Whether one Section 4 statement holds on :func:`axis_maxima` of its option (and of the
    second option, ``other``, for the "same maxima" statements).
    """
    m = maxima[statement["error"]]
    if len(statement["options"]) == 1:
        return bool(statement["test"](m))
    o = other[statement["error"]]
    return all(_eq(m[i], o[i]) for i in statement["axes"])


def _decisive_statements(option: int) -> tuple:
    """The decisive Section 4 pattern statements about one option alone."""
    return tuple(s for s in AXIS_STATEMENTS if s["decisive"] and s["options"] == (option,))


def meets_patterns(scheme: Scheme, option: int, reading: str = "base",
                   inner_axis: str | None = None) -> bool | None:
    """Whether a scheme meets every decisive Section 4 pattern statement of ``option`` (True for
    options without any; None when the letters are not realisable in ``reading``).
    """
    m = axis_maxima(scheme, reading, inner_axis)
    if m is None:
        return None
    return all(statement_holds(st, m) for st in _decisive_statements(option))
