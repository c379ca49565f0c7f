"""``experiment --scheme S [--start K] [--inner-axis y|x] [--align-min 15] [--hours 24] [--imu
FILE | --preset NAME] [--seed 0] [--runs 1] [--imu-rate 100] [--rate-dps 10] [--accel-dps2 10]
[--dwell-s 60] [--metric max|rms|final] [--json] [--out FILE] [--force] [--quiet]``: the
emulated laboratory experiment of one scheme (:func:`rinslib.studies.runs.experiment`).

Each run: the IMU is switched on (its turn-on biases drawn from the run's key), aligned for
``--align-min`` minutes at the scheme's first stop with the turntable still, then navigates for
``--hours`` while the laboratory turntable (the paper's rate resolution, an assumed encoder
error, the given timing) runs the scheme. One run by default, as in the paper; the sensor
errors default to the ``lab`` preset. The JSON has the shape of ``simulate`` plus ``status``,
``seed``, ``alignment`` (``minutes``, the attitude errors after the alignment as ``{"mean",
"std"}`` in arcsec, the filter's ``sigma_arcsec``, the per-run errors) and ``sensor_errors``.
"""
from __future__ import annotations

from .inputs import build
from .options import (add_align_min, add_case, add_force, add_json, add_metric, add_out,
                      add_quiet, add_seed)
from .output import Progress, closed_fields, emit
from .simulate import indicator_table
from .tables import format_table


def add_arguments(p) -> None:
    """The options of ``experiment``."""
    add_case(p)
    add_align_min(p, "alignment time before the run (min), default 15 (the paper's)")
    p.add_argument("--runs", type=int, default=1,
                   help="runs (each aligned on its own), default 1 (as in the paper)")
    add_seed(p)
    add_metric(p)
    add_json(p)
    add_out(p)
    add_force(p, out=True)
    add_quiet(p)


def run(args) -> int:
    """Run the emulated experiment and print the indicators and the alignment errors."""
    from ..studies.runs import experiment

    inputs = build(args, errors="lab")
    s = inputs.scheme
    with Progress(args, total=inputs.runs, unit="run", desc=s.name) as bar, inputs.blamed():
        res = experiment(s, inputs.errors, inputs.turntable, inputs.minutes, inputs.hours,
                         inputs.runs, inputs.seed, inputs.imu_rate, args.metric, bar.callback,
                         inputs.force)
    extra, warning = closed_fields(s)
    obj = {**res.to_dict(args.metric), **inputs.scheme_fields(), **extra,
           "sensor_errors": inputs.errors_name}
    al = obj["alignment"]
    title = (f"{s.name} ({s.status}): {inputs.runs} run(s), {inputs.minutes:g} min alignment "
             f"then {inputs.hours:g} h at {inputs.imu_rate:g} Hz, sensor errors "
             f"{inputs.errors_name}, metric {args.metric}")
    atab = format_table([[k, al[k]["mean"], al[k]["std"], al["sigma_arcsec"][k.split("_")[0]]]
                         for k in ("roll_arcsec", "pitch_arcsec", "yaw_arcsec")],
                        ["after alignment", "mean", "std", "filter sigma"],
                        [None, "arcsec", "arcsec", "arcsec"], indent="  ")
    emit(obj, args.json, "\n".join([title, indicator_table(obj["errors"]), "", atab]),
         cause="--imu (sensor errors too large for double precision)", warning=warning,
         out=inputs.out, force=inputs.force)
    return 0
