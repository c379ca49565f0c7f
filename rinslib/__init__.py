"""rinslib: reproducible companion to Chen et al., "Enhanced Dual-Axis Rotation Modulation
Scheme for Inertial Navigation Systems Using a 64-Position Approach", Sensors 2026, 26(6),
1796 (doi:10.3390/s26061796).

The user's path
---------------
>>> import rinslib
>>> mine = rinslib.Scheme.from_sequence("E E G G F F H H H H F F G G E E", name="mine")
>>> ev = rinslib.evaluate(mine, rinslib.Turntable.from_degrees(10, 10, 60))
>>> ev.to_dict()["linear"]["b"]["max_rms"]["lat_m"]          # doctest: +SKIP

:func:`evaluate` returns one :class:`Evaluation` (properties, residuals, velocity errors,
the linear model's 24 h statistics, the Monte Carlo on request). Schemes of the catalogue:
:func:`get_scheme` (``"option1"`` .. ``"option5"`` or an alias), :func:`resolve_scheme`
(also a CSV file or an inline sequence). Conventions (frames, readings, letters, units,
provenance): the book's conventions chapter, ``book/conventions.md``.

Modules
-------
units        units, the seven indicators, the Monte Carlo case names (one owner each)
validation   shared input checks (clear ValueError messages)
gaussian     covariance factors of correlated draws (Cholesky, the same on every machine)
ties         discrete outcomes (lowest, highest, order) with a tie tolerance
threads      one BLAS thread per executor task (the same bits in any executor)
rotations    elementary rotation matrices, ``C_p^b = Rz(alpha) Ry(beta)``
attitude     the Attitude value object: ``C_b^n`` and its Euler angles (one convention)
schemes      schemes as data: moves, readings (base / imu / gimbal), parsing, CSV
catalogue    the scheme catalogue with provenance: the paper's five compared schemes
             (option1..option5, :func:`paper_options`) and the project's designed ones
properties   cumulative angle, closure, compensation period, odd symmetry
quadrature   numerical modulation integrals along a gimbal path
turntable    trapezoidal turntable motion (sole owner of the profile and the cycle period)
closed_forms sympy closed forms of the per-move modulation integrals
modulation   attitude residuals of a scheme from the closed forms (Section 4)
velocity     east/north velocity errors of rotation modulation (static base, Section 5)
earth        WGS-84 Earth model value object, PSINS variant, Site
terms        the one table of sensor-error terms (names, groups, units, kernel rows, kinds)
sensors      SensorErrors value object (JSON keys, presets, SI inside)
imu_truth    true IMU inputs and periodic increment tables on the turning turntable
strapdown    strapdown navigation (public wrapper of the private numba kernel ``_kernel``)
montecarlo   Monte Carlo runner (cases a / b, any Executor), metrics max / rms / final
errormodel   linear static-base error model (package: system, propagation): exact unit
             responses, Monte Carlo moments, budget
studies      the studies layer (package), one module per study: linear statistics, sweeps
             and rankings, cross-checks, budgets, the census of the families, the paper's
             setting, the emulated experiment, the claims scorecard, the chapters' numbers
claims       the paper's claims as objects (words, status, scope, test, verdict rule) and
             the verdict vocabulary
evaluate     ``evaluate(scheme, ...)``: one result object per scheme
design       constrained exhaustive search over rotation schemes (package: movetable,
             constraints, blocks, search, objectives, reconstruct); reconstructions
report       tables, claim checks, studies and figures of the book, one module per chapter
             (schemes, residuals, velocity, simulation, budget, design, plotting)
cli          ``python -m rinslib`` (explicit command table, lazy imports)
"""
from .catalogue import catalogue, get_scheme, paper_options, resolve_scheme
from .earth import DEFAULT_SITE, PSINS, WGS84, Earth, Site
from .evaluate import Evaluation, evaluate
from .schemes import Move, Scheme, load_scheme_csv, parse_sequence
from .sensors import SensorErrors
from .turntable import Trajectory, Turntable

__version__ = "0.1.0"
__all__ = ["Move", "Scheme", "parse_sequence", "load_scheme_csv", "catalogue", "get_scheme",
           "paper_options", "resolve_scheme", "Trajectory", "Turntable", "SensorErrors", "Earth", "WGS84",
           "PSINS", "Site", "DEFAULT_SITE", "evaluate", "Evaluation"]
