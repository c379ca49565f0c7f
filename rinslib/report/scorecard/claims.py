"""The computation of the claims scorecard (:func:`scorecard`): every row from the library.

See :mod:`rinslib.report.scorecard` for what each claim is computed from.
"""
from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from ...catalogue import get_scheme
from ...closed_forms import ERRORS, unit_error_vector
from ...curves import combine_components, metric_summary
from ...design.families import PERIOD_TWICE, families, family_constraints, readings_of
from ...modulation import residual_components
from ...properties import (compensation_period, cyclic_compensation_period,
                           dwell_balance_period, odd_symmetry_count)
from ...units import DAY, HOUR
from ...velocity import source_vector, velocity_components
from ..schemes import paper_facts
from .words import (EXPERIMENTS, SAMPLE, SEED, STAGES, count_verdict, make_row, percent,
                    thousands)

__all__ = ["scorecard", "clear_scorecard_cache", "scorecard_envelope", "envelope_shares",
           "ENVELOPE_TIMINGS", "ENVELOPE_DT"]

_TOL = 1e-9
_ROLE = {2: "the 16-position scheme of ref. [24] (Option 2)",
         4: "the 32-position scheme (Option 4)", 5: "the 64-position scheme (Option 5)"}
_ERR_WORD = {"drift": "gyro drift", "scale": "scale factor", "install": "installation"}


# -- the family members and their numbers -----------------------------------------------------
def _member_numbers(s) -> dict:
    """Properties, residual and velocity metrics of one scheme (SI / rad; rate 1)."""
    R = residual_components(s)
    rmax, rmean = [], []
    for err in ERRORS:
        m = metric_summary(combine_components(R, unit_error_vector(err)))
        rmax.append(m["max"])
        rmean.append(m["mean"])
    V, _ = velocity_components(s, 1.0, 0.0, 1.0)
    vall = metric_summary(combine_components(V, source_vector("all")))
    sf = [source_vector("gyro_scale") != 0, source_vector("accel_scale") != 0]
    cols = sf[0] | sf[1]
    peak = float(np.abs(V[:, :, cols]).max())
    final = float(np.abs(V[-1][:, cols]).max())
    return {"max_cum_deg": max(math.degrees(v) for v in s.max_cumulative().values()),
            "odd": odd_symmetry_count(s), "period": compensation_period(s),
            "cyclic_period": cyclic_compensation_period(s)[0],
            "dwell_period": dwell_balance_period(s),
            "res_max": np.array(rmax), "res_mean": np.array(rmean),
            "vel_mean": np.asarray(vall["mean"], float),
            "sf_complete": bool(final <= _TOL * max(1.0, peak))}


@lru_cache(maxsize=16)
def _members(option: int, sample, seed: int) -> tuple:
    """``(reading, axis, scheme, numbers)`` of every (sampled) member of an option."""
    out = []
    for fam in families(option, sample=sample, seed=seed):
        for s in fam.schemes:
            out.append((fam.reading, fam.inner_axis, s, _member_numbers(s)))
    return tuple(out)


def _sizes(option: int, readings=None) -> int:
    """Admissible count of an option's families (both axis assignments)."""
    return sum(f.size for f in families(option, sample=1)
               if readings is None or f.reading in readings)


def _pick(members, key, axis=None, readings=None):
    sel = [m for m in members if (axis is None or m[1] == axis)
           and (readings is None or m[0] in readings)]
    return np.array([m[3][key] for m in sel]), sel






def _pi3(v) -> str:
    return "/".join(f"{x / math.pi:.3g}" for x in v)






def _sample_note(sample, seed) -> str:
    return ("every member of every family" if sample is None else
            f"a seeded sample of up to {sample} members per family, seed {seed}")


# -- claims 1-3: scheme properties ------------------------------------------------------------
def _imposed(option: int, test) -> list:
    """Readings of an option whose constraint set imposes a property (``test(cons)``)."""
    return [r for r in readings_of(option) if test(family_constraints(option, r))]


