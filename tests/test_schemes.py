"""Schemes as data: parsing, readings, realisability, catalogue, CSV round trip."""
import math

import numpy as np
import pytest

from rinslib import Scheme, get_scheme, parse_sequence, resolve_scheme, load_scheme_csv
from rinslib.catalogue import catalogue, paper_options
from rinslib.rotations import gimbal_dcm, rot_y, rot_z
from rinslib.schemes import Move, scheme_to_csv

OPT1 = "A D A D D A D A B C B C C B C B"
OPT2 = "A C B D D B C A B D A C C A D B"


def test_letters_and_tokens_parse_to_the_same_moves():
    a = parse_sequence("A B C D E F G H")
    b = parse_sequence("Z+180, Z-180 Y+180 Y-180 Z+90 Z-90 Y+90 Y-90")
    assert a == b
    assert parse_sequence("ADAD") == parse_sequence("A D A D")
    # one rule for case: letters and tokens alike are read whatever their case
    assert parse_sequence("a d g h") == parse_sequence("A D G H")
    assert parse_sequence("z+90 y-90") == parse_sequence("Z+90 Y-90")
    assert [m.letter for m in a] == list("ABCDEFGH")


@pytest.mark.parametrize("bad, words", [
    ("", "empty"), ("   ", "empty"), ("A X B", "'X'"), ("Z+0", "zero"), ("Q+90", "Q+90"),
    ("Z+nan", "Z+nan"), ("Z+٩٠", "Z+"), ("A I", "'I'"),
])
def test_bad_sequences_are_rejected_with_the_token_named(bad, words):
    with pytest.raises(ValueError, match=words.replace("+", r"\+")):
        parse_sequence(bad)


@pytest.mark.parametrize("kwargs, words", [
    (dict(axis="x", angle=1.0), "axis"), (dict(axis="z", angle=float("nan")), "finite"),
    (dict(axis="z", angle=math.inf), "finite"), (dict(axis="z", angle=1.0, dwell=-1), "dwell"),
    (dict(axis="z", angle=1.0, dwell=float("nan")), "finite"),
])
def test_bad_moves(kwargs, words):
    with pytest.raises(ValueError, match=words):
        Move(**kwargs)


def test_unknown_reading_and_status():
    with pytest.raises(ValueError, match="reading"):
        Scheme.from_sequence("A", reading="platform")
    with pytest.raises(ValueError, match="status"):
        Scheme.from_sequence("A", status="official")


def _apply(seq, reading):
    """Independent composition of the physical attitude: base -> C <- R C, imu -> C <- C R."""
    C = np.eye(3)
    out = []
    for m in parse_sequence(seq):
        R = rot_z(m.angle) if m.axis == "z" else rot_y(m.angle)
        C = R @ C if reading == "base" else C @ R
        out.append(C)
    return np.array(out)


@pytest.mark.parametrize("seq", [OPT1, OPT2, "E E G G F F H H", "C E E C F F"])
@pytest.mark.parametrize("reading", ["base", "imu"])
def test_gimbal_path_reproduces_the_reading(seq, reading):
    try:
        s = Scheme.from_sequence(seq, reading=reading)
    except ValueError:
        pytest.skip("not realisable in this reading")
    p = s.gimbal_path()
    np.testing.assert_allclose(gimbal_dcm(p.alpha[1:], p.beta[1:]), _apply(seq, reading), atol=1e-12)


def test_option1_base_is_option2_letters_imu_and_vice_versa():
    b1 = Scheme.from_sequence(OPT1, reading="base").gimbal_path()
    i2 = Scheme.from_sequence(OPT2, reading="imu").gimbal_path()
    np.testing.assert_allclose(b1.delta, i2.delta)
    np.testing.assert_array_equal(b1.axis, i2.axis)
    b2 = Scheme.from_sequence(OPT2, reading="base").gimbal_path()
    i1 = Scheme.from_sequence(OPT1, reading="imu").gimbal_path()
    np.testing.assert_allclose(b2.delta, i1.delta)
    assert not np.allclose(b1.delta, b2.delta)


def test_reading_conversion_preserves_motion():
    s = Scheme.from_sequence(OPT1, reading="base")
    assert s.in_reading("imu").letters == OPT2
    for r in ("imu", "gimbal", "base"):
        np.testing.assert_allclose(s.in_reading(r).gimbal_path().delta, s.gimbal_path().delta)


def test_unrealisable_moves_are_rejected():
    with pytest.raises(ValueError, match="alpha = 0 or 180.*alpha = 90"):
        Scheme.from_sequence("E G", reading="base")
    with pytest.raises(ValueError, match="beta = 0 or 180"):
        Scheme.from_sequence("G E", reading="imu")
    Scheme.from_sequence("E G", reading="gimbal")  # always realisable
    with pytest.raises(ValueError, match="cannot be written"):
        Scheme.from_sequence("E G", reading="gimbal").in_reading("base")


def test_catalogue_has_five_options_with_provenance():
    cat = {n: s for n, s in catalogue().items() if s.option is not None}
    assert list(cat) == ["option1", "option2", "option3", "option4", "option5"]
    assert [s.name for s in paper_options()] == list(cat)
    assert all(s.status in ("designed", "user") for s in catalogue().values() if s.option is None)
    assert cat["option1"].status == "recovered"
    assert all(s.status == "reconstructed" for n, s in cat.items() if n != "option1")
    assert all(s.source for s in cat.values())
    assert get_scheme("traditional-16").name == "option1"
    assert get_scheme("64-POSITION").name == "option5"
    assert [cat[f"option{i}"].positions for i in range(1, 6)] == [16, 16, 16, 32, 64]
    assert cat["option1"].letters == OPT1
    with pytest.raises(ValueError, match="unknown scheme 'option9'.*option1"):
        get_scheme("option9")


