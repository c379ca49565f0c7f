"""Reproducibility check (``make check-repro``): the chapters' stochastic and discrete results
under other BLAS kernels and thread counts.

Every result the book shows that a seed or a discrete choice decides (the seeded draws
themselves, the emulated experiments and their rankings, a Monte Carlo, the sampled linear
indicators, an envelope sample with its sign patterns, start spans and extremes, the design
ranks and the chosen stops, the claims scorecard) is rerun small but real in one process
per *variant* of the environment: OpenBLAS core types (``OPENBLAS_CORETYPE``) and thread
counts (``OPENBLAS_NUM_THREADS``, ``OMP_NUM_THREADS``, ``NUMBA_NUM_THREADS``); by default
Haswell and Sandybridge kernels on two threads and on one, the last also with AVX and FMA
hidden from numpy's SIMD loops and from glibc's libm (``:oldcpu``, :data:`OLD_CPU`). The
kernel each variant really ran is printed (threadpoolctl). The reference variant also runs
the rankings through a process pool, which must give the same bits as its thread pool.
The results are compared with the first variant's: seeded draws and discrete outcomes
(ranks, stops, signs, verdicts, printed text) exactly, other floating-point results to
``1e-9`` relative (plus ``1e-12`` of the largest value of the same array, for entries that
are zero up to rounding). Each difference is printed with the command that
shows it; the exit status is 1 when there is one.

Usage::

    .venv/bin/python tools/check_repro.py                  # every variant, compare (about 3 min)
    .venv/bin/python tools/check_repro.py --variants Haswell:2,Sandybridge:1
    .venv/bin/python tools/check_repro.py --probe --only rankings   # one variant's numbers (JSON)
"""
from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RTOL = 1e-9
"""Relative tolerance of floating-point results."""
SCALE_TOL = 1e-12
"""Absolute tolerance as a fraction of the largest magnitude of the same array."""
DEFAULT_VARIANTS = "Haswell:2,Sandybridge:2,Haswell:1,Sandybridge:1:oldcpu"
"""Core type and thread count of each variant; the first is the reference."""
THREAD_VARS = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "NUMBA_NUM_THREADS", "MKL_NUM_THREADS")

STUDIES = {}


def study(name, command):
    """Register a probe ``name``; ``command`` reruns the same numbers by hand."""
    def deco(func):
        STUDIES[name] = (func, command)
        return func
    return deco


def _arr(x):
    import numpy as np

    return np.asarray(x).tolist()


# --------------------------------------------------------------------------- the probes


@study("draws", "(library) Sampler.draws, run_errors, SensorErrors.draw, splitmix_normals")
def _draws():
    """The seeded variates themselves: turn-on errors, Gauss-Markov starts, counter-based
    innovations, the Monte Carlo's drawn errors."""
    import numpy as np

    from rinslib import get_scheme
    from rinslib.errormodel import unit_responses
    from rinslib.experiment import Sampler, run_model
    from rinslib.montecarlo import run_keys
    from rinslib.sensors import lab_turntable
    from rinslib.sensors import SensorErrors
    from rinslib.strapdown import run_errors, splitmix_normals

    s, tt = get_scheme("option5"), lab_turntable()
    resp = unit_responses(s, tt, 1.0)
    sm = Sampler(resp, run_model("lab", s, 15.0, tt))
    exact, floats = {}, {}
    for e in range(3):
        key, delta, g0, noise = sm.draws(0, (e, 4))
        exact[f"run {e}"] = {"key": int(key), "turn_on": _arr(delta), "gm_start": _arr(g0),
                             "innovations": _arr(splitmix_normals(key, 0, 26))}
        floats[f"run {e} alignment noise"] = _arr(noise)
    keys, children = run_keys(0, 3)
    lab = SensorErrors.from_preset("lab")
    exact["monte carlo keys"] = [int(k) for k in keys]
    exact["turn-on biases"] = [_arr(run_errors(lab, k).gyro_bias) for k in keys]
    sd = SensorErrors.from_preset("default")
    exact["case b draws"] = [_arr(sd.draw(np.random.default_rng(c), sd.noise_only()).gyro_bias)
                             for c in children]
    return {"exact": exact, "float": floats}