def _property_row(claim, paper, option, members, ok, imposed, what, sample, seed,
                  scope=None):
    """A claim about one option's property, counted over its members.

    ``ok(reading, numbers)`` decides a member; ``imposed`` lists the readings whose
    constraint set imposes the property; ``scope`` names a restriction of the members.
    """
    hits = [bool(ok(r, num)) for r, _, _, num in members]
    n, m = sum(hits), len(members)
    per = {}
    for (r, _, _, _), h in zip(members, hits):
        a, b = per.get(r, (0, 0))
        per[r] = (a + h, b + 1)
    split = "; ".join(f"reading {r}: {a} of {b}" for r, (a, b) in per.items() if r is not None)
    readings = {mm[0] for mm in members}
    by_constraint = bool(readings) and readings <= set(imposed)
    verdict = ("untestable for the paper's own sequence" if by_constraint
               else count_verdict(n, m))
    lead = (f"a constraint of every family of Option {option} (holds by construction): "
            if by_constraint else "")
    ev = f"{lead}{what} in {thousands(n)} of {thousands(m)} members" + (f" ({split})" if split else "")
    of = (f"{thousands(m)} admissible reconstructions of Option {option}"
          + (f" {scope}" if scope else "")
          + f" ({_sample_note(sample, seed)}, of {thousands(_sizes(option, readings))}; both axis "
            "assignments)")
    return make_row(claim, paper, verdict, n, of, ev, n / m)


def _claims_1_3(sample, seed) -> list:
    facts = paper_facts()["schemes"]
    mem = {o: _members(o, sample, seed) for o in (1, 2, 4, 5)}
    rows = []
    o1 = mem[1][0][3]["max_cum_deg"]
    stated = facts["option1"]["max_cumulative_deg"]
    ok1 = abs(o1 - stated) < 1e-6
    rows.append(make_row("1a", f"the traditional 16-position scheme (ref. [20], Option 1) reaches "
                     f"{stated}° of cumulative rotation", "holds" if ok1 else "does not hold",
                     int(ok1), "1 recovered sequence (Option 1)",
                     f"Option 1 (recovered): maximum listed cumulative angle {o1:.0f}°",
                     float(ok1)))
    for claim, o, ref in (("1b", 2, "ref. [24]"), ("1c", 4, "ref. [30]"),
                          ("1d", 5, "the 64-position scheme")):
        bound = facts[f"option{o}"]["max_cumulative_deg"]
        imp = _imposed(o, lambda c, b=bound: c.max_angle_deg is not None and c.max_angle_deg <= b)
        worst = max(m[3]["max_cum_deg"] for m in mem[o])
        rows.append(_property_row(
            claim, f"{ref} (Option {o}) stays within {bound}° of cumulative rotation", o,
            mem[o], lambda r, n, b=bound: n["max_cum_deg"] <= b + 1e-6, imp,
            f"within {bound}° (largest {worst:.0f}°)", sample, seed))
    n16 = facts["option5"]["compensation_every_positions"]

    def div(p):
        return p is not None and n16 % p == 0

    own = {"A": "period", "B": "cyclic_period", "C": "dwell_period"}
    rows.append(_property_row(
        "2a", f"the 64-position scheme compensates the errors fully every {n16} positions "
        "(as each reading formalises it: A aligned blocks from position 1, B at some cut of "
        "the repeated cycle, C dwell orientations per block and the rest over the cycle)", 5,
        mem[5], lambda r, n: div(n[own[r]]), _imposed(5, lambda c: c.block == n16),
        "the reading's own statement met", sample, seed))
    lit = _imposed(5, lambda c: c.block == n16 and c.block_offset == 0
                   and c.block_cancels == "full")
    rest = [m for m in mem[5] if m[0] not in lit]
    rows.append(_property_row(
        "2b", f"... counted from position 1: every aligned {n16}-block cancels the drift, "
        "scale-factor and installation terms", 5, rest, lambda r, n: div(n["period"]), lit,
        f"aligned {n16}-blocks cancel", sample, seed,
        scope=f"under the readings that do not impose it (reading {', '.join(lit)} does)"))
    ratio = facts["option4"]["rotation_period_vs_option5_compensation_period"]
    twice = [r for r in readings_of(4) if r == "twice"]
    free = [m for m in mem[4] if m[0] not in twice]
    rows.append(_property_row(
        "2c", f"the rotation period of the 32-position scheme is {ratio} times the "
        "64-position scheme's (Section 5)", 4, free,
        lambda r, n: n["cyclic_period"] == ratio * n16, twice,
        f"smallest compensation period over all cuts = {ratio * n16} positions", sample, seed,
        scope=f"under the reading that does not impose it (reading 'twice' imposes "
              f"{PERIOD_TWICE})"))
    for claim, o, ref in (("3a", 5, "the 64-position scheme"), ("3b", 2, "ref. [24]"),
                          ("3c", 4, "ref. [30]")):
        k = facts[f"option{o}"]["odd_symmetry"]
        imp = _imposed(o, lambda c, k=k: c.odd_min == k and c.odd_max == k)
        rows.append(_property_row(
            claim, f"{ref} (Option {o}) has {k} odd-symmetric relations", o, mem[o],
            lambda r, n, k=k: n["odd"] == k, imp,
            f"{k} relations (the project's definition, half-width N/8; the paper gives none)",
            sample, seed))
    return rows


