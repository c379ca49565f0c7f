"""Hostile input: every command and the public API either answer or refuse clearly.

Table-driven: each hostile input asserts its outcome class,

* ``refused``: exit status 2, stdout empty, exactly ONE stderr line ``error: ...`` that names
  the option or file (a needle, case-insensitive), no traceback;
* ``ok``: exit 0, the printed JSON strict and finite (``NaN``/``Infinity`` rejected), stderr
  empty;
* ``warned``: as ``ok`` but with one ``warning: ...`` line on stderr and ``closed: false``
  in the JSON (non-closed schemes);
* for the Python API, ``api-refused`` (``ValueError``/``TypeError`` whose message names the
  input, including :class:`rinslib.validation.ResourceLimitError` refusals by estimate,
  without running the heavy job) and ``api-ok``;

plus ``hypothesis`` property tests of random sequences, scheme CSV files, sensor-error JSON
and turntable numbers: exit 0 with finite strict JSON, or exit 2 with one stderr line. The
commands run in-process (``rinslib.cli.main(argv)`` with ``capsys``); a subprocess only for
Ctrl-C and ``--help``. Every simulation is tiny (2 runs of 72 s at 20 Hz); the guards of
the huge jobs are tested by their refusal before the work.
"""
from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import representative
from rinslib.cli import main

ROOT = Path(__file__).resolve().parent.parent
TINY = ["--hours", "0.02", "--runs", "2", "--imu-rate", "20"]
"""A tiny Monte Carlo: 2 runs of 72 s at 20 Hz."""
LIN = ["--hours", "0.5"]
"""A short linear-model run (30 min)."""


def _strict(text: str):
    def bad(token):
        raise AssertionError(f"non-strict JSON constant {token}")
    return json.loads(text, parse_constant=bad)


def _finite(obj) -> bool:
    if isinstance(obj, float):
        return math.isfinite(obj)
    if isinstance(obj, dict):
        return all(_finite(v) for v in obj.values())
    if isinstance(obj, list):
        return all(_finite(v) for v in obj)
    return True


def run_cli(argv, capsys):
    """``(status, stdout, stderr lines)`` of ``main(argv)`` in-process."""
    capsys.readouterr()
    try:
        rc = main([str(a) for a in argv])
    except SystemExit as exc:
        rc = exc.code
    out, err = capsys.readouterr()
    return rc, out, [line for line in err.splitlines() if line.strip()]


def classify(rc, out, err) -> str:
    """The outcome class of one run (``refused``, ``ok``, ``warned``) or ``BAD: why``."""
    if any("Traceback" in line for line in err):
        return "BAD: traceback"
    if rc == 2:
        if out.strip():
            return "BAD: output with a refusal"
        if len(err) != 1 or not err[0].startswith("error: "):
            return f"BAD: refusal not one 'error:' line: {err}"
        return "refused"
    if rc == 0:
        try:
            obj = _strict(out) if out.strip().startswith(("{", "[")) else None
        except (AssertionError, ValueError) as exc:
            return f"BAD: output not strict JSON: {exc}"
        if obj is not None and not _finite(obj):
            return "BAD: non-finite JSON"
        if not err:
            return "ok"
        if len(err) == 1 and err[0].startswith("warning: "):
            return "warned"
        return f"BAD: stderr with exit 0: {err}"
    return f"BAD: exit status {rc}"


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """Hostile files: sensor-error JSON, scheme CSV, an existing output."""
    d = tmp_path_factory.mktemp("hostile")
    content = {
        "bad.json": "{nope",
        "list.json": "[1, 2]",
        "unknown.json": '{"unknown_key": 1}',
        "nan.json": '{"gyro_bias_dph": [NaN, 0, 0]}',
        "int400.json": '{"gyro_bias_dph": [1' + "0" * 400 + ', 0, 0]}',
        "short.json": '{"gyro_bias_dph": [1, 2]}',
        "text.json": '{"arw_dpsh": "x"}',
        "empty.json": "",
        "huge_ab.json": '{"accel_bias_ug": [1e15, 0, 0]}',
        "empty.csv": "",
        "header.csv": "# name: h\n",
        "badaxis.csv": "position,axis,angle_deg\n1,q,90\n",
        "badangle.csv": "position,axis,angle_deg\n1,z,abc\n",
        "nanangle.csv": "position,axis,angle_deg\n1,z,nan\n",
        "order.csv": "position,axis,angle_deg\n2,z,90\n1,z,-90\n",
        "fields.csv": "position,axis,angle_deg\n1,z\n",
        "nodwell.csv": "position,axis,angle_deg,dwell_s\n1,z,90,-5\n2,z,-90,\n",
        "open.csv": "position,axis,angle_deg\n1,z,90\n",
        "good.csv": "position,axis,angle_deg\n1,z,90\n2,z,-90\n",
        "existing.json": '{"keep": true}\n',
    }
    for name, text in content.items():
        (d / name).write_text(text)
    (d / "latin1.csv").write_bytes(b"position,axis,angle_deg\n1,z,90\xff\n")
    (d / "adir").mkdir()
    return d


def F(name):
    """A placeholder for the file ``name`` of the :func:`files` fixture."""
    return f"@{name}"


def _expand(argv, d):
    return [str(d / a[1:]) if isinstance(a, str) and a.startswith("@") else a for a in argv]


