"""The sensor-error terms: one table, from which every vocabulary of the library derives.

A constant term (:data:`TERMS`) is one scalar of the linear sensor model in the IMU frame p:
the output of ``sensor`` (gyro or accelerometer) along ``axis`` picks up ``value * input``,
the input being 1 (a bias), the rate along ``input_axis`` (scale factor and installation
of the gyros) or the specific force along ``input_axis`` (those of the accelerometers)::

    omega_meas_i = omega_i + sum_(gyro terms on axis i) value * input + noise
    f_meas_i     = f_i     + sum_(accel terms on axis i) value * input + noise

The random terms (:data:`RANDOM_TERMS`) are the white noise (angle and velocity random
walk), the first-order Gauss-Markov bias instability and the turn-on bias spread of
:mod:`rinslib.sensors`. Each row names its :class:`~rinslib.sensors.SensorErrors`
attribute and entry, its JSON key with unit and factor (SI value = JSON value * factor), its
kind (:data:`KINDS`), its rows in the numba kernel's per-lane parameter block
(:data:`KERNEL_BLOCKS`), its closed-form component symbol (:mod:`rinslib.closed_forms`,
:mod:`rinslib.velocity`; ``None`` for a term the per-move closed forms do not cover) and its
display label. Derived here: :data:`PARAMS` (the names, in the order of every parameter
vector), :data:`PARAM_GROUPS`, :data:`BIAS_PARAMS`, :data:`JSON_FIELDS`,
:data:`KERNEL_ROWS`. ``SensorErrors`` (its keys, :meth:`~rinslib.sensors.SensorErrors.
vector` and :meth:`~rinslib.sensors.SensorErrors.from_vector`), the linear model's
forcing, the kernel lanes, the budget and the closed-form components are built from it.

Optional terms (``optional=True``) come last, are zero in every preset and are listed in
records (the JSON of ``SensorErrors``, the budget, the groups of a breakdown) only when
nonzero; random draws over the terms take theirs after the others and only when one of
their standard deviations is nonzero (:func:`draw_terms`), so adding one changes no
existing number.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .units import ARCSEC, DPH, DPHPG, DPSH, PPM, UG, UGPSHZ

__all__ = ["Term", "TERMS", "N_TERMS", "RANDOM_TERMS", "KINDS", "PARAMS", "PARAM_GROUPS",
           "BIAS_PARAMS", "MISALIGNMENT_ORDER", "MISALIGNMENT_INDEX", "JSON_FIELDS",
           "KERNEL_BLOCKS", "KERNEL_ROWS", "N_KERNEL_ROWS", "term", "group_indices",
           "draw_terms"]

KINDS = ("constant", "per-run random", "random process")
"""How a term varies: fixed over a run (drawn per run only in Monte Carlo case b), drawn
once per run (turn-on spread), or a random process in time (white noise, Gauss-Markov)."""
MISALIGNMENT_ORDER = ("yz", "zy", "zx", "xz", "xy", "yx")
"""The six installation (non-orthogonality) terms of a triad, in the order of every
6-vector of misalignments: ``"yz"`` is the sensitivity of the y sensor to the input along z."""
MISALIGNMENT_INDEX = ((1, 2), (2, 1), (2, 0), (0, 2), (0, 1), (1, 0))
"""``(row, column)`` (output axis, input axis) of each term of :data:`MISALIGNMENT_ORDER`."""

KERNEL_BLOCKS = (("gyro_matrix", 9, "1"), ("gyro_bias", 3, "dt"), ("accel_matrix", 9, "1"),
                 ("accel_bias", 3, "dt"), ("arw", 1, "sqrt(dt)"), ("vrw", 1, "sqrt(dt)"),
                 ("gyro_gm", 3, "gauss-markov"), ("accel_gm", 3, "gauss-markov"),
                 ("gyro_gsens", 9, "1"))
"""The per-lane parameter block of the numba kernel (:func:`rinslib.strapdown.
lane_parameters`), in row order: name, rows, per-sample scaling of the SI value (``1``:
a matrix entry, row-major ``3 axis + input_axis``; ``dt``: a rate times the sample
interval; ``sqrt(dt)``: a noise density; ``gauss-markov``: ``exp(-dt/tau)``, ``sigma dt
sqrt(1 - exp(-2 dt/tau))``, ``sigma dt``)."""
KERNEL_ROWS = {}
_row = 0
for _name, _n, _ in KERNEL_BLOCKS:
    KERNEL_ROWS[_name] = slice(_row, _row + _n)
    _row += _n
N_KERNEL_ROWS = _row
"""Rows of the kernel's per-lane parameter block."""
del _row, _name, _n


