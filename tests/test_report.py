"""Tests of the book's tables of chapters 1-3 (rinslib.report.schemes, .residuals,
.velocity): claim tables computed from the catalogue, the two readings tables against the
readings of the conventions chapter, and names resolved at this edge."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rinslib import get_scheme
from rinslib.catalogue import OPTIONS
from rinslib.modulation import rotation_angle
from rinslib.report.plotting import scheme_color, scheme_label
from rinslib.report.residuals import (catalogue_horizon, claim4_table, component_table,
                                      readings_closed_form_table, residual_table)
from rinslib.report.schemes import (catalogue_schemes, readings_cumulative_table,
                                    schemes_by_option, sequence_table)
from rinslib.report.velocity import claim5_table, velocity_position_table, velocity_table

SECTION1 = {
    ("A D A D D A D A B C B C C B C B", "imu"): (0, 1, 1),
    ("A D A D D A D A B C B C C B C B", "base"): (0, 4, 4),
    ("A D A D D A D A B C B C C B C B", "gimbal"): (0, 1, 4),
    ("A C B D D B C A B D A C C A D B", "imu"): (0, 4, 4),
    ("A C B D D B C A B D A C C A D B", "base"): (0, 1, 1),
    ("A C B D D B C A B D A C C A D B", "gimbal"): (0, 4, 1),
}


def test_claim_tables_are_computed_from_the_catalogue():
    c4 = claim4_table()
    assert set(c4["error"]) == {"drift", "scale", "install"}
    assert all(isinstance(v, str) and v for v in c4["verdict"])
    c5 = claim5_table()
    assert len(c5) == 3 and "Option 5" in c5.columns
    assert c5.attrs["status"]["Option 1"] == get_scheme("option1").status


@pytest.mark.parametrize("table", [readings_closed_form_table, readings_cumulative_table])
def test_both_readings_tables_give_the_readings_of_the_conventions_chapter(table):
    df = table()
    for (seq, reading), want in SECTION1.items():
        got = [float(v) for v in df.loc[seq, reading].split(", ")]
        assert np.allclose(got, want, atol=1e-9), (table.__name__, seq, reading)


def test_tables_resolve_names_at_the_edge():
    names = ["option2", "32-position"]
    assert [s.name for s in catalogue_schemes(names)] == ["option2", "option4"]
    a = residual_table("scale", schemes=names)
    b = residual_table("scale", schemes=[get_scheme(n) for n in names])
    assert a.equals(b)
    assert velocity_position_table("option4").equals(velocity_position_table(get_scheme("option4")))
    assert set(schemes_by_option(catalogue_schemes())) == {1, 2, 3, 4, 5}


def test_horizon_and_labels():
    assert catalogue_horizon() == max(rotation_angle(get_scheme(n)) for n in OPTIONS)
    s = get_scheme("option2")
    assert scheme_label(s).startswith("Option 2 (") and s.status in scheme_label(s)
    assert scheme_label(s, short=True) == "Option 2"
    assert scheme_color(s) != scheme_color(get_scheme("option5"))


def test_table_shapes():
    assert component_table().shape == (12, len(OPTIONS))
    assert len(velocity_table()) == 5 * len(OPTIONS)
    t = sequence_table(get_scheme("option1"))
    assert len(t) == 16 and t["angle (deg)"].eq(180).all()
    assert math.isclose(residual_table("scale").loc[scheme_label(get_scheme("option1")),
                                                    "max z"], round(4 * math.pi, 4))
