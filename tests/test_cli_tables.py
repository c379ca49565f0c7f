"""The human-readable tables of every command: separated columns, one format per unit."""
from __future__ import annotations

import re
import sys

import pytest

from rinslib.cli import main
from rinslib.cli.tables import FORMATS, INDICATOR_UNITS, cell, format_number, format_table

NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:e[-+]\d+)?"
TOUCHING = re.compile(r"e[-+]\d+[.\-+e]|(?<=[\d.])[-+]\d|\.\d*\.")
"""Two numbers run together: an exponent followed by the next mantissa or sign
(``1.21e+031.03e+03``), a digit followed by a sign and a digit (``1.5-2.5``), two decimal
points in one token (``0.1.2``)."""


# (argv, number of title lines before the table's header)
COMMANDS = {
    "schemes": (["schemes"], 0),
    "schemes-inline": (["schemes", "--scheme", "option1", "--scheme", "E"], 0),
    "residuals": (["residuals", "--scheme", "option5", "--error", "drift"], 1),
    "velocity": (["velocity", "--scheme", "option5"], 1),
    "simulate": (["simulate", "--scheme", "option2", "--hours", "0.05", "--runs", "2"], 1),
    "covariance": (["covariance", "--scheme", "option5", "--hours", "0.5"], 1),
    "budget": (["budget", "--scheme", "option5", "--hours", "0.5"], 1),
    "design": (["design", "--positions", "16", "--moves", "180", "--max-angle", "180",
                "--block", "16", "--limit", "3"], 3),
}


def _fields(line: str) -> list[str]:
    return re.split(r"\s{2,}", line.strip())


def _check_table(lines: list[str]) -> None:
    """Every row: as many fields as the header, split on two spaces; no numbers touching;
    the columns start at the same place in every line."""
    assert len(lines) >= 2, lines
    head = _fields(lines[0])
    for line in lines:
        fields = _fields(line)
        assert len(fields) == len(head), (line, head)
        assert not TOUCHING.search(line), line
        for f in fields:  # a field is one number or text, never numbers only
            words = f.split(" ")
            assert len(words) == 1 or not all(re.fullmatch(NUMBER, w) for w in words), line
    # the column boundaries (two spaces) are at the same places in every line
    width = max(len(line) for line in lines)
    padded = [line.ljust(width) for line in lines]
    gaps = [all(p[i:i + 2] == "  " for p in padded) for i in range(width - 1)]
    assert sum(1 for i, g in enumerate(gaps) if g and (i == 0 or not gaps[i - 1])) >= len(head) - 1


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_every_command_table_has_separated_columns(name, capsys):
    argv, title = COMMANDS[name]
    capsys.readouterr()
    assert main(argv) == 0
    out, err = capsys.readouterr()
    lines = out.rstrip("\n").split("\n")
    _check_table(lines[title:])
    assert "\x1b" not in out and "\r" not in out  # no progress bar on stdout


def test_budget_rms_total_row_in_the_units_of_its_columns(capsys):
    assert main(COMMANDS["budget"][0]) == 0
    lines = capsys.readouterr().out.rstrip("\n").split("\n")
    head, last = _fields(lines[1]), _fields(lines[-1])
    assert last[0] == "rms total" and head[1:] == list(INDICATOR_UNITS)
    for name, text in zip(head[1:], last[1:]):
        assert text == format_number(float(text), INDICATOR_UNITS[name])


def test_indicator_units_follow_the_model():
    from rinslib.units import INDICATOR_NAMES

    assert tuple(INDICATOR_UNITS) == INDICATOR_NAMES


@pytest.mark.parametrize("unit", sorted(FORMATS))
def test_format_table_separates_huge_tiny_and_negative_values(unit):
    values = [1.2e30, -3.4e-30, 1.21e3, -1.03e3, 0.0, -0.0, 1e7, -9.99e6, 7e-9, 123456.789,
              -1e-3, 42]
    if unit == "count":
        values = [1, -2, 10**12, 0, 987654321, -5]
    rows = [[f"row {k}", v, -v, cell(v, "m/s"), "x" * k] for k, v in enumerate(values)]
    text = format_table(rows, ["name", "value", "negated", "in m/s", "note"],
                        [None, unit, unit, "m", None])
    lines = text.split("\n")
    assert len(lines) == len(values) + 1
    _check_table(lines)
    for line, v in zip(lines[1:], values):
        f = _fields(line)
        assert f[1] == format_number(v, unit) and f[2] == format_number(-v, unit)
        assert f[3] == format_number(v, "m/s")
        assert abs(float(f[1]) - v) <= max(abs(v) * 1e-3, 0.5 * 10.0 ** -FORMATS[unit][0])
        assert not f[1].startswith("-0") or float(f[1]) != 0  # no negative zero
    # numbers right-aligned (every line ends the column where its header ends), text
    # left-aligned (every line starts the column where its header starts)
    for header in ("value", "negated", "in m/s"):
        end = lines[0].index(header) + len(header)
        assert all(line[end - 1] != " " and line[end:end + 2] == "  " for line in lines)
    start = lines[0].index("note")
    assert all(line[start - 2:start] == "  " and line[start] == "x" for line in lines[2:])
    assert all(line.startswith(("name", "row ")) for line in lines)


def test_format_number_one_format_per_unit():
    assert format_number(1.21e3, "m") == "1210.00"
    assert format_number(1.03e3, "m") == "1030.00"
    assert format_number(1.2e30, "m") == "1.200e+30"
    assert format_number(3e-9, "arcsec") == "3.000e-09"
    assert format_number(3e-9, "%") == "0.0"  # shares stay fixed
    assert format_number(-1e-9, "%") == "0.0"  # no "-0.0"
    assert format_number(0.63346, "m/s") == "0.63346"
    assert format_number(16, "count") == "16"
    with pytest.raises(KeyError):
        format_number(1.0, "furlong")


def test_format_table_refuses_ragged_rows():
    with pytest.raises(ValueError):
        format_table([[1.0]], ["a", "b"], ["m", "m"])
    with pytest.raises(ValueError):
        format_table([[1.0, 2.0]], ["a", "b"], ["m"])


@pytest.mark.parametrize("argv", [COMMANDS["covariance"][0], COMMANDS["budget"][0]])
@pytest.mark.parametrize("quiet", [False, True])
def test_linear_model_progress_on_a_terminal_only(argv, quiet, capsys, monkeypatch):
    import json

    monkeypatch.setattr(sys.stderr, "isatty", lambda: True, raising=False)
    capsys.readouterr()
    assert main(argv + ["--json"] + (["--quiet"] if quiet else [])) == 0
    out, err = capsys.readouterr()
    json.loads(out)  # stdout stays clean JSON
    assert ("stage" in err) is not quiet  # tqdm's unit
    monkeypatch.setattr(sys.stderr, "isatty", lambda: False, raising=False)
    assert main(argv + ["--json"]) == 0
    assert capsys.readouterr().err == ""
