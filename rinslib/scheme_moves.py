"""Moves of a rotation scheme: letters, tokens, the reading rule and the gimbal path.

The building blocks of :class:`rinslib.schemes.Scheme` (which re-exports every name here):
a :class:`Move` turns the IMU about the outer axis (``"z"``, the base z axis) or the inner
axis (``"y"``; the inner axis lies along the base y axis, or along the base x axis for a
scheme with ``inner_axis="x"``, when the outer angle is 0) by a signed angle, then stops.
The paper writes schemes in letters (the conventions chapter, ``book/conventions.md``,
"Frames, letters and readings")::

    A = Z+180, B = Z-180, C = Y+180, D = Y-180, E = Z+90, F = Z-90, G = Y+90, H = Y-90

C, D, G and H are inner-axis moves under either axis assignment; the tokens ``X+90`` etc.
are the inner moves of an x-assigned scheme (:func:`sequence_inner_axis`).
:func:`reading_sign` is the rule that turns a rotation in a reading into a gimbal increment;
:class:`GimbalPath` is the physical gimbal motion of one cycle. Angles are radians inside,
degrees in the letter/token notation.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from .rotations import check_inner_axis, gimbal_dcm
from .validation import finite_number, nonnegative_number

__all__ = ["LETTERS", "READINGS", "STATUSES", "AXES", "Move", "GimbalPath", "parse_sequence",
           "sequence_inner_axis", "reading_sign"]

LETTERS: dict[str, tuple[str, float]] = {
    "A": ("z", 180.0), "B": ("z", -180.0), "C": ("y", 180.0), "D": ("y", -180.0),
    "E": ("z", 90.0), "F": ("z", -90.0), "G": ("y", 90.0), "H": ("y", -90.0),
}
READINGS = ("base", "imu", "gimbal")
STATUSES = ("recovered", "reconstructed", "designed", "user")
AXES = ("z", "y")
"""Move axes: ``"z"`` the outer gimbal axis (base z), ``"y"`` the inner gimbal axis (base y
at alpha = 0, or base x for an x-assigned scheme: the label names the gimbal, not the base
axis)."""
_TOKEN = re.compile(r"^([ZzYyXx])\s*([+-])\s*([0-9]+(?:\.[0-9]*)?|\.[0-9]+)$")  # ASCII digits
_ANGLE_TOL = 1e-9  # rad, tolerance for "alpha is a multiple of 180 deg"


@dataclass(frozen=True)
class Move:
    """One move of a scheme: a rotation about the outer (``z``) or inner (``y``) axis, then a stop.

    Parameters
    ----------
    axis : {"z", "y"}
        The rotation axis, in the scheme's reading: ``"z"`` the outer axis, ``"y"`` the
        inner axis (base x for a scheme with ``inner_axis="x"``; :data:`AXES`).
    angle : float
        Signed rotation angle (rad), in the scheme's reading; finite and non-zero.
    dwell : float or None
        Dwell after the move (s), >= 0; ``None`` means "the turntable's default dwell".

    Raises
    ------
    ValueError
        If ``axis`` is not ``"z"`` or ``"y"``, ``angle`` is not a finite non-zero number, or
        ``dwell`` is not a finite number >= 0.
    """

    axis: str
    angle: float
    dwell: float | None = None

    def __post_init__(self):
        if self.axis not in AXES:
            raise ValueError(f"move axis must be 'z' (outer) or 'y' (inner; an x-assigned "
                             f"scheme keeps 'y' and sets inner_axis='x'), got {self.axis!r}")
        a = finite_number(self.angle, "move angle")
        if a == 0.0:
            raise ValueError("move angle must be non-zero")
        object.__setattr__(self, "angle", a)
        if self.dwell is not None:
            object.__setattr__(self, "dwell", nonnegative_number(self.dwell, "move dwell (s)"))

    @property
    def angle_deg(self) -> float:
        """The signed angle in degrees.

        Returns
        -------
        float
            ``angle`` (rad) converted to deg.
        """
        return math.degrees(self.angle)

    @property
    def letter(self) -> str | None:
        """The paper's letter for this move (``A`` = Z+180 ... ``H`` = Y-90).

        Returns
        -------
        str or None
            The letter of :data:`LETTERS` with this axis and angle (to 1e-9 deg), or
            ``None`` if the move has none.
        """
        for letter, (axis, deg) in LETTERS.items():
            if axis == self.axis and abs(self.angle_deg - deg) < 1e-9:
                return letter
        return None

    @property
    def token(self) -> str:
        """The move as an axis token, e.g. ``"Z+90"`` or ``"Y-180"``.

        Returns
        -------
        str
            Upper-case axis, sign and ``|angle|`` in degrees (up to 10 significant digits).
        """
        deg = self.angle_deg
        text = f"{abs(deg):.10g}"
        return f"{self.axis.upper()}{'+' if deg > 0 else '-'}{text}"


def parse_sequence(text: str) -> list[Move]:
    """Parse a sequence in letters (``"A D A D ..."``, ``"ADAD"``) or tokens (``"Z+90 Y-180"``).

    Parameters
    ----------
    text : str
        Tokens separated by white space, commas or semicolons. A token is either a run of
        letters A-H (:data:`LETTERS`) or an axis token: ``Z`` or ``Y``, a sign and an angle
        in degrees with ASCII digits (``"Z+90"``, ``"y-45.5"``). Case does not matter, for
        letters and tokens alike. ``X`` tokens are inner moves, as ``Y`` tokens are (a
        sequence naming its inner axis x: :func:`sequence_inner_axis`).

    Returns
    -------
    list of Move
        The moves in order, angles in rad, ``dwell`` None (the turntable's default); inner
        moves have axis ``"y"`` (:data:`AXES`).

    Raises
    ------
    ValueError
        If ``text`` is not a string, a token has a zero angle, a token is neither a letter
        string nor an axis token (the first such token is named), or there is no move.
    """
    if not isinstance(text, str):
        raise ValueError(f"a scheme sequence must be a string, got {type(text).__name__}")
    moves: list[Move] = []
    for i, tok in enumerate(t for t in re.split(r"[\s,;]+", text.strip()) if t):
        m = _TOKEN.match(tok)
        if m:
            sign = 1.0 if m.group(2) == "+" else -1.0
            deg = sign * float(m.group(3))
            if deg == 0:
                raise ValueError(f"token {i + 1} {tok!r}: zero angle")
            axis = "z" if m.group(1) in "Zz" else "y"
            moves.append(Move(axis, math.radians(deg)))
        elif re.fullmatch(r"[A-Ha-h]+", tok):
            for letter in tok.upper():
                axis, deg = LETTERS[letter]
                moves.append(Move(axis, math.radians(deg)))
        else:
            raise ValueError(
                f"token {i + 1} {tok!r} is neither a letter A-H nor an axis token like "
                "'Z+90', 'Y-180' or 'X+90'")
    if not moves:
        raise ValueError("empty scheme: the sequence has no moves")
    return moves


def sequence_inner_axis(text: str) -> str | None:
    """The inner axis a sequence names by its axis tokens.

    Parameters
    ----------
    text : str
        A sequence as :func:`parse_sequence` reads it.

    Returns
    -------
    str or None
        ``"x"`` if it has ``X`` tokens, ``"y"`` if it has ``Y`` tokens, ``None`` if it has
        neither (letters and ``Z`` tokens name no inner axis).

    Raises
    ------
    ValueError
        If ``text`` is not a string or has both ``X`` and ``Y`` tokens (the first token of
        the second kind is named).
    """
    if not isinstance(text, str):
        raise ValueError(f"a scheme sequence must be a string, got {type(text).__name__}")
    seen = None
    for i, tok in enumerate(t for t in re.split(r"[\s,;]+", text.strip()) if t):
        m = _TOKEN.match(tok)
        if not m or m.group(1) in "Zz":
            continue
        ax = m.group(1).lower()
        if seen is not None and ax != seen:
            raise ValueError(f"token {i + 1} {tok!r}: a sequence has X or Y inner moves, not "
                             "both (the inner axis lies along base y or base x)")
        seen = ax
    return seen


@dataclass(frozen=True)
class GimbalPath:
    """The physical gimbal motion of a scheme (one cycle of N moves, from its start).

    Built by :meth:`rinslib.schemes.Scheme.gimbal_path`; ``C_p^b = gimbal_dcm(alpha, beta,
    inner_axis)`` (:func:`rinslib.rotations.gimbal_dcm`).

    Parameters
    ----------
    axis : numpy.ndarray of int, shape (N,)
        Gimbal axis of each move: 0 = outer (alpha, about base z), 1 = inner (beta).
    delta : numpy.ndarray of float, shape (N,)
        Signed gimbal-angle increment of each move (rad).
    alpha, beta : numpy.ndarray of float, shape (N+1,)
        Unwrapped outer and inner gimbal angles (rad) at the start of the cycle (index 0)
        and after every move j = 1..N of the cycle.
    inner_axis : {"y", "x"}
        The axis assignment (:data:`rinslib.rotations.INNER_AXES`).
    order : numpy.ndarray of int, shape (N,), or None
        Index into the scheme's catalogued moves of each move of this cycle: ``0..N-1`` for
        start 1 (``None`` means that), ``K-1, ..., N-1, 0, ..., K-2`` for start K.
    """

    axis: np.ndarray
    delta: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    inner_axis: str = "y"
    order: np.ndarray | None = None

    def __post_init__(self):
        check_inner_axis(self.inner_axis)
        if self.order is None:
            object.__setattr__(self, "order", np.arange(len(self.delta)))

    @property
    def positions(self) -> int:
        """The number of moves (positions) N of the cycle.

        Returns
        -------
        int
            ``len(delta)``.
        """
        return len(self.delta)

    def stop_dcm(self) -> np.ndarray:
        """The attitude ``C_p^b`` at the stops j = 1..N of the cycle.

        Returns
        -------
        numpy.ndarray
            Shape (N, 3, 3); maps vectors from the IMU frame p to the carrier frame b
            (:func:`rinslib.rotations.gimbal_dcm` with the path's ``inner_axis``).
        """
        return gimbal_dcm(self.alpha[1:], self.beta[1:], self.inner_axis)

    def phased(self, start: int) -> "GimbalPath":
        """The same repeated motion, one cycle read from the start of move ``start``.

        The cycle repeats its gimbal increments (as :class:`rinslib.turntable.Trajectory`
        does), so the moves ``1..start-1`` of the phased cycle are those of the next
        catalogued cycle: their angles are the catalogued ones plus the cycle increment
        ``(alpha_N - alpha_0, beta_N - beta_0)``.

        Parameters
        ----------
        start : int
            The move (1..N) at which the cycle begins; 1 returns the path itself.

        Returns
        -------
        GimbalPath
            Rolled axes and increments, angles from ``alpha_{start-1}``, ``order``
            composed with this path's.

        Raises
        ------
        ValueError
            If ``start`` is not an integer 1..N.
        """
        n = self.positions
        if isinstance(start, bool) or not isinstance(start, (int, np.integer)) or not 1 <= start <= n:
            raise ValueError(f"start must be a position 1..{n}, got {start!r}")
        k0 = int(start) - 1
        if k0 == 0:
            return self
        da, db = self.alpha[-1] - self.alpha[0], self.beta[-1] - self.beta[0]
        alpha = np.concatenate([self.alpha[k0:], self.alpha[1:k0 + 1] + da])
        beta = np.concatenate([self.beta[k0:], self.beta[1:k0 + 1] + db])
        return GimbalPath(axis=np.roll(self.axis, -k0), delta=np.roll(self.delta, -k0),
                          alpha=alpha, beta=beta, inner_axis=self.inner_axis,
                          order=np.roll(self.order, -k0))


def _multiple_of_pi(angle: float) -> int | None:
    """Return +1 if angle = 0 mod 2 pi, -1 if angle = pi mod 2 pi, else None."""
    r = math.remainder(angle, 2 * math.pi)
    if abs(r) < _ANGLE_TOL:
        return 1
    if abs(abs(r) - math.pi) < _ANGLE_TOL:
        return -1
    return None


def reading_sign(reading: str, axis: str, alpha: float, beta: float) -> int | None:
    """The reading rule: the sign with which a rotation in ``reading`` turns its gimbal.

    A rotation by ``t`` about ``axis`` in ``reading``, made at gimbal angles (alpha, beta),
    is the gimbal increment ``s * t`` of alpha (``axis="z"``) or beta (``axis="y"``).
    s = +-1 is its own inverse, so it also converts gimbal increments back. The identities
    (the conventions chapter, ``book/conventions.md``, "Frames, letters and readings"):

    ``imu``: Rz(a) Ry(b) Rz(t) = Rz(a + t) Ry(b) at b = 0 and Rz(a - t) Ry(b) at b = 180 deg.
    ``base``: Ry(t) Rz(a) Ry(b) = Rz(a) Ry(b + t) at a = 0 and Rz(a) Ry(b - t) at a = 180 deg.
    A ``z`` rotation in ``base`` and a ``y`` rotation in ``imu`` are always s = +1, and so is
    every ``gimbal`` rotation. The rule is the same for an x-assigned scheme (``y`` = the
    inner axis, base x at alpha = 0): conjugating by ``T = Rz(-90 deg)`` maps the identities
    with ``Ry`` onto the same identities with ``Rx``, so realisability does not depend on the
    axis assignment.

    Parameters
    ----------
    reading : {"base", "imu", "gimbal"}
        The reading of the rotation.
    axis : {"z", "y"}
        The rotation axis in that reading.
    alpha, beta : float
        Outer and inner gimbal angles (rad) at which the rotation is made.

    Returns
    -------
    int or None
        +1 or -1, or ``None`` if the gimbal cannot make the rotation (a ``z`` rotation in
        ``imu`` needs beta = 0 or 180 deg, a ``y`` rotation in ``base`` needs alpha = 0 or
        180 deg, modulo 360 deg, to 1e-9 rad).
    """
    if axis == "z":
        return _multiple_of_pi(beta) if reading == "imu" else 1
    return _multiple_of_pi(alpha) if reading == "base" else 1
