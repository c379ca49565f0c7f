"""Compute and store the envelope results: the shares of claim 6 and the nonlinear spot checks.

    .venv/bin/python data/results/envelope_results.py            (envelope + spot checks)
    .venv/bin/python data/results/envelope_results.py --skip-spot (envelope and shares only)

Writes, in this folder:

* ``envelope_shares.json``: the default envelope of :func:`rinslib.envelope.evaluate_envelope`
  (the five options, each reconstruction family's seeded sample of 2 members, every cyclic
  start, the presets ``default`` and ``calibrated``, the six timings of
  ``rinslib.envelope.TIMINGS``, case a with the given, the worst and the best sign pattern
  and case b, 24 h, 10 s output step): its minimum, weighted median and maximum per option
  and setting (SI: m, m/s, rad), the largest error bound of the best sign pattern, and the
  share of the envelope in which each sub-claim of claim 6 holds
  (:func:`rinslib.envelope.claim_shares`, also per setting);
* ``envelope_spot_checks.json``: the best and the worst case-a point of each option
  (latitude) in the nonlinear Monte Carlo, 50 runs x 24 h x 100 Hz, seed 0
  (:func:`rinslib.envelope.spot.spot_checks`).

Each file carries its provenance (the exact command, git commit, date, versions), the
configuration and the catalogue's sequences and axis assignments it was computed for
(``catalogue``); ``tests/test_envelope.py`` fails when those differ from the current
catalogue (the files are then stale: rerun this script). The envelope took 940 CPU seconds
(``benchmarks/bench_envelope.py --json``: about 8 minutes of two idle cores; 17 to 40 minutes
of wall time on a machine shared at load 4 to 11), the spot checks 10 x 50 runs of 24 h at
100 Hz (4 to 9 s each).
"""
from __future__ import annotations

import argparse
import datetime
import json
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def _provenance(command: str) -> dict:
    import numpy

    import rinslib
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                            cwd=ROOT).stdout.strip()
    return {"generated_by": "data/results/envelope_results.py", "command": command,
            "git_commit": commit or "unknown",
            "date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
            "rinslib": rinslib.__version__, "python": sys.version.split()[0],
            "numpy": numpy.__version__,
            "assumptions": "sensor presets 'default' and 'calibrated' (assumed values), "
                           "turntable 10 deg/s, 10 deg/s^2, site 34.8 N 113.6 E (assumed); "
                           "options 2-5 are reconstructions"}


def catalogue_record() -> dict:
    """The catalogue's sequence, axis assignment and status of each option.

    Returns
    -------
    dict
        ``{option: {"sequence", "inner_axis", "status"}}``.
    """
    from rinslib.catalogue import OPTIONS, get_scheme

    return {o: {"sequence": get_scheme(o).sequence, "inner_axis": get_scheme(o).inner_axis,
                "status": get_scheme(o).status} for o in OPTIONS}


def _si(x) -> dict:
    from rinslib.units import INDICATOR_NAMES

    return {n: float(v) for n, v in zip(INDICATOR_NAMES, x)}


