"""The simulation at the paper's setting, and the stored envelope as per-setting tables.

**The paper's setting** (:data:`rinslib.claims.PAPER_SETTING`): navigation from stop 1,
60 s dwell, the default sensors, 24 h, case b and case a with the given signs, the
catalogue's schemes (the recovered Option 1 and the representatives of the adopted
reconstruction families). :func:`paper_setting` evaluates the exact linear model there for
every start stop of each scheme (so that a start stop drawn uniformly over the cycle is a
stated distribution with an exact probability), for the default and the calibrated sensor
presets, with the worst and the best sign pattern of case a as bounds
(:func:`rinslib.envelope.evaluate_envelope`: 10 deg/s, 10 deg/s^2, output step
:data:`PAPER_DT`). One evaluation serves the scorecard, the envelope chapter and the
introduction's answer (cached for the process).

**The stored envelope** (``data/results/envelope_shares.json``, :func:`stored_envelope`):
the families' seeded samples over six timings and two presets. Its shares are kept per
setting (preset x timing x case column) and never averaged over the grid of settings.
"""
from __future__ import annotations

from dataclasses import dataclass
import numpy as np

from ..catalogue import OPTIONS, get_scheme
from ..turntable import Trajectory, Turntable
from ..units import SCHULER_PERIOD_S

__all__ = ["PAPER_DT", "PaperSetting", "paper_setting", "stored_envelope", "setting_extremes",
           "clear_envelope_cache"]

PAPER_DT = 60.0
"""Output step (s) of the evaluation at the paper's setting (the maximum over 24 h differs
from a 10 s step by less than 0.05 %)."""
_PAPER_PRESETS = ("default", "calibrated")
"""The sensor presets evaluated: the paper's setting (``default``) and the calibrated
sensitivity."""


def _cycle_schuler_ratio(scheme, dwell: float = 60.0) -> float:
    """The cycle time of a scheme at a dwell, in Schuler periods (84.4 min)."""
    return Trajectory(scheme, Turntable().with_dwell(dwell)).cycle_time / SCHULER_PERIOD_S


@dataclass(frozen=True)
class PaperSetting:
    """The indicators of the catalogue's schemes at the paper's setting, every start stop, from
    one ``envelope`` evaluation (60 s dwell; presets ``default``, ``calibrated``; case columns
    ``a``, ``a-worst``, ``a-best``, ``b``).
    """

    envelope: object

    @property
    def options(self) -> tuple:
        """The options (``"option1"`` .. ``"option5"``)."""
        return self.envelope.options

    def values(self, option: str, preset: str = "default", case: str = "b") -> np.ndarray:
        """(K, 7) SI indicators of an option over its start stops 1..K."""
        e = self.envelope
        return e.values[option][:, e.presets.index(preset), 0, e.cases.index(case)]

    def at_start(self, option: str, preset: str = "default", case: str = "b",
                 start: int = 1) -> np.ndarray:
        """(7,) SI indicators at one start stop (default stop 1, the paper's)."""
        return self.values(option, preset, case)[start - 1]

    def best_lower(self, option: str, preset: str = "default") -> np.ndarray:
        """(K, 7) lower bounds of the best sign pattern (the best minus its error bound)."""
        e = self.envelope
        p = e.presets.index(preset)
        return self.values(option, preset, "a-best") - e.best_gap[option][:, p, 0]

    def scheme(self, option: str):
        """The catalogue scheme evaluated for an option."""
        return next(iter(self.envelope.schemes[option].values()))

    def cycle_schuler(self, option: str) -> float:
        """The cycle time of an option's scheme at the 60 s dwell, in Schuler periods."""
        return _cycle_schuler_ratio(self.scheme(option), 60.0)

    @property
    def settings(self) -> dict:
        """``hours``, ``dt`` and the sign-pattern settings of the evaluation."""
        return dict(self.envelope.settings)


_SETTINGS: dict = {}


def paper_setting(presets=_PAPER_PRESETS, progress=None) -> PaperSetting:
    """The evaluation at the paper's setting, every start stop (module docstring; cached for the
    process; ``progress(done, total)`` in schemes when computed).
    """
    from ..envelope import evaluate_envelope

    key = tuple(presets)
    if key not in _SETTINGS:
        members = {o: [("catalogue", 1.0, get_scheme(o))] for o in OPTIONS}
        _SETTINGS[key] = PaperSetting(evaluate_envelope(
            OPTIONS, families=members, presets=key, timings=(("dwell", 60.0),),
            cases=("a", "b"), dt=PAPER_DT, progress=progress))
    return _SETTINGS[key]


def stored_envelope():
    """The stored envelope: ``record`` (the JSON), ``stale`` (differences with the current
    catalogue; empty when current) and ``envelope``; None when there is none.
    """
    from ..envelope.results import SHARES_FILE, StoredEnvelope, load_results, catalogue_differences

    try:
        rec = load_results(SHARES_FILE)
    except (FileNotFoundError, ValueError):
        return None
    return {"record": rec, "stale": catalogue_differences(rec), "envelope": StoredEnvelope(rec)}


def setting_extremes(by_setting: dict) -> dict:
    """The lowest and highest per-setting probability of a stored sub-claim: ``settings`` (count),
    ``low``, ``high`` as ``(value, [(preset, timing, case), ...])`` with every tied setting.
    """
    from ..ties import tied

    cells = [(x, (p, t, c)) for p, pt in by_setting.items() for t, tc in pt.items()
             for c, x in tc.items()]
    vals = [x for x, _ in cells]
    out = {"settings": len(cells)}
    for key, v in (("low", min(vals)), ("high", max(vals))):
        out[key] = (v, [w for x, w in cells if tied(x, v, atol=1e-15)])
    return out


def clear_envelope_cache() -> None:
    """Forget the evaluation at the paper's setting computed in this process."""
    _SETTINGS.clear()
