"""The command line ``python -m rinslib``, as a user runs it: every command's JSON record
against the library function it wraps, the shared option names and their old aliases,
bad input (one ``error:`` line naming the option, exit status 2), and a light, circle-free
``rinslib.cli`` (``--help`` imports no numba, sympy or scipy)."""
import ast
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from rinslib import Turntable, get_scheme
import importlib

from rinslib.cli import COMMANDS, main
from rinslib.units import INDICATOR_NAMES as INDICATORS
from rinslib.units import indicator_factors

ROOT = Path(__file__).resolve().parents[1]
HEAVY = ("numba", "sympy", "scipy")


def run(*args, python_flags=()):
    p = subprocess.run([sys.executable, *python_flags, "-m", "rinslib", *args],
                       capture_output=True, text=True, cwd=ROOT)
    return p.returncode, p.stdout, p.stderr


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def _imported(stderr: str) -> set[str]:
    """Module names of a ``python -X importtime`` report."""
    names = set()
    for line in stderr.splitlines():
        if line.startswith("import time:") and line.count("|") == 2:
            name = line.rsplit("|", 1)[1].strip()
            if name != "package":
                names.add(name)
    return names


# ---- the command table, lazy imports, no circle ---------------------------------------------
def test_every_command_loads_its_entry_points():
    core = {"schemes", "residuals", "velocity", "simulate", "covariance", "budget", "design"}
    assert set(COMMANDS) == core | {"report", "align", "experiment", "rankings", "envelope",
                                   "scorecard"}
    for name, help_ in COMMANDS.items():
        module = importlib.import_module(f"rinslib.cli.{name}")
        assert callable(module.add_arguments) and callable(module.run) and help_
        assert "issue" not in help_.lower()


def test_help_imports_no_numba_sympy_or_scipy():
    rc, out, err = run("--help", python_flags=("-X", "importtime"))
    assert rc == 0
    for name in COMMANDS:
        assert name in out
    mods = _imported(err)
    assert "rinslib.cli" in mods
    heavy = sorted(m for m in mods if m.split(".")[0] in HEAVY)
    assert not heavy, f"python -m rinslib --help imports {heavy[:5]}"
    assert not [m for m in mods if m.startswith("rinslib.cli.")]  # no command module


