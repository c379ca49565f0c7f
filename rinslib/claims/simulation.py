"""Claim 6: the simulation (Section 6, Table 6), judged first at the paper's setting.

The paper's setting (:data:`rinslib.claims.PAPER_SETTING`): the catalogue's schemes,
navigation from stop 1, 60 s dwell, the default sensors, 24 h, case b and case a with the
given signs, the exact linear model (:func:`rinslib.studies.envelope.paper_setting`). Beside
it, in this order: the probability over a start stop drawn uniformly over each scheme's
cycle, independently per scheme (every start enumerated, so exact); the worst and the best
sign pattern of case a as bounds, not as configurations (no IMU has a pattern chosen per
scheme and indicator); the calibrated sensors; and the stored envelope per setting (never
averaged over its grid of settings).

A sub-claim holds in one comparison when Option 5's indicator is below ``factor`` times
the other option's, beyond the tie tolerance, in every indicator listed, against every
option listed (:data:`COMPARISONS`).
"""
from __future__ import annotations

import numpy as np

from ..units import INDICATOR_NAMES, indicator_factors
from .claim import PAPER_SETTING, Claim
from .verdicts import Verdict, compare_axes

__all__ = ["COMPARISONS", "CLAIMS_6", "holds", "start_probability", "sign_bounds",
           "setting_words"]

COMPARISONS = {
    "6a": {"text": "Option 5 lowest of the five in every indicator",
           "others": ("option1", "option2", "option3", "option4"),
           "indicators": (0, 1, 2, 3, 4, 5, 6), "factor": 1.0, "key": "lowest"},
    "6b": {"text": "position and velocity errors more than 60 % below Option 1",
           "others": ("option1",), "indicators": (0, 1, 2, 3), "factor": 0.4,
           "key": "pv_60_below_option1"},
    "6c": {"text": "longitude, east velocity and yaw more than 30 % below Option 2",
           "others": ("option2",), "indicators": (1, 2, 6), "factor": 0.7,
           "key": "lon_ve_yaw_30_below_option2"},
    "6d": {"text": "longitude, east velocity and yaw more than 30 % below Option 4",
           "others": ("option4",), "indicators": (1, 2, 6), "factor": 0.7,
           "key": "lon_ve_yaw_30_below_option4"},
}
"""The sub-claims of claim 6: the options compared, the indicators (indices into
:data:`rinslib.units.INDICATORS`), the factor (the claim is ``x_5 < factor * x_other``) and
the key of the stored envelope's shares."""

_F = indicator_factors()
_SHORT = {"lat_m": "latitude", "lon_m": "longitude", "ve_mps": "east velocity",
          "vn_mps": "north velocity", "roll_arcsec": "roll", "pitch_arcsec": "pitch",
          "yaw_arcsec": "yaw"}
_UNIT = {"lat_m": "m", "lon_m": "m", "ve_mps": "m/s", "vn_mps": "m/s", "roll_arcsec": "″",
         "pitch_arcsec": "″", "yaw_arcsec": "″"}


def holds(x5, others, indicators, factor: float) -> bool:
    """Whether ``x5 < factor * x_o`` beyond the tie tolerance in every indicator and option."""
    idx = list(indicators)
    return all(bool((compare_axes(np.asarray(x5)[idx],
                                  factor * np.asarray(xo)[idx]) < 0).all()) for xo in others)


def start_probability(ps, spec: dict, case: str, preset: str = "default") -> float:
    """P(the sub-claim holds) for start stops drawn uniformly and independently per scheme."""
    idx = list(spec["indicators"])
    x5 = ps.values("option5", preset, case)[:, idx]                     # (K5, k)
    prob = np.ones(len(x5))
    for o in spec["others"]:
        xo = spec["factor"] * ps.values(o, preset, case)[:, idx]        # (Ko, k)
        below = (compare_axes(x5[:, None], xo[None]) < 0).all(axis=2)  # (K5, Ko)
        prob *= below.mean(axis=1)
    return float(prob.mean())


