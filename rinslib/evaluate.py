"""One call that evaluates a rotation scheme: :func:`evaluate` and its :class:`Evaluation`.

The evaluation gathers, for one scheme, turntable, set of sensor errors and site, what the
book's chapters compute for the paper's five options: the properties (Sections 2-3), the
attitude residuals (Section 4) and velocity errors (Section 5) of one cycle, the exact 24 h
statistics of the linear error model for both Monte Carlo cases (Section 6, with the
laboratory terms of the sensor errors when they have any) and, on request, the nonlinear
Monte Carlo simulation.

Normalisation of ``residuals`` and ``velocity`` (as the ``residuals`` and ``velocity``
commands): unit turntable rate, every error component equal to one, the dwell entering as
``omega * T_dwell``; by default without dwell (``section4_dwell_s=0``), the paper's
idealisation of Sections 4 and 5. Units are in the records' ``unit`` entries. Indicators
are in the display units of :data:`rinslib.units.INDICATORS` (m, m/s, arcsec).
"""
from __future__ import annotations

from dataclasses import dataclass, field

from .earth import DEFAULT_SITE, Site
from .schemes import Scheme
from .sensors import SensorErrors
from .turntable import Turntable
from .units import DEG, INDICATOR_NAMES, MC_CASE_DESCRIPTIONS, indicator_factors
from .validation import nonnegative_integer, nonnegative_number, positive_integer, positive_number
from .docparams import shared_parameters

__all__ = ["evaluate", "Evaluation"]

_RESIDUAL_UNITS = {
    "drift": "rad of attitude per (rad/s of drift on each gyro / rad/s of turntable rate)",
    "scale": "rad of attitude per unit gyro scale factor on each gyro",
    "install": "rad of attitude per rad of each of the six gyro installation angles",
}
"""Units of the ``residuals`` record per gyro error type (unit turntable rate)."""

_VELOCITY_SOURCES = ("gyro_scale", "gyro_install", "accel_scale", "accel_install", "all")
"""The velocity-error sources of the ``velocity`` record (the paper's Section 5 sources)."""

_VELOCITY_UNIT = "g/omega per unit error (scale factor 1, misalignment 1 rad)"


def _xyz(v) -> dict:
    return {a: float(x) for a, x in zip("xyz", v)}


def _en(v) -> dict:
    return {a: float(x) for a, x in zip(("east", "north"), v)}


def _indicators(si_values) -> dict:
    return {k: float(v) for k, v in zip(INDICATOR_NAMES, si_values * indicator_factors())}


