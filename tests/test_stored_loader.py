"""The one reader of the stored studies (rinslib.store.load_study) on a temporary store: a
fresh study gives back its stored payload bit for bit; an absent or stale one is one line
naming the study and the command that regenerates it; only an explicit compute_if_stale
computes it here. Also the refusal of a record of other inputs, the spot-check comparison,
and that every reader of rinslib goes through the loader."""
import ast
from pathlib import Path

import numpy as np
import pytest

from rinslib import store as ST
from rinslib.store import StaleResultError, Store, Study

PRODUCER = '''\
"""A small study."""
import numpy as np


def compute(n, scale):
    """Seeded values and a tuple (stored as a JSON list)."""
    rng = np.random.default_rng(n)
    return {"x": rng.standard_normal(n) * scale, "shape": (n, 1), "label": "small"}
'''


@pytest.fixture
def small(tmp_path):
    (tmp_path / "small.py").write_text(PRODUCER, encoding="utf-8")
    study = Study("small", "small.py:compute", {"n": 7, "scale": 0.3},
                  ("data/results/small.json",))
    return Store(tmp_path, {"small": study})


def _expected():
    return np.random.default_rng(7).standard_normal(7) * 0.3


def _one_line_naming_the_study(exc) -> str:
    text = str(exc.value)
    assert "\n" not in text
    assert "stored study 'small'" in text and "data/results/small.json" in text
    assert text.endswith("regenerate it with make results ONLY=small")
    return text


def test_fresh_gives_the_stored_payload_bit_for_bit(small):
    small.run(log=lambda line: None, executor=None)
    payload, source = ST.load_study("small", store=small)
    assert source == "stored"
    assert payload["x"].dtype == np.float64 and np.array_equal(payload["x"], _expected())
    assert payload["shape"] == [7, 1] and payload["label"] == "small"


def test_absent_raises_one_line_naming_the_study_and_the_command(small):
    with pytest.raises(StaleResultError) as exc:
        ST.load_study("small", store=small)
    assert "the file does not exist" in _one_line_naming_the_study(exc)


def test_stale_code_raises_and_is_not_read(small, tmp_path):
    small.run(log=lambda line: None)
    producer = tmp_path / "small.py"
    producer.write_text(producer.read_text().replace("* scale", "* scale * 2"), encoding="utf-8")
    with pytest.raises(StaleResultError) as exc:
        ST.load_study("small", store=small)
    assert "code changed: small.py" in _one_line_naming_the_study(exc)


def test_a_hand_edited_file_raises(small, tmp_path):
    small.run(log=lambda line: None)
    path = tmp_path / "data/results/small.json"
    path.write_text(path.read_text().replace('"small"', '"edited"'), encoding="utf-8")
    with pytest.raises(StaleResultError) as exc:
        ST.load_study("small", store=small)
    assert "changed after its digest was recorded" in _one_line_naming_the_study(exc)


def test_compute_if_stale_computes_the_stored_form_here_and_writes_nothing(small, tmp_path):
    payload, source = ST.load_study("small", compute_if_stale=True, store=small)
    assert source == "computed" and not (tmp_path / "data/results/small.json").exists()
    assert np.array_equal(payload["x"], _expected()) and payload["shape"] == [7, 1]
    small.run(log=lambda line: None)
    stored, source = ST.load_study("small", compute_if_stale=True, store=small)
    assert source == "stored" and np.array_equal(stored["x"], payload["x"])


def test_an_unknown_study_is_refused(small):
    with pytest.raises(ValueError, match="no stored study 'other'"):
        ST.load_study("other", store=small)


def test_same_inputs_refuses_other_inputs_naming_the_study():
    ST.same_inputs("small", [["a"], np.arange(3.0)], [["a"], np.arange(3.0)], "schemes")
    with pytest.raises(ValueError, match=r"stored study 'small' was computed for other schemes "
                                         r".*make results ONLY=small$"):
        ST.same_inputs("small", [["a"], np.arange(3.0)], [["b"], np.arange(3.0)], "schemes")
    with pytest.raises(ValueError):   # one value differs in the last bit
        ST.same_inputs("small", np.arange(3.0), np.nextafter(np.arange(3.0), 9), "cycles")


def test_compare_agrees_within_the_tolerance_and_counts_discrete_mismatches():
    x = np.array([1.0, -2.0, 0.0])
    ok = ST.compare([(x, x * (1 + 1e-12))], "three values", where="here")
    assert ok["agree"] and ok["largest"] == pytest.approx(1e-12, rel=1e-3)
    assert ok["where"] == "here" and ok["subject"] == "three values" and ok["mismatched"] == 0
    assert not ST.compare([(x, x * (1 + 1e-8))], "three values")["agree"]
    assert not ST.compare([(x, x[:2])], "a shorter live sample")["agree"]
    assert not ST.compare([], "verdicts", mismatched=1)["agree"]
    assert ST.compare([], "nothing")["largest"] == 0.0


def test_every_reader_of_the_store_goes_through_load_study():
    """No module of rinslib but the store's own reads a stored study with the store's
    low-level reader: no import of ``load`` or ``Store`` from rinslib.store, no
    ``DEFAULT.load`` (the registry, ``DEFAULT.study``, may be read). The envelope's two files
    are still read as JSON by rinslib.envelope.results.load_results, outside this check."""
    package = Path(ST.__file__).parent
    offenders = []
    for path in sorted(package.rglob("*.py")):
        if path.name in ("store.py", "stored.py") and path.parent == package:
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[-1] == "store":
                names = {a.name for a in node.names} & {"load", "Store"}
                if names:
                    offenders.append(f"{path.relative_to(package)}: imports {sorted(names)}")
            if (isinstance(node, ast.Attribute) and node.attr == "load"
                    and isinstance(node.value, ast.Name) and node.value.id in ("DEFAULT", "store")):
                offenders.append(f"{path.relative_to(package)}: {node.value.id}.load")
    assert offenders == []
