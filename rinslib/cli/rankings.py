"""``rankings [--experiments 2000] [--seed 0] [--imu FILE | --preset NAME] [--align-min 15]
[--hours 24] [--null-scheme option1] [--rate-dps 10] [--accel-dps2 10] [--dwell-s 60] [--json]
[--out FILE] [--force] [--quiet]``: how much one run per scheme can show
(:func:`rinslib.studies.runs.experiment_rankings`).

Each emulated experiment is five runs, one per option, each with its own turn-on biases, bias
instability, noise and alignment, on the laboratory turntable with the given timing; per
indicator (the 24 h maximum of ``|x|``) and option, the probability of being lowest, for
``reconstructed`` (Options 1-5) and ``null`` (``--null-scheme`` five times: every probability
1/5 by exchangeability), and the probability that Option 5 is lowest in the four indicators of
the paper's Section 7, against the null pooled over its five slots (a test and a likelihood
ratio: :func:`rinslib.claims.null_comparison`). The probabilities are over the stated
distribution of the sensor errors' random terms (turn-on biases, bias instability, noise),
estimated from the experiments (ties share credit). The sensor errors default to the ``lab``
preset. The JSON is :meth:`rinslib.experiment.Rankings.to_dict` (probabilities in 0..1) plus
``null_test`` (:func:`rinslib.claims.null_comparison`); the table shows %.
"""
from __future__ import annotations

from ..catalogue import OPTIONS
from ..units import INDICATOR_NAMES
from .inputs import build, scheme_of
from .options import (add_align_min, add_force, add_hours, add_imu, add_json, add_out,
                      add_quiet, add_seed, add_turntable)
from .output import Progress, closed_fields, emit
from .tables import format_table


def add_arguments(p) -> None:
    """The options of ``rankings``."""
    p.add_argument("--experiments", type=int, default=2000,
                   help="emulated experiments per variant, default 2000")
    add_seed(p)
    add_imu(p)
    add_align_min(p, "alignment time before each run (min), default 15 (the paper's)")
    add_hours(p, "navigation time per run (h), default 24 (the paper's)")
    p.add_argument("--null-scheme", dest="null_scheme", default="option1",
                   help="the scheme run five times in the null variant, default option1")
    add_turntable(p)
    add_json(p)
    add_out(p)
    add_force(p, out=True)
    add_quiet(p)


def run(args) -> int:
    """Emulate the experiments and print the ranking probabilities."""
    from ..studies.runs import experiment_rankings

    inputs = build(args, errors="lab")
    null = scheme_of(args.null_scheme, option="--null-scheme")
    n, variants = inputs.runs, ("reconstructed", "null")
    with Progress(args, total=5 * n * len(variants), unit="run", desc="rankings") as bar, \
            inputs.blamed():
        res = experiment_rankings(inputs.errors, inputs.turntable, n, inputs.seed, null,
                                  inputs.minutes, inputs.hours, bar.callback, inputs.force)
    from ..claims import null_comparison

    res.settings["errors"] = inputs.errors_name
    extra, warning = closed_fields(null)
    test = null_comparison(res)
    obj = {**res.to_dict(), "null_test": test, **extra}
    lines = [f"{n} emulated experiments per variant (five runs each, one per option; "
             f"{inputs.minutes:g} min alignment, {inputs.hours:g} h; sensor errors: "
             f"{inputs.errors_name}), seed {inputs.seed}: probability (%) that each option is "
             "lowest, over the sensor errors' random terms (estimated from the experiments; "
             "ties share credit)"]
    for v in res.schemes:
        rows = [[name] + [100 * res.lowest[v][i, j] for j in range(5)]
                for i, name in enumerate(INDICATOR_NAMES)]
        rows.append(["all four*"] + [100 * x for x in res.joint[v]])
        lines += ["", f"{v}: " + ", ".join(res.schemes[v]),
                  format_table(rows, ["indicator"] + list(OPTIONS), [None] + ["%"] * 5,
                               indent="  ")]
    (lo, hi), (lo0, hi0) = test["p_interval"], test["p0_interval"]
    ratio = test["likelihood_ratio"]
    lines += ["", "* lowest in all of " + ", ".join(obj["claim_indicators"])
              + f" (the paper's Section 7): Option 5 in {100 * test['p']:.1f} % of the "
              f"experiments (95 % interval {100 * lo:.1f}-{100 * hi:.1f} %), {test['relation']} "
              f"the null, pooled over its five slots: {100 * test['p0']:.1f} % "
              f"({100 * lo0:.1f}-{100 * hi0:.1f} %); z = {test['z']:.2f}, p-value "
              f"{test['p_value']:.3g}, likelihood ratio "
              + ("undefined (the null never lowest)" if ratio is None else f"{ratio:.2f}")]
    emit(obj, args.json, "\n".join(lines), cause="--imu (the result overflows)",
         warning=warning and warning.replace("warning: scheme", "warning: --null-scheme", 1),
         out=inputs.out, force=inputs.force)
    return 0
