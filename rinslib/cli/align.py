"""``align [--minutes 15] [--imu FILE | --preset NAME] [--scheme S] [--reading R] [--start K]
[--inner-axis y|x] [--imu-rate 100] [--seed 0] [--force] [--json]``: the static alignment at a
scheme's first stop (:func:`rinslib.studies.runs.first_stop_alignment`): analytic coarse
alignment, then the zero-velocity Kalman filter, the turntable still at the start orientation
of ``--scheme`` (default ``option5``; every catalogued scheme starts with p = b, so only
``--start`` and ``--inner-axis`` change it), at the assumed site (34.8 N, 113.6 E, 100 m),
WGS-84. The filter is designed for the datasheet of the sensor class the user names (the
preset of ``--preset`` or of ``--imu NAME``), else for the ``default`` preset's
(:meth:`rinslib.alignment.AlignmentTuning.from_datasheet`), never for the errors of a
``--imu`` file.

The JSON: ``roll_arcsec``, ``pitch_arcsec``, ``yaw_arcsec`` (the errors after the
alignment), ``minutes``, ``sigma_arcsec`` (the filter's 1-sigma), ``coarse_arcsec``,
``predicted_arcsec`` (the errors the run's equivalent biases leave,
:func:`rinslib.alignment.predicted_error`), ``coarse_seconds``, ``seed``, ``seconds`` (wall
time), ``tuning``, ``scheme``, ``status``, ``imu_rate_hz`` (and ``start`` / ``inner_axis``).
"""
from __future__ import annotations

from ..units import ARCSEC
from .inputs import build
from .options import (add_force, add_imu, add_inner_axis, add_json, add_scheme, add_seed,
                      add_start)
from .output import closed_fields, emit
from .tables import format_table

_DEFAULT_SCHEME = "option5"
"""The scheme of ``align`` without ``--scheme``."""


def add_arguments(p) -> None:
    """The options of ``align``."""
    p.add_argument("--minutes", type=float, default=15.0,
                   help="alignment time (min), whole seconds, default 15 (the paper's)")
    add_imu(p)
    add_scheme(p, required=False)
    add_start(p, allow_all=False)
    add_inner_axis(p)
    p.add_argument("--imu-rate", dest="imu_rate", type=float, default=100.0,
                   help="IMU rate (Hz), default 100")
    add_seed(p)
    add_force(p)
    add_json(p)


def run(args) -> int:
    """Run the alignment and print its errors."""
    from ..studies.runs import first_stop_alignment

    inputs = build(args, imu_rate_most="1e5", even_imu_rate=True, scheme=_DEFAULT_SCHEME)
    s, rate = inputs.scheme, inputs.imu_rate
    named = None if inputs.errors_name == "custom" else inputs.errors_name
    with inputs.blamed():
        res, predicted, tuning = first_stop_alignment(s, inputs.errors, inputs.minutes, rate,
                                                      inputs.seed, named, inputs.force)
    obj = {"scheme": s.name, "status": s.status, **res.to_dict(), "imu_rate_hz": rate,
           "predicted_arcsec": {n: float(v / ARCSEC)
                                for n, v in zip(("roll", "pitch", "yaw"), predicted)},
           **inputs.scheme_fields()}
    extra, warning = closed_fields(s)
    obj.update(extra)
    title = (f"{s.name} ({s.status}): alignment {inputs.minutes:g} min at {rate:g} Hz "
             f"(coarse {res.coarse_seconds:g} s, then the Kalman filter tuned for the "
             f"{tuning.datasheet!r} datasheet), {inputs.errors_option}, seed {inputs.seed}, "
             f"{res.seconds:.2f} s")
    rows = [[name, obj[f"{name}_arcsec"], obj["sigma_arcsec"][name], obj["coarse_arcsec"][name],
             obj["predicted_arcsec"][name]] for name in ("roll", "pitch", "yaw")]
    table = format_table(rows, ["error", "after alignment", "filter sigma", "after coarse",
                                "predicted"], [None, "arcsec", "arcsec", "arcsec", "arcsec"],
                         indent="  ")
    note = ("  predicted: the errors the run's equivalent biases leave (unobservable on a "
            "static base); arcsec")
    emit(obj, args.json, "\n".join([title, table, note]),
         cause=f"{inputs.errors_option} (sensor errors too large for the alignment)",
         warning=warning)
    return 0