@dataclass(frozen=True)
class Term:
    """One sensor-error term (a row of :data:`TERMS` or :data:`RANDOM_TERMS`).

    Parameters
    ----------
    name : str
        Unique name (``"gyro_sf_x"``), the entry of :data:`PARAMS` for a constant term.
    group : str
        Budget and breakdown group (``"gyro scale factor"``).
    kind : str
        One of :data:`KINDS`.
    attr : str
        The :class:`~rinslib.sensors.SensorErrors` attribute holding it (SI).
    index : int
        Its entry in that attribute (0 for a scalar attribute).
    key : str
        JSON key of the attribute (engineering units).
    si_unit, json_unit : str
        Units of the attribute inside and in JSON.
    factor : float
        SI value of one JSON unit.
    sensor : str
        ``"gyro"`` or ``"accel"``: the triad whose output it enters.
    axis : int or None
        Output axis (0, 1, 2 = x, y, z of frame p); ``None`` for every axis alike.
    input : str
        What it multiplies: ``"1"`` (a bias), ``"rate"``, ``"specific force"``, or
        ``"noise"`` (a random term).
    input_axis : int or None
        Axis of the input (``None`` for a bias or a random term).
    kernel : tuple or None
        ``(block of KERNEL_BLOCKS, row in the block)``; ``None`` when the term reaches the
        kernel through another one (the turn-on spread is drawn into the bias before the
        call).
    symbol : str or None
        Closed-form component name (:data:`rinslib.closed_forms.ERROR_COMPONENTS`,
        :data:`rinslib.velocity.VELOCITY_COMPONENTS`); ``None`` if the closed forms do not
        cover it.
    label : str
        Display label.
    optional : bool
        Zero in every preset and listed only when nonzero (module docstring).
    time_attr, time_key : str or None
        Correlation-time attribute and JSON key (s) of a Gauss-Markov term.
    """

    name: str
    group: str
    kind: str
    attr: str
    index: int
    key: str
    si_unit: str
    json_unit: str
    factor: float
    sensor: str
    axis: int | None
    input: str
    input_axis: int | None
    kernel: tuple | None
    symbol: str | None
    label: str
    optional: bool = False
    time_attr: str | None = None
    time_key: str | None = None

    @property
    def kernel_row(self) -> int | None:
        """Row of the term in the kernel's parameter block (``None`` without a slot)."""
        return None if self.kernel is None else KERNEL_ROWS[self.kernel[0]].start + self.kernel[1]


_AXES = "xyz"
_TRIAD = {"gyro": dict(input="rate", bias=("gyro bias", "rad/s", "deg/h", DPH, "dph"),
                       sym=("eps_", "k_", "dA_")),
          "accel": dict(input="specific force", bias=("accel bias", "m/s^2", "ug", UG, "ug"),
                        sym=("bias_", "ka_", "dAa_"))}


def _triad(sensor: str) -> list:
    """The twelve constant terms of one triad: bias, scale factor, installation."""
    d = _TRIAD[sensor]
    bgroup, bsi, bunit, bfac, bsuf = d["bias"]
    bias, sf, mis = d["sym"]
    out = [Term(f"{sensor}_bias_{a}", bgroup, "constant", f"{sensor}_bias", i,
                f"{sensor}_bias_{bsuf}", bsi, bunit, bfac, sensor, i, "1", None,
                (f"{sensor}_bias", i), bias + a, f"{bgroup} {a}")
           for i, a in enumerate(_AXES)]
    g = f"{sensor} scale factor"
    out += [Term(f"{sensor}_sf_{a}", g, "constant", f"{sensor}_sf", i, f"{sensor}_sf_ppm", "1",
                 "ppm", PPM, sensor, i, d["input"], i, (f"{sensor}_matrix", 4 * i), sf + a,
                 f"{g} {a}") for i, a in enumerate(_AXES)]
    g = f"{sensor} installation"
    out += [Term(f"{sensor}_mis_{m}", g, "constant", f"{sensor}_misalignment", k,
                 f"{sensor}_misalignment_arcsec", "rad", "arcsec", ARCSEC, sensor, i,
                 d["input"], j, (f"{sensor}_matrix", 3 * i + j), mis + m, f"{g} {m}")
            for k, (m, (i, j)) in enumerate(zip(MISALIGNMENT_ORDER, MISALIGNMENT_INDEX))]
    return out


_GS = "gyro g-sensitivity"
_GSENS = [Term(f"gyro_gsens_{a}{b}", _GS, "constant", "gyro_gsens", 3 * i + j, "gyro_gsens_dphpg",
               "rad/s/(m/s^2)", "deg/h/g", DPHPG, "gyro", i, "specific force", j,
               ("gyro_gsens", 3 * i + j), None, f"{_GS} {a}{b}", optional=True)
          for i, a in enumerate(_AXES) for j, b in enumerate(_AXES)]
"""The g-sensitive gyro bias ``G f``: ``G[i, j]`` (row-major, 9 values) is the bias of gyro i
per unit specific force along j, frame p (the 3x3 g-dependent bias matrix of Groves, 2nd
ed., eq. 4.17; IEEE Std 952 D_I, D_O, D_S per gyro); zero in every preset."""

TERMS: tuple[Term, ...] = tuple(_triad("gyro") + _triad("accel") + _GSENS)
"""The constant sensor-error terms, in the order of every parameter vector (SI)."""
N_TERMS = len(TERMS)
"""Number of constant terms: the length of a parameter vector."""


def _random(name, group, kind, attr, key, si, unit, factor, sensor, kernel, label, **kw):
    return Term(name, group, kind, attr, 0, key, si, unit, factor, sensor, None, "noise", None,
                kernel, None, label, **kw)