S5 = ["--scheme", "option5"]
# (id, argv, outcome, needle): needle is a substring (case-insensitive) of the stderr line.
CLI_CASES = [
    # -- top level --------------------------------------------------------------------------
    ("no-command", [], "refused", "COMMAND"),
    ("unknown-command", ["frobnicate"], "refused", "frobnicate"),
    ("debug-only", ["--debug"], "refused", "COMMAND"),
    # -- schemes ------------------------------------------------------------------------------
    ("schemes-unknown", ["schemes", "--scheme", "nonexistent"], "refused", "nonexistent"),
    ("schemes-empty", ["schemes", "--scheme", ""], "refused", "scheme"),
    ("schemes-blank", ["schemes", "--scheme", "   "], "refused", "scheme"),
    ("schemes-bad-token", ["schemes", "--scheme", "Z Z"], "refused", "'Z'"),
    ("schemes-missing-csv", ["schemes", "--scheme", "/nonexistent/x.csv"], "refused",
     "/nonexistent/x.csv"),
    ("schemes-empty-csv", ["schemes", "--scheme", F("empty.csv")], "refused", "empty.csv"),
    ("schemes-header-csv", ["schemes", "--scheme", F("header.csv")], "refused", "header.csv"),
    ("schemes-badaxis-csv", ["schemes", "--scheme", F("badaxis.csv")], "refused", "badaxis.csv"),
    ("schemes-badangle-csv", ["schemes", "--scheme", F("badangle.csv")], "refused",
     "badangle.csv"),
    ("schemes-nanangle-csv", ["schemes", "--scheme", F("nanangle.csv")], "refused",
     "nanangle.csv"),
    ("schemes-order-csv", ["schemes", "--scheme", F("order.csv")], "refused", "order.csv"),
    ("schemes-fields-csv", ["schemes", "--scheme", F("fields.csv")], "refused", "fields.csv"),
    ("schemes-dwell-csv", ["schemes", "--scheme", F("nodwell.csv")], "refused", "nodwell.csv"),
    ("schemes-latin1-csv", ["schemes", "--scheme", F("latin1.csv")], "refused", "latin1.csv"),
    ("schemes-dir", ["schemes", "--scheme", F("adir")], "refused", "adir"),
    ("schemes-reading", ["schemes", "--reading", "foo"], "refused", "--reading"),
    ("schemes-unknown-option", ["schemes", "--bogus"], "refused", "--bogus"),
    ("schemes-open", ["schemes", "--scheme", "E E", "--json"], "warned", "not closed"),
    ("schemes-open-csv", ["schemes", "--scheme", F("open.csv"), "--json"], "warned", "closed"),
    ("schemes-long-inline", ["schemes", "--scheme", "E F " * 100, "--json"], "ok", None),
    ("schemes-good-csv", ["schemes", "--scheme", F("good.csv"), "--json"], "ok", None),
    # -- residuals ----------------------------------------------------------------------------
    ("res-no-error", ["residuals", *S5], "refused", "--error"),
    ("res-error-foo", ["residuals", *S5, "--error", "foo"], "refused", "--error"),
    ("res-no-scheme", ["residuals", "--error", "drift"], "refused", "--scheme"),
    ("res-dwell-1e300", ["residuals", *S5, "--error", "drift", "--dwell-s", "1e300"],
     "refused", "--dwell-s"),
    ("res-dwell-1e200", ["residuals", *S5, "--error", "drift", "--dwell-s", "1e200"],
     "refused", "--dwell-s"),
    ("res-dwell-neg", ["residuals", *S5, "--error", "drift", "--dwell-s", "-1"], "refused",
     "--dwell-s"),
    ("res-dwell-nan", ["residuals", *S5, "--error", "drift", "--dwell-s", "nan"], "refused",
     "--dwell-s"),
    ("res-dwell-inf", ["residuals", *S5, "--error", "drift", "--dwell-s", "inf"], "refused",
     "--dwell-s"),
    ("res-dwell-1e400", ["residuals", *S5, "--error", "drift", "--dwell-s", "1e400"],
     "refused", "--dwell-s"),
    ("res-dwell-text", ["residuals", *S5, "--error", "drift", "--dwell-s", "abc"], "refused",
     "--dwell-s"),
    ("res-rate-zero", ["residuals", *S5, "--error", "drift", "--rate-dps", "0"], "refused",
     "--rate-dps"),
    ("res-rate-neg", ["residuals", *S5, "--error", "scale", "--rate-dps", "-5"], "refused",
     "--rate-dps"),
    ("res-rate-nan", ["residuals", *S5, "--error", "scale", "--rate-dps", "nan"], "refused",
     "--rate-dps"),
    ("res-rate-huge", ["residuals", *S5, "--error", "drift", "--rate-dps", "1e300",
                       "--dwell-s", "60"], "refused", "--rate-dps"),
    ("res-rate-tiny", ["residuals", *S5, "--error", "drift", "--rate-dps", "1e-320",
                       "--dwell-s", "60", "--json"], "ok", None),
    ("res-legacy-rate", ["residuals", *S5, "--error", "drift", "--rate", "0"], "refused",
     "--rate-dps"),
    ("res-legacy-dwell", ["residuals", *S5, "--error", "drift", "--dwell", "-1"], "refused",
     "--dwell-s"),
    ("res-combine", ["residuals", *S5, "--error", "drift", "--combine", "foo"], "refused",
     "--combine"),
    ("res-reading", ["residuals", *S5, "--error", "drift", "--reading", "x"], "refused",
     "--reading"),
    ("res-gimbal-move", ["residuals", "--scheme", "E G F H", "--error", "drift"], "refused",
     "E G F H"),
    ("res-open", ["residuals", "--scheme", "E E", "--error", "drift", "--json"], "warned",
     "not closed"),
    ("res-ok", ["residuals", *S5, "--error", "install", "--json"], "ok", None),
    # -- velocity -----------------------------------------------------------------------------
    ("vel-error-foo", ["velocity", *S5, "--error", "foo"], "refused", "--error"),
    ("vel-source-foo", ["velocity", *S5, "--source", "foo"], "refused", "--error"),
    ("vel-dwell-1e300", ["velocity", *S5, "--dwell-s", "1e300"], "refused", "--dwell-s"),
    ("vel-both-huge", ["velocity", *S5, "--dwell-s", "1e300", "--rate-dps", "1e300"],
     "refused", "--dwell-s"),
    ("vel-dwell-neg", ["velocity", *S5, "--dwell-s", "-1"], "refused", "--dwell-s"),
    ("vel-rate-inf", ["velocity", *S5, "--rate-dps", "inf"], "refused", "--rate-dps"),
    ("vel-rate-text", ["velocity", *S5, "--rate-dps", "ten"], "refused", "--rate-dps"),
    ("vel-scheme-unknown", ["velocity", "--scheme", "option9"], "refused", "option9"),
    ("vel-open", ["velocity", "--scheme", "E E", "--json"], "warned", "not closed"),
    ("vel-ok", ["velocity", *S5, "--error", "gyro_drift", "--combine", "rss", "--json"],
     "ok", None),
    # -- simulate -----------------------------------------------------------------------------
    ("sim-runs-zero", ["simulate", *S5, *TINY, "--runs", "0"], "refused", "--runs"),
    ("sim-runs-neg", ["simulate", *S5, *TINY, "--runs", "-3"], "refused", "--runs"),
    ("sim-runs-float", ["simulate", *S5, *TINY, "--runs", "1.5"], "refused", "--runs"),
    ("sim-runs-text", ["simulate", *S5, *TINY, "--runs", "many"], "refused", "--runs"),
    ("sim-runs-1e9", ["simulate", *S5, "--runs", "1000000000"], "refused", "--force"),
    ("sim-seed-neg", ["simulate", *S5, *TINY, "--seed", "-1"], "refused", "--seed"),
    ("sim-seed-float", ["simulate", *S5, *TINY, "--seed", "1.7"], "refused", "--seed"),
    ("sim-seed-text", ["simulate", *S5, *TINY, "--seed", "abc"], "refused", "--seed"),
    ("sim-seed-huge", ["simulate", *S5, *TINY, "--seed", str(10**45)], "refused", "--seed"),
    ("sim-hours-zero", ["simulate", *S5, "--hours", "0"], "refused", "--hours"),
    ("sim-hours-neg", ["simulate", *S5, "--hours", "-1"], "refused", "--hours"),
    ("sim-hours-nan", ["simulate", *S5, "--hours", "nan"], "refused", "--hours"),
    ("sim-hours-inf", ["simulate", *S5, "--hours", "inf"], "refused", "--hours"),
    ("sim-hours-1e6", ["simulate", *S5, "--hours", "1e6"], "refused", "--hours"),
    ("sim-hours-1e300", ["simulate", *S5, "--hours", "1e300"], "refused", "--hours"),
    ("sim-hours-text", ["simulate", *S5, "--hours", "abc"], "refused", "--hours"),
    ("sim-hours-long", ["simulate", *S5, "--hours", "20000", "--runs", "200"], "refused",
     "--force"),
    ("sim-rate-zero", ["simulate", *S5, "--imu-rate", "0"], "refused", "--imu-rate"),
    ("sim-rate-neg", ["simulate", *S5, "--imu-rate", "-1"], "refused", "--imu-rate"),
    ("sim-rate-nan", ["simulate", *S5, "--imu-rate", "nan"], "refused", "--imu-rate"),
    ("sim-rate-1e6", ["simulate", *S5, "--imu-rate", "1e6"], "refused", "--imu-rate"),
    ("sim-rate-1e300", ["simulate", *S5, "--imu-rate", "1e300"], "refused", "--imu-rate"),
    ("sim-dwell-neg", ["simulate", *S5, *TINY, "--dwell-s", "-1"], "refused", "--dwell-s"),
    ("sim-dwell-nan", ["simulate", *S5, *TINY, "--dwell-s", "nan"], "refused", "--dwell-s"),
    ("sim-dwell-1e300", ["simulate", *S5, *TINY, "--dwell-s", "1e300"], "refused",
     "--dwell-s"),
    ("sim-turn-rate-zero", ["simulate", *S5, *TINY, "--rate-dps", "0"], "refused",
     "--rate-dps"),
    ("sim-accel-zero", ["simulate", *S5, *TINY, "--accel-dps2", "0"], "refused",
     "--accel-dps2"),
    ("sim-accel-nan", ["simulate", *S5, *TINY, "--accel-dps2", "nan"], "refused",
     "--accel-dps2"),
    ("sim-metric", ["simulate", *S5, *TINY, "--metric", "foo"], "refused", "--metric"),
    ("sim-imu-missing", ["simulate", *S5, *TINY, "--imu", "/nonexistent/e.json"], "refused",
     "--imu"),
    ("sim-imu-bad", ["simulate", *S5, *TINY, "--imu", F("bad.json")], "refused", "bad.json"),
    ("sim-imu-list", ["simulate", *S5, *TINY, "--imu", F("list.json")], "refused",
     "list.json"),
    ("sim-imu-unknown", ["simulate", *S5, *TINY, "--imu", F("unknown.json")], "refused",
     "unknown_key"),
    ("sim-imu-nan", ["simulate", *S5, *TINY, "--imu", F("nan.json")], "refused", "--imu"),
    ("sim-imu-int400", ["simulate", *S5, *TINY, "--imu", F("int400.json")], "refused",
     "--imu"),
    ("sim-imu-short", ["simulate", *S5, *TINY, "--imu", F("short.json")], "refused",
     "gyro_bias_dph"),
    ("sim-imu-text", ["simulate", *S5, *TINY, "--imu", F("text.json")], "refused", "arw_dpsh"),
    ("sim-imu-empty", ["simulate", *S5, *TINY, "--imu", F("empty.json")], "refused",
     "empty.json"),
    ("sim-imu-preset", ["simulate", *S5, *TINY, "--imu", "nosuchpreset"], "refused",
     "nosuchpreset"),
    ("sim-accel-bias-1e15", ["simulate", *S5, *TINY, "--imu", F("huge_ab.json")], "refused",
     "accel_bias_ug"),
    ("sim-gyro-bias-1e12", ["simulate", *S5, *TINY, "--imu",
                            '{"gyro_bias_dph": [1e12, 0, 0]}'], "refused", "gyro_bias_dph"),
    ("sim-misalign-1e300", ["simulate", *S5, *TINY, "--imu",
                            '{"gyro_misalignment_arcsec": [1e300, 0, 0, 0, 0, 0]}'],
     "refused", "--imu"),
    ("sim-arw-1e200", ["simulate", *S5, *TINY, "--imu", '{"arw_dpsh": 1e200}'], "refused",
     "arw"),
    ("sim-out-empty", ["simulate", *S5, *TINY, "--out", ""], "refused", "--out"),
    ("sim-out-dir", ["simulate", *S5, *TINY, "--out", F("adir")], "refused", "--out"),
    ("sim-out-noparent", ["simulate", *S5, *TINY, "--out", "/nonexistent/dir/r.json"],
     "refused", "--out"),
    ("sim-out-parent-file", ["simulate", *S5, *TINY, "--out", F("existing.json/r.json")],
     "refused", "--out"),
    ("sim-out-whitespace", ["simulate", *S5, *TINY, "--out", "  "], "refused", "--out"),
    ("sim-out-exists", ["simulate", *S5, *TINY, "--out", F("existing.json")], "refused",
     "--force"),
    ("sim-open", ["simulate", "--scheme", "E E", *TINY, "--json"], "warned", "not closed"),
    ("sim-ok-perfect", ["simulate", *S5, *TINY, "--imu", "perfect", "--json"], "ok", None),
    # -- covariance ---------------------------------------------------------------------------
    ("cov-dt-zero", ["covariance", *S5, *LIN, "--dt", "0"], "refused", "--dt"),
    ("cov-dt-neg", ["covariance", *S5, *LIN, "--dt", "-1"], "refused", "--dt"),
    ("cov-dt-nan", ["covariance", *S5, *LIN, "--dt", "nan"], "refused", "--dt"),
    ("cov-dt-inf", ["covariance", *S5, *LIN, "--dt", "inf"], "refused", "--dt"),
    ("cov-dt-1e9", ["covariance", *S5, "--dt", "1e9"], "refused", "--dt"),
    ("cov-dt-333", ["covariance", *S5, *LIN, "--dt", "333"], "refused", "--dt"),
    # a given step is used exactly as given or refused (never silently moved to a divisor)
    ("cov-dt-300-near", ["covariance", *S5, *LIN, "--dt", "300"], "refused", "298.6666667 s or 320 s"),
    ("cov-dt-divides", ["covariance", *S5, *LIN, "--dt", "320"], "ok", None),
    ("bud-dt-300-near", ["budget", *S5, *LIN, "--dt", "300"], "refused", "does not divide"),
    ("cov-dt-tiny", ["covariance", *S5, "--dt", "1e-6"], "refused", "--force"),
    ("cov-hours-short", ["covariance", *S5, "--hours", "0.001"], "refused", "--hours"),
    ("cov-hours-zero", ["covariance", *S5, "--hours", "0"], "refused", "--hours"),
    ("cov-hours-nan", ["covariance", *S5, "--hours", "nan"], "refused", "--hours"),
    ("cov-hours-1e6", ["covariance", *S5, "--hours", "1e6"], "refused", "--hours"),
    ("cov-case", ["covariance", *S5, *LIN, "--case", "c"], "refused", "--case"),
    ("cov-dwell-1e300", ["covariance", *S5, *LIN, "--dwell-s", "1e300"], "refused",
     "--dwell-s"),
    ("cov-dwell-neg", ["covariance", *S5, *LIN, "--dwell-s", "-60"], "refused", "--dwell-s"),
    ("cov-imu-rate-zero", ["covariance", *S5, *LIN, "--imu-rate", "0"], "refused",
     "--imu-rate"),
    ("cov-accel-bias-1e300", ["covariance", *S5, *LIN, "--imu",
                              '{"accel_bias_ug": [1e300, 0, 0]}'], "refused", "--imu"),
    ("cov-vrw-1e300", ["covariance", *S5, *LIN, "--imu", '{"vrw_ugpshz": 1e300}'], "refused",
     "--imu"),
    ("cov-imu-bad", ["covariance", *S5, *LIN, "--imu", F("bad.json")], "refused", "bad.json"),
    ("cov-open", ["covariance", "--scheme", "E E", *LIN, "--json"], "warned", "not closed"),
    ("cov-ok-force", ["covariance", *S5, *LIN, "--force", "--case", "b", "--json"], "ok", None),
    # -- budget -------------------------------------------------------------------------------
    ("bud-dt-zero", ["budget", *S5, *LIN, "--dt", "0"], "refused", "--dt"),
    ("bud-dt-nan", ["budget", *S5, *LIN, "--dt", "nan"], "refused", "--dt"),
    ("bud-dt-1e9", ["budget", *S5, "--dt", "1e9"], "refused", "--dt"),
    ("bud-dt-tiny", ["budget", *S5, "--dt", "1e-6"], "refused", "--force"),
    ("bud-hours-short", ["budget", *S5, "--hours", "0.001"], "refused", "--hours"),
    ("bud-hours-inf", ["budget", *S5, "--hours", "inf"], "refused", "--hours"),
    ("bud-arw-1e200", ["budget", *S5, *LIN, "--imu", '{"arw_dpsh": 1e200}'], "refused",
     "--imu"),
    ("bud-imu-missing", ["budget", *S5, *LIN, "--imu", "missing.json"], "refused",
     "missing.json"),
    ("bud-case", ["budget", *S5, *LIN, "--case", "a"], "refused", "--case"),
    ("bud-open", ["budget", "--scheme", "E E", *LIN, "--json"], "warned", "not closed"),
    ("bud-ok", ["budget", *S5, *LIN, "--json"], "ok", None),
    # -- sensor-error presets (--preset; not with --imu) ---------------------------------------
    ("sim-preset-unknown", ["simulate", *S5, *TINY, "--preset", "nosuchpreset"], "refused",
     "--preset"),
    ("sim-preset-known-listed", ["simulate", *S5, *TINY, "--preset", "nosuchpreset"],
     "refused", "calibrated"),
    ("sim-preset-empty", ["simulate", *S5, *TINY, "--preset", ""], "refused", "--preset"),
    ("sim-preset-file", ["simulate", *S5, *TINY, "--preset", F("existing.json")], "refused",
     "--preset"),
    ("sim-preset-json-text", ["simulate", *S5, *TINY, "--preset", '{"arw_dpsh": 0}'],
     "refused", "--preset"),
    ("sim-preset-nan", ["simulate", *S5, *TINY, "--preset", "nan"], "refused", "--preset"),
    ("sim-preset-case", ["simulate", *S5, *TINY, "--preset", "Calibrated"], "refused",
     "--preset"),
    ("sim-preset-and-imu", ["simulate", *S5, *TINY, "--preset", "perfect", "--imu",
                            "default"], "refused", "--preset"),
    ("sim-preset-no-value", ["simulate", *S5, *TINY, "--preset"], "refused", "--preset"),
    ("sim-preset-ok", ["simulate", *S5, *TINY, "--preset", "calibrated", "--json"], "ok",
     None),
    ("cov-preset-unknown", ["covariance", *S5, *LIN, "--preset", "lab-x"], "refused",
     "--preset"),
    ("cov-preset-and-imu", ["covariance", *S5, *LIN, "--imu", F("bad.json"), "--preset",
                            "default"], "refused", "not allowed"),
    ("cov-preset-ok", ["covariance", *S5, *LIN, "--preset", "perfect", "--case", "b",
                       "--json"], "ok", None),
    ("bud-preset-unknown", ["budget", *S5, *LIN, "--preset", "default,perfect"], "refused",
     "--preset"),
    ("bud-preset-ok", ["budget", *S5, *LIN, "--preset", "calibrated", "--json"], "ok", None),
    ("rep-preset-unknown", ["report", *S5, "--preset", "nosuchpreset", "--out",
                            F("new-report.html")], "refused", "--preset"),
    ("rep-preset-and-imu", ["report", *S5, "--preset", "default", "--imu", "perfect",
                            "--out", F("new-report.html")], "refused", "--preset"),
    # -- start position (--start K|all) and axis assignment (--inner-axis y|x) ----------------
    ("cov-start-zero", ["covariance", *S5, *LIN, "--start", "0"], "refused", "--start"),
    ("cov-start-over", ["covariance", *S5, *LIN, "--start", "65"], "refused", "1..64"),
    ("cov-start-neg", ["covariance", *S5, *LIN, "--start", "-1"], "refused", "--start"),
    ("cov-start-nan", ["covariance", *S5, *LIN, "--start", "nan"], "refused", "--start"),
    ("cov-start-inf", ["covariance", *S5, *LIN, "--start", "inf"], "refused", "--start"),
    ("cov-start-frac", ["covariance", *S5, *LIN, "--start", "1.5"], "refused", "--start"),
    ("cov-start-text", ["covariance", *S5, *LIN, "--start", "first"], "refused", "--start"),
    ("cov-start-empty", ["covariance", *S5, *LIN, "--start", ""], "refused", "--start"),
    ("cov-start-huge", ["covariance", *S5, *LIN, "--start", str(10**40)], "refused",
     "out of range"),
    ("cov-start-inline-over", ["covariance", "--scheme", "E F E F", *LIN, "--start", "5"],
     "refused", "1..4"),
    ("bud-start-zero", ["budget", *S5, *LIN, "--start", "0"], "refused", "--start"),
    ("bud-start-over", ["budget", "--scheme", "option1", *LIN, "--start", "17"], "refused",
     "1..16"),
    ("bud-start-nan", ["budget", *S5, *LIN, "--start", "NaN"], "refused", "--start"),
    ("sim-start-all", ["simulate", *S5, *TINY, "--start", "all"], "refused", "--start"),
    ("sim-start-over", ["simulate", *S5, *TINY, "--start", "65"], "refused", "--start"),
    ("sim-start-neg", ["simulate", *S5, *TINY, "--start", "-2"], "refused", "--start"),
    ("cov-axis-z", ["covariance", *S5, *LIN, "--inner-axis", "z"], "refused", "--inner-axis"),
    ("cov-axis-upper", ["covariance", *S5, *LIN, "--inner-axis", "X"], "refused",
     "--inner-axis"),
    ("bud-axis-empty", ["budget", *S5, *LIN, "--inner-axis", ""], "refused", "--inner-axis"),
    ("sim-axis-nan", ["simulate", *S5, *TINY, "--inner-axis", "nan"], "refused",
     "--inner-axis"),
    ("res-start-all", ["residuals", *S5, "--error", "drift", "--start", "all"], "refused",
     "--start"),
    ("res-start-over", ["residuals", *S5, "--error", "drift", "--start", "65"], "refused",
     "1..64"),
    ("res-start-nan", ["residuals", *S5, "--error", "drift", "--start", "nan"], "refused",
     "--start"),
    ("vel-start-neg", ["velocity", *S5, "--start", "-1"], "refused", "--start"),
    ("vel-axis-bad", ["velocity", *S5, "--inner-axis", "zz"], "refused", "--inner-axis"),
    ("vel-start-axis-ok", ["velocity", *S5, "--start", "64", "--inner-axis", "x", "--json"],
     "ok", None),
    ("cov-start-all-ok", ["covariance", *S5, *LIN, "--start", "all", "--json"], "ok", None),
    ("cov-start-upper-all-ok", ["covariance", "--scheme", "option1", *LIN, "--start", "ALL",
                                "--json"], "ok", None),
    ("cov-start-last-ok", ["covariance", *S5, *LIN, "--start", "64", "--case", "b",
                           "--json"], "ok", None),
    ("cov-start-open", ["covariance", "--scheme", "E E", *LIN, "--start", "all", "--json"],
     "warned", "not closed"),
    ("bud-start-axis-ok", ["budget", *S5, *LIN, "--start", "7", "--inner-axis", "x",
                           "--json"], "ok", None),
    ("sim-start-axis-ok", ["simulate", *S5, *TINY, "--start", "2", "--inner-axis", "x",
                           "--preset", "calibrated", "--json"], "ok", None),
    # -- design -------------------------------------------------------------------------------
    ("des-no-positions", ["design"], "refused", "--positions"),
    ("des-positions-zero", ["design", "--positions", "0"], "refused", "--positions"),
    ("des-positions-neg", ["design", "--positions", "-4"], "refused", "--positions"),
    ("des-positions-text", ["design", "--positions", "many"], "refused", "--positions"),
    ("des-32-unbounded", ["design", "--positions", "32", "--moves", "90", "--max-angle",
                          "180", "--limit", "5"], "refused", "--force"),
    ("des-64-unbounded", ["design", "--positions", "64", "--moves", "90", "--max-angle",
                          "180"], "refused", "--force"),
    ("des-64-block16-bounded", ["design", "--positions", "64", "--block", "16", "--top", "1",
                                "--json"], "ok", None),
    ("des-1000", ["design", "--positions", "1000"], "refused", "--positions"),
    ("des-limit-zero", ["design", "--positions", "8", "--limit", "0"], "refused", "--limit"),
    ("des-limit-neg", ["design", "--positions", "8", "--limit", "-5"], "refused", "--limit"),
    ("des-maxcand-zero", ["design", "--positions", "8", "--max-candidates", "0"], "refused",
     "--max-candidates"),
    ("des-angle-nan", ["design", "--positions", "8", "--max-angle", "nan"], "refused",
     "--max-angle"),
    ("des-angle-inf", ["design", "--positions", "8", "--max-angle", "inf"], "refused",
     "--max-angle"),
    ("des-angle-neg", ["design", "--positions", "8", "--max-angle", "-10"], "refused",
     "--max-angle"),
    ("des-angle-45", ["design", "--positions", "8", "--max-angle", "45"], "refused",
     "--max-angle"),
    ("des-objective", ["design", "--positions", "8", "--objective", "foo"], "refused",
     "--objective"),
    ("des-top-zero", ["design", "--preset", "option3", "--top", "0"], "refused", "--top"),
    ("des-moves", ["design", "--positions", "8", "--moves", "xyz"], "refused", "--moves"),
    ("des-block-3", ["design", "--positions", "8", "--block", "3"], "refused", "--block"),
    ("des-block-zero", ["design", "--positions", "8", "--block", "0"], "refused", "--block"),
    ("des-dwell-block", ["design", "--positions", "8", "--dwell-block", "3"], "refused",
     "--dwell-block"),
    ("des-max-run", ["design", "--positions", "8", "--max-run", "0"], "refused", "--max-run"),
    ("des-odd-contra", ["design", "--positions", "8", "--odd", "3", "--odd-min", "1"],
     "refused", "--odd"),
    ("des-odd-neg", ["design", "--positions", "8", "--odd", "-1"], "refused", "--odd"),
    ("des-exclude-noblock", ["design", "--positions", "8", "--exclude", "option1"], "refused",
     "--exclude"),
    ("des-exclude-unknown", ["design", "--positions", "8", "--block", "4", "--exclude",
                             "nonexistent"], "refused", "nonexistent"),
    ("des-preset", ["design", "--preset", "foo"], "refused", "--preset"),
    ("des-block-cancels", ["design", "--positions", "8", "--block-cancels", "x"], "refused",
     "--block-cancels"),
    ("des-infeasible", ["design", "--positions", "8"], "refused", "infeasible"),
    ("des-ok-preset", ["design", "--preset", "option3", "--top", "1", "--json"], "ok", None),
]


