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
import re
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


def _signal_masks(pid) -> str:
    """The SIGINT state of each thread of ``pid`` (Blocked, Ignored, Caught), for a failure."""
    bit = 1 << (signal.SIGINT - 1)
    out = []
    try:
        for task in sorted(os.listdir(f"/proc/{pid}/task")):
            st = dict(ln.split(":", 1) for ln in open(f"/proc/{pid}/task/{task}/status")
                      if ":" in ln)
            out.append(f"{task}:" + "".join(k[3] for k in ("SigBlk", "SigIgn", "SigCgt")
                                           if int(st[k], 16) & bit))
    except OSError:
        return ""
    return " ".join(out)


def _interrupt_a_monte_carlo(psutil):
    """Start the run, send SIGINT once it has used 4 s of CPU time: ``(status, out, err,
    seconds from the signal to the exit, CPU seconds of the run when the signal was sent)``."""
    cmd = [sys.executable, "-m", "rinslib", "simulate", "--scheme", "option5", "--hours", "100",
           "--runs", "32", "--imu-rate", "100", "--quiet"]
    # as from a shell: SIGINT at its default (a test runner may hand its children SIGINT
    # ignored, which Python then keeps: seen under the full parallel run)
    p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True, preexec_fn=lambda: signal.signal(signal.SIGINT,
                                                                     signal.SIG_DFL))
    try:
        proc, deadline = psutil.Process(p.pid), time.monotonic() + 300
        cpu = 0.0
        while p.poll() is None and time.monotonic() < deadline:
            try:
                t = proc.cpu_times()
            except psutil.NoSuchProcess:
                break
            cpu = t.user + t.system
            if cpu >= 4.0:
                break
            time.sleep(0.05)
        if p.poll() is not None:
            pytest.fail(f"the run ended before the signal (status {p.returncode})")
        masks = _signal_masks(p.pid)
        t0 = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
        return p.returncode, out, err, time.monotonic() - t0, cpu, masks
    finally:
        if p.poll() is None:
            p.kill()
            p.communicate()


@pytest.mark.slow
def test_ctrl_c_subprocess_prompt():
    """SIGINT during a Monte Carlo: status 130 and one line, no traceback, promptly.

    The run (32 runs of 100 h at 100 Hz) costs about 20 s of CPU time on 2 cores; its
    imports, the kernel (cached) and the truth table cost about 1.5 s. The signal is sent
    once the process has used 4 s of CPU time, so that it lands inside the Monte Carlo
    however busy the machine is (a fixed wall-clock delay lands in the imports on a loaded
    machine, or after the end on a fast one). The run starts with SIGINT at its default,
    as from a shell.
    """
    psutil = pytest.importorskip("psutil")
    status, out, err, elapsed, cpu, masks = _interrupt_a_monte_carlo(psutil)
    assert status == 130, (status, cpu, err, masks, out[-200:])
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


# == round 2: defaults that adapt, bounded inputs, estimates, files, names ======================
@pytest.fixture(scope="module")
def files2(tmp_path_factory):
    """Hostile files of the second round: bounds, duplicate keys, nesting, dwell columns."""
    d = tmp_path_factory.mktemp("hostile2")
    rows = "".join(f"{i + 1},z,{90 if i % 2 == 0 else -90}\n" for i in range(5000))
    content = {
        "big.csv": "position,axis,angle_deg\n" + rows,
        "wide.csv": "position,axis,angle_deg\n1,z,90" + "0" * (2 << 20) + "\n",
        "dwell.csv": "position,axis,angle_deg,dwell_s\n1,z,180,30\n2,z,-180,30\n",
        "dwellbad.csv": "position,axis,angle_deg,dwell_s\n1,z,180,-1\n2,z,-180,30\n",
        "dwellnan.csv": "position,axis,angle_deg,dwell_s\n1,z,180,nan\n2,z,-180,30\n",
        "dwellhuge.csv": "position,axis,angle_deg,dwell_s\n1,z,180,1e300\n2,z,-180,30\n",
        "cjk.csv": "# name: \u65cb\u8f6c\u65b9\u6848\nposition,axis,angle_deg\n1,z,180\n2,y,180\n"
                   "3,z,-180\n4,y,-180\n",
        "nested.json": "[" * 100000 + "]" * 100000,
        "nested2.json": '{"arw_dpsh": ' + "[" * 50000 + "0" + "]" * 50000 + "}",
        "dup.json": '{"gyro_bias_dph": [0.01, 0.01, 0.01], "gyro_bias_dph": [100, 100, 100]}',
        "big.json": '{"arw_dpsh": 0.001, "x": "' + "a" * (2 << 20) + '"}',
        "list.json": "[1, 2, 3]",
        "findings.md": "keep\n",
        "hdr.csv": "position,axis,angle_deg\n",
        "deepdict.json": '{"a":' * 3000 + "1" + "}" * 3000,
        "imustr.json": '{"gyro_bias_dph": "big"}',
    }
    for name, text in content.items():
        (d / name).write_text(text, encoding="utf-8")
    (d / "bom.json").write_bytes(b"\xef\xbb\xbf" + b'{"arw_dpsh": 0.001}')
    (d / "bom.csv").write_bytes(b"\xef\xbb\xbfposition,axis,angle_deg\n1,z,180\n2,z,-180\n")
    (d / "out").mkdir()
    (d / "bin.json").write_bytes(b"\x00\xff\xfe{}")
    os.mkfifo(d / "fifo.csv")
    os.mkfifo(d / "fifo.json")
    return d


def G(name):
    """A placeholder for the file ``name`` of the :func:`files2` fixture."""
    return f"%{name}"


def _expand2(argv, d):
    return [str(d / a[1:]) if isinstance(a, str) and a.startswith("%") else a for a in argv]


