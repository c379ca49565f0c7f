"""The schemes command, as a user runs it."""
import json
import subprocess
import sys

import pytest

from rinslib.cli import main


def run(*args):
    p = subprocess.run([sys.executable, "-m", "rinslib", *args], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def test_schemes_json_lists_the_five_options_with_properties():
    rc, out, _ = run("schemes", "--json")
    assert rc == 0
    rows = json.loads(out)
    assert [r["name"] for r in rows] == [f"option{i}" for i in range(1, 6)]
    for r in rows:
        for key in ("name", "aliases", "positions", "max_cumulative_deg", "closed",
                    "compensation_period", "odd_symmetry", "status", "source"):
            assert key in r
    assert rows[0]["max_cumulative_deg"] == {"z": 720.0, "y": 720.0}
    assert rows[0]["status"] == "recovered"


def test_schemes_table_and_inline_scheme(capsys):
    assert main(["schemes"]) == 0
    assert "option5" in capsys.readouterr().out
    assert main(["schemes", "--scheme", "E E G G F F H H H H F F G G E E", "--json"]) == 0
    rec = json.loads(capsys.readouterr().out)[0]
    assert rec["positions"] == 16 and rec["status"] == "user" and rec["closed"]


@pytest.mark.parametrize("spec, words", [("option9", "not a known scheme"), ("E G", "alpha = 0 or 180")])
def test_bad_scheme_is_a_clear_error(spec, words):
    rc, out, err = run("schemes", "--scheme", spec)
    assert rc == 2 and words in err and "Traceback" not in err


def test_unknown_command_or_option():
    rc, _, err = run("schemes", "--colour")
    assert rc == 2 and "unrecognized arguments" in err