def test_resolve_accepts_names_files_and_sequences(tmp_path):
    assert resolve_scheme("o2").name == "option2"
    s = resolve_scheme("E E G G")
    assert s.status == "user" and s.positions == 4
    f = tmp_path / "mine.csv"
    f.write_text(scheme_to_csv(get_scheme("option4")))
    assert resolve_scheme(str(f)).moves == get_scheme("option4").moves
    with pytest.raises(ValueError, match="not a known scheme"):
        resolve_scheme("nonsense")


def test_csv_round_trip_and_dwell(tmp_path):
    s = Scheme(name="mine", moves=(Move("z", math.pi / 2, 30.0), Move("y", -math.pi / 2)), reading="gimbal",
               status="user", source="test", aliases=("m",))
    f = tmp_path / "mine.csv"
    f.write_text(scheme_to_csv(s))
    t = load_scheme_csv(f)
    assert t.moves == s.moves and t.aliases == ("m",) and t.source == "test"


@pytest.mark.parametrize("body, words", [
    ("position,axis,angle_deg\n1,q,90\n", "axis must be z, y or x"),
    ("position,axis,angle_deg\n1,z,ninety\n", "row 2.*number"),
    ("position,axis,angle_deg\n1,z,90,5\n", "expected 3 fields"),
    ("position,axis\n1,z\n", "no column 'angle_deg'"),
    ("position,axis,angle_deg\n", "empty scheme"),
    ("position,axis,angle_deg,dwell_s\n1,z,90,-3\n", "dwell"),
    ("position,axis,angle_deg\n1,z,inf\n", "finite"),
])
def test_malformed_csv(tmp_path, body, words):
    f = tmp_path / "bad.csv"
    f.write_text("# name: bad\n" + body)
    with pytest.raises(ValueError, match=words):
        load_scheme_csv(f)


def test_missing_csv_file():
    with pytest.raises(ValueError, match="cannot read"):
        load_scheme_csv("/nonexistent/scheme.csv")


# -- hostile input at the scheme boundary ------------------------------------------------------
_TABLE = "position,axis,angle_deg\n1,z,180\n2,y,-180\n3,z,-180\n4,y,180\n"


@pytest.mark.parametrize("content, words", [
    (b"# option: three\n" + _TABLE.encode(), "option.*whole number.*'three'"),
    (b"# reading: sideways\n" + _TABLE.encode(), "bad.csv.*unknown reading 'sideways'"),
    (b"# status: great\n" + _TABLE.encode(), "bad.csv.*unknown status"),
    (b"# name: x\n\xff\xfe" + _TABLE.encode(), "bad.csv.*not UTF-8"),
    (b"position,axis,angle_deg\n5,z,180\n5,y,180\n1,z,180\n", "row 2: position must be 1.*'5'"),
    (b"position,axis,angle_deg\n1,z,180\n3,y,180\n", "row 3: position must be 2.*'3'"),
])
def test_malformed_scheme_files_name_the_file_and_the_problem(tmp_path, content, words):
    f = tmp_path / "bad.csv"
    f.write_bytes(content)
    with pytest.raises(ValueError, match=words):
        load_scheme_csv(f)


def test_a_byte_order_mark_before_the_header_is_read(tmp_path):
    f = tmp_path / "bom.csv"
    f.write_bytes(b"\xef\xbb\xbf# name: bom\n" + _TABLE.encode())
    s = load_scheme_csv(f)
    assert s.name == "bom" and s.sequence == "A D B C"


@pytest.mark.parametrize("call, words", [
    (lambda: Scheme.from_sequence(None), "must be a string"),
    (lambda: Scheme.from_sequence(123), "must be a string"),
    (lambda: Scheme.from_sequence(["A", "B"]), "must be a string"),
    (lambda: Scheme(name="x", moves=[("z", 1.0)]), "move 1 must be a Move"),
    (lambda: Scheme(name="x", moves="A B"), "moves must be a sequence of Move"),
    (lambda: load_scheme_csv(None), "str or Path"),
])
def test_api_type_holes_give_clear_errors(call, words):
    with pytest.raises((TypeError, ValueError), match=words):
        call()


def test_trajectory_needs_a_scheme():
    from rinslib import Trajectory
    with pytest.raises(TypeError, match="needs a rinslib Scheme"):
        Trajectory(None)
    with pytest.raises(TypeError, match="Turntable"):
        Trajectory(Scheme.from_sequence("A B"), turntable=(1, 2, 3))


def test_long_inline_sequences_and_files_named_like_sequences(tmp_path, monkeypatch):
    from rinslib import resolve_scheme
    long = " ".join(["A D A D D A D A B C B C C B C B"] * 40)  # 1,279 bytes
    assert resolve_scheme(long).positions == 640
    monkeypatch.chdir(tmp_path)
    (tmp_path / "A B").write_text("# name: impostor\n" + _TABLE)
    assert resolve_scheme("A B").sequence == "A B"          # the sequence, not the file
    (tmp_path / "mine.csv").write_text("# name: mine\n" + _TABLE)
    assert resolve_scheme("mine.csv").name == "mine"        # a .csv name is a file
