"""Rotation schemes as data: a cycle of moves in a reading, its axis assignment and start.

A *scheme* is an ordered list of moves (:class:`Move`, read from letters ``A``..``H`` or
axis tokens by :func:`parse_sequence`; the reading rule :func:`reading_sign`; the physical
motion :class:`GimbalPath`). A letter string is not a motion until it says about which axes
its angles are measured; :class:`Scheme` therefore carries a *reading*:

``base``
    rotations about the base-fixed axes (``C_p^b <- R C_p^b``). The project's default for
    the paper's letter strings. An inner move is realisable only when the inner axis lies
    along its base axis (outer angle alpha = 0 or 180 deg).
``imu``
    rotations about the IMU's own current axes (``C_p^b <- C_p^b R``), as PSINS applies
    its schedules. A ``z`` move is realisable only at inner angle beta = 0 or 180 deg.
``gimbal``
    increments of the outer (``z``, alpha) and inner (beta) gimbal angles; always
    realisable.

Two more properties complete the motion:

``inner_axis``
    the axis assignment (:mod:`rinslib.rotations`): the inner axis lies along base ``y``
    (default) or base ``x`` when alpha = 0; ``C_p^b = T Rz(alpha) Ry(beta) T^T`` with
    ``T = I`` or ``Rz(-90 deg)``. The letters C, D, G, H stay inner-axis moves.
``start``
    the cyclic position at which navigation starts (1..N). Start K is the same physical
    trajectory shifted in time by ``t_K``, the time at which move K begins in the
    catalogued timeline: at t = 0 the IMU is at the orientation it has just before move K
    (p does not coincide with b unless K = 1), and the cycle-mean attitude residual
    becomes ``rbar - r(t_K)``. :meth:`Scheme.gimbal_path` returns the cycle from the start.

:meth:`Scheme.gimbal_path` turns any reading into the physical gimbal increments and rejects
moves the gimbal cannot perform; :meth:`Scheme.in_reading` rewrites a scheme in another
reading without changing the motion. Angles are radians inside the library; the
letter/token notation and CSV files use degrees.
"""
from __future__ import annotations

import csv
import io
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from .rotations import INNER_AXES, check_inner_axis, gimbal_dcm
from .validation import finite_number, nonnegative_number, read_text