DES = ["design", "--positions", "16", "--moves", "180", "--block", "16"]
NAV = [*DES, "--objective", "nav-24h"]
SHORT = "Z+180 Z-180"  # a 158 s cycle: 10 s is 1.25 % from its nearest divisor
SQUARE = "Z+180 Y+180 Z-180 Y-180"
EXP = ["--hours", "0.05", "--imu-rate", "20", "--align-min", "1"]
RANK = ["--experiments", "3", "--hours", "1"]
ALIGN = ["--minutes", "1"]
slow = pytest.mark.slow
CLI_CASES_2 = [
    # -- 1. valid schemes at default settings: the default adapts, a given value may be refused
    ("def-cov-short", ["covariance", "--scheme", SHORT, *LIN, "--json"], "ok", None),
    ("def-bud-short", ["budget", "--scheme", SHORT, *LIN, "--json"], "ok", None),
    ("def-cov-short-dwell", ["covariance", "--scheme", SHORT, "--dwell-s", "7", *LIN, "--json"],
     "ok", None),
    ("def-cov-short-all", ["covariance", "--scheme", SHORT, *LIN, "--start", "all", "--json"],
     "ok", None),
    ("def-bud-short-all", ["budget", "--scheme", SHORT, *LIN, "--start", "all", "--json"], "ok",
     None),
    ("def-cov-quarter", ["covariance", "--scheme", "Z+90 Z+90 Z-90 Z-90", *LIN, "--json"], "ok",
     None),
    ("def-cov-rate7", ["covariance", "--scheme", SQUARE, "--rate-dps", "7", *LIN, "--json"], "ok",
     None),
    ("def-cov-short-given-dt", ["covariance", "--scheme", SHORT, *LIN, "--dt", "10"], "refused",
     "--dt"),
    ("def-bud-short-given-dt", ["budget", "--scheme", SHORT, *LIN, "--dt", "10"], "refused",
     "--dt"),
    ("def-cov-short-dt-divisor", ["covariance", "--scheme", SHORT, *LIN, "--dt", "9.875",
                                  "--json"], "ok", None),
    ("def-sim-short", ["simulate", "--scheme", SHORT, *TINY, "--json"], "ok", None),
    ("def-res-short", ["residuals", "--scheme", SHORT, "--error", "drift", "--json"], "ok", None),
    ("def-vel-short", ["velocity", "--scheme", SHORT, "--dwell-s", "60", "--json"], "ok", None),
    pytest.param("def-rank-null-square", ["rankings", "--null-scheme", SQUARE, *RANK, "--json"],
                 "ok", None, marks=slow),
    pytest.param("def-report-short", ["report", "--scheme", SHORT, "--hours", "1", "--out",
                                      G("short.html"), "--quiet"], "ok", None, marks=slow),
    # -- 2. unbounded input: a regular file, at most 1 MiB and 4096 moves, before it is read
    *[(f"big-{cmd}-{what}", [cmd, "--scheme", G(f), *extra], "refused", needle)
      for cmd, extra in (("schemes", []), ("residuals", ["--error", "drift"]),
                         ("covariance", LIN), ("simulate", TINY))
      for what, f, needle in (("rows", "big.csv", "big.csv"), ("fifo", "fifo.csv", "fifo"),
                              ("wide", "wide.csv", "wide.csv"))],
    *[(f"dev-{cmd}", [cmd, "--scheme", "/dev/zero", *extra], "refused", "/dev/zero")
      for cmd, extra in (("schemes", []), ("velocity", []), ("budget", LIN))],
    ("proc-mem-scheme", ["schemes", "--scheme", "/proc/self/mem"], "refused", "/proc/self/mem"),
    ("inline-huge", ["schemes", "--scheme", "E F " * 5000], "refused", "--scheme"),
    ("inline-long", ["residuals", "--scheme", "E F " * 2100, "--error", "drift"], "refused",
     "4096"),
    *[(f"imu-{what}-{cmd}", [cmd, *extra, "--imu", f], "refused", needle)
      for cmd, extra in (("simulate", S5 + TINY), ("covariance", S5 + LIN), ("align", ALIGN),
                         ("budget", S5 + LIN))
      for what, f, needle in (("dev", "/dev/zero", "/dev/zero"), ("fifo", G("fifo.json"), "fifo"),
                              ("big", G("big.json"), "big.json"))],
    ("rank-null-dev", ["rankings", "--null-scheme", "/dev/zero", *RANK], "refused", "/dev/zero"),
    ("rank-null-fifo", ["rankings", "--null-scheme", G("fifo.csv"), *RANK], "refused", "fifo"),
    ("des-exclude-fifo", ["design", "--positions", "16", "--moves", "180", "--block", "16",
                          "--exclude", G("fifo.csv")], "refused", "fifo"),
    ("rep-scheme-fifo", ["report", "--scheme", G("fifo.csv"), "--out", G("fifo.html")],
     "refused", "fifo"),
    ("des-sample-huge", ["design", "--positions", "16", "--moves", "180", "--block", "16",
                         "--objective", "nav-24h", "--sample", str(10**12)], "refused",
     "--sample"),
    ("des-sample-rss-huge", ["design", "--positions", "16", "--moves", "180", "--block", "16",
                             "--objective", "mean-residual-rss", "--sample", str(10**9)],
     "refused", "--sample"),
    ("des-maxcand-1", ["design", "--positions", "16", "--moves", "180", "--block", "16",
                       "--max-candidates", "1"], "refused", "--max-candidates"),
    ("des-maxcand-1-nav", ["design", "--positions", "16", "--moves", "180", "--block", "16",
                           "--objective", "nav-24h", "--max-candidates", "1"], "refused",
     "--max-candidates"),
    ("rank-huge", ["rankings", "--experiments", str(10**9)], "refused", "--force"),
    ("exp-huge", ["experiment", *S5, "--runs", "10000", "--hours", "100"], "refused", "--force"),
    ("bud-hours-huge", ["budget", *S5, "--hours", "20000"], "refused", "--force"),
    pytest.param("env-sample-huge", ["envelope", "--option", "option5", "--sample", "1000000"],
                 "refused", "--sample", marks=slow),
    ("score-sample-zero", ["scorecard", "--sample", "0"], "refused", "--sample"),
    ("score-experiments-huge", ["scorecard", "--sample", "1", "--experiments", str(10**8)],
     "refused", "--experiments"),
    # -- 3. no traceback: deep nesting, binary files, strings where lists belong
    *[(f"nested-{f[:-5]}-{cmd}", [cmd, *extra, "--imu", G(f)], "refused", f)
      for cmd, extra in (("simulate", S5 + TINY), ("covariance", S5 + LIN), ("align", ALIGN),
                         ("rankings", RANK), ("experiment", S5 + EXP))
      for f in ("nested.json", "nested2.json")],
    *[(f"imu-{what}-{cmd}", [cmd, *extra, "--imu", f], "refused", needle)
      for cmd, extra in (("simulate", S5 + TINY), ("budget", S5 + LIN))
      for what, f, needle in (("bin", G("bin.json"), "bin.json"), ("list", G("list.json"), "list"),
                              ("brackets", "[" * 5000, "--imu"))],
    ("des-exclude-nested", ["design", "--positions", "16", "--moves", "180", "--block", "16",
                            "--exclude", G("nested.json")], "refused", "nested.json"),
    # -- 4. silent wrong output: small angles, duplicate keys, one dwell rule, warnings
    ("align-gyro-1000", ["align", "--imu", '{"gyro_bias_dph": [1000, 1000, 1000]}', *ALIGN],
     "refused", "small-angle"),
    ("align-accel-1g", ["align", "--imu", '{"accel_bias_ug": [1e6, 0, 0]}', *ALIGN], "refused",
     "--imu"),
    ("align-small-ok", ["align", "--imu", '{"gyro_bias_dph": [0.01, 0.01, 0.01]}', *ALIGN,
                        "--json"], "ok", None),
    ("exp-gyro-1000", ["experiment", *S5, *EXP, "--imu", '{"gyro_bias_dph": [1000, 1000, 1000]}'],
     "refused", "small-angle"),
    *[(f"dup-{cmd}", [cmd, *extra, "--imu", G("dup.json")], "refused", "gyro_bias_dph")
      for cmd, extra in (("simulate", S5 + TINY), ("covariance", S5 + LIN), ("align", ALIGN),
                         ("budget", S5 + LIN))],
    *[(f"dup-inline-{cmd}", [cmd, *extra, "--imu", '{"arw_dpsh": 0.001, "arw_dpsh": 5}'],
       "refused", "duplicate") for cmd, extra in (("simulate", S5 + TINY), ("covariance", S5 + LIN))],
    *[(f"dwell-{what}-{cmd}", [cmd, "--scheme", G(f), *extra, "--json"], outcome, needle)
      for cmd, extra in (("residuals", ["--error", "drift"]), ("velocity", []),
                         ("covariance", LIN), ("simulate", TINY), ("budget", LIN),
                         ("schemes", []), ("align", ALIGN))
      for what, f, outcome, needle in (("ok", "dwell.csv", "ok", None),
                                       ("neg", "dwellbad.csv", "refused", "dwellbad.csv"),
                                       ("nan", "dwellnan.csv", "refused", "dwellnan.csv"))],
    ("dwell-huge-cov", ["covariance", "--scheme", G("dwellhuge.csv"), *LIN], "refused",
     "--scheme"),
    ("dwell-huge-res", ["residuals", "--scheme", G("dwellhuge.csv"), "--error", "drift"],
     "refused", "--scheme"),
    pytest.param("rank-null-open", ["rankings", "--null-scheme", "E E", *RANK, "--json"],
                 "warned", "not closed", marks=slow),
    ("exp-open", ["experiment", "--scheme", "E E", *EXP, "--json"], "warned", "not closed"),
    ("align-open", ["align", "--scheme", "E E", *ALIGN, "--json"], "warned", "not closed"),
    # -- 5. messages name the options the user typed, of the command that runs
    ("sim-imu-rate-odd", ["simulate", *S5, "--imu-rate", "3", "--hours", "0.02", "--runs", "2"],
     "refused", "--imu-rate"),
    ("sim-imu-rate-frac", ["simulate", *S5, "--imu-rate", "33.3", "--hours", "0.02", "--runs",
                           "2"], "refused", "--imu-rate"),
    ("sim-rate-too-fast", ["simulate", *S5, "--rate-dps", "1000", *TINY], "refused",
     "--rate-dps"),
    ("sim-hours-tiny", ["simulate", *S5, "--hours", "0.0001", "--runs", "2"], "refused",
     "--hours"),
    ("exp-align-long", ["experiment", *S5, "--align-min", "2000", "--hours", "1"], "refused",
     "--align-min"),
    ("exp-align-zero", ["experiment", *S5, "--align-min", "0"], "refused", "--align-min"),
    ("exp-imu-rate-odd", ["experiment", *S5, "--imu-rate", "7", "--hours", "0.05",
                          "--align-min", "1"], "refused", "--imu-rate"),
    ("rank-align-zero", ["rankings", "--align-min", "0"], "refused", "--align-min"),
    ("rank-rate-tiny", ["rankings", "--rate-dps", "1e-9", *RANK], "refused", "--rate-dps"),
    ("res-rate-underflow", ["residuals", *S5, "--error", "drift", "--rate-dps", "1e-323"],
     "refused", "--rate-dps"),
    ("align-imu-rate-odd", ["align", "--imu-rate", "3"], "refused", "--imu-rate"),
    ("align-minutes-short", ["align", "--minutes", "0.01"], "refused", "--minutes"),
    ("des-timing-neg-dwell", ["design", "--positions", "16", "--moves", "180", "--block", "16",
                              "--objective", "nav-24h", "--timing", "10,10,-60"], "refused",
     "--timing"),
    ("des-timing-text", ["design", "--positions", "16", "--moves", "180", "--block", "16",
                         "--objective", "nav-24h", "--timing", "a,b,c"], "refused", "--timing"),
    ("env-preset-lab", ["envelope", "--option", "option5", "--preset", "lab"], "refused",
     "--preset"),
    ("env-hours-zero", ["envelope", "--option", "option5", "--hours", "0"], "refused", "--hours"),
    ("env-option-typo", ["envelope", "--option", "option55"], "refused", "--option"),
    ("vel-error-empty", ["velocity", *S5, "--error", ""], "refused", "--error"),
    ("cov-open-one-move", ["covariance", "--scheme", "Z+180", *LIN, "--json"], "warned",
     "not closed"),
    ("cov-half-turn", ["covariance", "--scheme", "Z+45 Z-45", *LIN, "--json"], "ok", None),
    # -- 6. output files: checked before the work, no system files, one writer
    *[(f"out-{what}-{cmd}", [cmd, *extra, "--out", path], "refused", "--out")
      for cmd, extra in (("simulate", S5 + TINY), ("experiment", S5 + EXP), ("rankings", RANK))
      for what, path in (("proc", "/proc/version"), ("proc-new", "/proc/self/new.json"),
                         ("sys", "/sys/kernel/x.json"), ("slash", "/tmp/new.json/"),
                         ("devnull", "/dev/null"))],
    ("out-rep-proc", ["report", *S5, "--out", "/proc/version"], "refused", "--out"),
    ("out-rep-slash", ["report", *S5, "--out", "/tmp/x.html/"], "refused", "--out"),
    ("out-rep-sys", ["report", *S5, "--out", "/sys/x.html"], "refused", "--out"),
    ("findings-exists", ["scorecard", "--findings", G("findings.md"), "--sample", "1"],
     "refused", "--force"),
    ("findings-proc", ["scorecard", "--findings", "/proc/version", "--sample", "1"], "refused",
     "--findings"),
    ("findings-slash", ["scorecard", "--findings", "/tmp/f.md/", "--sample", "1"], "refused",
     "--findings"),
    # -- 7. non-ASCII scheme names
    ("cjk-schemes", ["schemes", "--scheme", G("cjk.csv"), "--json"], "ok", None),
    ("cjk-covariance", ["covariance", "--scheme", G("cjk.csv"), *LIN, "--json"], "ok", None),
    # -- the newer commands, every option: one line naming it, before any work
    *[(f"env-{name}", ["envelope", "--option", opt, *extra], "refused", needle)
      for name, opt, extra, needle in (
          ("sample-neg", "option5", ["--sample", "-3"], "--sample"),
          ("sample-text", "option5", ["--sample", "two"], "--sample"),
          ("hours-nan", "option5", ["--hours", "nan"], "--hours"),
          ("hours-inf", "option5", ["--hours", "inf"], "--hours"),
          ("hours-49", "option5", ["--hours", "49"], "--hours"),
          ("hours-tiny", "option5", ["--hours", "1e-9"], "--hours"),
          ("timing-both", "option5", ["--timing", "both"], "--timing"),
          ("preset-empty", "option5", ["--preset", ""], "--preset"),
          ("option-empty", "", [], "--option"),
          ("seed-neg", "option5", ["--seed", "-1"], "--seed"),
          ("seed-frac", "option5", ["--seed", "1.5"], "--seed"),
          ("sample-huge-all", "all", ["--sample", "100000"], "--sample"),
          ("sample-huge-one", "option5", ["--sample", str(10**9)], "--sample"),
          ("cycle-48h", "option5", ["--sample", "10", "--timing", "cycle", "--hours", "48"],
           "--force"))],
    ("env-option-missing", ["envelope"], "refused", "--option"),
    *[(f"score-{name}", ["scorecard", *extra], "refused", needle)
      for name, extra, needle in (
          ("sample-neg", ["--sample", "-1"], "--sample"),
          ("sample-frac", ["--sample", "1.5"], "--sample"),
          ("sample-empty", ["--sample", ""], "--sample"),
          ("experiments-zero", ["--experiments", "0"], "--experiments"),
          ("experiments-neg", ["--experiments", "-5"], "--experiments"),
          ("experiments-1e7", ["--experiments", str(10**7)], "--experiments"),
          ("seed-neg", ["--seed", "-1"], "--seed"),
          ("findings-empty", ["--findings", "", "--sample", "1"], "--findings"),
          ("findings-devnull", ["--findings", "/dev/null", "--sample", "1"], "--findings"),
          ("findings-nodir", ["--findings", "/nonexistent/dir/f.md", "--sample", "1"],
           "--findings"),
          ("findings-dir", ["--findings", G("out"), "--sample", "1"], "--findings"))],
    *[(f"rank-{name}", ["rankings", *extra], "refused", needle)
      for name, extra, needle in (
          ("experiments-zero", ["--experiments", "0"], "--experiments"),
          ("experiments-neg", ["--experiments", "-1"], "--experiments"),
          ("experiments-float", ["--experiments", "1e3"], "--experiments"),
          ("hours-zero", ["--hours", "0"], "--hours"),
          ("hours-nan", ["--hours", "nan"], "--hours"),
          ("hours-1e6", ["--hours", "1e6"], "--hours"),
          ("align-nan", ["--align-min", "nan"], "--align-min"),
          ("align-neg", ["--align-min", "-1"], "--align-min"),
          ("null-empty", ["--null-scheme", "", *RANK], "--null-scheme"),
          ("null-unknown", ["--null-scheme", "option9", *RANK], "--null-scheme"),
          ("null-no-moves", ["--null-scheme", G("hdr.csv"), *RANK], "hdr.csv"),
          ("dwell-neg", ["--dwell-s", "-60", *RANK], "--dwell-s"),
          ("accel-zero", ["--accel-dps2", "0", *RANK], "--accel-dps2"),
          ("rate-inf", ["--rate-dps", "inf", *RANK], "--rate-dps"),
          ("preset-unknown", ["--preset", "nope", *RANK], "--preset"),
          ("imu-text", ["--imu", G("imustr.json"), *RANK], "imustr.json"),
          ("imu-overflow", ["--imu", '{"gyro_bias_dph": [1e308, 1, 1]}', *RANK], "--imu"),
          ("imu-deep-dict", ["--imu", G("deepdict.json"), *RANK], "deepdict.json"),
          ("out-dir", ["--out", G("out"), *RANK], "--out"))],
    *[(f"exp-{name}", ["experiment", *extra], "refused", needle)
      for name, extra, needle in (
          ("runs-zero", [*S5, "--runs", "0", *EXP], "--runs"),
          ("runs-neg", [*S5, "--runs", "-1", *EXP], "--runs"),
          ("align-nan", [*S5, "--hours", "0.05", "--imu-rate", "20", "--align-min", "nan"],
           "--align-min"),
          ("rate-zero", [*S5, "--hours", "0.05", "--imu-rate", "0", "--align-min", "1"],
           "--imu-rate"),
          ("rate-nan", [*S5, "--hours", "0.05", "--imu-rate", "nan", "--align-min", "1"],
           "--imu-rate"),
          ("rate-neg", [*S5, "--hours", "0.05", "--imu-rate", "-100", "--align-min", "1"],
           "--imu-rate"),
          ("hours-inf", [*S5, "--hours", "inf", "--imu-rate", "20", "--align-min", "1"],
           "--hours"),
          ("scheme-empty", ["--scheme", "", *EXP], "--scheme ''"),
          ("scheme-no-moves", ["--scheme", G("hdr.csv"), *EXP], "hdr.csv"),
          ("scheme-fifo", ["--scheme", G("fifo.csv"), *EXP], "fifo"),
          ("seed-neg", [*S5, *EXP, "--seed", "-1"], "--seed"),
          ("accel-1e9", [*S5, *EXP, "--imu", '{"accel_bias_ug": [1e9, 0, 0]}'], "--imu"),
          ("arw-neg", [*S5, *EXP, "--imu", '{"arw_dpsh": -1}'], "--imu"),
          ("out-dir", [*S5, *EXP, "--out", G("out")], "--out"))],
    ("exp-imu-bom", ["experiment", *S5, *EXP, "--imu", G("bom.json"), "--json"], "ok", None),
    ("schemes-csv-bom", ["schemes", "--scheme", G("bom.csv"), "--json"], "ok", None),
    *[(f"align-{name}", ["align", *extra], "refused", needle)
      for name, extra, needle in (
          ("minutes-nan", ["--minutes", "nan"], "--minutes"),
          ("minutes-inf", ["--minutes", "inf"], "--minutes"),
          ("minutes-neg", ["--minutes", "-1"], "--minutes"),
          ("minutes-1e7", ["--minutes", "1e7"], "--minutes"),
          ("rate-1e9", [*ALIGN, "--imu-rate", "1e9"], "--imu-rate"),
          ("rate-zero", [*ALIGN, "--imu-rate", "0"], "--imu-rate"),
          ("scheme-unknown", ["--scheme", "option9", *ALIGN], "--scheme"),
          ("scheme-bad-move", ["--scheme", "Q+90", *ALIGN], "--scheme"),
          ("imu-nan", [*ALIGN, "--imu", '{"accel_bias_ug": [NaN, 0, 0]}'], "--imu"),
          ("imu-unknown-key", [*ALIGN, "--imu", '{"unknown_key": 1}'], "--imu"),
          ("start-zero", [*ALIGN, "--start", "0"], "--start"),
          ("start-65", [*ALIGN, "--start", "65"], "--start"),
          ("axis-z", [*ALIGN, "--inner-axis", "z"], "--inner-axis"),
          ("gyro-300", [*ALIGN, "--imu", '{"gyro_bias_dph": [300, 300, 300]}'], "small-angle"),
          ("seed-text", [*ALIGN, "--seed", "x"], "--seed"))],
    ("align-tiny-bias", ["align", *ALIGN, "--imu", '{"gyro_bias_dph": [1e-300, 0, 0]}',
                         "--json"], "ok", None),
    ("align-empty-imu", ["align", *ALIGN, "--imu", "{}", "--json"], "ok", None),
    *[(f"des-{name}", [*extra], "refused", needle)
      for name, extra, needle in (
          ("positions-zero", ["design", "--positions", "0"], "--positions"),
          ("positions-neg", ["design", "--positions", "-16"], "--positions"),
          ("moves-unknown", ["design", "--positions", "16", "--moves", "ZZ"], "--moves"),
          ("block-zero", [*DES, "--block", "0"], "--block"),
          ("block-odd", [*DES, "--block", "5"], "--block"),
          ("objective-unknown", [*DES, "--objective", "nope"], "--objective"),
          ("timing-empty", [*NAV, "--timing", ""], "--timing"),
          ("timing-two", [*NAV, "--timing", "10,10"], "--timing"),
          ("timing-nan", [*NAV, "--timing", "nan,10,60"], "--timing"),
          ("timing-inf", [*NAV, "--timing", "10,10,inf"], "--timing"),
          ("sample-zero", [*NAV, "--sample", "0"], "--sample"),
          ("sample-neg", [*NAV, "--sample", "-1"], "--sample"),
          ("rerank-zero", [*NAV, "--rerank", "0"], "--rerank"),
          ("errors-unknown", [*NAV, "--errors", "nope"], "--errors"),
          ("errors-deep", [*NAV, "--errors", G("deepdict.json")], "deepdict.json"),
          ("nav-start-2", [*NAV, "--nav-start", "2"], "--nav-start"),
          ("maxcand-zero", [*DES, "--max-candidates", "0"], "--max-candidates"),
          ("maxcand-neg", [*DES, "--max-candidates", "-1"], "--max-candidates"),
          ("limit-zero", [*DES, "--limit", "0"], "--limit"),
          ("top-neg", [*DES, "--top", "-1"], "--top"),
          ("seed-neg", [*DES, "--seed", "-1"], "--seed"),
          ("positions-4096", ["design", "--positions", "4096", "--moves", "180"], "--positions"),
          ("exclude-dev", [*DES, "--exclude", "/dev/zero"], "/dev/zero"),
          ("exclude-missing", [*DES, "--exclude", G("missing.csv")], "missing.csv"),
          ("exclude-dir", [*DES, "--exclude", G("out")], "out"),
          ("odd-neg", [*DES, "--odd", "-1"], "--odd"),
          ("max-angle-nan", [*DES, "--max-angle", "nan"], "--max-angle"),
          ("max-run-zero", [*DES, "--max-run", "0"], "--max-run"))],
]