def sign_bounds(ps, spec: dict, preset: str = "default", start: int = 1) -> str:
    """What the worst and best sign patterns of case a bound, at one start stop.

    Returns ``"holds for every sign pattern"`` when Option 5's worst is below ``factor``
    times every other option's best (its lower bound) in every indicator, ``"fails for
    every sign pattern"`` when, in some indicator and against some option, Option 5's best
    (its lower bound) is not below ``factor`` times that option's worst, else ``"not
    decided by the sign bounds"`` (the patterns are chosen per scheme and indicator, so
    between the bounds they say nothing).
    """
    idx = list(spec["indicators"])
    k = start - 1
    w5 = ps.values("option5", preset, "a-worst")[k, idx]
    b5 = ps.best_lower("option5", preset)[k, idx]
    every, never = True, False
    for o in spec["others"]:
        wo = spec["factor"] * ps.values(o, preset, "a-worst")[k, idx]
        bo = spec["factor"] * ps.best_lower(o, preset)[k, idx]
        every &= bool((compare_axes(w5, bo) < 0).all())
        never |= bool((compare_axes(b5, wo) >= 0).any())
    if every:
        return "holds for every sign pattern"
    return "fails for every sign pattern" if never else "not decided by the sign bounds"


def setting_words(ok_b: bool, ok_a: bool) -> str:
    """The verdict at the paper's setting from case b and case a (given signs)."""
    if ok_b and ok_a:
        return "holds at the paper's setting"
    if not ok_b and not ok_a:
        return "does not hold at the paper's setting"
    return f"holds at the paper's setting in case {'b' if ok_b else 'a'} only"


def _fmt(name: str, si: float) -> str:
    v = si * _F[INDICATOR_NAMES.index(name)]
    return f"{v:,.0f} {_UNIT[name]}" if abs(v) >= 100 else f"{v:.3g} {_UNIT[name]}"


def _failing(x5, others, spec) -> str:
    """Where the sub-claim fails: indicator, Option 5 against the lowest other (x factor)."""
    out = []
    n = len(spec["indicators"])
    for i in spec["indicators"]:
        name = INDICATOR_NAMES[i]
        lim = min(spec["factor"] * xo[i] for xo in others.values())
        if compare_axes(x5[i], lim) >= 0:
            o = min(others, key=lambda k: others[k][i])
            f = "" if spec["factor"] == 1.0 else f" x {spec['factor']:g}"
            out.append(f"{_SHORT[name]} {_fmt(name, x5[i])} against Option {o[-1]}'s "
                       f"{_fmt(name, others[o][i])}{f}")
    return f"fails in {len(out)} of {n} indicators (" + "; ".join(out) + ")"


def _stored_line(ev, spec) -> str:
    st = ev.stored
    if st is None or st["stale"] or spec["key"] not in st["record"].get("shares", {}):
        return "the stored envelope is missing or stale for the current catalogue"
    cfg = st["record"]["configuration"]

    def spread(by):
        vals = [v for p in by.values() for t in p.values() for v in t.values()]
        here = by.get("default", {}).get("dwell 60", {}).get("b")
        return (f"from {100 * min(vals):.1f} % to {100 * max(vals):.1f} %"
                + ("" if here is None else f", {100 * here:.1f} % at the paper's setting"))

    by = st["record"]["shares"][spec["key"]]["by_setting"]
    every = st["record"].get("shares_all_families", {}).get(spec["key"])
    n = sum(len(t) for p in by.values() for t in p.values())
    return (f"over the stored envelope, one configuration per option drawn from its adopted "
            f"family (seeded sample of {cfg.get('sample')} members x every start stop), per "
            f"setting ({n} settings: presets x {len(cfg['timings'])} timings x case columns) "
            f"{spread(by)}"
            + ("" if every is None else
               f"; with every family equally likely: {spread(every['by_setting'])}")
            + "; per-setting tables: the envelope chapter")


