"""The paper's Section 4 axis patterns and Section 5 period statement on the
reconstructions, and the axis decisions taken from them (rinslib.statements,
rinslib.studies.census)."""
from __future__ import annotations

import numpy as np
import pytest

import rinslib
from rinslib import modulation as M
from rinslib.catalogue import OPTIONS
from rinslib import statements as S
from rinslib.studies import census as E
from rinslib.design import families as F
from rinslib.properties import cyclic_compensation_period


def _max(scheme, error):
    return np.abs(M.residual_curves(scheme, error)).max(axis=0)


def test_maxima_are_the_modulation_residual_maxima():
    for name in OPTIONS:
        s = rinslib.get_scheme(name)
        for ax in ("y", "x"):
            m = S.axis_maxima(s, inner_axis=ax)
            for err in ("drift", "scale", "install"):
                np.testing.assert_allclose(m[err], _max(s.with_inner_axis(ax), err), atol=1e-12)


def test_scale_factor_maxima_swap_x_and_y_with_the_assignment():
    # unit scale factors on all gyros: T^T I T = I, so the x-assignment residual is T r_y and
    # its per-axis maxima are the y-assignment maxima with x and y exchanged
    for seq in F.family(5, "C", sample=6, seed=2).sequences + F.family(2, sample=6).sequences:
        y = S.letter_maxima(seq, "base", "y")["scale"]
        x = S.letter_maxima(seq, "base", "x")["scale"]
        np.testing.assert_allclose(x, y[[1, 0, 2]], atol=1e-9)


def test_unrealisable_letters_give_none():
    assert S.letter_maxima("E G", "base", "y") is None      # y move at alpha = 90 deg
    assert S.letter_maxima("E G", "gimbal", "y") is not None
    with pytest.raises(ValueError, match="reading"):
        S.letter_maxima("A C", "imu2")


@pytest.mark.parametrize("option, axis, other", [(2, "x", "y"), (4, "y", "x"), (5, "y", "x")])
def test_catalogue_meets_the_patterns_only_under_its_adopted_assignment(option, axis, other):
    s = rinslib.get_scheme(f"option{option}")
    assert s.inner_axis == axis == S.AXIS_DECISIONS[option][0]
    assert S.meets_patterns(s, option) is True
    assert S.meets_patterns(s, option, inner_axis=other) is False
    # the paper's words, checked on the numbers directly
    mx = {e: _max(s, e) for e in ("drift", "scale", "install")}
    x, y, z = mx["install"]
    if option == 2:
        assert np.isclose(x, z) and not np.isclose(y, x)
        assert mx["scale"][1] < 1e-9 and np.isclose(mx["scale"][0], mx["scale"][2])
    else:
        assert np.isclose(y, z) and not np.isclose(x, y)
        assert np.isclose(mx["scale"][1], mx["scale"][2])


def test_the_project_first_option2_candidate_has_the_32_64_pattern():
    old = rinslib.Scheme.from_sequence(F.OPTION3_EXCLUDED[1])
    assert not S.meets_patterns(old, 2)
    assert S.meets_patterns(old, 4)                  # the 32/64 pattern under the y assignment
    assert S.meets_patterns(old.with_inner_axis("x"), 2)


@pytest.mark.slow
def test_axis_decisions_follow_from_the_evidence():
    rows = E.axis_evidence(("base",), sample=24, seed=5)
    for option in (2, 4, 5):
        summ = E.evidence_summary(rows, option)
        adopted = S.AXIS_DECISIONS[option][0]
        other = "x" if adopted == "y" else "y"
        assert summ[adopted][0] > summ[other][0], (option, summ)
        assert E.axis_decision(option)["inner_axis"] == adopted
    for r in rows:
        assert 0 <= r["holds_in"] <= r["of"]
    with pytest.raises(ValueError):
        E.axis_decision(7)


@pytest.mark.slow
def test_evidence_counts_agree_with_a_direct_count():
    rows = E.axis_evidence(("base", "imu", "gimbal"), sample=8, seed=1)
    fam = F.family(2, inner_axis="x", sample=8, seed=1)
    for reading in ("base", "imu", "gimbal"):
        row = next(r for r in rows if r["statement"] == "4.2-[24]" and r["inner_axis"] == "x"
                   and r["reading"] == reading)
        n = 0
        for seq in fam.sequences:
            s = rinslib.Scheme.from_sequence(seq, reading=reading, inner_axis="x")
            m = _max(s, "scale")
            n += bool(m[1] < 1e-9 and np.isclose(m[0], m[2], rtol=1e-6))
        assert row["holds_in"] == n and row["of"] == 8
    imu = [r for r in rows if r["option"] == "5" and r["reading"] == "imu"]
    assert all(r["holds_in"] + r["of"] + r["unrealisable"] >= 1 for r in imu)


def test_period_statement():
    assert cyclic_compensation_period(rinslib.get_scheme("option4"))[0] == \
        2 * cyclic_compensation_period(rinslib.get_scheme("option5"))[0]
    old4 = rinslib.Scheme.from_sequence(F.OPTION5_EXCLUDED[0])
    assert cyclic_compensation_period(old4)[0] == cyclic_compensation_period(
        rinslib.get_scheme("option5"))[0]
    rows = E.period_evidence(("base",), sample=6, seed=0)
    by = {r["family"]: r for r in rows}
    assert by["twice/A"]["holds_in"] == by["twice/A"]["of"] > 0
    assert by["twice/C"]["holds_in"] < by["twice/C"]["of"]
    assert by["twice/A"]["representative"] is True


def test_book_tables():
    from rinslib.report import families as RF
    ft = RF.family_table()
    assert len(ft) == sum(len(F.families(o)) for o in range(1, 6))
    adopted = ft[ft["adopted"] == "yes"]
    assert sorted(adopted["representative"]) == [f"option{o}" for o in range(1, 6)]
    rows = E.axis_evidence(("base",), sample=5, seed=0)
    t = RF.axis_evidence_table(rows)
    assert len(t) == len({(r["statement"], r["family"]) for r in rows if r["decisive"]})
    row = t[(t["statement"] == "4.2-[24]")].iloc[0]
    assert row["representative, x"] == "holds" and row["representative, y"] == "fails"
    assert len(RF.axis_evidence_table(rows, decisive=False)) > 0
    pt = RF.period_table(E.period_evidence(("base",), sample=4))
    assert len(pt) == 6 and set(pt["representatives"]) <= {"holds", "fails", "not realisable"}
    dt = RF.decision_table()
    assert list(dt["inner axis"]) == [S.AXIS_DECISIONS[o][0] for o in range(1, 6)]
