"""Claim 7: the laboratory experiment (Section 7, Table 7), and its emulation.

The measured data are not public (7a). The emulation (7b) runs many one-run-per-scheme
experiments at the paper's setting of the laboratory (the ``lab`` sensor preset with its
turn-on spread, bias instability and noise, a 15 min alignment, 24 h, stop 1, 60 s dwell;
:func:`rinslib.studies.experiment.claim7_rankings`) and counts how often Option 5 comes out
lowest in the four indicators the paper names. Against it stands the null hypothesis that
the five schemes perform alike (one scheme in every slot), pooled over its five slots and
computed at the same setting; the two are compared by a test and a likelihood ratio
(:func:`rinslib.claims.verdicts.null_test`). The null is the yardstick, not a claim.
"""
from __future__ import annotations

from .claim import Claim
from .verdicts import Verdict, null_test

__all__ = ["CLAIMS_7", "null_comparison"]

_FOUR = "longitude, east and north velocity and yaw"


def null_comparison(r, slot: int = 4) -> dict:
    """:func:`rinslib.claims.verdicts.null_test` of one slot of a ranking against its null.

    Parameters
    ----------
    r : rinslib.experiment.Rankings
        With the ``reconstructed`` and ``null`` variants, same experiments.
    slot : int
        The candidate's slot (4: Option 5).

    Returns
    -------
    dict
        As :func:`rinslib.claims.verdicts.null_test`, plus ``experiments``.
    """
    n = r.experiments
    k = float(r.joint["reconstructed"][slot]) * n
    pooled = float(sum(r.joint["null"])) / len(r.joint["null"])
    out = null_test(k, n, pooled, n, slots=len(r.joint["null"]))
    out["experiments"] = n
    return out


def _pct(x: float) -> str:
    return f"{100 * x:.1f}"


def _test_7a(ev) -> Verdict:
    return Verdict("cannot be checked: data not public", "the paper's measured data",
                   "one run per scheme; the measured numbers were lost from the public copy "
                   "and the data are not public")


def _test_7b(ev) -> Verdict:
    r = ev.rankings
    t = null_comparison(r)
    st = r.settings
    lr = t["likelihood_ratio"]
    reps = ev.reading_rankings
    per = ", ".join(f"reading {rd} {_pct(j)} %" for rd, j in zip(reps["readings"], reps["joint"]))
    return Verdict(
        f"holds in {_pct(t['p'])} % of the emulated experiments, {t['relation']} under the "
        "null hypothesis",
        f"{r.experiments:,} emulated experiments, one run per scheme, of the catalogue's "
        f"Options 1-5 at the laboratory's setting (sensor preset {st.get('errors')!r}, "
        f"{st.get('align_minutes'):g} min alignment, {st.get('hours'):g} h, stop 1, "
        f"{ev.lab_dwell:g} s dwell; seed {r.seed}); the null hypothesis: one scheme "
        f"({st.get('null_scheme')}) in all five slots, pooled over the slots, same setting",
        f"Option 5 lowest in all of {_FOUR}: {_pct(t['p'])} % (95 % interval "
        f"{_pct(t['p_interval'][0])}-{_pct(t['p_interval'][1])} %); under the null "
        f"{_pct(t['p0'])} % ({_pct(t['p0_interval'][0])}-{_pct(t['p0_interval'][1])} %); "
        f"two-proportion z-test p = {t['p_value']:.2g}; likelihood ratio of one such "
        f"ranking, reconstructions against the null, "
        + ("undefined" if lr is None else f"{lr:.2f}"),
        t["p"], None, "seeded sample", t["p_interval"],
        sensitivity=f"with Option 5's place taken by the representative of each reading "
                    f"({reps['experiments']:,} experiments each): {per}",
        data=t)


CLAIMS_7 = (
    Claim("7a", "in the 24 h laboratory test the 64-position scheme has the lowest "
          "longitude, east and north velocity and yaw errors (its Table 7)", "stated",
          ("experiment",), "the paper's measured data", "cannot be checked: the data are "
          "not public", _test_7a,
          short="the 64-position scheme is the lowest in the measured Table 7"),
    Claim("7b", "... as an emulated one-run-per-scheme experiment shows it (Option 5 lowest "
          f"in all of {_FOUR})", "stated", ("experiment",),
          "the catalogue's Options 1-5, emulated laboratory runs (assumed lab IMU and "
          "turntable timing)", "the share of the emulated experiments (seeded; Wilson "
          "interval) and its relation to the null hypothesis at the same setting: as often "
          "as when the two-sided two-proportion z-test gives p >= 0.05, otherwise more or "
          "less often", _test_7b,
          short="the 64-position scheme comes out lowest in the four named indicators of an "
                "emulated experiment"),
)
"""Claim 7."""