def _test(cid: str):
    spec = COMPARISONS[cid]

    def test(ev) -> Verdict:
        ps = ev.setting
        pr, start = PAPER_SETTING["preset"], PAPER_SETTING["start"]
        x = {c: {o: ps.at_start(o, pr, c, start) for o in ps.options} for c in ("b", "a")}
        oth = {c: {o: x[c][o] for o in spec["others"]} for c in x}
        ok = {c: holds(x[c]["option5"], list(oth[c].values()), spec["indicators"],
                       spec["factor"]) for c in x}
        prob = {c: start_probability(ps, spec, c, pr) for c in x}
        bounds = sign_bounds(ps, spec, pr, start)
        cal = {c: holds(ps.at_start("option5", "calibrated", c, start),
                        [ps.at_start(o, "calibrated", c, start) for o in spec["others"]],
                        spec["indicators"], spec["factor"]) for c in x}
        why = "; ".join(f"case {c}: " + (_failing(x[c]["option5"], oth[c], spec) if not ok[c]
                                         else "holds") for c in x)
        lat = {o: float(x["b"][o][0]) for o in ps.options}
        lat_cal = {o: float(ps.at_start(o, "calibrated", "b", start)[0]) for o in ps.options}
        schuler = {o: ps.cycle_schuler(o) for o in ps.options}
        starts = {o: (float(ps.values(o, pr, "b")[:, 0].min()),
                      float(ps.values(o, pr, "b")[:, 0].max())) for o in ps.options}
        return Verdict(
            setting_words(ok["b"], ok["a"]),
            "the catalogue's Options 1-5 at the paper's setting (stop 1, 60 s dwell, default "
            "sensors, 24 h; exact linear model, case b and case a with the given signs)",
            f"{why}. Over a start stop drawn uniformly over each scheme's cycle (exact): "
            f"{100 * prob['b']:.1f} % in case b, {100 * prob['a']:.1f} % in case a; case a, "
            f"worst and best signs as bounds: {bounds}",
            None, None, "exact",
            sensitivity=f"calibrated sensors at the paper's setting: case b "
                        f"{'holds' if cal['b'] else 'does not hold'}, case a "
                        f"{'holds' if cal['a'] else 'does not hold'}; {_stored_line(ev, spec)}",
            data={"holds": ok, "start_probability": prob, "sign_bounds": bounds,
                  "calibrated": cal, "lat_b": lat, "lat_b_starts": starts,
                  "lat_b_calibrated": lat_cal, "cycle_schuler": schuler})
    return test


_SCOPE = ("the catalogue's Options 1-5 (Option 1 recovered, the others the representatives "
          "of the adopted reconstructions) at the paper's setting; the start stop, the signs, "
          "the calibrated sensors and the envelope's settings beside it")
_RULE = ("holds at the paper's setting when it holds in case b and in case a with the given "
         "signs (exact linear model; a tie is not 'below'); in case X only when in one; "
         "the probability over a uniform start stop is exact (every start enumerated); the "
         "sign patterns bound, they are not a distribution")

CLAIMS_6 = (
    Claim("6a", "the 64-position scheme (Option 5) gives the lowest value of every error "
          "indicator of the simulation", "stated", ("simulation_lowest",), _SCOPE, _RULE,
          _test("6a"),
          short="the 64-position scheme is the lowest in every indicator"),
    Claim("6b", "its position and velocity errors are more than 60 % below Option 1's",
          "stated", ("simulation_60",), _SCOPE, _RULE, _test("6b"),
          short="the 64-position scheme's position and velocity errors are more than 60 % below "
                "Option 1's"),
    Claim("6c", "its longitude, east-velocity and yaw errors are more than 30 % below "
          "Option 2's", "stated", ("simulation_option2", "simulation_30"), _SCOPE, _RULE,
          _test("6c"),
          short="the 64-position scheme's longitude, east-velocity and yaw errors are more than "
                "30 % below Option 2's"),
    Claim("6d", "its longitude, east-velocity and yaw errors are more than 30 % below the "
          "32-position scheme's (Option 4)", "stated", ("simulation_30",), _SCOPE, _RULE,
          _test("6d"),
          short="the 64-position scheme's longitude, east-velocity and yaw errors are more than "
                "30 % below Option 4's"),
)
"""Claim 6."""