@dataclass(frozen=True)
class Evaluation:
    """The result of :func:`evaluate` for one scheme.

    Attributes
    ----------
    scheme : Scheme
        The evaluated scheme.
    turntable : Turntable
        Turntable rate (rad/s), angular acceleration (rad/s^2) and dwell (s).
    errors : SensorErrors
        Sensor errors of the linear model and of the Monte Carlo (SI inside).
    site : Site
        Static navigation site (latitude, longitude rad, height m).
    hours : float
        Duration of the navigation indicators (h).
    properties : dict
        :func:`rinslib.properties.scheme_properties` (degrees at this edge).
    residuals : dict
        ``{error: {"max": {x, y, z}, "mean": {x, y, z}, "unit": str}}`` for ``drift``,
        ``scale``, ``install`` (attitude residual of one cycle, see the module docstring).
    velocity : dict
        ``{source: {"max": {east, north}, "mean": {east, north}, "final": {east, north},
        "unit": str}}`` for ``gyro_scale``, ``gyro_install``, ``accel_scale``,
        ``accel_install`` and ``all`` (the paper's Section 5 sources).
    linear : dict
        ``{case: {"description", "max_rms", "max_abs_mean", "max_lower_bound", "final",
        "rms"}}`` for cases ``"a"`` and ``"b"``; each figure ``{indicator: value}`` in the
        display units of :data:`rinslib.units.INDICATORS` (the exact moments of the linear
        error model, :func:`rinslib.errormodel.table6_expected`).
    monte_carlo : dict or None
        With ``monte_carlo=True``: ``{"case", "runs", "seed", "metric", "summary"}``,
        ``summary`` = ``{indicator: {"mean", "std"}}`` of the per-run metric (display
        units); else ``None``.
    settings : dict
        The settings used (turntable in degrees, dwell of the Section 4/5 figures, hours,
        output step), so that the record can be reproduced.
    """

    scheme: Scheme
    turntable: Turntable
    errors: SensorErrors
    site: Site
    hours: float
    properties: dict
    residuals: dict
    velocity: dict
    linear: dict
    monte_carlo: dict | None = None
    settings: dict = field(default_factory=dict)

    @property
    def dt(self) -> float | None:
        """The output step asked for.

        Returns
        -------
        float or None
            ``settings["dt_s"]`` (s), or None when it is the default (the divisor of the cycle
            nearest 10 s: pass it on, so that a later model of the same scheme adapts too).
        """
        from .errormodel import DEFAULT_STEP

        step = self.settings.get("dt_s")
        return None if step is None or step == DEFAULT_STEP else step

    def to_dict(self) -> dict:
        """The evaluation as plain JSON-ready data (floats, strings, lists, dicts).

        Returns
        -------
        dict
            Keys ``scheme``, ``status``, ``settings``, ``properties``, ``residuals``,
            ``velocity``, ``linear`` and ``monte_carlo`` (``None`` unless requested).
        """
        return {"scheme": self.scheme.name, "status": self.scheme.status,
                "settings": dict(self.settings), "properties": self.properties,
                "residuals": self.residuals, "velocity": self.velocity,
                "linear": self.linear, "monte_carlo": self.monte_carlo}

    def to_frame(self):
        """The numeric results as one long table.

        Returns
        -------
        pandas.DataFrame
            One row per number, columns ``section`` (``residuals``, ``velocity``,
            ``linear``, ``monte_carlo``), ``quantity`` (e.g. ``drift max``, ``a max_rms``),
            ``component`` (axis, direction or indicator), ``value`` and ``unit``.
        """
        import pandas as pd

        rows = []
        for err, rec in self.residuals.items():
            for stat in ("max", "mean"):
                rows += [("residuals", f"{err} {stat}", a, v, rec["unit"])
                         for a, v in rec[stat].items()]
        for src, rec in self.velocity.items():
            for stat in ("max", "mean", "final"):
                rows += [("velocity", f"{src} {stat}", a, v, rec["unit"])
                         for a, v in rec[stat].items()]
        units = dict(zip(INDICATOR_NAMES, (i.split("_")[-1] for i in INDICATOR_NAMES)))
        for case, rec in self.linear.items():
            for stat, vals in rec.items():
                if isinstance(vals, dict):
                    rows += [("linear", f"{case} {stat}", k, v, units[k]) for k, v in vals.items()]
        if self.monte_carlo:
            for k, ms in self.monte_carlo["summary"].items():
                rows += [("monte_carlo", f"{self.monte_carlo['case']} {self.monte_carlo['metric']} "
                          f"{stat}", k, v, units[k]) for stat, v in ms.items()]
        return pd.DataFrame(rows, columns=["section", "quantity", "component", "value", "unit"])