# -- claims 4-5: residual and velocity metrics over combinations of members --------------------
def _ax(sel, option):
    """The axis assignment of ``option`` in a selection (None: either)."""
    return None if sel is None else sel[option]


def _less(a, b):
    """a < b strictly (beyond the tie tolerance), elementwise with broadcasting."""
    return a < b - _TOL * np.maximum(1.0, np.abs(b))


def _combo_row(claim, paper, count, of_what, detail, sample, seed):
    """A claim about several options, counted over combinations of their members.

    ``count(sel)`` returns (holds, combinations) for the members of each option under the
    axis assignment ``sel[option]`` (``sel`` None: either assignment, independently per
    option, as the families carry them).
    """
    n, m = count(None)
    cat = {o: get_scheme(f"option{o}").inner_axis for o in (2, 4, 5)}
    a, b = count(cat)
    axes = ", ".join(f"{o} {ax}" for o, ax in cat.items())
    of = (f"{thousands(m)} admissible reconstructions ({of_what}, each option under either "
          f"axis assignment; {_sample_note(sample, seed)})")
    return make_row(claim, paper, count_verdict(n, m), n, of,
                    f"with the catalogue's axis assignments (Options {axes}): "
                    f"{thousands(a)} of {thousands(b)}; {detail}", n / m)


def _catalogue_numbers(options) -> dict:
    return {o: _member_numbers(get_scheme(f"option{o}")) for o in options}


