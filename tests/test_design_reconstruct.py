"""The reconstructions of Options 3 and 5 and the catalogue entries (rinslib.design.reconstruct)."""
import pytest

from rinslib.catalogue import catalogue as load_catalogue
from rinslib.catalogue import data_dir, get_scheme
from rinslib.design import reconstruct, save_to_catalogue
from rinslib.design.reconstruct import catalogue_csv, reconstructed_scheme
from rinslib.schemes import load_scheme_csv


@pytest.mark.parametrize("option", [3])
def test_catalogue_entries_are_the_rank_1_reconstructions(option):
    # Option 3 only: the catalogue's Options 2, 4, 5 are the representatives of their
    # reconstruction families (rinslib.design.families), tested in tests/test_families.py
    res = reconstruct(option)
    s = reconstructed_scheme(res, option)
    assert s.status == "reconstructed" and s.letters == get_scheme(f"option{option}").letters
    text = (data_dir() / "schemes" / f"option{option}.csv").read_text(encoding="utf-8")
    assert catalogue_csv(s) == text
    assert "issue" not in s.source


def test_save_to_catalogue(tmp_path, monkeypatch):
    monkeypatch.setenv("RINSLIB_DATA", str(tmp_path))
    (tmp_path / "schemes").mkdir()
    load_catalogue.cache_clear()
    try:
        path = save_to_catalogue("E E G G F F H H H H F F G G E E", "my-16")
        assert path.exists()
        s = get_scheme("my-16")
        assert s.positions == 16 and s.status == "user"
        assert load_scheme_csv(path).letters == s.letters
        with pytest.raises(ValueError, match="exists"):
            save_to_catalogue(s, "my-16")
        assert catalogue_csv(s).startswith("# name: my-16")
    finally:
        monkeypatch.delenv("RINSLIB_DATA")
        load_catalogue.cache_clear()
