"""Claims 4 and 5: the attitude residuals (Section 4) and the velocity errors (Section 5).

Each statement compares options; it is counted over combinations of one member of each
option compared, from the adopted families (:mod:`rinslib.studies.members`: Option 2, Option
4 reading ``"twice"``, Option 5 reading ``"A"``), in the schemes' own frames, with ties
within the tolerance never counted as a failed "smaller". The whole family (every reading)
is the sensitivity. Section 4's idealisation: unit errors on all gyros, rotation phases
only, rate 1; the maxima over the positions 0..N, the averages over 1..N.
"""
from __future__ import annotations

import math

import numpy as np

from ..design.families import ADOPTED
from ..ties import tied
from .claim import Claim
from .verdicts import Verdict, compare_axes, count_equal, count_smaller, count_words, wilson

__all__ = ["CLAIMS_4_5", "ERROR_INDEX", "pi_range"]

ERROR_INDEX = {"drift": 0, "scale": 1, "install": 2}
"""The error types of the census arrays."""
_ERR_WORD = {"drift": "gyro drift", "scale": "gyro scale factor", "install": "gyro installation"}
_AX = "xyz"
_VAX = ("east", "north")
_WHOLE = ("the whole family (every reading; in their own frames the two axis assignments "
          "give the same numbers)")
_EQUAL_RULE = ("equal in every admissible sequence when every pair is tied on every axis "
               "compared; otherwise the count of the pairs that are (census)")
_SMALLER_RULE = ("axes tied in every admissible sequence are ties, left out; equal in every "
                 "admissible sequence when no axis is left; otherwise the count of the "
                 "combinations smaller beyond the tolerance on every axis left (census, or a "
                 "seeded sample with its Wilson interval); a tie is never a failure")


def pi_range(values) -> str:
    """``"0.637π"`` or ``"1.27–2.55π"``: the range of values in units of pi."""
    v = np.asarray(values, float) / math.pi
    lo, hi = float(v.min()), float(v.max())
    if tied(lo, hi) or abs(hi - lo) < 1e-12:
        return f"{lo:.3g}π"
    return f"{lo:.3g}–{hi:.3g}π"


def _label(ev, option: int, readings) -> str:
    if readings == "adopted":
        r = ADOPTED[option]
        what = f"Option {option}" + ("" if r is None else f" reading {r}")
    else:
        what = f"Option {option} (every reading)"
    return f"{what} ({ev.census.size(option, readings):,})"


def _combos(ev, options, readings, what: str, count: str) -> str:
    members = ", ".join(_label(ev, o, readings) for o in options)
    return f"{what} of {members}: {count}, own frames"


def _res(ev, option, readings, key, err) -> np.ndarray:
    return ev.census.residuals(option, readings)[key][:, ERROR_INDEX[err], :]


def _equal(ev, err, options, cols, readings) -> dict:
    a, b = (_res(ev, o, readings, "max", err) for o in options)
    return count_equal(a, b, cols)


def _equal_verdict(ev, err, cols, quote, statement) -> Verdict:
    c = _equal(ev, err, (4, 5), cols, "adopted")
    whole = _equal(ev, err, (4, 5), cols, "all")
    words = ("equal in every admissible sequence" if c["equal"] == c["total"]
             else count_words(c["equal"], c["total"]))
    parts = []
    for o in (4, 5):
        x = _res(ev, o, "adopted", "max", err)
        parts.append(f"Option {o} " + "/".join(pi_range(x[:, k]) for k in range(3)))
    x4, x5 = (_res(ev, o, "adopted", "max", err) for o in (4, 5))
    where = []
    for k in c["differing"]:
        s = compare_axes(x5[:, None, k], x4[None, :, k])      # Option 5 against Option 4
        where.append(f"on {_AX[k]} Option 5's maximum is above Option 4's in "
                     f"{int((s > 0).sum()):,} pairs, below in {int((s < 0).sum()):,}")
    ev_text = (f"maxima x/y/z: {'; '.join(parts)}; "
               + (f"{', '.join(_AX[k] for k in c['tied_columns'])} equal in every admissible "
                  f"sequence; " if c["tied_columns"] else "")
               + f"{c['equal']:,} of {c['total']:,} pairs equal on "
               + ", ".join(_AX[k] for k in cols) + "".join(f"; {w}" for w in where))
    sens = (f"{_WHOLE}: " + ("equal in every admissible sequence" if whole["equal"] ==
                             whole["total"] else count_words(whole["equal"], whole["total"]))
            + f" ({whole['equal']:,} of {whole['total']:,} pairs)")
    return Verdict(words, _combos(ev, (4, 5), "adopted", "pairs", f"{c['total']:,} (census)"),
                   ev_text, c["equal"], c["total"], "census", sensitivity=sens,
                   data={"tied_columns": c["tied_columns"]})