@pytest.mark.parametrize("argv,outcome,needle", representative(
    [c[1:] for c in CLI_CASES], every=3, key=lambda c: (tuple(c[0][:1]), c[1]),
    slow=lambda c: c[1] == "ok" and "all" in [str(a).lower() for a in c[0]]),
    ids=[c[0] for c in CLI_CASES])
def test_cli_hostile(argv, outcome, needle, files, capsys):
    rc, out, err = run_cli(_expand(argv, files), capsys)
    got = classify(rc, out, err)
    assert got == outcome, (got, rc, err, out[:300])
    if needle is not None:
        assert needle.lower() in err[0].lower(), err
    if outcome == "warned":
        obj = _strict(out)
        records = obj if isinstance(obj, list) else [obj]
        assert any(r.get("closed") is False for r in records)


def test_out_existing_file_kept_then_forced(files, capsys):
    target = files / "existing.json"
    before = target.read_text()
    rc, _, err = run_cli(["simulate", *S5, *TINY, "--out", str(target)], capsys)
    assert rc == 2 and "--force" in err[0] and target.read_text() == before
    rc, out, err = run_cli(["simulate", *S5, *TINY, "--out", str(target), "--force", "--json"],
                           capsys)
    assert classify(rc, out, err) == "ok"
    assert _strict(target.read_text()) == _strict(out)
    assert not [p for p in files.iterdir() if p.name.startswith(".rinslib-")]  # no temp left