def _claims_4_5(sample, seed) -> list:
    mem = {o: _members(o, sample, seed) for o in (2, 4, 5)}
    cat = _catalogue_numbers((2, 4, 5))
    rows = []
    letters = iter("abcdefghi")
    for e, err in enumerate(ERRORS):
        def count(ax, e=e):
            x4 = _pick(mem[4], "res_max", _ax(ax, 4))[0][:, e]
            x5 = _pick(mem[5], "res_max", _ax(ax, 5))[0][:, e]
            eq = np.isclose(x4[:, None], x5[None], rtol=_TOL, atol=_TOL).all(-1)
            return int(eq.sum()), eq.size
        rows.append(_combo_row(
            f"4{next(letters)}", f"{_ERR_WORD[err]}: the 32- and 64-position schemes have "
            "the same maximum cumulative residual (x, y, z)", count,
            "pairs of an Option 4 and an Option 5 member",
            f"catalogue Options 4 / 5: max x/y/z = {_pi3(cat[4]['res_max'][e])} / "
            f"{_pi3(cat[5]['res_max'][e])} (pi units)", sample, seed))
    for e, err in enumerate(ERRORS):
        def count(ax, e=e):
            x2 = _pick(mem[2], "res_max", _ax(ax, 2))[0][:, e, 1:]
            c = [_less(_pick(mem[o], "res_max", _ax(ax, o))[0][None, :, e, 1:], x2[:, None]).all(-1)
                 .sum(1) for o in (4, 5)]
            return int((c[0] * c[1]).sum()), len(x2) * _cnt(mem[4], _ax(ax, 4)) * _cnt(mem[5], _ax(ax, 5))
        rows.append(_combo_row(
            f"4{next(letters)}", f"{_ERR_WORD[err]}: their maxima on y and z are smaller "
            f"than those of {_ROLE[2]}", count, "triples of an Option 2, 4 and 5 member",
            f"catalogue Options 2 / 4 / 5: max x/y/z = {_pi3(cat[2]['res_max'][e])} / "
            f"{_pi3(cat[4]['res_max'][e])} / {_pi3(cat[5]['res_max'][e])} (pi units)",
            sample, seed))
    for e, err in enumerate(ERRORS):
        def count(ax, e=e):
            x5 = _pick(mem[5], "res_mean", _ax(ax, 5))[0][:, e]
            c = [_less(x5[:, None], _pick(mem[o], "res_mean", _ax(ax, o))[0][None, :, e]).all(-1)
                 .sum(1) for o in (2, 4)]
            return int((c[0] * c[1]).sum()), len(x5) * _cnt(mem[2], _ax(ax, 2)) * _cnt(mem[4], _ax(ax, 4))
        rows.append(_combo_row(
            f"4{next(letters)}", f"{_ERR_WORD[err]}: the 64-position scheme has the "
            "smallest average cumulative residual (every axis, against Options 2 and 4)",
            count, "triples of an Option 2, 4 and 5 member; average = mean |phi| over the "
            "positions", f"catalogue Options 2 / 4 / 5: mean x/y/z = "
            f"{_pi3(cat[2]['res_mean'][e])} / {_pi3(cat[4]['res_mean'][e])} / "
            f"{_pi3(cat[5]['res_mean'][e])} (pi units)", sample, seed))
    for claim, o in (("5a", 4), ("5b", 5)):
        rows.append(_property_row(
            claim, f"{_ROLE[o]} modulates the scale-factor error completely (velocity back "
            "to 0 after a cycle, every gyro and accelerometer scale-factor component)", o,
            mem[o], lambda r, n: n["sf_complete"], [], "back to 0 after a cycle", sample, seed))
    rows.append(_property_row(
        "5c", f"{_ROLE[2]} does not (the contrast the statement draws)", 2, mem[2],
        lambda r, n: not n["sf_complete"], [], "not back to 0 after a cycle", sample, seed))
    for k, name in enumerate(("east", "north")):
        def count(ax, k=k):
            v5 = _pick(mem[5], "vel_mean", _ax(ax, 5))[0][:, k]
            c = [_less(v5[:, None], _pick(mem[o], "vel_mean", _ax(ax, o))[0][None, :, k]).sum(1)
                 for o in (2, 4)]
            return int((c[0] * c[1]).sum()), len(v5) * _cnt(mem[2], _ax(ax, 2)) * _cnt(mem[4], _ax(ax, 4))
        rows.append(_combo_row(
            f"5{'de'[k]}", f"the 64-position scheme has the smallest average cumulative "
            f"{name} velocity error (against Options 2 and 4)", count,
            "triples of an Option 2, 4 and 5 member; average = mean |dv| over the positions, "
            "scale-factor and installation sources", "catalogue Options 2 / 4 / 5: "
            + " / ".join(f"{cat[o]['vel_mean'][k]:.4g}" for o in (2, 4, 5)) + " g/omega",
            sample, seed))
    return rows