__all__ = [
    "LETTERS", "READINGS", "STATUSES", "AXES", "Move", "Scheme", "GimbalPath",
    "parse_sequence", "sequence_inner_axis", "load_scheme_csv", "scheme_to_csv",
    "reading_sign", "MAX_FILE_MOVES",
]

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
    """The inner axis a sequence names by its axis tokens."""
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
        """The number of moves (positions) N of the cycle."""
        return len(self.delta)

    def stop_dcm(self) -> np.ndarray:
        """The attitude ``C_p^b`` at the stops j = 1..N of the cycle."""
        return gimbal_dcm(self.alpha[1:], self.beta[1:], self.inner_axis)

    def phased(self, start: int) -> "GimbalPath":
        """The same repeated motion, one cycle read from the start of move ``start``.

        The cycle repeats its gimbal increments (as :class:`rinslib.turntable.Trajectory`
        does), so the moves ``1..start-1`` of the phased cycle are those of the next
        catalogued cycle: their angles are the catalogued ones plus the cycle increment
        ``(alpha_N - alpha_0, beta_N - beta_0)``.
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

MAX_FILE_MOVES = 4096
"""The most moves a scheme file (and an inline sequence at the command line) may hold: the
largest schemes the resource estimates were measured on; longer ones are built in Python."""


@dataclass(frozen=True)
class Scheme:
    """A rotation scheme: moves in a reading, with provenance.

    Parameters
    ----------
    name : str
        Short name (``"option5"``, or the user's).
    moves : tuple of Move
        The moves of one cycle, in order; each has an axis (``"z"`` or ``"y"``), a signed
        angle (rad) and an optional own dwell (s).
    reading : {"base", "imu", "gimbal"}
        About which axes the angles are measured (the conventions chapter,
        ``book/conventions.md``, "Frames, letters and readings"); default ``"base"``.
    status : {"recovered", "reconstructed", "designed", "user"}
        Provenance class: ``recovered`` (sequence found in public sources),
        ``reconstructed`` (built from the paper's stated properties), ``designed`` (found by
        this project's search for its own objectives) or ``user``.
    source : str
        Where the sequence comes from.
    aliases : tuple of str
        Other names the catalogue accepts.
    notes : str
        Free text (reading decisions, caveats).
    option : int or None
        The paper's option number (1-5) for catalogue schemes.
    inner_axis : {"y", "x"}
        The axis assignment: the base axis along which the inner gimbal axis lies at
        alpha = 0 (the outer axis is always base z); ``C_p^b`` is
        :func:`rinslib.rotations.gimbal_dcm` with it. Default ``"y"``.
    start : int
        The cyclic position (1..N) at which navigation starts: 1 = the catalogued timeline
        (t = 0 at the initial orientation, p = b, before move 1); K = the same physical
        trajectory shifted in time by ``t_K`` (t = 0 just before move K). Default 1.

    Raises
    ------
    ValueError
        If ``moves`` is empty, ``reading``, ``status`` or ``inner_axis`` is unknown,
        ``start`` is not a position 1..N, or a move cannot be performed by the gimbal in
        this reading (:meth:`gimbal_path`).
    """

    name: str
    moves: tuple[Move, ...]
    reading: str = "base"
    status: str = "user"
    source: str = ""
    aliases: tuple[str, ...] = ()
    notes: str = ""
    option: int | None = None
    inner_axis: str = "y"
    start: int = 1

    def __post_init__(self):
        if not isinstance(self.name, str):
            raise TypeError(f"scheme name must be a string, got {type(self.name).__name__}")
        if isinstance(self.moves, (str, bytes)) or not hasattr(self.moves, "__iter__"):
            raise TypeError(f"scheme {self.name!r}: moves must be a sequence of Move objects "
                            f"(build from letters with Scheme.from_sequence), got "
                            f"{type(self.moves).__name__}")
        for k, m in enumerate(self.moves):
            if not isinstance(m, Move):
                raise TypeError(f"scheme {self.name!r}: move {k + 1} must be a Move, got "
                                f"{type(m).__name__} {m!r} (build from letters with "
                                "Scheme.from_sequence)")
        if not self.moves:
            raise ValueError(f"scheme {self.name!r} is empty: it has no moves")
        if self.reading not in READINGS:
            raise ValueError(f"unknown reading {self.reading!r}; known: {', '.join(READINGS)}")
        if self.status not in STATUSES:
            raise ValueError(f"unknown status {self.status!r}; known: {', '.join(STATUSES)}")
        if not isinstance(self.inner_axis, str) or self.inner_axis not in INNER_AXES:
            raise ValueError(f"scheme {self.name!r}: unknown inner axis {self.inner_axis!r}; "
                             "known: y, x")
        n = len(self.moves)
        if (isinstance(self.start, bool) or not isinstance(self.start, (int, np.integer))
                or not 1 <= self.start <= n):
            raise ValueError(f"scheme {self.name!r}: start must be a position 1..{n}, got "
                             f"{self.start!r}")
        object.__setattr__(self, "start", int(self.start))
        object.__setattr__(self, "moves", tuple(self.moves))
        object.__setattr__(self, "aliases", tuple(self.aliases))
        self.catalogued_path()  # validates realisability

    # -- construction -------------------------------------------------------------------
    @classmethod
    def from_sequence(cls, sequence: str, name: str | None = None, reading: str = "base",
                      inner_axis: str | None = None, **kw) -> "Scheme":
        """Build a scheme from letters or tokens.

        Parameters
        ----------
        sequence : str
            Letters or axis tokens, as :func:`parse_sequence` reads them (angles in deg).
        name : str or None
            Scheme name; default the stripped ``sequence``.
        reading : {"base", "imu", "gimbal"}
            About which axes the angles are measured.
        inner_axis : {"y", "x"} or None
            The axis assignment; ``None``: the one the sequence's ``X``/``Y`` tokens name
            (:func:`sequence_inner_axis`), else ``"y"``.
        **kw
            Further :class:`Scheme` fields (``status``, ``source``, ``aliases``, ``notes``,
            ``option``, ``start``).

        Returns
        -------
        Scheme
            The scheme, every move with the turntable's default dwell.

        Raises
        ------
        ValueError
            If the sequence does not parse, its tokens name an inner axis other than
            ``inner_axis``, or the scheme is invalid (see :class:`Scheme`).
        """
        moves = tuple(parse_sequence(sequence))  # checks the type of ``sequence`` first
        named = sequence_inner_axis(sequence)
        if inner_axis is None:
            inner_axis = named or "y"
        elif named is not None and named != check_inner_axis(inner_axis):
            raise ValueError(f"the sequence's {named.upper()} tokens name inner axis {named}, "
                             f"but inner_axis={inner_axis!r}")
        return cls(name=name or sequence.strip(), moves=moves, reading=reading,
                   inner_axis=inner_axis, **kw)

    def with_start(self, k: int) -> "Scheme":
        """The same scheme with navigation starting at cyclic position ``k``.

        Parameters
        ----------
        k : int
            The start position 1..N (see :class:`Scheme`, ``start``).

        Returns
        -------
        Scheme
            A copy with ``start = k`` (moves, reading, axis assignment and name kept).

        Raises
        ------
        ValueError
            If ``k`` is not an integer 1..N.
        """
        return replace(self, start=k)

    def with_inner_axis(self, ax: str) -> "Scheme":
        """The same moves with another axis assignment.

        Parameters
        ----------
        ax : {"y", "x"}
            The base axis along which the inner gimbal axis lies at alpha = 0.

        Returns
        -------
        Scheme
            A copy with ``inner_axis = ax``; ``C_p^b`` becomes ``T C_p^b,y T^T``
            (:func:`rinslib.rotations.inner_axis_transform`); realisability is unchanged.

        Raises
        ------
        ValueError
            If ``ax`` is unknown.
        """
        return replace(self, inner_axis=check_inner_axis(ax))

    # -- views ---------------------------------------------------------------------------
    @property
    def positions(self) -> int:
        """The number of moves (positions) N of one cycle.

        Returns
        -------
        int
            ``len(moves)``.
        """
        return len(self.moves)

    @property
    def letters(self) -> str | None:
        """The sequence in the paper's letters.

        Returns
        -------
        str or None
            The letters separated by spaces (``"A D A D ..."``), or ``None`` if a move has
            no letter.
        """
        ls = [m.letter for m in self.moves]
        return None if None in ls else " ".join(ls)

    @property
    def sequence(self) -> str:
        """The sequence as text: letters where possible, else axis tokens.

        Returns
        -------
        str
            :attr:`letters`, or the moves' :attr:`Move.token` separated by spaces if a move
            has no letter (inner moves as ``X`` tokens for an x-assigned scheme), in the
            catalogued order (whatever the start).
        """
        if self.letters:
            return self.letters
        toks = [m.token for m in self.moves]
        if self.inner_axis == "x":
            toks = ["X" + t[1:] if t[0] == "Y" else t for t in toks]
        return " ".join(toks)

    @property
    def label(self) -> str:
        """The name with the start and the axis assignment when they are not the defaults.

        Returns
        -------
        str
            ``name``, plus ``" [start K]"``, ``" [inner x]"`` or ``" [start K, inner x]"``.
        """
        tags = ([f"start {self.start}"] if self.start != 1 else []) + \
               (["inner x"] if self.inner_axis != "y" else [])
        return self.name + (f" [{', '.join(tags)}]" if tags else "")

    def cycle_order(self) -> np.ndarray:
        """The catalogued moves in the order navigation meets them from the start.

        Returns
        -------
        numpy.ndarray of int, shape (N,)
            ``K-1, ..., N-1, 0, ..., K-2`` (0-based indices into :attr:`moves`) for start K.
        """
        return np.roll(np.arange(self.positions), 1 - self.start)

    def listed_cumulative(self) -> np.ndarray:
        """Running sums of the listed z and y angles: the paper's "cumulative rotation angle".

        The listed angles are the moves' angles in the scheme's reading (the paper's
        Figures 2-5), not the physical gimbal angles (:meth:`gimbal_path`). A property of
        the catalogued listing: the same for every ``start`` and ``inner_axis``.

        Returns
        -------
        numpy.ndarray
            Shape (N+1, 2), rad; column 0 is z, column 1 is the inner axis (y, or x for an
            x-assigned scheme); row 0 = 0, row k = the sums after catalogued move k.
        """
        inc = np.zeros((self.positions + 1, 2))
        for k, m in enumerate(self.moves, start=1):
            inc[k, AXES.index(m.axis)] = m.angle
        return np.cumsum(inc, axis=0)

    def max_cumulative(self) -> dict[str, float]:
        """Maximum absolute cumulative rotation angle per axis.

        Returns
        -------
        dict of str to float
            ``{"z": ..., "y": ...}``, the maximum of ``|listed_cumulative()|`` per axis (rad);
            ``"y"`` is the inner axis (base x for an x-assigned scheme).
        """
        c = np.abs(self.listed_cumulative()).max(axis=0)
        return {"z": float(c[0]), "y": float(c[1])}

    def gimbal_path(self) -> GimbalPath:
        """Physical gimbal increments of one cycle, as navigation meets them from the start.

        The catalogued walk (:meth:`catalogued_path`, from alpha = beta = 0) phased to the
        scheme's ``start`` (:meth:`GimbalPath.phased`: the same repeated motion, read from
        the start of move K), with the scheme's ``inner_axis``.

        Returns
        -------
        GimbalPath
            Axes, increments (rad), the gimbal angles at every position of the cycle (rad),
            the axis assignment and the catalogued index of each move (``order``).
        """
        p = self.catalogued_path()
        return p.phased(self.start) if self.start != 1 else p

    def catalogued_path(self) -> GimbalPath:
        """Physical gimbal increments of the catalogued cycle, starting from alpha = beta = 0.

        Each move becomes the increment ``reading_sign(reading, axis, alpha, beta) * angle``
        of alpha (z moves) or beta (inner moves), see :func:`reading_sign`; the start does
        not enter.

        Returns
        -------
        GimbalPath
            Axes, increments (rad) and the gimbal angles at every position (rad), with the
            scheme's ``inner_axis``.

        Raises
        ------
        ValueError
            Naming the position of the first move the gimbal cannot perform in this
            scheme's reading.

        Notes
        -----
        Computed once per scheme (the walk validates it at construction) and copied for
        every call, so that per-position loops over a long scheme (e.g.
        :func:`rinslib.properties.cyclic_compensation_period`) stay linear.
        """
        cached = self.__dict__.get("_gimbal_path")
        if cached is None:
            cached = self._walk_gimbal()
            self.__dict__["_gimbal_path"] = cached  # the moves are immutable (a tuple)
        # fresh arrays for every caller (they may be modified); O(N) copies, no Python loop
        return GimbalPath(axis=cached.axis.copy(), delta=cached.delta.copy(),
                          alpha=cached.alpha.copy(), beta=cached.beta.copy(),
                          inner_axis=self.inner_axis)

    def _walk_gimbal(self) -> GimbalPath:
        """The gimbal walk of :meth:`gimbal_path` (one pass over the moves)."""
        n = self.positions
        axis = np.zeros(n, dtype=np.int64)
        delta = np.zeros(n)
        alpha = np.zeros(n + 1)
        beta = np.zeros(n + 1)
        a = b = 0.0
        for k, m in enumerate(self.moves):
            s = reading_sign(self.reading, m.axis, a, b)
            if s is None:
                frame, needs, value = (("IMU", "beta", b) if m.axis == "z" else ("base", "alpha", a))
                name = self.name if len(self.name) <= 40 else self.name[:37] + "..."
                ax = "z" if m.axis == "z" else self.inner_axis
                tok = ax.upper() + m.token[1:]
                raise ValueError(
                    f"scheme {name!r}, move {k + 1} ({tok}): a {ax} rotation about "
                    f"the {frame} axis needs {needs} = 0 or 180 deg, but {needs} = "
                    f"{math.degrees(value) % 360:.6g} deg")
            d = s * m.angle
            if m.axis == "z":
                axis[k], a = 0, a + d
            else:
                axis[k], b = 1, b + d
            delta[k] = d
            alpha[k + 1], beta[k + 1] = a, b
        return GimbalPath(axis=axis, delta=delta, alpha=alpha, beta=beta,
                          inner_axis=self.inner_axis)

    def in_reading(self, reading: str) -> "Scheme":
        """The same physical motion written in another reading.

        Parameters
        ----------
        reading : {"base", "imu", "gimbal"}
            The target reading.

        Returns
        -------
        Scheme
            A copy with the moves (axis, angle in rad, own dwell kept) in ``reading``; its
            name gets the suffix ``" (<reading>)"`` unless ``reading`` is the scheme's own;
            start and axis assignment kept.

        Raises
        ------
        ValueError
            If ``reading`` is unknown, or a gimbal move cannot be written as a rotation
            about the target reading's axes (for example an inner move at alpha = 90 deg in
            ``base``).
        """
        if reading not in READINGS:
            raise ValueError(f"unknown reading {reading!r}; known: {', '.join(READINGS)}")
        path = self.catalogued_path()
        moves = []
        for k, m in enumerate(self.moves):
            d = path.delta[k]
            a, b = path.alpha[k], path.beta[k]
            s = reading_sign(reading, AXES[path.axis[k]], a, b)
            if s is None:
                raise ValueError(
                    f"scheme {self.name!r}, move {k + 1}: the gimbal move cannot be written "
                    f"as a rotation about the {reading} axes at alpha = "
                    f"{math.degrees(a) % 360:.6g} deg, beta = {math.degrees(b) % 360:.6g} deg")
            moves.append(Move(AXES[path.axis[k]], s * d, m.dwell))
        return replace(self, moves=tuple(moves), reading=reading,
                       name=self.name if reading == self.reading else f"{self.name} ({reading})")

    def closed(self) -> bool:
        """Whether one cycle returns the IMU to its start orientation.

        The same for every start and axis assignment (the cycle's gimbal increments sum to
        multiples of 360 deg).

        Returns
        -------
        bool
            True if ``Rz(alpha_N) Ry(beta_N)`` of the catalogued walk equals the identity to
            :meth:`closure_tolerance` (absolute; 1e-9 plus the rounding of long schemes).
        """
        p = self.catalogued_path()
        return bool(np.allclose(gimbal_dcm(p.alpha[-1], p.beta[-1]), np.eye(3),
                                atol=self.closure_tolerance()))

    def closure_tolerance(self) -> float:
        """The tolerance of the closure tests (rad).

        Returns
        -------
        float
            ``1e-9`` rad plus the rounding that the running gimbal angles can accumulate
            over the cycle (``4 eps`` per move times the largest |angle|): 1e-9 for every
            catalogue scheme, larger only for very long schemes (e.g. 100 000 moves).
        """
        p = self.catalogued_path()
        big = max(1.0, float(np.abs(p.alpha).max()), float(np.abs(p.beta).max()))
        return 1e-9 + 4.0 * np.finfo(float).eps * self.positions * big

    def describe(self) -> str:
        """A one-line description of the scheme.

        Returns
        -------
        str
            ``"<name> [<status>, <N> positions, reading <reading>]: <sequence>"``, with
            ``", inner axis x"`` and ``", start K"`` when they are not the defaults.
        """
        extra = (", inner axis x" if self.inner_axis != "y" else "") + \
                (f", start {self.start}" if self.start != 1 else "")
        return (f"{self.name} [{self.status}, {self.positions} positions, reading "
                f"{self.reading}{extra}]: {self.sequence}")


# -- CSV ------------------------------------------------------------------------------------
_HEADER_KEYS = ("name", "option", "aliases", "status", "reading", "source", "notes",
                "inner_axis", "start")


def load_scheme_csv(path: str | Path) -> Scheme:
    """Load a scheme from a CSV file.

    Format: ``# key: value`` header lines (``name``, ``option``, ``aliases`` (comma
    separated), ``status``, ``reading``, ``source``, ``notes``, ``inner_axis`` (``y`` or
    ``x``), ``start`` (1..N); repeated keys are joined), then a table with columns
    ``position,axis,angle_deg[,dwell_s]``, one move per row (axis ``z``, or the inner axis
    ``y`` or ``x``).

    Parameters
    ----------
    path : str or pathlib.Path
        The CSV file (UTF-8).

    Returns
    -------
    Scheme
        The scheme, angles converted from deg to rad, dwells in s (an empty ``dwell_s``
        means the turntable's default). Missing header keys default to the file's stem
        (name), ``"base"`` (reading), ``"user"`` (status), ``"file <name>"`` (source), the
        inner axis of the rows (``y`` if they name none) and 1 (start).

    Raises
    ------
    TypeError
        If ``path`` is not a str or Path.
    ValueError
        If the file cannot be read or is not UTF-8 text, or naming the file (and the row) of
        any malformed entry: missing column, wrong field count, a ``position`` out of order
        (rows must be numbered 1, 2, ...), unknown axis, rows with both ``y`` and ``x``
        moves or an inner axis other than the header's, bad angle or dwell, no moves, a
        non-integer ``# option:`` or ``# start:``, a start outside 1..N, an unknown
        ``# reading:``, ``# status:`` or ``# inner_axis:``, or a move the gimbal cannot make
        in the reading.
    """
    if not isinstance(path, (str, Path)):
        raise TypeError(f"a scheme file path must be a str or Path, got {type(path).__name__}")
    path = Path(path)
    text = read_text(path, "scheme file", encoding="utf-8-sig")  # a byte-order mark is allowed
    meta: dict[str, str] = {}
    body = []
    for line in text.splitlines():
        s = line.strip()
        if s.startswith("#"):
            key, sep, value = s[1:].partition(":")
            key = key.strip().lower()
            if sep and key in _HEADER_KEYS:
                meta[key] = (meta[key] + " " if key in meta else "") + value.strip()
        elif s:
            body.append(line)
    if len(body) > MAX_FILE_MOVES + 1:
        raise ValueError(f"scheme file {path}: {len(body) - 1} table rows, more than the "
                         f"{MAX_FILE_MOVES} moves a scheme file may hold")
    try:
        rows = list(csv.reader(io.StringIO("\n".join(body))))
    except csv.Error as exc:
        raise ValueError(f"scheme file {path}: not a table ({exc})") from None
    if not rows:
        raise ValueError(f"{path}: no table (expected a header 'position,axis,angle_deg')")
    header = [h.strip().lower() for h in rows[0]]
    for col in ("axis", "angle_deg"):
        if col not in header:
            raise ValueError(f"{path}: the table has no column {col!r} (header: {rows[0]})")
    moves = []
    inner = None
    for r, row in enumerate(rows[1:], start=2):
        rec = dict(zip(header, (c.strip() for c in row)))
        if len(row) != len(header):
            raise ValueError(f"{path}, table row {r}: expected {len(header)} fields, got {len(row)}")
        if "position" in rec and rec["position"] != str(len(moves) + 1):
            raise ValueError(f"{path}, table row {r}: position must be {len(moves) + 1} (rows "
                             f"are numbered 1, 2, ... in order), got {rec['position']!r}")
        axis = rec["axis"].lower()
        if axis not in ("z", "y", "x"):
            raise ValueError(f"{path}, table row {r}: axis must be z, y or x, got {rec['axis']!r}")
        if axis != "z":
            if inner is not None and axis != inner:
                raise ValueError(f"{path}, table row {r}: inner axis {axis} after {inner} moves "
                                 "(the inner axis lies along y or x, not both)")
            inner, axis = axis, "y"
        try:
            deg = finite_number(rec["angle_deg"], "angle_deg", text=True)
            dwell = rec.get("dwell_s") or None
            moves.append(Move(axis, math.radians(deg), None if dwell is None else
                              finite_number(dwell, "dwell_s", text=True)))
        except ValueError as exc:
            raise ValueError(f"{path}, table row {r}: {exc}") from None
    if not moves:
        raise ValueError(f"{path}: empty scheme (the table has no moves)")
    aliases = tuple(a.strip() for a in meta.get("aliases", "").split(",") if a.strip())
    option = None
    if meta.get("option"):
        if not re.fullmatch(r"[0-9]+", meta["option"]):
            raise ValueError(f"{path}: header '# option:' must be a whole number, got "
                             f"{meta['option']!r}")
        option = int(meta["option"])
    inner_axis = meta.get("inner_axis") or inner or "y"
    if inner_axis not in INNER_AXES:
        raise ValueError(f"{path}: header '# inner_axis:' must be y or x, got {inner_axis!r}")
    if inner is not None and inner != inner_axis:
        raise ValueError(f"{path}: header '# inner_axis: {inner_axis}' but the table's inner "
                         f"moves are about {inner}")
    start = 1
    if meta.get("start"):
        if not re.fullmatch(r"[0-9]+", meta["start"]) or not 1 <= int(meta["start"]) <= len(moves):
            raise ValueError(f"{path}: header '# start:' must be a position 1..{len(moves)}, got "
                             f"{meta['start']!r}")
        start = int(meta["start"])
    try:
        return Scheme(name=meta.get("name", path.stem), moves=tuple(moves),
                      reading=meta.get("reading", "base"), status=meta.get("status", "user"),
                      source=meta.get("source", f"file {path.name}"), aliases=aliases,
                      notes=meta.get("notes", ""), option=option, inner_axis=inner_axis,
                      start=start)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


def scheme_to_csv(scheme: Scheme) -> str:
    """Serialise a scheme in the format read by :func:`load_scheme_csv`."""
    out = [f"# name: {scheme.name}"]
    if scheme.option is not None:
        out.append(f"# option: {scheme.option}")
    out += [f"# aliases: {', '.join(scheme.aliases)}", f"# status: {scheme.status}",
            f"# reading: {scheme.reading}", f"# source: {scheme.source}"]
    if scheme.notes:
        out.append(f"# notes: {scheme.notes}")
    if scheme.inner_axis != "y":
        out.append(f"# inner_axis: {scheme.inner_axis}")
    if scheme.start != 1:
        out.append(f"# start: {scheme.start}")
    out.append("position,axis,angle_deg,dwell_s")
    inner = scheme.inner_axis
    for k, m in enumerate(scheme.moves, start=1):
        ax = "z" if m.axis == "z" else inner
        out.append(f"{k},{ax},{m.angle_deg:+.10g},{'' if m.dwell is None else m.dwell}")
    return "\n".join(out) + "\n"