def _case_id(case):
    return case.values[0] if hasattr(case, "values") else case[0]


@pytest.mark.parametrize("cid,argv,outcome,needle", representative(
    CLI_CASES_2, every=1, ids=[_case_id(c) for c in CLI_CASES_2],
    slow=set()))
def test_cli_hostile_round2(cid, argv, outcome, needle, files2, capsys):
    rc, out, err = run_cli(_expand2(argv, files2), capsys)
    got = classify(rc, out, err)
    assert got == outcome, (got, rc, err, out[:300])
    if needle is not None:
        assert needle.lower() in err[0].lower(), err
    if outcome == "refused":  # a refusal names only options of the command that runs
        from rinslib.cli import build_parser

        parser, _ = build_parser(argv[0])
        sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
        known = {o for a in sub.choices[argv[0]]._actions for o in a.option_strings}
        named = set(re.findall(r"--[a-z][a-z0-9-]*", err[0]))
        assert named <= known, (named - known, err[0])
        for leak in ("did not converge", "truth value", "Traceback", "object has no attribute",
                     "Recursion", "MemoryError"):
            assert leak not in err[0], err[0]


def test_round2_case_count():
    """At least 120 new hostile inputs of the second round, most in the fast tier."""
    slow_n = sum(1 for c in CLI_CASES_2 if hasattr(c, "marks") and c.marks)
    assert len(CLI_CASES_2) + len(API_CASES_2) >= 120
    assert slow_n < len(CLI_CASES_2) / 10
    ids = [_case_id(c) for c in CLI_CASES_2]
    assert len(set(ids)) == len(ids)