def _rankings_record(executor=None):
    from rinslib.experiment import rankings
    from rinslib.sensors import lab_turntable

    r = rankings("lab", experiments=40, seed=0, turntable=lab_turntable(), executor=executor)
    d = r.to_dict()
    d.pop("seconds")
    return {"exact": d, "float": {v: _arr(m) for v, m in r.maxima.items()}}


@study("rankings", "python -m rinslib rankings --experiments 40 --json")
def _rankings():
    """Chapter 7: the one-run-per-scheme rankings (probabilities exact, maxima 1e-9)."""
    return _rankings_record()


@study("rankings_process_pool", "(library) rankings(..., executor=ProcessPoolExecutor(2))")
def _rankings_pool():
    """The same rankings through a process pool: the same bits as the thread pool."""
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(2) as ex:
        return _rankings_record(ex)


@study("experiment", "python -m rinslib experiment --scheme option5 --imu lab --hours 0.25 "
                     "--runs 2 --json")
def _experiment():
    """Chapter 7: emulated laboratory runs (alignment, then the nonlinear navigation)."""
    from rinslib import get_scheme
    from rinslib.experiment import run_experiment

    r = run_experiment(get_scheme("option5"), "lab", 15.0, 0.25, runs=2, seed=0)
    d = r.to_dict()
    d.pop("samples_per_s")
    return {"exact": {"runs": d["runs"], "seed": d["seed"]},
            "float": {"errors": d["errors"], "alignment": d["alignment"],
                      "max": _arr(r.indicators("max"))}}


@study("monte_carlo", "python -m rinslib simulate --scheme option1 --hours 0.2 --runs 4 "
                      "--case b --json")
def _monte_carlo():
    """Chapter 4: a case-b Monte Carlo (drawn errors, noise)."""
    from rinslib import get_scheme
    from rinslib.montecarlo import SimConfig, run_monte_carlo
    from rinslib.sensors import SensorErrors

    r = run_monte_carlo(SimConfig(get_scheme("option1"), hours=0.2),
                        SensorErrors.from_preset("default"), runs=4, seed=0, case="b")
    return {"exact": {}, "float": {"max": _arr(r.indicators("max")),
                                   "final": _arr(r.indicators("final"))}}


@study("sampled_indicators", "(library) errormodel.sampled_indicators(option5, lab, 40 runs)")
def _sampled():
    """Chapter 5: runs of the linear model with laboratory terms (Cholesky draws)."""
    from rinslib import get_scheme
    from rinslib.errormodel import noise_levels, parameter_vector, sampled_indicators
    from rinslib.errormodel import unit_responses
    from rinslib.sensors import SensorErrors

    lab = SensorErrors.from_preset("lab")
    resp = unit_responses(get_scheme("option5"), hours=6.0)
    out = sampled_indicators(resp, parameter_vector(lab), *noise_levels(lab), "a", runs=40,
                             seed=1, lab=lab)
    return {"exact": {"runs": out["runs"]},
            "float": {"max_mean": _arr(out["max_mean"]), "max_std": _arr(out["max_std"])}}


@study("envelope", "(library) evaluate_envelope(catalogue and one sampled member per family, "
                   "2 h, default and calibrated)")
def _envelope():
    """Chapter 8: an envelope sample (values, sign patterns, start spans, extremes, shares)."""
    import numpy as np

    from rinslib.envelope import evaluate_envelope
    from rinslib.envelope.claims import claim_shares
    from rinslib.envelope.evaluate import configurations
    from rinslib.envelope.phases import catalogue_families, start_spans
    from rinslib.envelope.spot import envelope_extremes

    fams = catalogue_families()
    sampled = configurations(("option2", "option5"), sample=1, seed=0)
    for o, members in sampled.items():
        fams[o] = fams[o] + members[:2]
    env = evaluate_envelope(families=fams, timings=(("dwell", 60.0),),
                            presets=("default", "calibrated"), hours=2.0)
    exact = {"members": {o: [c for c in env.configs[o]] for o in env.options},
             "worst_signs": {o: _arr(v) for o, v in env.worst_signs.items()},
             "best_signs": {o: _arr(v) for o, v in env.best_signs.items()}}
    floats = {"values": {o: _arr(v) for o, v in env.values.items()}}
    spans = {}
    for p in env.presets:
        for o, per in start_spans(env, preset=p).items():
            for name, d in per.items():
                spans[f"{p} {o} {name}"] = {"argmin": d["argmin"], "argmax": d["argmax"]}
    exact["start spans"] = spans
    ext = envelope_extremes(env, 0)
    exact["extremes"] = [{k: (_arr(v) if k == "signs" else v) for k, v in e.items()
                          if k != "value"} for e in ext]
    floats["extreme values"] = [e["value"] for e in ext]
    shares = claim_shares(env)
    floats["shares per setting"] = {k: _arr(np.nan_to_num(v["by_setting"], nan=-1.0))
                                    for k, v in shares.items()}  # -1: no such setting
    exact["shares everywhere"] = {k: [v["holds_everywhere"], v["fails_everywhere"]]
                                  for k, v in shares.items()}
    return {"exact": exact, "float": floats}