def _smaller_words(c, census: bool = True) -> str:
    if not c["compared"]:
        return "equal in every admissible sequence"
    return count_words(c["reproduced"], c["total"], census)


def _smaller_text(c, axes=_AX) -> str:
    parts = []
    if c["tied_columns"]:
        parts.append(f"{', '.join(axes[k] for k in c['tied_columns'])}: equal in every "
                     "admissible sequence")
    if c["compared"]:
        parts.append(f"on {', '.join(axes[k] for k in c['compared'])}: smaller in "
                     f"{c['reproduced']:,}, tied in {c['tied']:,}, larger in "
                     f"{c['contradicted']:,} of {c['total']:,}")
    return "; ".join(parts)


def _smaller_verdict(ev, key, err, smaller, larger, cols) -> Verdict:
    def run(readings):
        lo = [_res(ev, o, readings, key, err) for o in smaller]
        hi = [_res(ev, o, readings, key, err) for o in larger]
        return count_smaller(lo, hi, cols)

    c, whole = run("adopted"), run("all")
    opts = tuple(sorted(set(smaller) | set(larger)))
    vals = "; ".join(f"Option {o} " + "/".join(pi_range(_res(ev, o, "adopted", key, err)[:, k])
                                               for k in range(3)) for o in opts)
    word = "maxima" if key == "max" else "averages"
    return Verdict(_smaller_words(c),
                   _combos(ev, opts, "adopted", "combinations", f"{c['total']:,} (census)"),
                   f"{word} x/y/z: {vals}; {_smaller_text(c)}", c["reproduced"], c["total"],
                   "census", sensitivity=f"{_WHOLE}: {_smaller_words(whole)} "
                                         f"({_smaller_text(whole)})",
                   data={"tied_columns": c["tied_columns"], "compared": c["compared"]})


def _test_same(err, cols):
    return lambda ev: _equal_verdict(ev, err, cols, None, None)


def _test_below_24(err):
    return lambda ev: _smaller_verdict(ev, "max", err, (4, 5), (2,), (1, 2))


def _test_average(err):
    return lambda ev: _smaller_verdict(ev, "mean", err, (5,), (2, 4), (0, 1, 2))


def _three_equal(ev, readings) -> dict:
    x = {o: ev.census.residuals(o, readings)["max"].reshape(-1, 9) for o in (2, 4, 5)}
    eq24 = tied(x[4][:, None], x[2][None]).all(axis=2)      # (n4, n2)
    eq45 = tied(x[4][:, None], x[5][None]).all(axis=2)      # (n4, n5)
    n = int((eq24.sum(axis=1) * eq45.sum(axis=1)).sum())
    return {"equal": n, "total": len(x[2]) * len(x[4]) * len(x[5])}


def _test_4j(ev) -> Verdict:
    c, whole = _three_equal(ev, "adopted"), _three_equal(ev, "all")
    words = ("equal in every admissible sequence" if c["equal"] == c["total"]
             else count_words(c["equal"], c["total"]))
    parts = []
    for err in ERROR_INDEX:
        parts.append(f"{_ERR_WORD[err]} " + "; ".join(
            f"Option {o} " + "/".join(pi_range(_res(ev, o, "adopted", "max", err)[:, k])
                                      for k in range(3)) for o in (2, 4, 5)))
    return Verdict(words, _combos(ev, (2, 4, 5), "adopted", "triples",
                                  f"{c['total']:,} (census)"),
                   "maxima x/y/z, " + " | ".join(parts) + f"; equal on all three errors and "
                   f"axes in {c['equal']:,} of {c['total']:,}", c["equal"], c["total"],
                   "census",
                   sensitivity=f"{_WHOLE}: {count_words(whole['equal'], whole['total'])}")


# -- claim 5: velocity ------------------------------------------------------------------------
def _vel(ev, option, readings="adopted") -> dict:
    return ev.census.velocity(option, readings)


def _sample_note(v: dict) -> str:
    return (f"{v['n']:,} of {v['size']:,}, " + ("census" if v["count"] == "census" else
                                               f"seeded sample, seed {v['seed']}"))


def _interval(k, n, count):
    return None if count == "census" else wilson(k, n)