def _nav(**kw):
    from rinslib.design.navsearch import nav_search

    return nav_search(_cons(positions=16, moves="180", block=16), kw.pop("objective", "nav_24h"),
                      **kw)


def _envelope(**kw):
    from rinslib.envelope import evaluate_envelope

    return evaluate_envelope(**{"options": ("option1",), "sample": 1, "hours": 1.0, **kw})


def _timing(mode, value):
    from rinslib.envelope import timing_turntable

    return timing_turntable(_o1(), mode, value)


def _o1():
    from rinslib import get_scheme

    return get_scheme("option1")


def _errors(spec):
    from rinslib.sensors import SensorErrors

    return SensorErrors.coerce(spec)


def _fifo(tmp_path, name):
    p = tmp_path / name
    os.mkfifo(p)
    return p


def _experiment(**kw):
    from rinslib.experiment import run_experiment

    return run_experiment(_o1(), **{"hours": 0.01, "imu_rate": 20.0, **kw})


def _estimate(name, *a, **kw):
    import importlib

    module, func = name.rsplit(".", 1)
    return getattr(importlib.import_module(module), func)(*a, **kw)


def _checked_estimate(name, *a, **kw):
    est = _estimate(name, *a, **kw)
    assert _finite_estimate(est), est
    return est


API_CASES_2 = [
    # unbounded work or input
    ("env-hours-1e5", lambda t: _envelope(hours=1e5), "api-refused", "budget"),
    ("env-sample-all-estimated", lambda t: _estimate("rinslib.envelope.estimate_envelope",
                                                     ("option5",), ("default",), sample=None),
     "api-ok", None),
    ("nav-sample-huge", lambda t: _nav(sample=10**12), "api-refused", "sample"),
    ("nav-sample-bool", lambda t: _nav(sample=True), "api-refused", "sample"),
    ("nav-sample-text", lambda t: _nav(sample="many"), "api-refused", "sample"),
    ("scheme-dev-zero", lambda t: _evaluate_spec("/dev/zero"), "api-refused", "/dev/zero"),
    ("scheme-fifo", lambda t: _evaluate_spec(str(_fifo(t, "s.csv"))), "api-refused", "FIFO"),
    ("scheme-dir", lambda t: _evaluate_spec(str(t) + "/"), "api-refused", "directory"),
    ("errors-fifo", lambda t: _se(str(_fifo(t, "e.json"))), "api-refused", "FIFO"),
    ("errors-dev-zero", lambda t: _se("/dev/zero"), "api-refused", "/dev/zero"),
    ("rankings-huge", lambda t: _estimate("rinslib.experiment.rankings", experiments=10**9),
     "api-refused", "budget"),
    # tracebacks
    ("nav-turntable-text", lambda t: _nav(turntable="fast"), "api-refused", "turntable"),
    ("nav-errors-number", lambda t: _nav(errors=42), "api-refused", "errors"),
    ("nav-cons-dict", lambda t: _estimate("rinslib.design.navsearch.nav_search",
                                          {"positions": 16}), "api-refused", "cons"),
    ("nav-objective", lambda t: _nav(objective="bogus"), "api-refused", "objective"),
    ("exp-align-none", lambda t: _experiment(align_minutes=None), "api-refused", "align_minutes"),
    ("errors-nested", lambda t: _se('{"arw_dpsh": ' + "[" * 50000 + "]" * 50000 + "}"),
     "api-refused", "nested"),
    ("errors-duplicate", lambda t: _se('{"arw_dpsh": 0, "arw_dpsh": 1}'), "api-refused",
     "duplicate"),
    ("errors-nan-constant", lambda t: _se('{"arw_dpsh": NaN}'), "api-refused", "NaN"),
    ("errors-list", lambda t: _se("[1, 2]"), "api-refused", "sensor"),
    # silent wrong output
    ("misalignment-2x3", lambda t: _estimate("rinslib.sensors.SensorErrors",
                                             gyro_misalignment=np.zeros((2, 3))),
     "api-refused", "gyro_misalignment"),
    ("bias-3x1", lambda t: _estimate("rinslib.sensors.SensorErrors", gyro_bias=np.zeros((3, 1))),
     "api-refused", "gyro_bias"),
    ("accel-1x3", lambda t: _estimate("rinslib.sensors.SensorErrors", accel_bias=[[1, 2, 3]]),
     "api-refused", "accel_bias"),
    *[(f"align-estimate-{name}", lambda t, v=v: _checked_estimate(
        "rinslib.alignment.estimate_alignment", v), "api-refused", "alignment time")
      for name, v in (("neg", -5), ("nan", float("nan")), ("inf", float("inf")), ("zero", 0),
                      ("bool", True), ("list", [5]))],
    ("align-estimate-rate", lambda t: _checked_estimate("rinslib.alignment.estimate_alignment",
                                                        5, imu_rate=-100), "api-refused",
     "IMU rate"),
    ("rank-estimate-neg", lambda t: _checked_estimate("rinslib.experiment.estimate_rankings",
                                                      -10), "api-refused", "experiments"),
    ("rank-estimate-nan", lambda t: _checked_estimate("rinslib.experiment.estimate_rankings",
                                                      10, hours=float("nan")), "api-refused",
     "hours"),
    ("env-options-empty", lambda t: _envelope(options=[]), "api-refused", "options"),
    ("env-options-text", lambda t: _envelope(options="option1"), "api-refused", "options"),
    ("env-presets-text", lambda t: _envelope(presets="default"), "api-refused", "presets"),
    ("env-presets-empty", lambda t: _envelope(presets=()), "api-refused", "presets"),
    ("env-timings-empty", lambda t: _envelope(timings=()), "api-refused", "timing"),
    ("env-cases-empty", lambda t: _envelope(cases=()), "api-refused", "cases"),
    ("env-sample-zero", lambda t: _envelope(sample=0), "api-refused", "sample"),
    ("timing-cycle-neg", lambda t: _timing("cycle", -5), "api-refused", "cycle"),
    ("timing-cycle-nan", lambda t: _timing("cycle", float("nan")), "api-refused", "cycle"),
    ("timing-dwell-neg", lambda t: _timing("dwell", -1), "api-refused", "dwell"),
    ("timing-mode", lambda t: _timing("bogus", 10), "api-refused", "mode"),
    ("align-gyro-1000", lambda t: _estimate("rinslib.alignment.align", _o1(),
                                            _errors({"gyro_bias_dph": [1000, 1000, 1000]}),
                                            minutes=2),
     "api-refused", "small-angle"),
    ("output-step-default-adapts", lambda t: _estimate("rinslib.errormodel.output_step", 158.0),
     "api-ok", None),
    # the newer entry points, every argument checked before the work
    ("env-dt-zero", lambda t: _envelope(dt=0), "api-refused", "dt"),
    ("env-dt-nan", lambda t: _envelope(dt=float("nan")), "api-refused", "dt"),
    ("env-timings-text", lambda t: _envelope(timings="dwell"), "api-refused", "timings"),
    ("env-timing-not-pair", lambda t: _envelope(timings=("dwell",)), "api-refused", "timing"),
    ("env-timing-value-text", lambda t: _envelope(timings=(("dwell", "60"),)), "api-refused",
     "timing"),
    ("env-timing-value-nan", lambda t: _envelope(timings=(("dwell", float("nan")),)),
     "api-refused", "timing"),
    ("env-estimate-dt-zero", lambda t: _estimate("rinslib.envelope.estimate_envelope",
                                                 ("option5",), dt=0), "api-refused", "dt"),
    ("env-estimate-option", lambda t: _estimate("rinslib.envelope.estimate_envelope",
                                                ("option9",)), "api-refused", "options"),
    ("env-estimate-huge-fast", lambda t: _estimate("rinslib.envelope.estimate_envelope",
                                                   sample=None), "api-ok", None),
    ("nav-seed-neg", lambda t: _nav(seed=-1), "api-refused", "seed"),
    ("nav-seed-float", lambda t: _nav(seed=1.5), "api-refused", "seed"),
    ("nav-rerank-zero-24h", lambda t: _nav(rerank=0), "api-refused", "rerank"),
    ("nav-rerank-neg", lambda t: _nav(rerank=-1), "api-refused", "rerank"),
    ("nav-hours-nan", lambda t: _nav(hours=float("nan")), "api-refused", "hours"),
    ("nav-dt-zero", lambda t: _nav(dt=0), "api-refused", "dt"),
    ("nav-max-candidates-zero", lambda t: _nav(max_candidates=0), "api-refused",
     "max_candidates"),
    ("nav-source", lambda t: _nav(source="bogus"), "api-refused", "source"),
    ("nav-objective-list", lambda t: _nav(objective=["nav_24h"]), "api-refused", "objective"),
    ("align-estimate-coarse-2", lambda t: _checked_estimate(
        "rinslib.alignment.estimate_alignment", 5, coarse_fraction=2), "api-refused", "coarse"),
    ("align-estimate-step-zero", lambda t: _checked_estimate(
        "rinslib.alignment.estimate_alignment", 5, step=0), "api-refused", "step"),
    ("align-disturbance-neg", lambda t: _estimate("rinslib.alignment.align", _o1(),
                                                  _errors("default"), minutes=1,
                                                  disturbance=-1), "api-refused", "disturbance"),
    ("align-errors-text", lambda t: _estimate("rinslib.alignment.align", _o1(), "default",
                                              minutes=1), "api-refused", "SensorErrors"),
    ("exp-runs-frac", lambda t: _experiment(runs=2.5, align_minutes=0.1), "api-refused", "runs"),
    ("exp-scheme-text", lambda t: _estimate("rinslib.experiment.run_experiment", "option1",
                                            hours=0.01, imu_rate=20.0), "api-refused", "Scheme"),
    ("rank-variants-empty", lambda t: _estimate("rinslib.experiment.rankings", experiments=3,
                                                hours=1, variants=()), "api-refused", "variants"),
    ("rank-schemes-one", lambda t: _estimate("rinslib.experiment.rankings", experiments=3,
                                             hours=1, schemes=["option1"]), "api-refused",
     "five"),
    ("rank-estimate-dt-zero", lambda t: _checked_estimate(
        "rinslib.experiment.estimate_rankings", 10, dt=0), "api-refused", "dt"),
    ("study-scorecard-sample", lambda t: _estimate("rinslib.studies.scorecard.scorecard",
                                                   sample=0), "api-refused", "sample"),
    ("study-scorecard-seed", lambda t: _estimate("rinslib.studies.scorecard.scorecard",
                                                 seed=-1), "api-refused", "seed"),
    ("study-envelope-option", lambda t: _estimate("rinslib.studies.envelopes.option_envelope",
                                                  "option9"), "api-refused", "option"),
    ("study-envelope-sample", lambda t: _estimate("rinslib.studies.envelopes.option_envelope",
                                                  "option5", sample=0), "api-refused",
     "sample"),
    ("study-claim7-experiments", lambda t: _estimate(
        "rinslib.studies.experiment.claim7_rankings", 0), "api-refused", "experiments"),
    ("study-claim7-dwell", lambda t: _estimate("rinslib.studies.experiment.claim7_rankings", 3,
                                               dwells=(-60.0,)), "api-refused", "dwell"),
    ("study-paper-setting-presets", lambda t: _estimate(
        "rinslib.studies.envelope.paper_setting", presets=()), "api-refused", "presets"),
]