def _cnt(members, axis) -> int:
    return sum(1 for m in members if axis is None or m[1] == axis)


_CLAIM6 = (("6a", "lowest"), ("6b", "pv_60_below_option1"),
           ("6c", "lon_ve_yaw_30_below_option2"), ("6d", "lon_ve_yaw_30_below_option4"))


ENVELOPE_TIMINGS = (("dwell", 60.0),)
"""The timing of the scorecard's envelope (the default 60 s dwell)."""
ENVELOPE_DT = 60.0
"""Output step (s) of the scorecard's envelope."""


@lru_cache(maxsize=1)
def scorecard_envelope():
    """The reduced envelope of claim 6 when no current stored one exists (cached).

    Reduced so that the scorecard takes seconds: the catalogue's representative of each
    option (not the whole families), every cyclic start, the sign patterns of case a (given,
    worst, best) and case b, both presets of :data:`rinslib.envelope.evaluate.PRESETS`, the
    timing :data:`ENVELOPE_TIMINGS` and the output step :data:`ENVELOPE_DT`; the envelope
    chapter evaluates the full one.

    Returns
    -------
    rinslib.envelope.evaluate.Envelope
        :func:`rinslib.envelope.evaluate.evaluate_envelope` of that configuration.
    """
    from ...catalogue import OPTIONS
    from ...envelope.evaluate import CASES, PRESETS, evaluate_envelope

    members = {o: [("catalogue", 1.0, get_scheme(o))] for o in OPTIONS}
    return evaluate_envelope(OPTIONS, families=members, presets=PRESETS,
                             timings=ENVELOPE_TIMINGS, cases=CASES, dt=ENVELOPE_DT)


def _timings(timings) -> str:
    """``[["dwell", 10], ["cycle", 1280]]`` -> ``"equal dwell 10 s; equal cycle 1280 s"``."""
    groups: dict = {}
    for mode, value in timings:
        groups.setdefault(mode, []).append(f"{float(value):g}")
    return "; ".join(f"equal {m} {', '.join(v)} s" for m, v in groups.items())


@lru_cache(maxsize=1)
def envelope_shares() -> dict:
    """The shares of claim 6's sub-claims, and what they are counted over.

    The stored full envelope (:func:`rinslib.envelope.results.load_results`,
    ``data/results/envelope_shares.json``) when it exists and was computed for the current
    catalogue (:func:`rinslib.envelope.results.stale` empty); otherwise the reduced envelope
    of :func:`scorecard_envelope`, evaluated here. Cached for the process.

    Returns
    -------
    dict
        ``shares`` (:func:`rinslib.envelope.claims.claim_shares` form: sub-claim key ->
        ``text``, ``share``, ``by_preset``, ``by_case``), ``of`` (one line: what the shares
        are counted over), ``source`` (``"stored"`` or ``"reduced"``).
    """
    from ...envelope.claims import claim_shares
    from ...envelope.results import SHARES_FILE, load_results, stale

    try:
        rec = load_results(SHARES_FILE)
    except (FileNotFoundError, ValueError):
        rec = None
    if rec is not None and not stale(rec) and all(k in rec.get("shares", {}) for _, k in _CLAIM6):
        cfg = rec["configuration"]
        sample = cfg.get("sample")
        fam = ("every member of each reconstruction family" if sample is None else
               f"each reconstruction family's seeded sample of up to {sample} members (seed "
               f"{cfg.get('seed')})")
        of = (f"the envelope of {thousands(rec['configs'])} indicator sets stored in "
              f"data/results/{SHARES_FILE}: {fam} x every cyclic start x case a with the "
              f"given, the worst and the best error signs, and case b x presets "
              f"{' and '.join(cfg['presets'])} x {len(cfg['timings'])} turntable timings "
              f"({_timings(cfg['timings'])}); {cfg.get('hours', DAY / HOUR):g} h")
        return {"shares": rec["shares"], "of": of, "source": "stored"}
    env = scorecard_envelope()
    timing = ", ".join(f"{v:g} s {m}" for m, v in ENVELOPE_TIMINGS)
    of = (f"an envelope of {thousands(env.n_configs)} indicator sets, reduced to the "
          f"catalogue's Options 1-5 (not their families): every cyclic start x case a with "
          f"the given, the worst and the best error signs, and case b x presets "
          f"{' and '.join(env.presets)}; {timing}, {env.settings['hours']:g} h, output step "
          f"{ENVELOPE_DT:g} s")
    return {"shares": claim_shares(env), "of": of, "source": "reduced"}


