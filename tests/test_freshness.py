"""Every stored result is fresh by its provenance digest (rinslib.store), and the mechanism
itself: digests, round trips, recomputation, executors, the command line (on tiny studies in
a temporary folder; nothing here writes into data/)."""
import json
import shutil
import textwrap
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from rinslib import store
from rinslib.store import StaleResultError, Store, Study

ROOT = Path(__file__).resolve().parents[1]


# -- the repository's stored results ------------------------------------------------------------
@pytest.mark.parametrize("path", store.stored_files())
def test_stored_result_is_fresh(path):
    why = store.stale(path)
    if why:
        s = store.DEFAULT.owner(path)
        pytest.fail(f"{path} is stale ({'; '.join(why)}): regenerate it with `{s.regenerate}` "
                    f"(it was produced by `{s.command}`)", pytrace=False)


def test_every_stored_file_is_registered():
    """Each result file in data/results and book/_generated has a study, and each study
    writes there: an unregistered file would never be checked."""
    on_disk = {p.relative_to(ROOT).as_posix() for folder in ("data/results", "book/_generated")
               for p in (ROOT / folder).iterdir()
               if p.is_file() and p.suffix != ".py" and p.name != "provenance.json"}
    registered = set(store.stored_files())
    assert on_disk - registered == set(), "unregistered stored files"
    assert all(p.startswith(("data/results/", "book/_generated/")) for p in registered)
    assert len(registered) == len(store.stored_files())  # one study per file


def test_the_registered_producers_and_sources_exist():
    for s in store.REGISTRY.values():
        assert callable(store._callable(str(ROOT), s.producer)), s.name
        assert store.DEFAULT.code(s.sources or (s.producer.partition(":")[0],)), s.name
        assert s.regenerate == f"make results ONLY={s.name}"
    assert store.REGISTRY["simulate_option1"].command == (
        "python -m rinslib simulate --scheme option1 --hours 24 --runs 50 --seed 0 --quiet --json")


def test_the_code_digest_follows_imports_inside_functions():
    """rinslib.cli.simulate imports the Monte Carlo inside run(); its kernel is part of the
    digest of the simulate results, the design search is not."""
    code = store.DEFAULT.code(["rinslib.cli.simulate"])
    assert {"rinslib.cli.simulate", "rinslib.montecarlo", "rinslib._kernel",
            "rinslib.sensors"} <= set(code)
    assert "rinslib.design.search" not in code


def test_the_registry_is_not_part_of_a_study_code():
    """A study that reads the store (the chapter-4/5 loaders import rinslib.store) does not
    digest the store's registry: adding a study to rinslib/stored.py leaves the others
    fresh. The loaders' own code is still followed."""
    code = set(store.DEFAULT.code(["rinslib.studies.spotcheck"]))
    assert "rinslib.studies.spotcheck" in code and "rinslib.errormodel" in code
    assert not code & {"rinslib.store", "rinslib.stored"}


def test_shared_parameter_text_is_not_part_of_a_study_code():
    """rinslib.docparams writes docstrings only; the modules that use it are still followed."""
    users = [m for m in store.DEFAULT.code(["rinslib.studies.spotcheck"])
             if "shared_parameters" in (store._rinslib_file(m).read_text(encoding="utf-8"))]
    assert users, "no digested module uses rinslib.docparams: the test lost its subject"
    assert "rinslib.docparams" not in store.DEFAULT.code(users)


# -- the mechanism, on tiny studies -------------------------------------------------------------
TINY = '''\
"""A tiny study."""
import numpy as np

from rinslib.ties import TIE_RTOL


def compute(n, scale):
    """The values."""
    # a comment
    return {"x": np.arange(n) * scale, "tol": TIE_RTOL, "label": "tiny"}


def spread(n, executor=None):
    """Spread over the executor."""
    return {"roots": [f.result() for f in [executor.submit(np.sqrt, float(k)) for k in range(n)]]}


def reads(path):
    """A study that reads another stored result."""
    import json
    from pathlib import Path
    return "tiny sum " + repr(sum(json.loads(Path(path).read_text())["x"]["data"])) + "\\n"
'''


@pytest.fixture
def tiny(tmp_path):
    (tmp_path / "tiny.py").write_text(TINY, encoding="utf-8")
    studies = {
        "tiny": Study("tiny", "tiny.py:compute", {"n": 5, "scale": 0.1},
                      ("data/results/tiny.json",), "tiny command"),
        "spread": Study("spread", "tiny.py:spread", {"n": 4}, ("data/results/spread.json",)),
        "summary": Study("summary", "tiny.py:reads",
                         {"path": str(tmp_path / "data/results/tiny.json")},
                         ("out/summary.md",), inputs=("data/results/tiny.json",)),
    }
    return Store(tmp_path, studies)


def _quiet(line):
    pass