def _evaluate_spec(spec):
    from rinslib.catalogue import resolve_scheme

    return resolve_scheme(spec)


@pytest.mark.parametrize("thunk,outcome,needle", representative(
    [c[1:] for c in API_CASES_2], every=1, ids=[c[0] for c in API_CASES_2],
    slow={"env-sample-all-estimated"}))
def test_api_hostile_round2(thunk, outcome, needle, tmp_path):
    test_api_hostile(thunk, outcome, needle, tmp_path)


def test_the_envelope_is_refused_before_its_members_are_built(monkeypatch, capsys):
    """A huge --sample is refused from the families' sizes: no member is built first."""
    import rinslib.envelope.evaluate as ev

    def built(*a, **kw):
        raise AssertionError("the members were built before the refusal")

    monkeypatch.setattr(ev, "configurations", built)
    rc, out, err = run_cli(["envelope", "--option", "all", "--sample", "100000"], capsys)
    assert classify(rc, out, err) == "refused" and "--sample" in err[0] and "--force" in err[0]
    est = ev.estimate_envelope(sample=None)
    assert est["complete"] is False and est["seconds"] > 3600


def test_a_suggestion_the_command_lacks_is_dropped_with_its_verb():
    """The envelope has --hours but no --dt: 'or shorten dt' is not suggested."""
    from rinslib.cli.output import cli_message

    lib = "the run is shorter than one output step (10 s): lengthen hours or shorten dt"
    assert cli_message(lib, {"--hours", "--option"}).endswith("lengthen --hours")
    assert cli_message(lib, {"--hours", "--dt"}).endswith("lengthen --hours or shorten --dt")