@pytest.mark.skipif(hasattr(os, "geteuid") and os.geteuid() == 0, reason="root writes anywhere")
def test_out_unwritable_directory(tmp_path, capsys):
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        rc, out, err = run_cli(["simulate", *S5, *TINY, "--out", str(locked / "r.json")], capsys)
    finally:
        locked.chmod(0o700)
    assert classify(rc, out, err) == "refused" and "--out" in err[0]


def test_unexpected_error_one_line_and_debug(monkeypatch, capsys):
    from rinslib.cli import residuals

    def boom(args):
        raise RuntimeError("synthetic bug")

    monkeypatch.setattr(residuals, "run", boom)
    rc, out, err = run_cli(["residuals", *S5, "--error", "drift"], capsys)
    assert rc == 1 and len(err) == 1 and "synthetic bug" in err[0] and "--debug" in err[0]
    with pytest.raises(RuntimeError, match="synthetic bug"):
        main(["residuals", *S5, "--error", "drift", "--debug"])


def test_keyboard_interrupt_in_process(monkeypatch, capsys):
    from rinslib.cli import residuals

    def interrupted(args):
        raise KeyboardInterrupt

    monkeypatch.setattr(residuals, "run", interrupted)
    rc, out, err = run_cli(["residuals", *S5, "--error", "drift"], capsys)
    assert rc == 130 and err == ["interrupted"] and not out