@study("design", "python -m rinslib design --positions 16 --moves 180 --objective nav-24h "
                 "--limit 10 --json")
def _design():
    """Chapters 6 and 9: design ranks, the designed 16-position scheme, the worst stops."""
    from rinslib import design as D
    from rinslib import get_scheme
    from rinslib.catalogue import OPTIONS
    from rinslib.design.navigation import nav_objectives, nav_table, scheme_codes
    from rinslib.design.navsearch import NAV_24H, nav_search
    from rinslib.terms import PARAMS
    from rinslib.turntable import Turntable

    r3 = D.reconstruct(3)
    r5 = D.reconstruct(5)
    nav = nav_search(D.Constraints(16, "180"), NAV_24H, rerank=3, dt=60.0)
    exact = {"option3 ranks": list(r3.sequences[:20]), "option3 found": int(r3.found),
             "option5 ranks": list(r5.sequences[:20]),
             "nav-24h ranks": list(nav.sequences[:10]),
             "nav-24h reranked worst starts": [[_arr(r["worst_start_a"]), _arr(r["worst_start_b"])]
                                               for r in nav.reranked]}
    floats = {"nav-24h objective": {k: _arr(v[:10]) for k, v in nav.values.items()
                                    if k not in ("worst_term", "worst_start")},
              "nav-24h reranked": [r[NAV_24H] for r in nav.reranked]}
    exact["nav-24h worst"] = {"term": [PARAMS[int(i)] for i in nav.values["worst_term"][:10]],
                              "start": _arr(nav.values["worst_start"][:10])}
    stops = {}
    names = list(OPTIONS) + ["designed-16", "designed-32", "designed-64"]
    for name in names:
        s = get_scheme(name)
        moves, codes = scheme_codes(s)
        o = nav_objectives(codes, nav_table(moves, s.reading, Turntable(), s.inner_axis))
        stops[name] = {"worst_start": int(o["worst_start"][0]),
                       "worst_term": PARAMS[int(o["worst_term"][0])]}
        floats[f"{name} objectives"] = {k: float(v[0]) for k, v in o.items()
                                        if k not in ("worst_term", "worst_start")}
    exact["catalogue worst stops and terms"] = stops
    return {"exact": exact, "float": floats}


@study("scorecard", "python -m rinslib scorecard --sample 1 --experiments 20 --json")
def _scorecard():
    """Chapter 10: every verdict and its evidence text (exact), the shares (1e-9)."""
    out = subprocess.run([sys.executable, "-m", "rinslib", "scorecard", "--sample", "1",
                          "--experiments", "20", "--json", "--quiet"], cwd=ROOT,
                         capture_output=True, text=True, check=True)
    rec = json.loads(out.stdout)
    rows = rec["claims"] if isinstance(rec, dict) else rec
    exact = {r["claim"]: {k: v for k, v in r.items() if k != "share"} for r in rows}
    floats = {r["claim"]: r.get("share") for r in rows}
    return {"exact": exact, "float": floats}


def blas_in_use() -> list:
    """The BLAS libraries of this process: ``[(prefix, kernel, threads)]`` (threadpoolctl)."""
    import numpy  # noqa: F401  (load numpy's and scipy's BLAS before asking)
    import scipy.linalg  # noqa: F401
    from threadpoolctl import threadpool_info

    return [(i.get("prefix"), i.get("architecture"), i.get("num_threads"))
            for i in threadpool_info() if i.get("user_api") == "blas"]


def probe(only=None) -> dict:
    """Run the probes in this process: ``{name: {"exact", "float", "seconds"}}``."""
    out = {}
    for name, (func, _) in STUDIES.items():
        if only and name not in only:
            continue
        t0 = time.perf_counter()
        res = func()
        res["seconds"] = round(time.perf_counter() - t0, 2)
        out[name] = res
    return out