def test_default_step_adapts_in_the_reports_and_rankings_models():
    from rinslib import Scheme
    from rinslib.errormodel import output_step

    assert output_step(158.0) == 158.0 / 16 and output_step(1264.0) == 1264.0 / 126
    ev = _evaluate(Scheme.from_sequence(SHORT, name="short"), hours=0.5)
    assert ev.dt is None and ev.settings["dt_s"] == 10.0  # recorded as requested


def test_one_dwell_rule_for_every_command(files2, capsys):
    """A scheme file's dwell_s column is the dwell at its positions in every command: the
    residuals of the file equal those of the same moves with that dwell given as --dwell-s."""
    base = ["--error", "drift", "--json"]
    rc, out, _ = run_cli(["residuals", "--scheme", str(files2 / "dwell.csv"), *base], capsys)
    rc2, out2, _ = run_cli(["residuals", "--scheme", "Z+180 Z-180", "--dwell-s", "30", *base],
                           capsys)
    rc3, out3, _ = run_cli(["residuals", "--scheme", "Z+180 Z-180", *base], capsys)
    a, b, c = (_strict(o) for o in (out, out2, out3))
    assert rc == rc2 == rc3 == 0
    assert a["max"] == b["max"] and a["mean"] == b["mean"] and a["max"] != c["max"]


def test_out_files_are_readable_by_all_and_reserved_at_once(tmp_path, capsys):
    target = tmp_path / "r.json"
    rc, out, err = run_cli(["simulate", *S5, *TINY, "--out", str(target), "--json"], capsys)
    assert rc == 0 and (target.stat().st_mode & 0o777) == 0o644
    from rinslib.cli.output import check_out, release

    new = tmp_path / "new.json"
    assert check_out(str(new)) == str(new) and new.exists()  # reserved before the work
    release()
    assert not new.exists()  # a run that failed leaves no empty file


def test_refused_run_leaves_no_reserved_file(tmp_path, capsys):
    target = tmp_path / "r.json"
    rc, out, err = run_cli(["simulate", *S5, "--runs", str(10**9), "--out", str(target)], capsys)
    assert rc == 2 and "--force" in err[0] and not target.exists()


def test_two_writers_of_one_out_the_second_refused_before_its_work(tmp_path):
    target = tmp_path / "r.json"
    code = ("import sys, time; from rinslib.cli import output; output.check_out(sys.argv[1]); "
            "print('reserved', flush=True); time.sleep(30)")
    first = subprocess.Popen([sys.executable, "-c", code, str(target)], stdout=subprocess.PIPE,
                             text=True, cwd=ROOT)
    try:
        assert first.stdout.readline().strip() == "reserved"
        t0 = time.monotonic()
        p = subprocess.run([sys.executable, "-m", "rinslib", "simulate", *S5, *TINY, "--out",
                            str(target)], capture_output=True, text=True, cwd=ROOT, timeout=120)
        assert p.returncode == 2 and "--out" in p.stderr and p.stderr.count("\n") == 1
        assert time.monotonic() - t0 < 30
    finally:
        first.kill()
        first.communicate()


def test_scorecard_findings_needs_force_and_is_replaced_atomically(files2, capsys):
    path = files2 / "findings.md"
    rc, out, err = run_cli(["scorecard", "--findings", str(path), "--sample", "1"], capsys)
    assert rc == 2 and "--force" in err[0] and path.read_text() == "keep\n"


@pytest.mark.slow
def test_report_of_a_cjk_named_scheme_draws_no_missing_glyphs(files2, tmp_path, capsys):
    import warnings

    out = tmp_path / "cjk.html"
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a missing glyph is a matplotlib UserWarning
        rc, _, err = run_cli(["report", "--scheme", str(files2 / "cjk.csv"), "--hours", "1",
                              "--out", str(out), "--quiet"], capsys)
    assert rc == 0 and not [e for e in err if "glyph" in e.lower()], err
    assert "\u65cb\u8f6c\u65b9\u6848" in out.read_text(encoding="utf-8")  # the page keeps it


# -- round 2 properties: the API's numeric arguments (finite, sign, shape) -------------------
NUMBERS = st.one_of(st.floats(allow_nan=True, allow_infinity=True),
                    st.integers(-10**12, 10**12), st.booleans(),
                    st.sampled_from([0, -0.0, 1e-320, 1e300, "1", None]))


def _answer_or_refusal(call):
    """The call's answer, or None when it refuses with a ValueError or TypeError."""
    try:
        return call()
    except (ValueError, TypeError):
        return None


def _finite_estimate(est):
    """No NaN and no negative figure (an overflow to infinity is an honest 'too large')."""
    return est is None or all(not math.isnan(v) and v >= 0 for v in est.values()
                              if isinstance(v, float))


@PROPS
@given(NUMBERS, NUMBERS)
def test_alignment_estimate_finite_and_signed(minutes, rate):
    from rinslib.alignment import estimate_alignment

    assert _finite_estimate(_answer_or_refusal(lambda: estimate_alignment(minutes, rate)))


@PROPS
@given(NUMBERS, NUMBERS)
def test_rankings_estimate_finite_and_signed(experiments, hours):
    from rinslib.experiment import estimate_rankings

    assert _finite_estimate(_answer_or_refusal(lambda: estimate_rankings(experiments, hours)))


@PROPS
@given(NUMBERS, NUMBERS)
def test_output_step_divides_or_refuses(period, dt):
    from rinslib.errormodel import output_step

    step = _answer_or_refusal(lambda: output_step(float(period), dt)) \
        if isinstance(period, (int, float)) and not isinstance(period, bool) \
        and math.isfinite(float(period)) and float(period) > 0 else None
    if step is not None:
        n = float(period) / step
        assert math.isfinite(step) and step > 0 and abs(n - round(n)) < 1e-6 * max(1.0, n)


@PROPS
@given(NUMBERS, NUMBERS, NUMBERS)
def test_turntable_finite_and_signed(rate, accel, dwell):
    from rinslib.turntable import Turntable

    tt = _answer_or_refusal(lambda: Turntable.from_degrees(rate, accel, dwell))
    if tt is not None:
        assert tt.rate > 0 and tt.accel > 0 and tt.dwell >= 0
        assert all(math.isfinite(x) for x in (tt.rate, tt.accel, tt.dwell))


@PROPS
@given(st.sampled_from(["gyro_bias", "gyro_misalignment", "accel_sf"]),
       st.lists(st.integers(0, 7), min_size=0, max_size=3), NUMBERS)