def test_absent_is_stale_and_load_names_the_file_and_command(tiny):
    assert tiny.stale("data/results/tiny.json") == ["the file does not exist"]
    with pytest.raises(StaleResultError, match=r"data/results/tiny\.json is stale .*"
                                               r"make results ONLY=tiny"):
        tiny.load("tiny")


def test_run_stores_what_load_returns_bit_for_bit(tiny):
    done = tiny.run(executor=ThreadPoolExecutor(2), log=_quiet)
    assert sorted(done[:2]) == ["spread", "tiny"] and done[2] == "summary"
    got = tiny.load("tiny")
    assert got["x"].dtype == np.float64 and np.array_equal(got["x"], np.arange(5) * 0.1)
    assert got["label"] == "tiny" and got["tol"] == 1e-9
    assert tiny.load("spread")["roots"] == [np.sqrt(float(k)) for k in range(4)]
    assert tiny.load("summary") == f"tiny sum {sum((np.arange(5) * 0.1).tolist())!r}\n"
    entry = tiny.manifest()["data/results/tiny.json"]
    assert entry["command"] == "tiny command" and entry["params"] == {"n": 5, "scale": 0.1}
    assert set(entry["parts"]["code"]) == {"tiny.py", "rinslib.ties"}
    assert tiny.stale_studies() == []
    assert tiny.run(log=_quiet) == []  # nothing stale: nothing recomputed
    again = tiny.run(["tiny"], everything=True, executor=ThreadPoolExecutor(1), log=_quiet)
    assert again == ["tiny"]


def test_a_docstring_or_comment_edit_keeps_a_result_fresh_a_code_edit_stales_it(tiny, tmp_path):
    tiny.run(["tiny"], executor=ThreadPoolExecutor(1), log=_quiet)
    src = tmp_path / "tiny.py"
    src.write_text(TINY.replace('"""The values."""', '"""The values, reworded."""')
                   .replace("# a comment", "# another comment"), encoding="utf-8")
    assert tiny.stale("data/results/tiny.json") == []
    src.write_text(TINY.replace('"label": "tiny"', '"label": "tiny2"'), encoding="utf-8")
    assert tiny.stale("data/results/tiny.json") == ["code changed: tiny.py"]
    with pytest.raises(StaleResultError, match="code changed: tiny.py"):
        tiny.load("tiny")
    assert tiny.load("tiny", check=False)["label"] == "tiny"


def test_parameters_catalogue_content_and_inputs_stale_a_result(tiny, tmp_path, monkeypatch):
    tiny.run(executor=ThreadPoolExecutor(1), log=_quiet)
    path = "data/results/tiny.json"
    other = Store(tmp_path, {**tiny.studies, "tiny": Study(
        "tiny", "tiny.py:compute", {"n": 6, "scale": 0.1}, (path,))})
    assert other.stale(path)[0].startswith("params changed")
    data = tmp_path / "data-copy"
    shutil.copytree(ROOT / "data" / "schemes", data / "schemes")
    monkeypatch.setenv("RINSLIB_DATA", str(data))
    assert tiny.stale(path) == []
    csv = data / "schemes" / "option2.csv"
    csv.write_text(csv.read_text(encoding="utf-8") + "\n# notes: edited\n", encoding="utf-8")
    assert tiny.stale(path) == ["catalogue changed"]
    monkeypatch.delenv("RINSLIB_DATA")
    text = (tmp_path / path).read_text(encoding="utf-8")
    (tmp_path / path).write_text(text.replace('"tiny"', '"edited"'), encoding="utf-8")
    assert tiny.stale(path) == ["the file was changed after its digest was recorded"]
    assert tiny.stale("out/summary.md") == ["input data/results/tiny.json changed"]
    assert tiny.stale_studies() == ["tiny", "summary"]


def test_a_study_runs_after_the_study_whose_file_it_reads(tiny):
    tiny.run(executor=ThreadPoolExecutor(1), log=_quiet)
    tiny.save("tiny", {"x": np.array([1.0, 2.0]), "tol": 0.0, "label": "saved"})
    assert tiny.stale_studies() == ["summary"]
    done = tiny.run(["summary", "tiny"], everything=True, executor=ThreadPoolExecutor(2),
                    log=_quiet)
    assert done.index("tiny") < done.index("summary")
    assert tiny.load("summary") == f"tiny sum {sum((np.arange(5) * 0.1).tolist())!r}\n"


def test_save_with_other_parameters_is_stale(tiny):
    tiny.save("tiny", {"x": np.zeros(2)}, params={"n": 2, "scale": 0.1})
    assert tiny.stale("data/results/tiny.json")[0].startswith("params changed")


def test_process_pool_results_equal_the_thread_pool_ones(tiny, tmp_path):
    tiny.run(["tiny", "spread"], executor=ThreadPoolExecutor(1), log=_quiet)
    first = {p: (tmp_path / p).read_bytes() for p in ("data/results/tiny.json",
                                                      "data/results/spread.json")}
    with ProcessPoolExecutor(2) as ex:
        tiny.run(["tiny", "spread"], everything=True, executor=ex, log=_quiet)
    assert {p: (tmp_path / p).read_bytes() for p in first} == first


