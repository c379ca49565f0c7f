"""Shared parameter descriptions fill the placeholders of a docstring."""
import inspect

import pytest

from rinslib.docparams import PARAMETERS, shared_parameters


def test_a_placeholder_line_becomes_the_shared_entry_at_its_indentation():
    @shared_parameters
    def f(scheme, x):
        """Summary.

        Parameters
        ----------
        {scheme}
        x : float
            A value (m).

        Returns
        -------
        float
            ``x`` (m).
        """
        return x

    doc = inspect.getdoc(f)
    assert PARAMETERS["scheme"] in doc and "{scheme}" not in doc
    assert doc.index("scheme : ") < doc.index("x : float")


def test_an_unknown_placeholder_is_refused_and_braces_elsewhere_are_kept():
    def g():
        """Summary with a dict ``{"a": 1}`` and a set {x}.

        {no_such_parameter}
        """
    with pytest.raises(KeyError):
        shared_parameters(g)

    def h():
        """Summary with ``{"a": 1}``."""
    assert shared_parameters(h).__doc__ == 'Summary with ``{"a": 1}``.'