@pytest.mark.slow
def test_ctrl_c_subprocess_prompt():
    """SIGINT during a Monte Carlo: status 130 and one line, no traceback, promptly.

    The run (32 runs of 100 h at 100 Hz) costs about 16 s of CPU time on 2 cores; its
    imports, the kernel (cached) and the truth table cost about 1.5 s. The signal is sent
    once the process has used 4 s of CPU time, so that it lands inside the Monte Carlo
    however busy the machine is (a fixed wall-clock delay lands in the imports on a loaded
    machine, or after the end on a fast one); the process is killed in any case at the end.
    """
    psutil = pytest.importorskip("psutil")
    cmd = [sys.executable, "-m", "rinslib", "simulate", "--scheme", "option5", "--hours", "100",
           "--runs", "32", "--imu-rate", "100", "--quiet"]
    p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    try:
        proc, deadline = psutil.Process(p.pid), time.monotonic() + 300
        while p.poll() is None and time.monotonic() < deadline:
            try:
                cpu = proc.cpu_times()
            except psutil.NoSuchProcess:
                break
            if cpu.user + cpu.system >= 4.0:
                break
            time.sleep(0.05)
        if p.poll() is not None:
            pytest.fail(f"the run ended before the signal (status {p.returncode})")
        t0 = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
        elapsed = time.monotonic() - t0
    finally:
        if p.poll() is None:
            p.kill()
            p.communicate()
    assert p.returncode == 130, err
    assert not out and "Traceback" not in err and err.strip().splitlines() == ["interrupted"]
    assert elapsed < 30  # generous bound


