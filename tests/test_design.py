"""The ``design`` command of the CLI (the library tests are tests/test_design_*.py)."""


def test_cli_json_and_infeasible(capsys):
    import json

    from rinslib.cli import main

    assert main(["design", "--positions", "32", "--moves", "90", "--block", "16", "--json",
                 "--top", "2"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["found"] == 64 and out["found_is"] == "exact" and len(out["best"]) == 2
    assert {"sequence", "metrics"} <= set(out["best"][0])
    assert main(["design", "--positions", "16", "--moves", "180", "--max-run", "1"]) == 2
    err = capsys.readouterr().err
    assert "max_run" in err and "infeasible" in err