def _claim_6() -> list:
    """Claim 6 from the shares of the envelope (:func:`envelope_shares`)."""
    got = envelope_shares()
    rows = []
    for claim, key in _CLAIM6:
        sh = got["shares"][key]
        share = float(sh["share"])
        ev = ("by preset " + ", ".join(f"{k} {percent(v)} %" for k, v in sh["by_preset"].items())
              + "; by case " + ", ".join(f"{k} {percent(v)} %" for k, v in sh["by_case"].items()))
        rows.append(make_row(claim, f"simulation (50 Monte Carlo runs): {sh['text']}",
                             f"holds in {percent(share)} % of the envelope", share, got["of"],
                             ev, share))
    return rows


def _claim_7(experiments, seed) -> list:
    from ...experiment import CLAIM_INDICATORS, rankings
    from ...sensor_presets import lab_turntable
    from ...units import INDICATOR_NAMES

    r = rankings("lab", experiments=experiments, seed=seed, turntable=lab_turntable())
    st = r.settings
    names = {"lon_m": "longitude", "ve_mps": "east velocity", "vn_mps": "north velocity",
             "yaw_arcsec": "yaw"}
    words = [names.get(k, k) for k in CLAIM_INDICATORS]
    four = ", ".join(words[:-1]) + " and " + words[-1]
    setup = (f"{thousands(r.experiments)} emulated experiments, one run per scheme (sensor preset "
             f"{st.get('errors')!r}, {st.get('align_minutes'):g} min alignment, "
             f"{st.get('hours'):g} h, the laboratory turntable; seed {r.seed})")
    rows = [make_row("7a", f"the 64-position scheme has the lowest {four} errors in the paper's "
                 "24 h laboratory test (its Table 7)", "cannot be checked: data not public",
                 None, "the paper's measured data (not public)",
                 "one run per scheme; the measured numbers were lost from the public copy and "
                 "the data are not public", None)]
    for claim, v, what in (("7b", "reconstructed", "the catalogue's Options 1-5"),
                           ("7c", "null", f"one scheme ({st.get('null_scheme')}) five times: "
                                          "the null hypothesis that all five perform alike")):
        share = float(r.claim[v])
        idx = [INDICATOR_NAMES.index(k) for k in CLAIM_INDICATORS]
        per = ", ".join(f"{names.get(k, k)} {percent(float(r.lowest[v][i, 4]))} %"
                        for k, i in zip(CLAIM_INDICATORS, idx))
        joint = " / ".join(percent(float(x)) for x in r.joint[v])
        paper = (f"an emulated one-run-per-scheme experiment shows Option 5 lowest in {four}"
                 + (" (the reconstructions)" if v == "reconstructed" else
                    " by chance (the null hypothesis)"))
        se = 100.0 * float(r.stderr(share))
        rows.append(make_row(claim, paper, f"holds in {percent(share)} % of the emulated experiments",
                         int(round(share * r.experiments)), f"{setup}; {what}",
                         f"standard error {se:.1f} %; Option 5 lowest per indicator: {per}; "
                         f"lowest in all four, Options 1-5: {joint} %", share))
    rows.append(_claim_7_families(experiments, seed, four, setup))
    return rows


