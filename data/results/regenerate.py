"""Regenerate the result files in this folder from the library, with their provenance.

    .venv/bin/python data/results/regenerate.py        (about 2 minutes on 2 cores)
    .venv/bin/python data/results/regenerate.py --out-dir /tmp/r --skip simulate

For each catalogue option it runs, through the command line a user would type:
``simulate`` (the paper-scale Monte Carlo: 50 runs x 24 h x 100 Hz, metric max |x|),
``covariance`` (the linear model's exact statistics), ``residuals`` (drift, scale,
install) and ``velocity``, all with the assumed default sensor errors and turntable timing
(10 deg/s, 10 deg/s^2, 60 s dwell; see book chapter "Navigation simulation"). Each JSON is
written as ``<command>_<option>[_<error>].json``; ``provenance.json`` records the git
commit, the date, the exact commands and the package versions. The book does not read
these files: it recomputes everything on every build. They are here so that a user can
compare numbers without running anything, and diff them across versions.

``--out-dir DIR`` writes the files (and ``provenance.json``) to ``DIR`` instead of this
folder, ``--skip COMMAND`` (repeatable) leaves a command out: together they check that a
change of the code leaves the stored results unchanged (e.g. ``diff`` against this folder)
without the paper-scale simulation.
"""
from __future__ import annotations

import argparse
import datetime
import json
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent


def _run(args: list[str]) -> dict:
    cmd = [sys.executable, "-m", "rinslib", *args, "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, check=True).stdout
    return json.loads(out)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="regenerate data/results")
    parser.add_argument("--out-dir", type=Path, default=HERE,
                        help="folder to write to (default: data/results)")
    parser.add_argument("--skip", action="append", default=[],
                        choices=["simulate", "covariance", "velocity", "residuals"],
                        help="leave this command out (repeatable)")
    opts = parser.parse_args(argv)
    out_dir = opts.out_dir
    out_dir.mkdir(parents=True, exist_ok=True)
    sys.path.insert(0, str(ROOT))
    import numpy
    import rinslib
    from rinslib.catalogue import OPTIONS, get_scheme

    commands = []
    for option in OPTIONS:
        jobs = [(["simulate", "--scheme", option, "--hours", "24", "--runs", "50", "--seed", "0"],
                 f"simulate_{option}.json"),
                (["covariance", "--scheme", option, "--hours", "24"], f"covariance_{option}.json"),
                (["velocity", "--scheme", option], f"velocity_{option}.json")]
        jobs += [(["residuals", "--scheme", option, "--error", e], f"residuals_{option}_{e}.json")
                 for e in ("drift", "scale", "install")]
        jobs = [(args, name) for args, name in jobs if args[0] not in opts.skip]
        for args, name in jobs:
            print("python -m rinslib", " ".join(args), "--json", flush=True)
            obj = _run(args)
            obj.setdefault("status", get_scheme(option).status)
            (out_dir / name).write_text(json.dumps(obj, indent=2) + "\n", encoding="utf-8")
            commands.append({"file": name, "command": "python -m rinslib " + " ".join(args) + " --json"})
    commit = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                            cwd=ROOT).stdout.strip()
    prov = {
        "generated_by": "data/results/regenerate.py",
        "git_commit": commit or "unknown",
        "date_utc": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
        "rinslib": rinslib.__version__, "python": sys.version.split()[0], "numpy": numpy.__version__,
        "assumptions": "default sensor errors (rinslib.sensors preset 'default': assumed values, "
                       "except the paper's 50 ug accelerometer bias), turntable 10 deg/s, "
                       "10 deg/s^2, 60 s dwell, 100 Hz, site 34.8 N 113.6 E (all assumed)",
        "scheme_statuses": {o: get_scheme(o).status for o in OPTIONS},
        "files": commands,
    }
    (out_dir / "provenance.json").write_text(json.dumps(prov, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