def test_only_the_chosen_command_module_is_imported():
    code = ("import sys; from rinslib.cli import main; rc = main(['schemes', '--json']); "
            "print(sorted(m for m in sys.modules if m.startswith('rinslib.cli')), file=sys.stderr)")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert p.returncode == 0 and json.loads(p.stdout)
    assert set(ast.literal_eval(p.stderr.strip().splitlines()[-1])) == {
        "rinslib.cli", "rinslib.cli.inputs", "rinslib.cli.options", "rinslib.cli.output",
        "rinslib.cli.schemes", "rinslib.cli.tables"}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _rinslib_imports(path: Path) -> set[str]:
    """The rinslib modules that the file ``path`` imports, at the top or in functions
    (``from . import x`` counts as ``<package>.x``)."""
    name = _module_name(path)
    pkg = name if path.name == "__init__.py" else name.rpartition(".")[0]
    deps = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = pkg.split(".")
                base = base[: len(base) - (node.level - 1)]
            else:
                base = []
            target = ".".join(base + ([node.module] if node.module else []))
            if node.module:
                deps.add(target)
            else:
                deps.update(f"{target}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            deps.update(a.name for a in node.names)
    return {d for d in deps if d == "rinslib" or d.startswith("rinslib.")}


def test_cli_has_no_import_circle():
    files = sorted((ROOT / "rinslib").rglob("*.py"))
    graph = {_module_name(p): _rinslib_imports(p) for p in files}
    cli = {m for m in graph if m == "rinslib.cli" or m.startswith("rinslib.cli.")}
    # nothing of the library imports the command line (only rinslib/__main__.py does)
    for m, deps in graph.items():
        if m not in cli and m != "rinslib.__main__":
            assert not {d for d in deps if d == "rinslib.cli" or d.startswith("rinslib.cli.")}, m
    # the command modules import the shared options, never the package that dispatches
    for m in cli - {"rinslib.cli"}:
        assert "rinslib.cli" not in graph[m], m
    # the shared options and output import nothing of cli; the inputs only the output
    assert not graph["rinslib.cli.options"] & cli
    assert not graph["rinslib.cli.output"] & cli
    assert graph["rinslib.cli.inputs"] & cli <= {"rinslib.cli.output"}
    state = {}

    def visit(m, stack):
        state[m] = 1
        for d in sorted(graph[m] & cli):
            assert state.get(d) != 1, "import circle: " + " -> ".join(stack + [d])
            if d not in state:
                visit(d, stack + [d])
        state[m] = 2

    for m in sorted(cli):
        if m not in state:
            visit(m, [m])


# ---- schemes --------------------------------------------------------------------------------
def test_schemes_json_lists_the_five_options_with_properties():
    from rinslib.catalogue import catalogue

    rc, out, _ = run("schemes", "--json")
    assert rc == 0
    rows = json.loads(out)
    # the whole catalogue: the paper's five options first, then this project's designed schemes
    assert [r["name"] for r in rows] == list(catalogue())
    assert [r["name"] for r in rows[:5]] == [f"option{i}" for i in range(1, 6)]
    assert all(r["status"] == "designed" for r in rows[5:])
    for r in rows:
        for key in ("name", "aliases", "positions", "max_cumulative_deg", "closed",
                    "compensation_period", "odd_symmetry", "status", "source"):
            assert key in r
    assert rows[0]["max_cumulative_deg"] == {"z": 720.0, "y": 720.0}
    assert rows[0]["status"] == "recovered"


def test_schemes_record_is_scheme_properties(capsys):
    from rinslib.properties import scheme_properties

    rows = _json(capsys, ["schemes", "--scheme", "option5", "--scheme", "o1", "--json"])
    assert rows == json.loads(json.dumps([scheme_properties(get_scheme("option5")),
                                          scheme_properties(get_scheme("option1"))]))


def test_schemes_table_and_inline_scheme(capsys):
    assert main(["schemes"]) == 0
    assert "option5" in capsys.readouterr().out
    assert main(["schemes", "--scheme", "E E G G F F H H H H F F G G E E", "--json"]) == 0
    rec = json.loads(capsys.readouterr().out)[0]
    assert rec["positions"] == 16 and rec["status"] == "user" and rec["closed"]


@pytest.mark.parametrize("spec, words", [("option9", "not a known scheme"),
                                         ("E G", "alpha = 0 or 180")])
def test_bad_scheme_is_a_clear_error(spec, words):
    rc, out, err = run("schemes", "--scheme", spec)
    assert rc == 2 and words in err and "Traceback" not in err


def test_unknown_command_or_option():
    rc, _, err = run("schemes", "--colour")
    assert rc == 2 and "unrecognized arguments" in err
    rc, _, err = run("colour")
    assert rc == 2 and "invalid choice" in err


# ---- residuals and velocity -----------------------------------------------------------------
def test_cli_residuals_json(capsys):
    assert main(["residuals", "--scheme", "option1", "--error", "scale", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    for key in ("scheme", "error", "unit", "max", "mean"):
        assert key in r
    assert set(r["max"]) == set(r["mean"]) == {"x", "y", "z"}
    assert r["max"]["z"] == pytest.approx(4 * math.pi)


def test_residuals_record_is_scheme_metrics(capsys):
    from rinslib.catalogue import paper_options
    from rinslib.modulation import rotation_angle, scheme_metrics

    r = _json(capsys, ["residuals", "--scheme", "option5", "--error", "drift", "--rate-dps",
                       "4", "--dwell-s", "9", "--json"])
    assert set(r) == {"scheme", "status", "positions", "reading", "error", "unit", "combine",
                      "dwell_s", "rate_dps", "omega_dwell_rad", "max", "mean", "area",
                      "area_repeats", "area_note", "rotation_deg"}
    wd = math.radians(4.0) * 9.0
    horizon = max(rotation_angle(s) for s in paper_options())
    m = scheme_metrics(get_scheme("option5"), errors=("drift",), rate=1.0, dwell=wd,
                       horizon=horizon, combine="sum")["drift"]
    assert r["omega_dwell_rad"] == wd and r["dwell_s"] == 9.0 and r["rate_dps"] == 4.0
    assert [r["max"][a] for a in "xyz"] == [float(round(x, 12)) for x in m["max"]]
    assert [r["mean"][a] for a in "xyz"] == [float(round(x, 12)) for x in m["mean"]]
    assert r["rotation_deg"] == math.degrees(rotation_angle(get_scheme("option5")))


def test_cli_inline_scheme_and_velocity(capsys):
    assert main(["residuals", "--scheme", "A C B D", "--error", "drift", "--json"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["scheme"] == "A C B D" and r["status"] == "user"
    assert main(["velocity", "--scheme", "option2", "--json"]) == 0
    v = json.loads(capsys.readouterr().out)
    assert set(v["max"]) == set(v["mean"]) == {"east", "north"}
    assert set(v["east"]) == {"max", "mean"}
    assert main(["velocity", "--scheme", "option2"]) == 0
    assert "east" in capsys.readouterr().out


def test_velocity_record_is_velocity_metrics(capsys):
    from rinslib.velocity import velocity_metrics

    v = _json(capsys, ["velocity", "--scheme", "option2", "--error", "gyro_scale", "--json"])
    assert set(v) - {"inner_axis"} == {"scheme", "status", "positions", "reading", "error",
                                       "unit", "combine", "dwell_s", "rate_dps",
                                       "omega_dwell_rad", "max", "mean", "final", "east",
                                       "north"}
    assert v.get("inner_axis", "y") == get_scheme("option2").inner_axis  # only if not y
    m = velocity_metrics(get_scheme("option2"), sources=("gyro_scale",), rate=1.0, dwell=0.0,
                         g=1.0, combine="sum")["gyro_scale"]
    for k in ("max", "mean", "final"):
        assert [v[k]["east"], v[k]["north"]] == [float(round(x, 12)) for x in m[k]]
    assert v["east"] == {"max": v["max"]["east"], "mean": v["mean"]["east"]}


@pytest.mark.parametrize("command, extra", [("residuals", ["--error", "drift"]),
                                            ("velocity", [])])
def test_rate_and_dwell_keep_their_old_names_as_hidden_aliases(command, extra, capsys):
    base = [command, "--scheme", "option3", *extra, "--json"]
    new = _json(capsys, base + ["--rate-dps", "3", "--dwell-s", "7"])
    old = _json(capsys, base + ["--rate", "3", "--dwell", "7"])
    assert new == old and new["rate_dps"] == 3.0 and new["dwell_s"] == 7.0
    assert new["omega_dwell_rad"] == math.radians(3.0) * 7.0
    default = _json(capsys, base)
    assert default["rate_dps"] == 10.0 and default["dwell_s"] == 0.0
    with pytest.raises(SystemExit):
        main([command, "--help"])
    helptext = capsys.readouterr().out
    assert "--rate-dps" in helptext and "--dwell-s" in helptext
    assert "--rate " not in helptext and "--dwell " not in helptext


def test_residuals_and_velocity_bad_input(capsys):
    assert main(["residuals", "--scheme", "Q Q", "--error", "drift"]) == 2
    assert "error:" in capsys.readouterr().err
    assert main(["velocity", "--scheme", "option1", "--dwell", "-3"]) == 2


# ---- simulate -------------------------------------------------------------------------------
def test_cli_json(tmp_path, capsys):
    path = tmp_path / "r.json"
    rc = main(["simulate", "--scheme", "option4", "--hours", "0.1", "--runs", "3",
               "--imu-rate", "20", "--json", "--out", str(path), "--metric", "rms"])
    assert rc == 0
    obj = json.loads(capsys.readouterr().out)
    assert obj == json.loads(path.read_text())
    assert {"scheme", "hours", "runs", "metric", "samples_per_s", "errors"} <= set(obj)
    assert obj["scheme"] == "option4" and obj["runs"] == 3 and obj["metric"] == "rms"
    assert set(obj["errors"]) == {"lat_m", "lon_m", "ve_mps", "vn_mps", "roll_arcsec",
                                  "pitch_arcsec", "yaw_arcsec"}
    assert all(set(v) == {"mean", "std"} for v in obj["errors"].values())


def test_simulate_record_is_run_monte_carlo(capsys):
    from rinslib.montecarlo import SimConfig, run_monte_carlo
    from rinslib.sensors import SensorErrors

    obj = _json(capsys, ["simulate", "--scheme", "option2", "--hours", "0.05", "--runs", "2",
                         "--imu-rate", "20", "--seed", "3", "--dwell-s", "30", "--json"])
    assert set(obj) - {"inner_axis"} == {"scheme", "hours", "runs", "metric", "samples_per_s",
                                         "errors"}
    assert obj.get("inner_axis", "y") == get_scheme("option2").inner_axis  # only if not y
    cfg = SimConfig(get_scheme("option2"), hours=0.05, imu_rate=20.0,
                    turntable=Turntable.from_degrees(10.0, 10.0, 30.0))
    res = run_monte_carlo(cfg, SensorErrors.from_preset("default"), runs=2, seed=3,
                          metric="max")
    assert obj["errors"] == json.loads(json.dumps(res.summary()))
    assert obj["metric"] == "max" and obj["hours"] == 0.05


@pytest.mark.parametrize("argv, msg", [
    (["--scheme", "nonsense"], "not a known scheme"),
    (["--scheme", "o1", "--hours", "-1"], "hours"),
    (["--scheme", "o1", "--hours", "0"], "hours"),
    (["--scheme", "o1", "--runs", "-2"], "runs"),
    (["--scheme", "o1", "--imu-rate", "0"], "imu-rate"),
    (["--scheme", "o1", "--rate-dps", "0"], "rate"),
    (["--scheme", "o1", "--accel-dps2", "-1"], "acceleration"),
    (["--scheme", "o1", "--dwell-s", "-1"], "dwell"),
    (["--scheme", "o1", "--imu", "BAD"], "malformed"),
    (["--scheme", "o1", "--imu", "UNKNOWN"], "unknown sensor-error key"),
])
def test_simulate_bad_input(argv, msg, tmp_path, capsys):
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    unknown = tmp_path / "unknown.json"
    unknown.write_text('{"gyro_drift": [1, 2, 3]}')
    argv = [str(bad) if a == "BAD" else str(unknown) if a == "UNKNOWN" else a for a in argv]
    assert main(["simulate", "--hours", "0.01", "--runs", "1"] + argv
                if "--hours" not in argv else ["simulate", "--runs", "1"] + argv) == 2
    assert msg in capsys.readouterr().err


# ---- covariance and budget ------------------------------------------------------------------
def test_cli_covariance_and_budget(capsys):
    assert main(["covariance", "--scheme", "option2", "--hours", "2", "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["scheme"] == "option2" and rep["hours"] == 2
    assert set(rep["rms_max"]) == set(INDICATORS)
    assert main(["budget", "--scheme", "o1", "--hours", "1", "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert abs(sum(rep["share"]["lat_m"].values()) - 1) < 1e-4
    assert main(["covariance", "--scheme", "nope"]) == 2
    assert main(["covariance", "--scheme", "o1", "--dwell-s", "-3"]) == 2


def test_covariance_record_is_the_linear_model(capsys):
    from rinslib.sensors import SensorErrors
    from rinslib.studies import analyse

    rep = _json(capsys, ["covariance", "--scheme", "option3", "--hours", "2", "--case", "b",
                         "--rate-dps", "6", "--json"])
    assert set(rep) == {"scheme", "status", "hours", "case", "cycle_s", "rms_max", "expected",
                        "note"}
    assert set(rep["expected"]) == {"max_lower_bound", "max_abs_mean", "final", "rms"}
    res = analyse(get_scheme("option3"), SensorErrors.from_preset("default"),
                  Turntable.from_degrees(6.0, 10.0, 60.0), 2.0, case="b", dt=10.0)
    f = indicator_factors()
    assert list(rep["rms_max"].values()) == [float(round(v * s, 6))
                                             for v, s in zip(res["expected"]["max_rms"], f)]
    assert rep["case"] == "b" and rep["cycle_s"] == round(res["responses"].period, 6)


def test_budget_record_is_the_error_budget(capsys):
    from rinslib.errormodel import budget, noise_levels, parameter_vector, unit_responses
    from rinslib.sensors import SensorErrors

    rep = _json(capsys, ["budget", "--scheme", "option1", "--hours", "1", "--json"])
    assert set(rep) == {"scheme", "status", "hours", "share", "alone_max", "rms_total", "note"}
    e = SensorErrors.from_preset("default")
    from rinslib.studies.grid import output_times
    tt = Turntable.from_degrees(10.0, 10.0, 60.0)
    times = output_times(get_scheme("option1"), tt, 1.0, 10.0)
    resp = unit_responses(get_scheme("option1"), tt, 1.0, times=times, keep_states=False)
    b = budget(resp, parameter_vector(e), *noise_levels(e))
    assert list(rep["alone_max"]) == list(b["terms"])
    assert list(rep["rms_total"].values()) == [float(round(v * s, 6)) for v, s in
                                               zip(b["rms_total"], indicator_factors())]


def test_budget_of_the_lab_preset_has_the_laboratory_terms(capsys):
    from rinslib.errormodel import LAB_TERMS

    lab = _json(capsys, ["budget", "--scheme", "option1", "--hours", "1", "--preset", "lab",
                         "--json"])
    default = _json(capsys, ["budget", "--scheme", "option1", "--hours", "1", "--json"])
    assert set(LAB_TERMS) <= set(lab["alone_max"])
    assert not set(LAB_TERMS) & set(default["alone_max"])
    for ind in INDICATORS:
        assert abs(sum(lab["share"][ind].values()) - 1) < 1e-4


def test_covariance_uses_hours_exactly():
    # Option 1's 1264 s cycle takes 10.0317 s steps: 1 h is not a whole number of them, and
    # the record's final value must still be the one at 3600 s exactly.
    import numpy as np
    from rinslib.errormodel import (noise_levels, parameter_vector, statistics,
                                    table6_expected, unit_responses)
    from rinslib.sensors import SensorErrors
    from rinslib.studies.grid import output_times
    from rinslib.studies.starts import linear_statistics

    s, tt = get_scheme("option1"), Turntable.from_degrees(10.0, 10.0, 60.0)
    t = output_times(s, tt, 1.0, 10.0)
    step = np.diff(t[:-1])
    assert t[-1] == 3600.0 and np.ptp(step) < 1e-9 and 0 < t[-1] - t[-2] < step[0]
    e = SensorErrors.from_preset("default")
    end_only = unit_responses(s, tt, 1.0, times=np.array([0.0, 3600.0]))
    exp = table6_expected(statistics(end_only, parameter_vector(e), *noise_levels(e), "a"))
    [res] = linear_statistics(s, tt, e, 1.0, "a")
    np.testing.assert_allclose(res["expected"]["final"], exp["final"], rtol=1e-9)


# ---- sensor-error presets, start position, axis assignment -----------------------------------
def _options_of(command: str) -> set[str]:
    import argparse

    p = argparse.ArgumentParser()
    importlib.import_module(f"rinslib.cli.{command}").add_arguments(p)
    return {o for a in p._actions for o in a.option_strings}


def test_every_command_with_imu_takes_preset_and_the_case_commands_take_start():
    with_imu = [name for name in COMMANDS if "--imu" in _options_of(name)]
    assert {"simulate", "covariance", "budget", "report"} <= set(with_imu)
    for name in with_imu:
        assert "--preset" in _options_of(name), name
    for name in ("simulate", "covariance", "budget"):
        assert {"--start", "--inner-axis"} <= _options_of(name), name


def _display(values) -> dict:
    return {k: float(round(v * f, 6)) for k, v, f in zip(INDICATORS, values, indicator_factors())}


def test_preset_is_the_library_preset_and_the_same_as_imu_name(capsys):
    from rinslib.sensors import PRESETS, SensorErrors
    from rinslib.studies.starts import linear_statistics

    assert {"default", "calibrated", "perfect"} <= set(PRESETS)
    base = ["covariance", "--scheme", "option2", "--hours", "1", "--case", "b", "--json"]
    by_preset = _json(capsys, base + ["--preset", "calibrated"])
    assert by_preset == _json(capsys, base + ["--imu", "calibrated"])
    [ref] = linear_statistics(get_scheme("option2"), Turntable.from_degrees(10.0, 10.0, 60.0),
                              SensorErrors.from_preset("calibrated"), 1.0, "b")
    assert by_preset["rms_max"] == _display(ref["expected"]["max_rms"])
    assert by_preset["expected"]["final"] == _display(ref["expected"]["final"])
    # smaller misalignments and scale factors (biases as default): every error is smaller
    default = _json(capsys, base)
    assert all(by_preset["rms_max"][k] < default["rms_max"][k] for k in INDICATORS)
    assert _json(capsys, base + ["--preset", "default"]) == default


@pytest.mark.parametrize("argv, words", [
    (["--preset", "nosuch"], ["--preset", "default", "calibrated", "perfect"]),
    (["--preset", "calibrated", "--imu", "calibrated"], ["--preset", "--imu"]),
    (["--start", "17"], ["--start", "1..16"]),
    (["--start", "nan"], ["--start", "all"]),
    (["--inner-axis", "z"], ["--inner-axis"]),
])
def test_bad_preset_start_or_axis_is_one_line(argv, words, capsys):
    for command in ("covariance", "budget"):
        try:
            rc = main([command, "--scheme", "option1", "--hours", "1"] + argv)
        except SystemExit as exc:  # a usage error of argparse
            rc = exc.code
        assert rc == 2
        captured = capsys.readouterr()
        assert captured.out == "" and captured.err.count("\n") == 1, captured.err
        assert all(w in captured.err for w in words), captured.err


def test_start_all_is_refused_by_the_estimate_of_all_starts(monkeypatch, capsys):
    import rinslib.validation as validation

    from rinslib.errormodel import estimate_linear_model
    from rinslib.studies.grid import output_times

    s, tt = get_scheme("option5"), Turntable.from_degrees(10.0, 10.0, 60.0)
    one = estimate_linear_model(s, tt, times=output_times(s, tt, 24.0, 10.0))["seconds"]
    monkeypatch.setattr(validation, "TIME_BUDGET_S", 4 * one)  # one start fits, 64 do not
    assert main(["covariance", "--scheme", "option5", "--start", "all"]) == 2
    err = capsys.readouterr().err
    assert "64 start positions" in err and "--force" in err and err.count("\n") == 1


def test_start_all_lists_one_entry_per_start(capsys):
    from rinslib.sensors import SensorErrors
    from rinslib.studies.starts import linear_statistics

    base = ["covariance", "--scheme", "option3", "--hours", "1", "--case", "b", "--json"]
    single = _json(capsys, base)
    rec = _json(capsys, base + ["--start", "all"])
    assert {k: rec[k] for k in ("scheme", "status", "hours", "case")} == \
        {k: single[k] for k in ("scheme", "status", "hours", "case")}
    assert rec["start"] == "all" and [e["start"] for e in rec["starts"]] == list(range(1, 17))
    for e in rec["starts"]:
        assert set(e) == set(single) | {"start"}
    assert {k: v for k, v in rec["starts"][0].items() if k != "start"} == single
    # one start K is the same record as entry K, and the library's scheme.with_start(K)
    k5 = _json(capsys, base + ["--start", "5"])
    assert k5 == rec["starts"][4]
    [ref] = linear_statistics(get_scheme("option3").with_start(5),
                              Turntable.from_degrees(10.0, 10.0, 60.0),
                              SensorErrors.from_preset("default"), 1.0, "b")
    assert k5["rms_max"] == _display(ref["expected"]["max_rms"])
    assert k5["cycle_s"] == round(ref["period"], 6)
    # the start position changes the result (the cycle-mean residual is rbar - r(t_K))
    assert len({e["rms_max"]["lat_m"] for e in rec["starts"]}) > 1


def test_budget_start_all_and_inner_axis(capsys):
    base = ["budget", "--scheme", "option1", "--hours", "1", "--json"]
    rec = _json(capsys, base + ["--start", "all", "--inner-axis", "x"])
    assert rec["start"] == "all" and rec["inner_axis"] == "x" and len(rec["starts"]) == 16
    one = _json(capsys, base + ["--start", "3", "--inner-axis", "x"])
    assert one == rec["starts"][2] and one["start"] == 3 and one["inner_axis"] == "x"
    for e in rec["starts"]:
        assert abs(sum(e["share"]["lat_m"].values()) - 1) < 1e-4
    y = _json(capsys, base + ["--inner-axis", "y"])
    assert y["inner_axis"] == "y" and "start" not in y
    assert {k: v for k, v in y.items() if k != "inner_axis"} == _json(capsys, base)


def test_residuals_and_velocity_take_one_start_and_the_axis(capsys):
    from rinslib.studies.cycle import attitude_residuals, velocity_errors

    base = ["velocity", "--scheme", "option5", "--error", "gyro_scale", "--json"]
    rec = _json(capsys, base + ["--start", "5"])
    no_dwell = Turntable.from_degrees(10.0, 10.0, 0.0)  # the commands' default: no dwell
    ref = velocity_errors(get_scheme("option5").with_start(5), "gyro_scale", no_dwell)
    for k in ("max", "mean", "final"):
        assert [rec[k]["east"], rec[k]["north"]] == [float(round(x, 12)) for x in ref[k]]
    assert rec["start"] == 5
    # the scale-factor velocity returns to zero after a cycle from the catalogued start only
    # where the cumulative angle at the start equals its cycle mean: not from stop 5
    assert _json(capsys, base)["final"]["east"] == pytest.approx(0.0, abs=1e-9)
    assert abs(rec["final"]["east"]) > 1.0
    res = _json(capsys, ["residuals", "--scheme", "option2", "--error", "install",
                         "--inner-axis", "x", "--start", "3", "--json"])
    ref = attitude_residuals(get_scheme("option2").with_inner_axis("x").with_start(3), "install",
                             no_dwell)
    for k in ("max", "mean", "area"):
        assert [res[k][a] for a in "xyz"] == [float(round(x, 12)) for x in ref[k]]
    assert (res["start"], res["inner_axis"]) == (3, "x")


def test_simulate_start_is_the_shifted_scheme(capsys):
    from rinslib.montecarlo import SimConfig, run_monte_carlo
    from rinslib.sensors import SensorErrors

    rec = _json(capsys, ["simulate", "--scheme", "option1", "--hours", "0.05", "--runs", "2",
                         "--imu-rate", "20", "--start", "4", "--json"])
    assert rec["start"] == 4
    cfg = SimConfig(get_scheme("option1").with_start(4), hours=0.05, imu_rate=20.0,
                    turntable=Turntable.from_degrees(10.0, 10.0, 60.0))
    res = run_monte_carlo(cfg, SensorErrors.from_preset("default"), runs=2, seed=0)
    assert rec["errors"] == json.loads(json.dumps(res.summary()))


# ---- design ---------------------------------------------------------------------------------
def test_cli_json_and_infeasible(capsys):
    assert main(["design", "--positions", "32", "--moves", "90", "--block", "16", "--json",
                 "--top", "2"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["found"] == 64 and out["found_is"] == "exact" and len(out["best"]) == 2
    assert {"sequence", "metrics"} <= set(out["best"][0])
    assert main(["design", "--positions", "16", "--moves", "180", "--max-run", "1"]) == 2
    err = capsys.readouterr().err
    assert "max_run" in err and "infeasible" in err


def test_design_record_is_the_search(capsys):
    from rinslib.design import Constraints, search

    out = _json(capsys, ["design", "--positions", "32", "--block", "16", "--json", "--top",
                         "3"])
    ref = search(Constraints(positions=32, moves="90", block=16)).to_json(3)
    out.pop("seconds"), ref.pop("seconds")
    assert out == json.loads(json.dumps(ref))


# ---- one error path -------------------------------------------------------------------------
@pytest.mark.parametrize("argv, option", [
    (["residuals", "--scheme", "o1", "--error", "drift", "--rate-dps", "0"], "--rate-dps"),
    (["residuals", "--scheme", "o1", "--error", "drift", "--dwell", "-1"], "--dwell-s"),
    (["velocity", "--scheme", "o1", "--rate", "-2"], "--rate-dps"),
    (["velocity", "--scheme", "o1", "--error", "wind"], "--error"),
    (["simulate", "--scheme", "o1", "--metric", "mean"], "--metric"),
    (["simulate", "--scheme", "o1", "--runs", "0"], "--runs"),
    (["simulate", "--scheme", "o1", "--accel-dps2", "0"], "--accel-dps2"),
    (["covariance", "--scheme", "o1", "--hours", "0"], "--hours"),
    (["budget", "--scheme", "o1", "--imu-rate", "-5"], "--imu-rate"),
    (["budget", "--scheme", "o1", "--dwell-s", "-5"], "--dwell-s"),
    (["design", "--moves", "90"], "--positions"),
    (["design", "--positions", "16", "--top", "0"], "--top"),
    (["design", "--positions", "16", "--objective", "beauty"], "--objective"),
])
def test_bad_input_is_one_line_naming_the_option(argv, option, capsys):
    assert main(argv) == 2
    captured = capsys.readouterr()
    err = captured.err
    assert captured.out == ""
    assert err.endswith("\n") and err.count("\n") == 1, err
    assert err.startswith("error: ") and option in err


def test_design_preset_is_the_documented_constraints(capsys):
    import rinslib.design as design

    out = _json(capsys, ["design", "--preset", "option3", "--positions", "8", "--top", "1",
                         "--json"])
    assert out["constraints"] == json.loads(json.dumps(design.OPTION3.describe()))