RANDOM_TERMS: tuple[Term, ...] = (
    _random("arw", "gyro white noise", "random process", "arw", "arw_dpsh", "rad/sqrt(s)",
            "deg/sqrt(h)", DPSH, "gyro", ("arw", 0), "angle random walk"),
    _random("vrw", "accel white noise", "random process", "vrw", "vrw_ugpshz", "m/s/sqrt(s)",
            "ug/sqrt(Hz)", UGPSHZ, "accel", ("vrw", 0), "velocity random walk"),
    _random("gyro_gm", "gyro bias instability", "random process", "gyro_gm_sigma",
            "gyro_gm_sigma_dph", "rad/s", "deg/h", DPH, "gyro", ("gyro_gm", 0),
            "gyro Gauss-Markov bias instability", time_attr="gyro_gm_tau",
            time_key="gyro_gm_tau_s"),
    _random("accel_gm", "accel bias instability", "random process", "accel_gm_sigma",
            "accel_gm_sigma_ug", "m/s^2", "ug", UG, "accel", ("accel_gm", 0),
            "accel Gauss-Markov bias instability", time_attr="accel_gm_tau",
            time_key="accel_gm_tau_s"),
    _random("gyro_bias_repeat", "gyro turn-on bias", "per-run random", "gyro_bias_repeat",
            "gyro_bias_repeat_dph", "rad/s", "deg/h", DPH, "gyro", None,
            "gyro turn-on bias spread"),
    _random("accel_bias_repeat", "accel turn-on bias", "per-run random", "accel_bias_repeat",
            "accel_bias_repeat_ug", "m/s^2", "ug", UG, "accel", None,
            "accel turn-on bias spread"),
)
"""The random terms (one value each, the same on the three axes), in the order of the
budget's extra rows after the constant terms."""

PARAMS: tuple[str, ...] = tuple(t.name for t in TERMS)
"""The names of the constant terms, in parameter-vector order."""


def _groups(terms) -> dict:
    out = {}
    for k, t in enumerate(terms):
        out.setdefault(t.group, []).append(k)
    return out


PARAM_GROUPS = {g: slice(ix[0], ix[-1] + 1) for g, ix in _groups(TERMS).items()}
"""The groups of the constant terms: name -> slice of the parameter vector."""
BIAS_PARAMS = tuple(k for k, t in enumerate(TERMS) if t.input == "1")
"""Indices of the bias terms (gyro x y z, accelerometer x y z) in the parameter vector."""


def _fields() -> dict:
    """JSON key -> (attribute, values, factor, optional): every constant attribute in the
    order of :data:`TERMS`, then the random terms (a correlation time after its sigma)."""
    out = {}
    for t in TERMS:
        attr, n, fac, opt = out.get(t.key, (t.attr, 0, t.factor, t.optional))
        out[t.key] = (attr, n + 1, fac, opt)
    for t in RANDOM_TERMS:
        out[t.key] = (t.attr, 1, t.factor, t.optional)
        if t.time_key:
            out[t.time_key] = (t.time_attr, 1, 1.0, t.optional)
    return out


JSON_FIELDS = _fields()
"""The keys of the sensor-error JSON: key -> ``(attribute, number of values, factor to SI,
optional)``, in the order of :meth:`rinslib.sensors.SensorErrors.to_dict`."""


def term(name: str) -> Term:
    """The row of a term by name."""
    for t in TERMS + RANDOM_TERMS:
        if t.name == name:
            return t
    raise ValueError(f"unknown sensor-error term {name!r}; groups: "
                     f"{', '.join(_groups(TERMS + RANDOM_TERMS))}")


def group_indices(group: str) -> list[int]:
    """Indices in the parameter vector of the constant terms of one group."""
    ix = _groups(TERMS).get(group)
    if ix is None:
        raise ValueError(f"unknown term group {group!r}; known: {', '.join(PARAM_GROUPS)}")
    return list(ix)


_CORE = [k for k, t in enumerate(TERMS) if not t.optional]
_OPTIONAL = [k for k, t in enumerate(TERMS) if t.optional]
assert _CORE == list(range(len(_CORE))), "optional terms come last in TERMS"


def draw_terms(rng: np.random.Generator, sigma, n: int | None = None) -> np.ndarray:
    """Zero-mean normal draws over the constant terms, ``sigma * N(0, 1)``.

    The standard normals of the terms that are not optional are drawn first, in one call;
    those of the optional terms after them and only when one of their sigmas is nonzero,
    so that draws without them are those of a table without them.
    """
    sig = np.asarray(sigma, dtype=float)
    shape = (N_TERMS,) if n is None else (n, N_TERMS)
    if not _OPTIONAL:
        return sig * rng.standard_normal(shape)
    z = np.zeros(shape)
    z[..., _CORE] = rng.standard_normal(shape[:-1] + (len(_CORE),))
    if np.any(sig[_OPTIONAL]):
        z[..., _OPTIONAL] = rng.standard_normal(shape[:-1] + (len(_OPTIONAL),))
    return sig * z