def _test_sf(option: int, complete: bool):
    def test(ev) -> Verdict:
        v = _vel(ev, option)
        ok = v["sf_complete"] if complete else ~v["sf_complete"]
        k, n = int(ok.sum()), v["n"]
        whole = _vel(ev, option, "all")
        okw = whole["sf_complete"] if complete else ~whole["sf_complete"]
        census_w = whole["count"] == "census"
        what = "back to 0 after a cycle" if complete else "not back to 0 after a cycle"
        return Verdict(count_words(k, n, v["count"] == "census"),
                       f"{_label(ev, option, 'adopted')} members ({_sample_note(v)})",
                       f"every scale-factor velocity term {what} in {k:,} of {n:,}",
                       k, n, v["count"], _interval(k, n, v["count"]),
                       sensitivity=f"{_WHOLE}: "
                                   f"{count_words(int(okw.sum()), whole['n'], census_w)} "
                                   f"({int(okw.sum()):,} of {whole['n']:,}, "
                                   f"{whole['count']})")
    return test


def _velocity_smaller(ev, k, readings) -> tuple:
    v = {o: _vel(ev, o, readings) for o in (2, 4, 5)}
    c = count_smaller([v[5]["mean"]], [v[2]["mean"], v[4]["mean"]], (k,))
    count = "census" if all(x["count"] == "census" for x in v.values()) else "seeded sample"
    n_min = min(x["n"] for x in v.values())
    return c, v, count, n_min


def _test_velocity_mean(k: int):
    def test(ev) -> Verdict:
        c, v, count, n_min = _velocity_smaller(ev, k, "adopted")
        cw, vw, countw, n_minw = _velocity_smaller(ev, k, "all")
        share = c["reproduced"] / c["total"]
        interval = None if count == "census" else wilson(share * n_min, n_min)
        vals = "; ".join(f"Option {o} {v[o]['mean'][:, k].min():.4g}–"
                         f"{v[o]['mean'][:, k].max():.4g}" for o in (2, 4, 5))
        members = ", ".join(f"{_label(ev, o, 'adopted')}: {_sample_note(v[o])}"
                            for o in (2, 4, 5))
        note = "" if count == "census" else (f"; Wilson 95 % interval "
                                             f"{100 * interval[0]:.1f}–{100 * interval[1]:.1f} "
                                             f"% with the effective sample size {n_min}")
        return Verdict(
            _smaller_words(c, count == "census"), f"combinations of one member each of {members}: "
            f"{c['total']:,}, own frames", f"average |{_VAX[k]} velocity| (g/omega per unit "
            f"error): {vals}; {_smaller_text(c, _VAX)}{note}", c["reproduced"], c["total"],
            count, interval, sensitivity=f"{_WHOLE}: {_smaller_words(cw, countw == 'census')} "
                                         f"({_smaller_text(cw, _VAX)}; {countw})")
    return test


_SECTION4 = ("Section 4's idealisation (unit errors on all gyros, rotation phases only, rate "
             "1), maxima over the positions, own frames")

