"""Parameter descriptions that many public functions share, written once.

A docstring names a shared parameter by a line that holds only ``{name}`` inside its
``Parameters`` section; :func:`shared_parameters` replaces that line by the entry of
:data:`PARAMETERS`, indented as the line was::

    @shared_parameters
    def analyse(scheme, errors, turntable=None):
        '''Exact statistics of one scheme.

        Parameters
        ----------
        {scheme}
        {errors}
        {turntable}
        '''
"""
from __future__ import annotations

import re

__all__ = ["PARAMETERS", "shared_parameters"]

PARAMETERS = {
    "scheme": "scheme : rinslib.schemes.Scheme\n"
              "    The rotation scheme (names, files and sequences are resolved at the edge by\n"
              "    :func:`rinslib.resolve_scheme`).",
    "schemes": "schemes : sequence of rinslib.schemes.Scheme\n"
               "    The schemes compared, in the order of the result.",
    "turntable": "turntable : rinslib.turntable.Turntable, optional\n"
                 "    Rate (rad/s), acceleration (rad/s^2) and dwell (s) of the moves; default\n"
                 "    ``Turntable()`` (10 deg/s, 10 deg/s^2, 60 s dwell).",
    "errors": "errors : rinslib.sensors.SensorErrors\n"
              "    The IMU errors, SI inside (:meth:`rinslib.sensors.SensorErrors.coerce`\n"
              "    converts presets, JSON text and files at the edge).",
    "site": "site : rinslib.earth.Site, optional\n"
            "    Latitude (rad), longitude (rad) and height (m); default\n"
            "    :data:`rinslib.earth.DEFAULT_SITE`.",
    "hours": "hours : float\n"
             "    Navigation time (h).",
    "case": "case : {'a', 'b'}\n"
            "    Monte Carlo case: ``'a'`` the constant errors fixed at their values, noise\n"
            "    drawn per run; ``'b'`` the constant errors drawn per run with these standard\n"
            "    deviations and zero mean, plus noise (:data:`rinslib.units.MC_CASES`).",
    "seed": "seed : int\n"
            "    Seed of the random streams (>= 0): the same seed gives the same draws on\n"
            "    every machine, thread count and executor.",
    "executor": "executor : concurrent.futures.Executor, optional\n"
                "    Where the independent tasks run (in this process when None); the result\n"
                "    does not depend on it.",
    "progress": "progress : callable, optional\n"
                "    ``progress(done, total)`` after each unit of work; None for none.",
    "force": "force : bool\n"
             "    Run even when the estimate exceeds the memory or time budget\n"
             "    (:func:`rinslib.validation.check_budget`).",
    "start": "start : int, optional\n"
             "    Cyclic position 1..N at which the navigation starts (the same trajectory\n"
             "    shifted in time); default the scheme's own start.",
    "inner_axis": "inner_axis : {'y', 'x'}, optional\n"
                  "    Base axis of the turntable's inner axis when the outer angle is 0;\n"
                  "    default the scheme's own assignment.",
    "model": "model : rinslib.errormodel.ErrorModel, optional\n"
             "    The linear static-base error model; default the one of the site.",
    "dt": "dt : float\n"
          "    Output step (s).",
}
"""Shared parameter entries, numpydoc ``name : type`` line then the indented description."""

_PLACEHOLDER = re.compile(r"^(?P<indent>[ \t]*)\{(?P<name>\w+)\}[ \t]*$", re.MULTILINE)


def shared_parameters(obj):
    """Replace each ``{name}`` line of ``obj``'s docstring by ``PARAMETERS[name]``."""
    doc = obj.__doc__
    if doc:
        def fill(m):
            entry = PARAMETERS[m["name"]]
            return "\n".join(m["indent"] + line if line else line for line in entry.splitlines())
        obj.__doc__ = _PLACEHOLDER.sub(fill, doc)
    return obj