def test_a_failing_study_is_named_and_the_others_are_stored(tiny, tmp_path):
    broken = Store(tmp_path, {**tiny.studies, "bad": Study(
        "bad", "tiny.py:compute", {"n": 2}, ("data/results/bad.json",))})
    lines = []
    with pytest.raises(RuntimeError, match="1 stored study failed: bad"):
        broken.run(["bad", "tiny"], executor=ThreadPoolExecutor(1), log=lines.append)
    assert (tmp_path / "data/results/tiny.json").is_file()
    assert any(line.startswith("bad: failed (TypeError") for line in lines)


@pytest.mark.parametrize("values", [
    np.array([0.1, 1 / 3, -0.0, 5e-324, np.finfo(float).max, np.pi * 1e-300]),
    np.arange(12, dtype=np.int64).reshape(3, 4), np.array([[True, False]]),
    np.zeros((0, 3)), np.float32([0.1, 1 / 3])])
def test_arrays_round_trip_exactly(values):
    back = store.decode(json.loads(json.dumps(store.encode({"a": values}))))["a"]
    assert back.dtype == values.dtype and back.shape == values.shape
    assert back.tobytes() == values.tobytes()


@pytest.mark.parametrize("bad, error, where", [
    ({"a": {"b": np.array([1.0, np.nan])}}, ValueError, "result.a.b"),
    ({"a": [1.0, float("inf")]}, ValueError, r"result.a\[1\]"),
    ({1: 2}, TypeError, "keys must be strings"), ({"a": object()}, TypeError, "result.a")])
def test_non_finite_and_unsupported_values_are_refused_by_name(bad, error, where):
    with pytest.raises(error, match=where):
        store.encode(bad)


def test_the_command_line(tiny, tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("DASK_SCHEDULER_ADDRESS", raising=False)
    assert store.main(["--list"], tiny) == 0
    out = capsys.readouterr().out
    assert "data/results/tiny.json: stale (the file does not exist); make results ONLY=tiny" in out
    assert store.main(["--only", "t*", "--workers", "1"], tiny) == 0
    assert (tmp_path / "data/results/tiny.json").is_file()
    assert not (tmp_path / "data/results/spread.json").exists()
    capsys.readouterr()
    for argv, word in ((["--only", "nosuch"], "--only nosuch"), (["--workers", "0"], "--workers"),
                       (["--scheduler", "nonsense://nowhere"], "--scheduler nonsense://nowhere")):
        assert store.main(argv, tiny) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("error: ") and word in err[0], err


def test_make_results_on_a_dask_cluster(tiny, tmp_path, monkeypatch):
    """DASK_SCHEDULER_ADDRESS sends the studies to the cluster; the stored files are the
    same as those computed on local processes."""
    distributed = pytest.importorskip("distributed")
    tiny.run(["tiny", "spread"], executor=ThreadPoolExecutor(1), log=_quiet)
    local = {p: (tmp_path / p).read_bytes() for p in ("data/results/tiny.json",
                                                      "data/results/spread.json")}
    # worker processes and a TCP address, as a user's cluster has
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=True,
                                  dashboard_address=None) as cluster:
        monkeypatch.setenv("DASK_SCHEDULER_ADDRESS", cluster.scheduler_address)
        assert store.main(["--all", "--only", "tiny", "--only", "spread"], tiny) == 0
    assert {p: (tmp_path / p).read_bytes() for p in local} == local
    assert tiny.stale_studies(["tiny", "spread"]) == []


def _script(name):
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, ROOT / "data/results" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
def test_the_regeneration_scripts_keep_their_options(tmp_path, capsys):
    """The scripts of data/results write scratch copies with --out-dir (here: the velocity
    results, seconds) and refuse a partial envelope in place of the registered one."""
    assert _script("regenerate").main(["--out-dir", str(tmp_path), "--skip", "simulate",
                                       "--skip", "covariance", "--skip", "residuals"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        f"velocity_option{k}.json" for k in range(1, 6)]
    rec = json.loads((tmp_path / "velocity_option1.json").read_text(encoding="utf-8"))
    assert rec["scheme"] == "option1" and rec["status"] == "recovered"
    assert _script("envelope_results").main(["--skip-spot"]) == 2
    assert "give --out-dir" in capsys.readouterr().err


def test_a_study_whose_input_failed_is_not_run(tiny, tmp_path):
    broken = Store(tmp_path, {**tiny.studies, "tiny": Study(
        "tiny", "tiny.py:compute", {"n": 2}, ("data/results/tiny.json",))})
    lines = []
    with pytest.raises(RuntimeError, match="2 stored studies failed: tiny, summary"):
        broken.run(["tiny", "summary"], executor=ThreadPoolExecutor(1), log=lines.append)
    assert "summary: not run (a study it reads failed)" in lines
    assert not (tmp_path / "out/summary.md").exists()