def test_sensor_error_shapes(attr, shape, fill):
    from rinslib.sensors import SensorErrors

    n = 6 if attr.endswith("misalignment") else 3
    value = np.full(tuple(shape), fill if isinstance(fill, (int, float)) else np.nan, dtype=float) \
        if not isinstance(fill, (str, type(None))) else fill
    e = _answer_or_refusal(lambda: SensorErrors(**{attr: value}))
    if e is not None:  # only a flat vector of n finite numbers (or None/zeros) is accepted
        v = getattr(e, attr)
        assert v.shape == (n,) and np.all(np.isfinite(v))
        assert value is None or np.shape(value) == (n,)


@PROPS
@given(NUMBERS)
def test_envelope_hours_refused_or_bounded(hours):
    from rinslib.envelope import estimate_envelope

    est = _answer_or_refusal(lambda: estimate_envelope(("option1",), ("default",),
                                                       (("dwell", 60.0),), hours, sample=1))
    assert _finite_estimate(est)


def test_a_long_file_name_in_a_message_keeps_its_end():
    """A path longer than a message's limit is cut in the middle, so the user still reads the
    file name they gave."""
    from rinslib.cli.output import short

    path = "/a/very/long/temporary/directory/of/some/machine/and/user/imu_errors.json"
    cut = short(path)
    assert len(cut) == 60 and "..." in cut
    assert cut.endswith("imu_errors.json") and cut.startswith("/a/very")
    assert short("imu.json") == "imu.json"


# -- round 3: a number written as text, an empty selection -----------------------------------
# The library's arguments take numbers: "15" given for one is refused (it is not converted);
# only the fields of a file (a scheme table) are read from text.
def _align_estimate(**kw):
    from rinslib.alignment import estimate_alignment

    return estimate_alignment(**{"minutes": 5, **kw})


def _claim7(**kw):
    from rinslib.studies.experiment import claim7_rankings

    return claim7_rankings(**{"experiments": 3, **kw})


API_CASES_3 = [
    ("exp-align-text", lambda t: _experiment(align_minutes="15"), "api-refused",
     "alignment time"),
    ("exp-imu-rate-text", lambda t: _experiment(imu_rate="20", align_minutes=0.1),
     "api-refused", "IMU rate"),
    ("exp-hours-text", lambda t: _experiment(hours="0.01"), "api-refused", "hours"),
    ("timing-dwell-text", lambda t: _timing("dwell", "60"), "api-refused", "dwell"),
    ("timing-cycle-text", lambda t: _timing("cycle", "600"), "api-refused", "cycle"),
    ("timing-dwell-bytes", lambda t: _timing("dwell", b"60"), "api-refused", "dwell"),
    ("timing-dwell-np-str", lambda t: _timing("dwell", np.str_("60")), "api-refused", "dwell"),
    ("timing-dwell-np-bool", lambda t: _timing("dwell", np.True_), "api-refused", "dwell"),
    ("align-estimate-text", lambda t: _align_estimate(minutes="5"), "api-refused",
     "alignment time"),
    ("align-estimate-rate-text", lambda t: _align_estimate(imu_rate="100"), "api-refused",
     "IMU rate"),
    ("align-estimate-text-array", lambda t: _align_estimate(minutes=np.array("5")),
     "api-refused", "alignment time"),
    ("align-minutes-text", lambda t: _estimate("rinslib.alignment.align", _o1(),
                                               _errors("default"), minutes="1"), "api-refused",
     "alignment time"),
    ("env-hours-text", lambda t: _envelope(hours="1"), "api-refused", "hours"),
    ("env-dt-text", lambda t: _envelope(dt="10"), "api-refused", "dt"),
    ("nav-hours-text", lambda t: _nav(hours="24"), "api-refused", "hours"),
    ("nav-hours-huge", lambda t: _nav(hours=1e6), "api-refused", "hours"),  # by its estimate
    ("rank-estimate-hours-text", lambda t: _checked_estimate(
        "rinslib.experiment.estimate_rankings", 10, hours="24"), "api-refused", "hours"),
    ("rank-align-text", lambda t: _estimate("rinslib.experiment.rankings", experiments=3,
                                            hours=1, align_minutes="15"), "api-refused",
     "alignment time"),
    ("tt-rate-text", lambda t: _tt("10", 10, 60), "api-refused", "rate"),
    ("tt-dwell-text", lambda t: _tt(10, 10, "60"), "api-refused", "dwell"),
    ("cfg-hours-text", lambda t: _cfg(hours="0.02"), "api-refused", "hours"),
    ("evaluate-hours-text", lambda t: _evaluate(_scheme_cat("option5"), hours="24"),
     "api-refused", "hours"),
    ("output-step-text", lambda t: _estimate("rinslib.errormodel.output_step", 160.0, "10"),
     "api-refused", "dt"),
    ("truth-dt-text", lambda t: _estimate("rinslib.imu_truth.truth_table", None, "0.01"),
     "api-refused", "sample interval"),
    ("move-rate-text", lambda t: _estimate("rinslib.closed_forms.move_contributions", 0.0, 0.0,
                                           0, 1.0, rate="1"), "api-refused", "rate"),
    ("lin-dt-text", lambda t: _resp(hours=0.5, dt="10"), "api-refused", "dt"),
    ("claim7-dwells-empty", lambda t: _claim7(dwells=()), "api-refused", "dwells"),
    ("claim7-dwells-empty-list", lambda t: _claim7(dwells=[]), "api-refused", "dwells"),
    ("claim7-dwells-scalar", lambda t: _claim7(dwells=60.0), "api-refused", "dwells"),
    ("claim7-dwells-text", lambda t: _claim7(dwells="60"), "api-refused", "dwells"),
    ("claim7-dwell-text", lambda t: _claim7(dwells=("60",)), "api-refused", "dwells"),
    ("claim7-dwell-nan", lambda t: _claim7(dwells=(float("nan"),)), "api-refused", "dwells"),
    ("claim7-dwells-repeated", lambda t: _claim7(dwells=(60.0, 60)), "api-refused", "dwells"),
    ("claim7-empty-before-experiments", lambda t: _claim7(experiments=0, dwells=()),
     "api-refused", "experiments"),
    # the other public entry points with a number argument (every default given as text)
    ("earth-a-text", lambda t: _estimate("rinslib.earth.Earth", a="6378137"), "api-refused",
     "Earth parameter a"),
    ("earth-f-text", lambda t: _estimate("rinslib.earth.Earth", f="0.003"), "api-refused",
     "flattening"),
    ("site-lat-text", lambda t: _estimate("rinslib.earth.Site", lat="0.6"), "api-refused",
     "site lat"),
    ("site-degrees-text", lambda t: __import__("rinslib.earth", fromlist=["x"])
     .Site.from_degrees("34.8"), "api-refused", "latitude"),
    ("residuals-dwell-text", lambda t: _estimate("rinslib.modulation.residual_curves", _o1(),
                                                 dwell="0.0"), "api-refused", "dwell"),
    ("residuals-dwell-bool", lambda t: _estimate("rinslib.modulation.residual_curves", _o1(),
                                                 dwell=True), "api-refused", "dwell"),
    ("residuals-dwell-length", lambda t: _estimate("rinslib.modulation.residual_curves", _o1(),
                                                   dwell=[1.0, 2.0]), "api-refused", "dwell"),
    ("residuals-samples-text", lambda t: _estimate("rinslib.modulation.residual_dense", _o1(),
                                                   samples="16"), "api-refused", "samples"),
    ("residuals-samples-float", lambda t: _estimate("rinslib.modulation.residual_dense", _o1(),
                                                    samples=16.7), "api-refused", "samples"),
    ("time-area-samples-text", lambda t: _estimate("rinslib.modulation.time_area", _o1(),
                                                   samples="64"), "api-refused", "samples"),
    ("velocity-dwell-text", lambda t: _estimate("rinslib.velocity.velocity_metrics", _o1(),
                                                dwell="0.0"), "api-refused", "dwell"),
    ("velocity-g-text", lambda t: _estimate("rinslib.velocity.velocity_components", _o1(),
                                            g="1.0"), "api-refused", "gravity"),
    ("evaluate-runs-text", lambda t: _evaluate(_scheme_cat("option5"), runs="50"),
     "api-refused", "runs"),
    ("evaluate-imu-rate-text", lambda t: _evaluate(_scheme_cat("option5"), imu_rate="100"),
     "api-refused", "IMU rate"),
    ("lin-estimate-columns-text", lambda t: _estimate(
        "rinslib.errormodel.estimate_linear_model", _o1(), pvec_columns="33"), "api-refused",
     "pvec_columns"),
    ("nodes-text", lambda t: _resp(hours=0.5, nodes="8"), "api-refused", "nodes"),
    ("reference-hours-text", lambda t: _estimate("rinslib.errormodel.propagate_reference",
                                                 _o1(), hours="1.0"), "api-refused", "hours"),
    ("reference-step-text", lambda t: _estimate("rinslib.errormodel.propagate_reference",
                                                _o1(), step="1.0"), "api-refused", "step"),
    ("evidence-experiments-text", lambda t: _estimate("rinslib.studies.scorecard.Evidence",
                                                      experiments="2000"), "api-refused",
     "experiments"),
    ("env-seed-text", lambda t: _envelope(seed="0"), "api-refused", "seed"),
    ("env-best-terms-text", lambda t: _envelope(best_terms="6"), "api-refused", "best_terms"),
    ("env-coarse-text", lambda t: _envelope(coarse="8"), "api-refused", "coarse"),
    ("env-estimate-sample-text", lambda t: _estimate("rinslib.envelope.estimate_envelope",
                                                     ("option5",), sample="2"), "api-refused",
     "sample"),
    ("env-members-seed-text", lambda t: _estimate("rinslib.envelope.option_members",
                                                  "option5", sample=2, seed="0"),
     "api-refused", "seed"),
    ("study-envelope-seed-text", lambda t: _estimate(
        "rinslib.studies.envelopes.option_envelope", "option5", seed="0"), "api-refused",
     "seed"),
    ("estimates-mc-runs-text", lambda t: _estimate(
        "rinslib.studies.crosscheck.indicator_estimates_study", mc_runs="50"), "api-refused",
     "mc_runs"),
    ("estimates-mc-runs-one", lambda t: _estimate(
        "rinslib.studies.crosscheck.indicator_estimates_study", mc_runs=1), "api-refused",
     "mc_runs"),
    ("estimates-linear-seed-text", lambda t: _estimate(
        "rinslib.studies.crosscheck.indicator_estimates_study", linear_seed="1"),
     "api-refused", "linear_seed"),
    ("interpretations-seed-text", lambda t: _estimate(
        "rinslib.studies.design.interpretation_record", seed="0"), "api-refused", "seed"),
    ("readings-experiments-text", lambda t: _estimate(
        "rinslib.studies.experiment.reading_rankings", experiments="500"), "api-refused",
     "experiments"),
    ("beyond-top-text", lambda t: _estimate("rinslib.studies.design.beyond_paper", top="3"),
     "api-refused", "top"),
    ("offset-blocks-positions-text", lambda t: _estimate(
        "rinslib.design.offset_block_sequences", positions="64"), "api-refused", "positions"),
    ("offset-blocks-angle-text", lambda t: _estimate(
        "rinslib.design.offset_block_sequences", max_angle_deg="180"), "api-refused",
     "max_angle_deg"),
    ("cons-angle-text", lambda t: _cons(positions=16, max_angle_deg="180"), "api-refused",
     "max_angle_deg"),
    ("nav-indicators-dt-text", lambda t: _estimate("rinslib.design.navsearch.indicators_24h",
                                                   _o1(), dt="10"), "api-refused", "dt"),
    ("starts-hours-text", lambda t: _estimate("rinslib.studies.starts.linear_statistics",
                                              _o1(), None, _errors("default"), hours="24"),
     "api-refused", "hours"),
]