# --------------------------------------------------------------------------- comparison


def _leaves(x, path=""):
    """Flatten nested dicts and lists into ``{path: scalar}``."""
    if isinstance(x, dict):
        for k, v in x.items():
            yield from _leaves(v, f"{path}/{k}")
    elif isinstance(x, (list, tuple)):
        for i, v in enumerate(x):
            yield from _leaves(v, f"{path}[{i}]")
    else:
        yield path, x


def _scale(x) -> float:
    vals = [abs(v) for _, v in _leaves(x) if isinstance(v, float) and math.isfinite(v)]
    return max(vals, default=0.0)


def compare(ref: dict, got: dict) -> list:
    """Differences of one variant's results from the reference's.

    Returns
    -------
    list of (study, kind, path, reference value, value)
    """
    diffs = []
    for name, r in ref.items():
        g = got.get(name)
        if g is None:
            diffs.append((name, "missing", "", "present", "absent"))
            continue
        a, b = dict(_leaves(r["exact"])), dict(_leaves(g["exact"]))
        for k in sorted(set(a) | set(b)):
            if a.get(k, "absent") != b.get(k, "absent"):
                diffs.append((name, "exact", k, a.get(k, "absent"), b.get(k, "absent")))
        for top in r["float"] if isinstance(r["float"], dict) else [None]:
            ra = r["float"] if top is None else r["float"][top]
            ga = g["float"] if top is None else g["float"].get(top)
            scale = _scale(ra)
            a, b = dict(_leaves(ra)), dict(_leaves(ga))
            for k in sorted(set(a) | set(b)):
                x, y = a.get(k, "absent"), b.get(k, "absent")
                if isinstance(x, float) and isinstance(y, float):
                    if math.isnan(x) and math.isnan(y):
                        continue
                    tol = RTOL * max(abs(x), abs(y)) + SCALE_TOL * scale
                    if not abs(x - y) <= tol:
                        diffs.append((name, "float", f"/{top}{k}", x, y))
                elif x != y:
                    diffs.append((name, "float", f"/{top}{k}", x, y))
    return diffs


OLD_CPU = {"NPY_DISABLE_CPU_FEATURES": "AVX2 FMA3 X86_V3 X86_V4",
           "GLIBC_TUNABLES": "glibc.cpu.hwcaps=-AVX2,-FMA,-AVX"}
"""A variant ``CORE:THREADS:oldcpu`` also hides AVX and FMA from numpy's SIMD dispatch and
from glibc's libm (the ``exp``, ``sin``, ... of the compiled kernels): a CPU without them."""


def _env(core: str, threads: int, old_cpu: bool = False) -> dict:
    env = dict(os.environ)
    env["OPENBLAS_CORETYPE"] = core
    for v in THREAD_VARS:
        env[v] = str(threads)
    if old_cpu:
        env.update(OLD_CPU)
    return env


def _prefix(core: str, threads: int, old_cpu: bool = False) -> str:
    extra = "".join(f" {k}='{v}'" for k, v in OLD_CPU.items()) if old_cpu else ""
    return (f"OPENBLAS_CORETYPE={core} " + " ".join(f"{v}={threads}" for v in THREAD_VARS[:3])
            + extra)


