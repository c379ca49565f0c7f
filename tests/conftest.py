"""The test tiers.

Two markers (registered in ``pyproject.toml``) split the suite:

* ``slow``: a test that takes more than about 2 s on an idle 2-core machine, and the
  cases of a broad table beyond its representative ones (:func:`representative`);
* ``nb``: every notebook cell that nbval collects (``--nbval``), marked here at collection.

``make test-fast`` runs ``pytest tests -m "not slow and not nb"`` (the unit tier: pull
requests and the edit-test loop); ``make test`` runs everything, the notebooks under nbval
included. ``benchmarks/bench_book.py`` times each tier.
"""
from __future__ import annotations

import pytest
from _pytest.mark.structures import ParameterSet


def pytest_collection_modifyitems(config, items):
    """Mark every cell that nbval collected ``nb``."""
    for item in items:
        if item.path.suffix == ".ipynb":
            item.add_marker(pytest.mark.nb)


def representative(cases, every=4, key=None, slow=None, one_arg=False, ids=None):
    """The cases of a broad table, a representative subset of them in the fast tier.

    The fast tier runs every ``every``-th case and the first case of each class of input
    (``key(case)``, e.g. the command and the expected outcome); the other cases, and those
    that are expensive themselves (``slow(case)``), are marked ``slow`` and run in the full
    suite only. Use it as the argument list of ``pytest.mark.parametrize``; the order and
    ids of the cases are unchanged.

    Parameters
    ----------
    cases : sequence
        The table: tuples (one per case, as ``parametrize`` takes them), single values, or
        ``pytest.param(...)`` objects (their marks and id are kept).
    every : int
        One case in ``every`` is kept in the fast tier besides the first of each class.
    key : callable, optional
        The class of a case, given the case as the table holds it (the values of a
        ``pytest.param``); each class keeps its first case in the fast tier.
    slow : callable or collection of str, optional
        The cases that take more than about 2 s, marked ``slow`` whatever ``every`` and
        ``key`` say: a predicate called like ``key``, or the ids of those cases.
    one_arg : bool
        True when ``parametrize`` has one argument name: each case is one value, even a
        tuple.
    ids : sequence of str, optional
        The ids of the cases (instead of ``parametrize``'s ``ids=``).

    Returns
    -------
    list of ParameterSet
        ``pytest.param`` objects, those outside the subset marked ``slow``.
    """
    if not isinstance(every, int) or every < 1:
        raise ValueError(f"representative: every={every!r} must be a positive integer")
    if ids is not None and len(ids) != len(cases):
        raise ValueError(f"representative: {len(ids)} ids for {len(cases)} cases")
    slow_ids = None if slow is None or callable(slow) else set(slow)
    seen = set()
    out = []
    for index, case in enumerate(cases):
        if isinstance(case, ParameterSet):
            values, marks, case_id = case.values, list(case.marks), case.id
            arg = values[0] if one_arg else values
        else:
            values = case if isinstance(case, tuple) and not one_arg else (case,)
            marks, case_id, arg = [], None, case
        if ids is not None:
            case_id = ids[index]
        kept = index % every == 0
        if key is not None and key(arg) not in seen:
            seen.add(key(arg))
            kept = True
        expensive = (case_id in slow_ids) if slow_ids is not None else \
            (slow is not None and slow(arg))
        if not kept or expensive:
            marks.append(pytest.mark.slow)
        out.append(pytest.param(*values, marks=marks, id=case_id))
    return out


def _synthetic_monte_carlo(scale):
    """``{"optionK": MonteCarloResult}`` with synthetic outputs: option k's errors are
    ``scale[k] * (1 + 1 % noise)`` (5 runs, 0.01 h at 20 Hz, perfect sensors, seed 0)."""
    import numpy as np

    from rinslib.catalogue import get_scheme
    from rinslib.montecarlo import MonteCarloResult, SimConfig
    from rinslib.sensors import SensorErrors

    perfect = SensorErrors.from_preset("perfect")
    res = {}
    rng = np.random.default_rng(0)
    for k, f in scale.items():
        cfg = SimConfig(get_scheme(f"option{k}"), hours=0.01, imu_rate=20)
        out = f * (1 + 0.01 * rng.standard_normal((5, cfg.n_out, 7)))
        res[f"option{k}"] = MonteCarloResult(cfg, perfect, "a", 0, out, cfg.times)
    return res


@pytest.fixture
def synthetic_monte_carlo():
    """A factory of synthetic Monte Carlo results per option (:func:`_synthetic_monte_carlo`)."""
    return _synthetic_monte_carlo