@pytest.mark.parametrize("quiet", [False, True])
def test_design_progress_bar_on_a_terminal_only(quiet, capsys, monkeypatch):
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True, raising=False)
    argv = ["design", "--positions", "16", "--block", "8", "--moves", "180", "--top", "1",
            "--json"] + (["--quiet"] if quiet else [])
    capsys.readouterr()
    rc = main(argv)
    out, err = capsys.readouterr()
    assert rc == 0 and _finite(_strict(out))
    assert ("block" in err) is not quiet  # tqdm's unit


def test_help_subprocess():
    p = subprocess.run([sys.executable, "-m", "rinslib", "design", "--help"], cwd=ROOT,
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 0
    for option in ("--max-candidates", "--limit", "--force", "--quiet"):
        assert option in p.stdout


# -- the public API ---------------------------------------------------------------------------
def _cfg(**kw):
    from rinslib.catalogue import resolve_scheme
    from rinslib.montecarlo import SimConfig

    kw.setdefault("hours", 0.02)
    kw.setdefault("imu_rate", 20.0)
    return SimConfig(resolve_scheme("option5"), **kw)


def _mc(**kw):
    from rinslib.montecarlo import run_monte_carlo
    from rinslib.sensors import SensorErrors

    kw.setdefault("runs", 1)
    return run_monte_carlo(_cfg(), kw.pop("errors", SensorErrors.from_preset("perfect")), **kw)


def _scheme(s):
    from rinslib.schemes import Scheme

    return Scheme.from_sequence(s)


def _csv(text, tmp_path, binary=False):
    from rinslib.schemes import load_scheme_csv

    p = tmp_path / "s.csv"
    p.write_bytes(text) if binary else p.write_text(text)
    return load_scheme_csv(p)


def _se(src):
    from rinslib.sensors import SensorErrors

    return SensorErrors.from_json(src)


def _cons(**kw):
    from rinslib.design import Constraints

    return Constraints(**kw)


def _search(cons_kw, **kw):
    from rinslib.design import search

    return search(_cons(**cons_kw), **kw)


def _evaluate(scheme, **kw):
    import rinslib

    return rinslib.evaluate(scheme, **kw)


def _tt(*a):
    from rinslib.turntable import Turntable

    return Turntable.from_degrees(*a)


def _resp(**kw):
    from rinslib.errormodel import unit_responses

    return unit_responses(_scheme_cat("option5"), **kw)


def _scheme_cat(name):
    from rinslib.catalogue import resolve_scheme

    return resolve_scheme(name)


# (id, thunk(tmp_path), outcome, needle): "api-refused" (ValueError or TypeError naming the
# input) or "api-ok".
API_CASES = [
    ("seq-none", lambda t: _scheme(None), "api-refused", "sequence"),
    ("seq-int", lambda t: _scheme(123), "api-refused", "sequence"),
    ("seq-list", lambda t: _scheme(["E"]), "api-refused", "sequence"),
    ("seq-empty", lambda t: _scheme(""), "api-refused", "sequence"),
    ("seq-bad-letter", lambda t: _scheme("Q"), "api-refused", "'Q'"),
    ("seq-long", lambda t: _scheme("E F " * 2000), "api-ok", None),
    ("scheme-tuple-moves", lambda t: __import__("rinslib.schemes", fromlist=["Scheme"]).Scheme(
        name="t", moves=[("z", 1)]), "api-refused", "move"),
    ("csv-none", lambda t: __import__("rinslib.schemes", fromlist=["x"]).load_scheme_csv(None),
     "api-refused", "path"),
    ("csv-missing", lambda t: __import__("rinslib.schemes", fromlist=["x"]).load_scheme_csv(
        t / "missing.csv"), "api-refused", "missing.csv"),
    ("csv-empty", lambda t: _csv("", t), "api-refused", "s.csv"),
    ("csv-bad-axis", lambda t: _csv("position,axis,angle_deg\n1,q,90\n", t), "api-refused",
     "s.csv"),
    ("csv-bad-angle", lambda t: _csv("position,axis,angle_deg\n1,z,1e400\n", t),
     "api-refused", "s.csv"),
    ("csv-latin1", lambda t: _csv(b"position,axis,angle_deg\n1,z,9\xff0\n", t, True),
     "api-refused", "s.csv"),
    ("csv-order", lambda t: _csv("position,axis,angle_deg\n3,z,90\n", t), "api-refused",
     "s.csv"),
    ("se-none", lambda t: _se(None), "api-refused", "sensor errors"),
    ("se-malformed", lambda t: _se("{nope"), "api-refused", "malformed"),
    ("se-int400", lambda t: _se({"gyro_bias_dph": [10**400, 0, 0]}), "api-refused",
     "gyro_bias_dph"),
    ("se-unknown", lambda t: _se({"bogus": 1}), "api-refused", "bogus"),
    ("se-nan", lambda t: _se({"arw_dpsh": float("nan")}), "api-refused", "arw_dpsh"),
    ("se-missing-file", lambda t: _se(str(t / "nope.json")), "api-refused", "nope.json"),
    ("se-np-scalars", lambda t: _se({"arw_dpsh": np.float32(0.001),
                                     "gyro_bias_dph": [np.int64(1), 0.0, 0]}), "api-ok", None),
    ("se-arw-none", lambda t: __import__("rinslib.sensors", fromlist=["x"]).SensorErrors(
        arw=None), "api-ok", None),
    ("mc-seed-none", lambda t: _mc(seed=None), "api-refused", "seed"),
    ("mc-seed-float", lambda t: _mc(seed=1.7), "api-refused", "seed"),
    ("mc-seed-neg", lambda t: _mc(seed=-1), "api-refused", "seed"),
    ("mc-seed-bool", lambda t: _mc(seed=True), "api-refused", "seed"),
    ("mc-runs-zero", lambda t: _mc(runs=0), "api-refused", "runs"),
    ("mc-runs-float", lambda t: _mc(runs=1.5), "api-refused", "runs"),
    ("mc-runs-1e9", lambda t: _mc(runs=10**9), "api-refused", "memory"),
    ("mc-metric", lambda t: _mc(metric="foo"), "api-refused", "metric"),
    ("mc-case", lambda t: _mc(case="c"), "api-refused", "case"),
    ("mc-huge-bias", lambda t: _mc(errors=_se({"gyro_bias_dph": [1e12, 0, 0]})), "api-refused",
     "gyro_bias_dph"),
    ("mc-np-int", lambda t: _mc(runs=np.int64(1), seed=np.int64(3)), "api-ok", None),
    ("cfg-turntable-none", lambda t: _cfg(turntable=None), "api-ok", None),
    ("cfg-hours-zero", lambda t: _cfg(hours=0), "api-refused", "hours"),
    ("cfg-hours-nan", lambda t: _cfg(hours=float("nan")), "api-refused", "hours"),
    ("cfg-rate-neg", lambda t: _cfg(imu_rate=-1), "api-refused", "rate"),
    ("cfg-np-float", lambda t: _cfg(hours=np.float32(0.02)), "api-ok", None),
    ("tt-rate-zero", lambda t: _tt(0, 10, 60), "api-refused", "rate"),
    ("tt-accel-nan", lambda t: _tt(10, float("nan"), 60), "api-refused", "accel"),
    ("tt-dwell-neg", lambda t: _tt(10, 10, -1), "api-refused", "dwell"),
    ("lin-short", lambda t: _resp(hours=0.001), "api-refused", "shorter"),
    ("lin-dt-zero", lambda t: _resp(hours=0.5, dt=0), "api-refused", "dt"),
    ("lin-dt-tiny", lambda t: _resp(hours=24, dt=1e-6), "api-refused", "memory"),
    ("search-none", lambda t: __import__("rinslib.design", fromlist=["x"]).search(None),
     "api-refused", "Constraints"),
    ("search-limit-zero", lambda t: _search({"positions": 8}, limit=0), "api-refused",
     "limit"),
    ("search-limit-float", lambda t: _search({"positions": 8}, limit=1.5), "api-refused",
     "limit"),
    ("search-maxcand", lambda t: _search({"positions": 8}, max_candidates=0), "api-refused",
     "max_candidates"),
    ("search-objective", lambda t: _search({"positions": 8}, objective="foo"), "api-refused",
     "objective"),
    ("search-32", lambda t: _search({"positions": 32}), "api-refused", "memory"),
    ("cons-positions-zero", lambda t: _cons(positions=0), "api-refused", "positions"),
    ("cons-moves", lambda t: _cons(positions=8, moves="xyz"), "api-refused", "move"),
    ("estimate-search-32", lambda t: __import__("rinslib.design", fromlist=["x"])
     .estimate_search(_cons(positions=32)), "api-ok", None),
    ("evaluate-none", lambda t: _evaluate(None), "api-refused", "scheme"),
    ("evaluate-hours", lambda t: _evaluate(_scheme_cat("option5"), hours=-1), "api-refused",
     "hours"),
    ("evaluate-runs", lambda t: _evaluate(_scheme_cat("option5"), monte_carlo=True, runs=0),
     "api-refused", "runs"),
]


@pytest.mark.parametrize("thunk,outcome,needle", representative(
    [c[1:] for c in API_CASES], every=3, key=lambda c: c[1]),
                         ids=[c[0] for c in API_CASES])
def test_api_hostile(thunk, outcome, needle, tmp_path):
    if outcome == "api-ok":
        thunk(tmp_path)
        return
    with pytest.raises((ValueError, TypeError)) as info:
        thunk(tmp_path)
    message = str(info.value)
    assert "\n" not in message.strip() or len(message) < 2000
    assert needle.lower() in message.lower(), message


def test_estimate_search_is_large_without_running():
    from rinslib.design import estimate_search

    est = estimate_search(_cons(positions=32))
    assert est["bytes"] > 8 * 2**30


def test_case_counts():
    """At least 120 hostile inputs in the tables (plus the property tests)."""
    assert len(CLI_CASES) + len(API_CASES) >= 120
    assert len({c[0] for c in CLI_CASES}) == len(CLI_CASES)
    assert len({c[0] for c in API_CASES}) == len(API_CASES)


# -- property tests -----------------------------------------------------------------------------
PROPS = settings(max_examples=50, deadline=None, derandomize=True,
                 suppress_health_check=[HealthCheck.function_scoped_fixture,
                                        HealthCheck.too_slow])
NUMBER = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                   st.integers(-10**30, 10**30), st.sampled_from([0, 1e-320, 1e300, -0.0]))