def envelope_record(env, shares) -> dict:
    """The stored form of an envelope and its shares (SI).

    Parameters
    ----------
    env : rinslib.envelope.Envelope
    shares : dict
        :func:`rinslib.envelope.claim_shares` of it.

    Returns
    -------
    dict
        ``configuration``, ``members``, ``configs``, ``seconds``, ``summary`` (option ->
        preset -> "mode value" -> case -> min/median/max), ``best_gap_max`` (option -> preset
        -> timing), ``shares``.
    """
    import numpy as np

    summ = env.summary()
    timing_keys = [f"{m} {v:g}" for m, v in env.timings]
    out = {"summary": {}, "best_gap_max": {}}
    for o in env.options:
        out["summary"][o] = {pr: {tk: {c: {k: _si(summ[o][k][p, g, ci])
                                           for k in ("min", "median", "max")}
                                       for ci, c in enumerate(env.cases)}
                                  for g, tk in enumerate(timing_keys)}
                             for p, pr in enumerate(env.presets)}
        out["best_gap_max"][o] = {pr: {tk: _si(np.nanmax(env.best_gap[o][:, p, g], axis=0))
                                       for g, tk in enumerate(timing_keys)}
                                  for p, pr in enumerate(env.presets)}
    out["shares"] = {k: {"text": v["text"], "share": v["share"], "by_preset": v["by_preset"],
                         "by_case": v["by_case"], "holds_everywhere": v["holds_everywhere"],
                         "fails_everywhere": v["fails_everywhere"],
                         "by_setting": {pr: {tk: {c: float(v["by_setting"][p, g, ci])
                                                  for ci, c in enumerate(env.cases)}
                                             for g, tk in enumerate(timing_keys)}
                                        for p, pr in enumerate(env.presets)}}
                     for k, v in shares.items()}
    out["configuration"] = {"options": list(env.options), "presets": list(env.presets),
                            "timings": [[m, v] for m, v in env.timings],
                            "cases": list(env.cases), **env.settings}
    out["members"] = {o: {name: {"sequence": s.sequence, "inner_axis": s.inner_axis,
                                 "status": s.status} for name, s in env.schemes[o].items()}
                      for o in env.options}
    out["configs"] = env.n_configs
    out["seconds"] = round(env.seconds, 1)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="store the envelope results")
    parser.add_argument("--out-dir", type=Path, default=HERE, help="folder (default here)")
    parser.add_argument("--skip-spot", action="store_true", help="no nonlinear spot checks")
    parser.add_argument("--runs", type=int, default=50, help="Monte Carlo runs per point")
    opts = parser.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    from rinslib.envelope import claim_shares, evaluate_envelope
    from rinslib.envelope.spot import spot_checks

    command = "python data/results/envelope_results.py" + (" --skip-spot" if opts.skip_spot
                                                           else "")
    opts.out_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    env = evaluate_envelope(progress=lambda d, t: print(f"envelope: {d}/{t} tasks, "
                                                         f"{time.perf_counter() - t0:.0f} s",
                                                         file=sys.stderr, flush=True))
    shares = claim_shares(env)
    rec = {"provenance": _provenance(command), "catalogue": catalogue_record(),
           **envelope_record(env, shares)}
    (opts.out_dir / "envelope_shares.json").write_text(json.dumps(rec, indent=1) + "\n",
                                                       encoding="utf-8")
    if opts.skip_spot:
        return 0
    res = spot_checks(env, runs=opts.runs, hours=24.0, imu_rate=100.0, seed=0,
                      progress=lambda d, t: print(f"spot checks: {d}/{t}", file=sys.stderr,
                                                  flush=True))
    points = []
    for r in res:
        s = env.schemes[r["option"]][r["scheme"]]
        points.append({"option": r["option"], "which": r["which"], "family": r["family"],
                       "scheme": r["scheme"], "sequence": s.sequence, "inner_axis": s.inner_axis,
                       "start": r["start"], "preset": r["preset"], "timing": list(r["timing"]),
                       "case": r["case"], "signs": [int(x) for x in r["signs"]],
                       "envelope_value": r["value"], "linear": _si(r["linear"]),
                       "nonlinear": _si(r["nonlinear"]),
                       "nonlinear_stderr": _si(r["nonlinear_stderr"]),
                       "rel_indicator": _si(r["rel_indicator"]), "rel_path": _si(r["rel_path"]),
                       "rel_beyond_noise": _si(r["rel_beyond_noise"]),
                       "confirmed": r["confirmed"], "wall_s": round(r["wall_s"], 1)})
    spot = {"provenance": _provenance(command), "catalogue": catalogue_record(),
            "configuration": {"runs": opts.runs, "hours": 24.0, "imu_rate": 100.0, "seed": 0,
                              "indicator": "lat_m", "tolerance": 0.02,
                              "envelope": rec["configuration"]},
            "points": points}
    (opts.out_dir / "envelope_spot_checks.json").write_text(json.dumps(spot, indent=1) + "\n",
                                                            encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
