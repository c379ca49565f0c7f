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


def representative(cases, every=4, key=None, slow=None, one_arg=False):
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
    slow : callable, optional
        True for a case that takes more than about 2 s: marked ``slow`` whatever ``every``
        and ``key`` say. Called like ``key``.
    one_arg : bool
        True when ``parametrize`` has one argument name: each case is one value, even a
        tuple.

    Returns
    -------
    list of ParameterSet
        ``pytest.param`` objects, those outside the subset marked ``slow``.
    """
    if not isinstance(every, int) or every < 1:
        raise ValueError(f"representative: every={every!r} must be a positive integer")
    seen = set()
    out = []
    for index, case in enumerate(cases):
        if isinstance(case, ParameterSet):
            values, marks, case_id = case.values, list(case.marks), case.id
            arg = values[0] if one_arg else values
        else:
            values = case if isinstance(case, tuple) and not one_arg else (case,)
            marks, case_id, arg = [], None, case
        kept = index % every == 0
        if key is not None and key(arg) not in seen:
            seen.add(key(arg))
            kept = True
        if not kept or (slow is not None and slow(arg)):
            marks.append(pytest.mark.slow)
        out.append(pytest.param(*values, marks=marks, id=case_id))
    return out
