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
Generated from each module's docstring by ``python tools/layout.py``; base modules
first (each after the modules it imports).

docparams    Parameter descriptions that many public functions share, written once.
gaussian     Correlated Gaussian draws that do not depend on the machine: the covariance factor.
rotations    Elementary rotation matrices and small frame helpers.
attitude     The carrier attitude as a value object: ``C_b^n`` and its Euler angles, one
             convention.
threads      The BLAS thread count of the library's parallel studies: one, whatever the
             executor.
ties         Discrete outcomes that rounding cannot flip: the lowest, the highest and the order
             of computed values, with a stated tie tolerance and the lowest index as the
             tie-break.
units        Units and the navigation indicators, defined once for the whole library.
terms        The sensor-error terms: one table, from which every vocabulary of the library
             derives.
validation   Input checks shared by the library: clear ``ValueError`` messages that name the
             input.
closed_forms Closed forms of one turntable move: sympy integrals of the modulated gyro errors.
earth        Earth model as a value object: WGS-84 (default) and the PSINS-truncated variant.
schemes      Rotation schemes as data: a cycle of moves in a reading, its axis assignment and
             start.
catalogue    The catalogue of the paper's five compared schemes (``data/schemes/option*.csv``).
quadrature   Numerical quadrature of the modulation integrals along a scheme's gimbal path.
properties   Properties of a scheme computed from its physical gimbal motion.
stored       The repository's stored results: one entry per study of :mod:`rinslib.store`.
turntable    Dual-axis turntable motion: trapezoidal rate profiles and the gimbal trajectory.
imu_truth    IMU truth on a static, level base (heading north) with the IMU on the turntable.
modulation   Rotation modulation of gyro errors: the attitude residuals of a scheme, per unit
             error.
sensors      IMU sensor errors as one value object, SI inside, engineering units at the edge.
errormodel   Linear error-state model of a static-base rotating SINS, propagated exactly
             (package).
statements   The paper's axis-pattern and period statements, tested on every reconstruction.
store        Stored results: their registry, provenance digests, freshness check and
             recomputation.
strapdown    Strapdown navigation in ENU (numba kernel) with sensor-error injection.
alignment    Static initial alignment before the navigation: analytic coarse alignment, then a
             Kalman filter with zero-velocity measurements, with the turntable still at the
             scheme's first stop (package).
montecarlo   Monte Carlo runner of the nonlinear navigation simulation (the paper's Section 6).
experiment   The emulated laboratory experiment (the paper's Section 7, Table 7, Figures 15/17)
             (package).
velocity     Horizontal velocity errors of rotation modulation, per move and cumulative (Section
             5).
claims       The paper's claims as objects: one :class:`Claim` per sub-claim, and the verdict
             logic (package).
design       Scheme design: a constrained, exhaustive search over dual-axis rotation schemes
             (package).
envelope     Envelope evaluation: the paper's claims judged over what the paper does not state
             (package).
evaluate     One call that evaluates a rotation scheme: :func:`evaluate` and its
             :class:`Evaluation`.
studies      The studies layer: analyses built on the models, one module per study (package).
report       Presentation for the book and the reports: tables, claim checks and figures
             (package).
cli          Command line: ``python -m rinslib COMMAND ...`` (package).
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