def _probe_command(name: str) -> str:
    return f"{Path(sys.executable).name} tools/check_repro.py --probe --only {name}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variants", default=DEFAULT_VARIANTS,
                    help=f"CORETYPE:THREADS,... (the first is the reference), default "
                         f"{DEFAULT_VARIANTS}")
    ap.add_argument("--only", default=None, help="comma-separated probes (default all): "
                    + ", ".join(STUDIES))
    ap.add_argument("--probe", action="store_true",
                    help="run the probes in this process and print their JSON")
    ap.add_argument("--keep", default=None, help="directory for each variant's JSON")
    args = ap.parse_args(argv)
    only = None if args.only is None else [s.strip() for s in args.only.split(",") if s.strip()]
    if only and any(s not in STUDIES for s in only):
        print(f"error: --only: unknown probe(s) {sorted(set(only) - set(STUDIES))}; known: "
              f"{', '.join(STUDIES)}", file=sys.stderr)
        return 2
    if args.probe:
        res = probe(only)
        res["_blas"] = blas_in_use()
        json.dump(res, sys.stdout)
        print()
        return 0
    variants = []
    for item in args.variants.split(","):
        core, _, rest = item.strip().partition(":")
        thr, _, flag = rest.partition(":")
        if not core or not thr.isdigit() or int(thr) < 1 or flag not in ("", "oldcpu"):
            print(f"error: --variants: {item!r} is not CORETYPE:THREADS[:oldcpu]",
                  file=sys.stderr)
            return 2
        variants.append((core, int(thr), flag == "oldcpu"))
    if len(variants) < 2:
        print("error: --variants: at least two variants are needed", file=sys.stderr)
        return 2
    results, kernels_of, t_all = [], [], time.perf_counter()
    for core, thr, old in variants:
        cmd = [sys.executable, str(Path(__file__).resolve()), "--probe"]
        if only:
            cmd += ["--only", ",".join(only)]
        t0 = time.perf_counter()
        p = subprocess.run(cmd, cwd=ROOT, env=_env(core, thr, old), capture_output=True,
                           text=True)
        if p.returncode != 0:
            print(f"{_prefix(core, thr, old)}: the probe failed (status {p.returncode}):\n"
                  f"{p.stderr[-3000:]}", file=sys.stderr)
            return 1
        res = json.loads(p.stdout)
        blas = res.pop("_blas")
        results.append(res)
        kernels = sorted({f"{k} kernel, {n} thread(s)" for _, k, n in blas})
        timing = ", ".join(f"{k} {v['seconds']:.0f} s" for k, v in res.items())
        print(f"variant {_prefix(core, thr, old)}: BLAS {'; '.join(kernels)}; "
              f"{time.perf_counter() - t0:.0f} s ({timing})", flush=True)
        kernels_of.append({k for _, k, _ in blas})
        if args.keep:
            Path(args.keep).mkdir(parents=True, exist_ok=True)
            Path(args.keep, f"{core}_{thr}{'_oldcpu' if old else ''}.json").write_text(p.stdout)
    n_diff = 0
    for (core, _, _), used in zip(variants[1:], kernels_of[1:]):
        if core != variants[0][0] and used == kernels_of[0]:
            print(f"note: OPENBLAS_CORETYPE={core} ran the same kernels as the reference "
                  f"({', '.join(sorted(map(str, used)))}): not a kernel change on this CPU")
    ref_v = variants[0]
    ref = results[0]
    checks = [(ref_v, "rankings_process_pool", "rankings")] if (
        "rankings" in ref and "rankings_process_pool" in ref) else []
    for var, res in zip(variants[1:], results[1:]):
        groups = {}
        for study_name, kind, path, x, y in compare(ref, res):
            groups.setdefault(study_name, []).append((kind, path, x, y))
        for study_name, items in groups.items():
            n_diff += len(items)
            print(f"DIFFERENT {study_name}: {len(items)} value(s) under {_prefix(*var)} "
                  f"against {_prefix(*ref_v)}\n  shown by: {_prefix(*var)} "
                  f"{_probe_command(study_name)}\n  (the same numbers: "
                  f"{STUDIES[study_name][1]})")
            for kind, path, x, y in items:
                print(f"  {kind} {path}: {x!r} -> {y!r}")
    for var, a, b in checks:  # executors within the reference variant: bitwise
        la = dict(_leaves([ref[a]["exact"], ref[a]["float"]]))
        lb = dict(_leaves([ref[b]["exact"], ref[b]["float"]]))
        bad = [k for k in la if la[k] != lb.get(k)]
        if bad:
            n_diff += len(bad)
            print(f"DIFFERENT {a} against {b}: {len(bad)} value(s), must be bitwise equal\n"
                  f"  shown by: {_prefix(*var)} {_probe_command(a + ',' + b)}")
            for k in bad:
                print(f"  {k}: {la[k]!r} -> {lb.get(k)!r}")
    total = time.perf_counter() - t_all
    names = ", ".join(ref)
    if n_diff:
        print(f"check-repro: {n_diff} difference(s) over {len(variants)} variants "
              f"({total:.0f} s)")
        return 1
    print(f"check-repro: no difference over {len(variants)} variants "
          f"({'; '.join(_prefix(*v) for v in variants)}) in {names}: seeded draws and "
          f"discrete outcomes bitwise, other values within {RTOL:g} relative"
          + ("; the rankings through a process pool bitwise equal to the thread pool's"
             if checks else "") + f" ({total:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