@shared_parameters
def evaluate(scheme: Scheme, turntable: Turntable | None = None,
             errors=None, site: Site | None = None,
             hours: float = 24.0, section4_dwell_s: float = 0.0, dt: float | None = None,
             monte_carlo: bool = False, runs: int = 50, seed: int = 0, case: str = "a",
             imu_rate: float = 100.0, force: bool = False) -> Evaluation:
    """Evaluate one rotation scheme: properties, residuals, velocity errors, 24 h statistics.

    Parameters
    ----------
    scheme : Scheme
        The scheme (any reading). Resolve names or files first, e.g. with
        :func:`rinslib.get_scheme` or :func:`rinslib.resolve_scheme`.
    turntable : Turntable, optional
        Rate (rad/s), angular acceleration (rad/s^2) and dwell (s); default the assumed
        10 deg/s, 10 deg/s^2, 60 s.
    errors : SensorErrors, str, dict or pathlib.Path, optional
        Sensor errors, or a preset name, JSON text, dict or JSON file
        (:meth:`~rinslib.sensors.SensorErrors.coerce`); default the ``default`` preset
        (assumed inertial-grade values, the paper's 50 ug accelerometer bias).
    {site}
    hours : float
        Duration of the linear-model statistics and of the Monte Carlo (h), > 0.
    section4_dwell_s : float
        Dwell (s) entering the Section 4 and 5 figures (``residuals``, ``velocity``) as
        ``rate * dwell``; default 0 (rotation phases only, the paper's idealisation).
    dt : float or None
        Output step of the linear model (s), > 0; None: the divisor of the cycle nearest
        10 s (:data:`rinslib.errormodel.DEFAULT_STEP`), recorded as 10 s.
    monte_carlo : bool
        Also run the nonlinear Monte Carlo simulation (slow: about a minute for 50 runs of
        24 h at 100 Hz on two cores).
    runs, seed : int
        Monte Carlo runs and seed (same seed, same numbers).
    case : {"a", "b"}
        Monte Carlo case (:data:`rinslib.units.MC_CASES`); the linear model always gives both.
    imu_rate : float
        IMU sample rate of the Monte Carlo (Hz).
    {force}

    Returns
    -------
    Evaluation
        The records described in :class:`Evaluation`; ``to_dict()`` and ``to_frame()``
        give JSON-ready data and a table.

    Raises
    ------
    TypeError
        If ``scheme``, ``turntable`` or ``site`` is not a rinslib
        :class:`~rinslib.schemes.Scheme`, :class:`~rinslib.turntable.Turntable` or
        :class:`~rinslib.earth.Site` (scheme names are not resolved here).
    ValueError
        If ``hours`` or ``dt`` is not a finite number > 0, ``section4_dwell_s`` not one
        >= 0, ``case`` is not ``"a"`` or ``"b"``, or ``errors`` cannot be converted.
    """
    from . import errormodel, modulation, velocity
    from .properties import scheme_properties
    from .studies.linear import analyse

    if not isinstance(scheme, Scheme):
        raise TypeError(f"scheme must be a rinslib Scheme (resolve names with "
                        f"rinslib.get_scheme), got {type(scheme).__name__}")
    turntable = Turntable() if turntable is None else turntable
    if not isinstance(turntable, Turntable):
        raise TypeError(f"turntable must be a rinslib Turntable, got {type(turntable).__name__}")
    errors = SensorErrors.from_preset("default") if errors is None else SensorErrors.coerce(errors)
    site = DEFAULT_SITE if site is None else site
    if not isinstance(site, Site):
        raise TypeError(f"site must be a rinslib Site, got {type(site).__name__}")
    hours = positive_number(hours, "hours")
    dwell4 = nonnegative_number(section4_dwell_s, "section4_dwell_s")
    step = errormodel.DEFAULT_STEP if dt is None else positive_number(dt, "dt")
    if case not in MC_CASE_DESCRIPTIONS:
        raise ValueError(f"unknown Monte Carlo case {case!r}; known: a, b")
    # the Monte Carlo's own inputs are checked even without it (a value given is a number)
    runs = positive_integer(runs, "runs")
    seed = nonnegative_integer(seed, "seed")
    imu_rate = positive_number(imu_rate, "IMU rate (Hz)")

    wd = turntable.rate * dwell4
    res = modulation.scheme_metrics(scheme, errors=tuple(_RESIDUAL_UNITS), rate=1.0, dwell=wd)
    residuals = {err: {"max": _xyz(m["max"]), "mean": _xyz(m["mean"]),
                       "unit": _RESIDUAL_UNITS[err]} for err, m in res.items()}
    vel = velocity.velocity_metrics(scheme, sources=_VELOCITY_SOURCES, rate=1.0, dwell=wd, g=1.0)
    velocity_rec = {src: {"max": _en(m["max"]), "mean": _en(m["mean"]),
                          "final": _en(m["final"]), "unit": _VELOCITY_UNIT}
                    for src, m in vel.items()}

    model = errormodel.ErrorModel(site=site)
    resp = errormodel.unit_responses(scheme, turntable, hours, model=model, dt=dt, force=force)
    linear = {}
    for c in MC_CASE_DESCRIPTIONS:
        exp = analyse(scheme, errors, case=c, responses=resp)["expected"]
        linear[c] = {"description": MC_CASE_DESCRIPTIONS[c],
                     "max_rms": _indicators(exp["max_rms"]),
                     "max_abs_mean": _indicators(exp["max_mean"]),
                     "max_lower_bound": _indicators(exp["max_lower"]),
                     "final": _indicators(exp["final"]), "rms": _indicators(exp["rms"])}

    mc = None
    if monte_carlo:
        from .montecarlo import SimConfig, run_monte_carlo

        cfg = SimConfig(scheme, hours=hours, imu_rate=imu_rate, turntable=turntable, site=site,
                        earth=model.earth)
        result = run_monte_carlo(cfg, errors, runs=runs, seed=seed, case=case, force=force)
        mc = {"case": case, "runs": int(runs), "seed": int(seed), "metric": result.metric,
              "summary": result.summary()}

    settings = {"rate_dps": turntable.rate / DEG, "accel_dps2": turntable.accel / DEG,
                "dwell_s": turntable.dwell, "section4_dwell_s": dwell4, "hours": hours,
                "dt_s": step, "site": {"lat_deg": site.lat / DEG, "lon_deg": site.lon / DEG,
                                     "height_m": site.h}}
    return Evaluation(scheme, turntable, errors, site, hours, scheme_properties(scheme),
                      residuals, velocity_rec, linear, mc, settings)