CLAIMS_4_5 = (
    Claim("4a", "gyro drift: the 32- and 64-position schemes have the same maximum "
          "cumulative residual on x, y and z", "stated", ("drift_same",),
          f"Options 4 and 5, adopted families; {_SECTION4}", _EQUAL_RULE,
          _test_same("drift", (0, 1, 2)),
          short="the 32- and 64-position schemes have equal drift maxima"),
    Claim("4b", "gyro scale factor: the 32- and 64-position schemes have the same maximum "
          "cumulative residual on y and z", "stated", ("scale_same",),
          f"Options 4 and 5, adopted families; {_SECTION4}", _EQUAL_RULE,
          _test_same("scale", (1, 2)),
          short="the 32- and 64-position schemes have equal scale-factor maxima"),
    Claim("4c", "gyro installation: the 32- and 64-position schemes have the same maximum "
          "cumulative residual on x, y and z", "stated", ("install_same",),
          f"Options 4 and 5, adopted families; {_SECTION4}", _EQUAL_RULE,
          _test_same("install", (0, 1, 2)),
          short="the 32- and 64-position schemes have equal installation maxima"),
    Claim("4d", "gyro drift: the maxima of the 32- and 64-position schemes on y and z are "
          "smaller than those of ref. [24] (Option 2)", "stated", ("drift_reduced",),
          f"Options 2, 4 and 5, adopted families; {_SECTION4}", _SMALLER_RULE,
          _test_below_24("drift"),
          short="the drift maxima of the 32- and 64-position schemes on y and z are below ref. "
                "[24]'s"),
    Claim("4e", "gyro scale factor: their maxima on y and z are smaller than those of ref. "
          "[24]", "stated", ("scale_reduced",),
          f"Options 2, 4 and 5, adopted families; {_SECTION4}", _SMALLER_RULE,
          _test_below_24("scale"),
          short="the scale-factor maxima of the 32- and 64-position schemes on y and z are "
                "below ref. [24]'s"),
    Claim("4f", "gyro installation: their maxima on y and z are smaller than those of ref. "
          "[24]", "stated", ("install_reduced",),
          f"Options 2, 4 and 5, adopted families; {_SECTION4}", _SMALLER_RULE,
          _test_below_24("install"),
          short="the installation maxima of the 32- and 64-position schemes on y and z are "
                "below ref. [24]'s"),
    Claim("4g", "gyro drift: the 64-position scheme has the smallest average cumulative "
          "residual (every axis, against Options 2 and 4)", "stated",
          ("drift_average", "average_gyro"),
          "Options 2, 4 and 5, adopted families; averages over the positions, own frames",
          _SMALLER_RULE, _test_average("drift"),
          short="the 64-position scheme has the smallest average drift residual"),
    Claim("4h", "gyro scale factor: the 64-position scheme has the smallest average "
          "cumulative residual (every axis, against Options 2 and 4); the paper states "
          "averages for the gyro drift only", "extension", (),
          "Options 2, 4 and 5, adopted families; averages over the positions, own frames",
          _SMALLER_RULE, _test_average("scale"),
          short="the 64-position scheme has the smallest average scale-factor residual"),
    Claim("4i", "gyro installation: the 64-position scheme has the smallest average "
          "cumulative residual (every axis, against Options 2 and 4); the paper states "
          "averages for the gyro drift only", "extension", (),
          "Options 2, 4 and 5, adopted families; averages over the positions, own frames",
          _SMALLER_RULE, _test_average("install"),
          short="the 64-position scheme has the smallest average installation residual"),
    Claim("4j", "ref. [24], the 32- and the 64-position schemes have the same maximum "
          "cumulative residual for drift, scale factor and installation", "stated",
          ("no_difference",), f"Options 2, 4 and 5, adopted families; {_SECTION4}",
          "equal in every admissible sequence when every triple is tied on every error and "
          "axis; otherwise the count of the triples that are (census)", _test_4j,
          short="ref. [24] and the 32- and 64-position schemes have equal maxima"),
    Claim("5a", "the 32-position scheme (Option 4) modulates the scale-factor error "
          "completely (every scale-factor velocity term back to 0 after a cycle)", "stated",
          ("scale_velocity",), "Option 4, adopted family; Section 5's idealisation (static "
          "base, unit errors, g = 1, rate 1)", "the count of the members (census or seeded "
          "sample with its Wilson interval)", _test_sf(4, True),
          short="the 32-position scheme modulates the scale factor completely"),
    Claim("5b", "the 64-position scheme (Option 5) modulates the scale-factor error "
          "completely", "stated", ("scale_velocity",),
          "Option 5, adopted family; Section 5's idealisation",
          "the count of the members (census or seeded sample with its Wilson interval)",
          _test_sf(5, True), short="the 64-position scheme modulates the scale factor completely"),
    Claim("5c", "ref. [24] (Option 2) does not (the contrast the statement draws)", "stated",
          ("scale_velocity",), "Option 2, adopted family; Section 5's idealisation",
          "the count of the members (census or seeded sample with its Wilson interval)",
          _test_sf(2, False), short="ref. [24] does not modulate the scale factor completely"),
    Claim("5d", "the 64-position scheme has the smallest average cumulative east velocity "
          "error (against Options 2 and 4)", "stated", ("velocity_average",),
          "Options 2, 4 and 5, adopted families; average |east velocity| over the positions, "
          "scale-factor and installation sources, own frames", _SMALLER_RULE,
          _test_velocity_mean(0),
          short="the 64-position scheme has the smallest average east velocity error"),
    Claim("5e", "the 64-position scheme has the smallest average cumulative north velocity "
          "error (against Options 2 and 4)", "stated", ("velocity_average",),
          "Options 2, 4 and 5, adopted families; average |north velocity| over the positions, "
          "scale-factor and installation sources, own frames", _SMALLER_RULE,
          _test_velocity_mean(1),
          short="the 64-position scheme has the smallest average north velocity error"),
)
"""Claims 4 and 5."""