def _claim_7_families(experiments, seed, four, setup) -> dict:
    """7d: the representative of each Option 5 reading in Option 5's place (catalogue axis)."""
    from ...experiment import candidate_rankings
    from ...sensor_presets import lab_turntable

    axis = get_scheme("option5").inner_axis
    fams = [f for f in families(5, sample=1) if f.inner_axis == axis]
    c = candidate_rankings([f.representative for f in fams], "lab", experiments=experiments,
                           seed=seed, turntable=lab_turntable())
    joint = [float(x) for x in c["joint"]]
    share = float(np.mean(joint))  # the readings weighted equally
    per = ", ".join(f"reading {f.reading} {percent(j)} %" for f, j in zip(fams, joint))
    return make_row("7d", f"... with Option 5's place taken by the representative of each "
                    f"reading of its stated properties (Option 5 lowest in {four})",
                    f"holds in {percent(share)} % of the emulated experiments",
                    int(round(share * len(fams) * experiments)),
                    f"{setup}, for each of {len(fams)} Option 5 representatives (readings "
                    f"{', '.join(f.reading for f in fams)}, inner axis {fams[0].inner_axis}) "
                    "beside the catalogue's Options 1-4; readings weighted equally",
                    f"Option 5 lowest in all four: {per}", share)


_CACHE: dict = {}


def scorecard(sample: int | None = SAMPLE, seed: int = SEED, experiments: int = EXPERIMENTS,
              progress=None) -> list[dict]:
    """The claims scorecard: one row per sub-claim of the paper's seven claims.

    Parameters
    ----------
    sample : int or None
        Members per reconstruction family (a seeded sample,
        :func:`rinslib.design.families.family`); ``None``: every member (minutes).
    seed : int
        Seed (>= 0) of the family samples and of the emulated experiments.
    experiments : int
        Emulated one-run-per-scheme experiments per variant (claim 7, >= 1).
    progress : callable, optional
        ``progress(done, total)`` in stages (:data:`STAGES`): before each stage and at the
        end (not called when the rows come from the process cache).

    Returns
    -------
    list of dict
        One row per sub-claim (``"1a"``, ``"1b"``, ...): the keys of :data:`KEYS` --
        ``claim``, ``paper`` (the statement, short), ``verdict`` (the words of
        :data:`VERDICT_PATTERNS`), ``holds_in`` (count, or None), ``of`` (out of what),
        ``evidence`` (the numbers, one line), ``chapter`` (book doc name) -- and ``share``
        (``holds_in`` as a fraction, or None). Copies: changing them does not change the
        cache.

    Raises
    ------
    ValueError
        For a ``sample`` < 1, a negative ``seed`` or ``experiments`` < 1.
    """
    from ...validation import nonnegative_integer, positive_integer

    if sample is not None:
        sample = positive_integer(sample, "sample")
    seed = nonnegative_integer(seed, "seed")
    experiments = positive_integer(experiments, "experiments")
    key = (sample, seed, experiments)
    if key not in _CACHE:
        rows = []
        for k, (stage, build) in enumerate((
                (STAGES[0], lambda: _claims_1_3(sample, seed)),
                (STAGES[1], lambda: _claims_4_5(sample, seed)),
                (STAGES[2], _claim_6),
                (STAGES[3], lambda: _claim_7(experiments, seed)))):
            if progress is not None:
                progress(k, len(STAGES))
            rows += build()
        if progress is not None:
            progress(len(STAGES), len(STAGES))
        _CACHE[key] = tuple(rows)
    return [dict(r) for r in _CACHE[key]]




def clear_scorecard_cache() -> None:
    """Forget the scorecard and the member numbers computed in this process.

    Returns
    -------
    None
    """
    _CACHE.clear()
    _members.cache_clear()
    envelope_shares.cache_clear()
    scorecard_envelope.cache_clear()