def _assert_answer_or_refusal(rc, out, err):
    got = classify(rc, out, err)
    assert got in ("ok", "warned", "refused"), (got, err, out[:300])
    return got


@PROPS
@given(st.text(alphabet="ABCDEFGHXYZ+-0123456789 ,'q", max_size=40))
def test_random_sequences(capsys, seq):
    rc, out, err = run_cli(["residuals", "--scheme", seq, "--error", "drift", "--json"], capsys)
    _assert_answer_or_refusal(rc, out, err)


CSV_AXIS = st.sampled_from(["x", "y", "z", "Z", "q", "", "zz"])
CSV_ANGLE = st.one_of(st.sampled_from(["90", "-90", "180", "-180", "nan", "inf", "1e400", "abc",
                                       "", "45", "1e300"]),
                      st.integers(-720, 720).map(str))
CSV_ROW = st.tuples(CSV_AXIS, CSV_ANGLE, st.sampled_from(["", "0", "60", "-1", "nan", "1e300"]))


@PROPS
@given(st.lists(CSV_ROW, max_size=6), st.booleans(), st.booleans())
def test_random_csv(capsys, tmp_path, rows, with_dwell, shuffle):
    head = "position,axis,angle_deg" + (",dwell_s" if with_dwell else "")
    lines = ["# name: prop", head]
    order = list(range(1, len(rows) + 1))
    if shuffle:
        order = order[::-1]
    for k, (axis, angle, dwell) in zip(order, rows):
        lines.append(f"{k},{axis},{angle}" + (f",{dwell}" if with_dwell else ""))
    path = tmp_path / "prop.csv"
    path.write_text("\n".join(lines) + "\n")
    rc, out, err = run_cli(["residuals", "--scheme", str(path), "--error", "scale", "--json"],
                           capsys)
    if _assert_answer_or_refusal(rc, out, err) == "refused":
        assert "prop" in err[0]