@pytest.mark.parametrize("thunk,outcome,needle", representative(
    [c[1:] for c in API_CASES_3], every=3, key=lambda c: c[2], ids=[c[0] for c in API_CASES_3],
    slow={"nav-hours-huge"}))
def test_api_hostile_round3(thunk, outcome, needle, tmp_path):
    test_api_hostile(thunk, outcome, needle, tmp_path)


def test_round3_case_count():
    assert len(API_CASES_3) >= 60
    assert len({c[0] for c in API_CASES_3}) == len(API_CASES_3)


def test_a_number_as_text_is_refused_in_one_line_that_names_it_and_the_text():
    from rinslib.experiment import run_experiment
    from rinslib.validation import InputError

    for call, what in ((lambda: run_experiment(_o1(), hours=1, imu_rate=20.0,
                                               align_minutes="15"), "alignment time (min)"),
                       (lambda: _timing("dwell", "60"), "the dwell of a timing (s)"),
                       (lambda: _align_estimate(minutes="5"), "alignment time (minutes)")):
        with pytest.raises(InputError) as info:
            call()
        message = str(info.value)
        assert "\n" not in message and message.startswith(what), message
        assert info.value.what == what and "text" in info.value.problem, message


def test_the_same_numbers_of_any_numeric_type_give_the_same_answer():
    """Refusing text does not refuse numbers: Python and numpy ints and floats of one value
    give the same turntable and the same alignment estimate."""
    tt = [_timing("dwell", v) for v in (60, 60.0, np.int64(60), np.float32(60.0))]
    assert all(t.dwell == 60.0 and t == tt[0] for t in tt)
    cyc = [_timing("cycle", v) for v in (1200, np.float64(1200.0))]
    assert cyc[0] == cyc[1] and cyc[0].dwell > 0
    est = [_align_estimate(minutes=v) for v in (5, 5.0, np.int32(5), np.float64(5.0))]
    assert all(e == est[0] for e in est) and _finite_estimate(est[0])


def test_a_dwell_of_any_numeric_form_gives_the_same_residuals():
    """One dwell per scheme as an int, a float, a numpy scalar or one per position: the same
    residual curves; the same numbers as text are refused."""
    from rinslib.modulation import residual_curves

    o1 = _o1()
    n = o1.positions
    ref = residual_curves(o1, dwell=30.0)
    for d in (30, np.int64(30), np.float32(30.0), [30.0], [30] * n, np.full(n, 30.0)):
        assert np.array_equal(residual_curves(o1, dwell=d), ref), d
    assert not np.array_equal(residual_curves(o1, dwell=0.0), ref)
    for d in ("30", ["30"] * n, np.array(["30"] * n)):
        with pytest.raises(ValueError, match="dwell"):
            residual_curves(o1, dwell=d)


def test_the_scheme_table_still_reads_its_numbers_from_text(tmp_path):
    """A scheme file's fields are text: their numbers are read (and checked) as before."""
    import math

    s = _csv("position,axis,angle_deg,dwell_s\n1,z,90,30\n2,z,-90,\n", tmp_path)
    assert [m.angle for m in s.moves] == [math.pi / 2, -math.pi / 2]
    assert s.moves[0].dwell == 30.0 and s.moves[1].dwell is None
    with pytest.raises(ValueError, match="angle_deg"):
        _csv("position,axis,angle_deg\n1,z,ninety\n", tmp_path)


def test_claim7_rankings_refuses_before_any_run(monkeypatch):
    """An empty, scalar or repeated ``dwells`` is refused before a single ranking is run; a
    valid sequence of numbers of any numeric type reaches the rankings once per dwell."""
    import rinslib.studies.experiment as ex

    calls = []
    monkeypatch.setattr(ex, "rankings", lambda *a, **kw: calls.append(kw["turntable"].dwell)
                        or "ranked")
    for bad in ((), [], 60.0, "60", ("60",), (60.0, 60)):
        with pytest.raises(ValueError, match="dwells"):
            ex.claim7_rankings(3, dwells=bad)
    assert calls == []
    assert ex.claim7_rankings(3, dwells=(10, np.float64(30.0))) == {10.0: "ranked",
                                                                     30.0: "ranked"}
    assert calls == [10.0, 30.0]


@pytest.mark.parametrize("argv,needle", [
    (["experiment", *S5, "--align-min", "15min"], "--align-min"),
    (["rankings", "--align-min", "fifteen"], "--align-min"),
    (["align", "--minutes", "five"], "--minutes"),
    (["envelope", "--option", "option5", "--hours", "1h"], "--hours"),
    (["rankings", "--dwell-s", "60s"], "--dwell-s"),
    ([*NAV, "--timing", "10,10,sixty"], "--timing"),
])
def test_cli_text_that_is_not_a_number_is_one_line(argv, needle, capsys):
    """On the command line every value is text: a number is read, anything else refused in
    one line naming the option, exit 2."""
    rc, out, err = run_cli(argv, capsys)
    assert classify(rc, out, err) == "refused", (rc, err)
    assert needle in err[0], err
