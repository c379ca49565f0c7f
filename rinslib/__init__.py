"""rinslib: reproducible companion to Chen et al., "Enhanced Dual-Axis Rotation Modulation
Scheme for Inertial Navigation Systems Using a 64-Position Approach", Sensors 2026, 26(6),
1796 (doi:10.3390/s26061796).

Modules
-------
rotations   elementary rotation matrices, ``C_p^b = Rz(alpha) Ry(beta)``
schemes     schemes as data: moves, readings (base / imu / gimbal), parsing, CSV
catalogue   the paper's five compared schemes (option1..option5) with provenance
turntable   trapezoidal turntable motion and the gimbal trajectory
quadrature  numerical modulation integrals along a gimbal path
properties  cumulative angle, closure, compensation period, odd symmetry
modulation  sympy closed forms of the modulated gyro errors, attitude residuals per scheme
velocity    east/north velocity errors of rotation modulation (static base, Section 5)
earth       WGS-84 Earth model value object (radii, gravity, Earth rate), PSINS variant, Site
sensors     SensorErrors value object (JSON keys, presets default / perfect, SI inside)
imu_truth   true IMU inputs and periodic increment tables on the turning turntable
strapdown   numba ENU strapdown kernel (coning, sculling), SIMD over runs, in-kernel noise
montecarlo  Monte Carlo runner (cases fixed / drawn, any Executor), metrics max / rms / final
errormodel  linear static-base error model: exact unit responses, Monte Carlo moments, budget, sweeps
design      constrained exhaustive search over rotation schemes; reconstructions of options 3 and 5
validation  shared input checks (clear ValueError messages)
reporting   tables for the book: sequence tables, readings, claims 1-3, paper facts
plotting    shared figure style; scheme labels that carry the provenance status
cli         ``python -m rinslib`` (schemes, residuals, velocity, simulate, covariance,
            budget, design)
"""
from .catalogue import catalogue, get_scheme, resolve_scheme
from .schemes import Move, Scheme, parse_sequence, load_scheme_csv
from .turntable import Trajectory, Turntable

__version__ = "0.1.0"
__all__ = ["Move", "Scheme", "parse_sequence", "load_scheme_csv", "catalogue", "get_scheme",
           "resolve_scheme", "Trajectory", "Turntable"]