KEYS3 = ["gyro_bias_dph", "gyro_sf_ppm", "accel_bias_ug", "accel_sf_ppm"]
KEYS6 = ["gyro_misalignment_arcsec", "accel_misalignment_arcsec"]
KEYS1 = ["arw_dpsh", "vrw_ugpshz"]
SE_VALUE = st.one_of(NUMBER, st.text(max_size=3), st.none(), st.lists(NUMBER, max_size=7))


@st.composite
def sensor_json(draw):
    obj = {}
    for k in draw(st.lists(st.sampled_from(KEYS3 + KEYS6 + KEYS1 + ["bogus"]), max_size=4,
                           unique=True)):
        n = 3 if k in KEYS3 else 6 if k in KEYS6 else 1
        good = st.lists(NUMBER, min_size=n, max_size=n) if n > 1 else NUMBER
        obj[k] = draw(st.one_of(good, SE_VALUE))
    return json.dumps(obj)


@pytest.mark.slow
@PROPS
@given(sensor_json())
def test_random_sensor_errors_linear(capsys, text):
    rc, out, err = run_cli(["covariance", "--scheme", "option5", *LIN, "--imu", text, "--json"],
                           capsys)
    _assert_answer_or_refusal(rc, out, err)


@settings(max_examples=12, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(sensor_json())
def test_random_sensor_errors_simulate(capsys, text):
    rc, out, err = run_cli(["simulate", "--scheme", "option5", "--hours", "0.01", "--runs", "1",
                            "--imu-rate", "10", "--imu", text, "--json"], capsys)
    _assert_answer_or_refusal(rc, out, err)


@PROPS
@given(NUMBER, NUMBER, st.sampled_from(["residuals", "velocity"]))
def test_random_turntable_numbers(capsys, rate, dwell, command):
    argv = [command, "--scheme", "option3", f"--rate-dps={rate}", f"--dwell-s={dwell}", "--json"]
    if command == "residuals":
        argv += ["--error", "drift"]
    rc, out, err = run_cli(argv, capsys)
    _assert_answer_or_refusal(rc, out, err)
