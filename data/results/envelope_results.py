"""Compute and store the envelope results: the shares of claim 6 and the nonlinear spot checks.

    .venv/bin/python data/results/envelope_results.py     (= make results ONLY=envelope ALL=1)
    .venv/bin/python data/results/envelope_results.py --out-dir /tmp/e --skip-spot
                                                           (a scratch copy, shares only)

:func:`compute` is the study ``envelope`` of :mod:`rinslib.store` (``make results``
recomputes it when its digest is stale, on local processes or a Dask cluster). Without
``--out-dir`` this script recomputes it through the store (digests in ``provenance.json``);
``--out-dir DIR`` writes a scratch copy to ``DIR`` (no digest), where ``--skip-spot`` and
``--runs`` may differ from the registered study. The files:

* ``envelope_shares.json``: the default envelope of :func:`rinslib.envelope.evaluate_envelope`
  (the five options, each reconstruction family's seeded sample of 2 members, every cyclic
  start, the presets ``default`` and ``calibrated``, the six timings of
  ``rinslib.envelope.TIMINGS``, case a with the given, the worst and the best sign pattern
  and case b, 24 h, 10 s output step): its minimum, weighted median and maximum per option
  and setting (display units, ``units``: m, m/s, arcsec; :func:`rinslib.envelope.results.
  shares_record`), the largest error bound of the best sign pattern, and the
  probability, per setting, that each sub-claim of claim 6 holds
  (:func:`rinslib.envelope.claim_shares`): over the adopted families (``shares``) and, the
  sensitivity, over every family equally (``shares_all_families``);
* ``envelope_spot_checks.json``: the best and the worst case-a point of each option
  (latitude) in the nonlinear Monte Carlo, 50 runs x 24 h x 100 Hz, seed 0
  (:func:`rinslib.envelope.spot.spot_checks`).

Each file carries its provenance (the exact command, git commit, date, versions), the
configuration and the catalogue's sequences and axis assignments it was computed for
(``catalogue``); its digest is in ``provenance.json`` and ``tests/test_freshness.py`` fails
when it is stale. The envelope took 940 CPU seconds
(``benchmarks/bench_envelope.py --json``: about 8 minutes of two idle cores; 17 to 40 minutes
of wall time on a machine shared at load 4 to 11), the spot checks 10 x 50 runs of 24 h at
100 Hz (4 to 9 s each).
"""
from __future__ import annotations

import argparse
import datetime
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


def _log(what: str, t0: float):
    """A progress callback printing ``what: done/total`` lines on stderr."""
    return lambda d, t: print(f"{what}: {d}/{t} tasks, {time.perf_counter() - t0:.0f} s",
                              file=sys.stderr, flush=True)


def compute(runs: int = 50, spot: bool = True, executor=None) -> dict:
    """The stored envelope records, by repository path.

    Parameters
    ----------
    runs : int
        Monte Carlo runs per spot check.
    spot : bool
        Also the nonlinear spot checks (``envelope_spot_checks.json``).
    executor : concurrent.futures.Executor, optional
        Spreads the envelope's and the spot checks' tasks (default: a local thread pool).

    Returns
    -------
    dict
        ``{"data/results/envelope_shares.json": record, ...}``.
    """
    sys.path.insert(0, str(ROOT))
    from rinslib.envelope import claim_shares, evaluate_envelope
    from rinslib.envelope.results import UNITS, catalogue_record, shares_record, spot_record
    from rinslib.envelope.spot import spot_checks

    command = "python data/results/envelope_results.py"
    t0 = time.perf_counter()
    env = evaluate_envelope(executor=executor, progress=_log("envelope", t0))
    rec = {"provenance": _provenance(command), "catalogue": catalogue_record(),
           **shares_record(env, claim_shares(env), claim_shares(env, families="all"))}
    out = {"data/results/envelope_shares.json": rec}
    if not spot:
        return out
    res = spot_checks(env, runs=runs, hours=24.0, imu_rate=100.0, seed=0, executor=executor,
                      progress=_log("spot checks", t0))
    points = spot_record(env, res)
    out["data/results/envelope_spot_checks.json"] = {
        "provenance": _provenance(command), "catalogue": catalogue_record(),
        "units": dict(UNITS), "configuration": {"runs": runs, "hours": 24.0, "imu_rate": 100.0, "seed": 0,
                          "indicator": "lat_m", "tolerance": 0.02,
                          "envelope": rec["configuration"]},
        "points": points}
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="store the envelope results")
    parser.add_argument("--out-dir", type=Path, help="write a scratch copy to this folder "
                        "(default: data/results, through the store, with digests)")
    parser.add_argument("--skip-spot", action="store_true",
                        help="no nonlinear spot checks (with --out-dir only)")
    parser.add_argument("--runs", type=int, default=50,
                        help="Monte Carlo runs per point (other than 50: with --out-dir only)")
    opts = parser.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    from rinslib import store

    if opts.out_dir is None:
        if opts.skip_spot or opts.runs != 50:
            print("error: --skip-spot and --runs write a result other than the registered one: "
                  "give --out-dir", file=sys.stderr)
            return 2
        return store.main(["--all", "--only", "envelope"])
    if opts.runs < 1:
        print(f"error: --runs must be at least 1, got {opts.runs}", file=sys.stderr)
        return 2
    for path, obj in compute(opts.runs, not opts.skip_spot).items():
        target = opts.out_dir / Path(path).name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(store.serialize(path, obj), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
