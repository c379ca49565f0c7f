"""The stored envelope results (``data/results/envelope_shares.json`` and
``envelope_spot_checks.json``, written by ``data/results/envelope_results.py``).

:func:`load_results` reads a file; :class:`StoredEnvelope` gives the stored summary the
interface of :class:`rinslib.envelope.Envelope` that the chapter's tables use (``options``,
``presets``, ``timings``, ``cases``, :meth:`StoredEnvelope.summary`); :func:`stale` lists
the differences between the catalogue a file was computed for and the current one (a file
is stale when the list is not empty).
"""
from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..catalogue import data_dir, get_scheme
from ..units import INDICATOR_NAMES

__all__ = ["SHARES_FILE", "SPOT_FILE", "load_results", "stale", "StoredEnvelope"]

SHARES_FILE = "envelope_shares.json"
"""The envelope summary and the shares of claim 6 (in ``data/results``)."""
SPOT_FILE = "envelope_spot_checks.json"
"""The nonlinear spot checks (in ``data/results``)."""


def load_results(name: str = SHARES_FILE, folder=None) -> dict:
    """A stored envelope result.

    Parameters
    ----------
    name : str
        :data:`SHARES_FILE` or :data:`SPOT_FILE`.
    folder : str or pathlib.Path, optional
        Default ``data_dir() / "results"``.

    Returns
    -------
    dict
        The JSON record.

    Raises
    ------
    FileNotFoundError
        If the file does not exist (run ``data/results/envelope_results.py``).
    """
    path = Path(folder) if folder is not None else data_dir() / "results"
    path = path / name
    if not path.is_file():
        raise FileNotFoundError(f"{path} does not exist: run data/results/envelope_results.py")
    return json.loads(path.read_text(encoding="utf-8"))


def stale(record: dict) -> list:
    """The differences between a record's catalogue and the current catalogue.

    Parameters
    ----------
    record : dict
        A stored record (its ``catalogue``: option -> sequence, inner axis, status).

    Returns
    -------
    list of str
        One line per option whose sequence, axis assignment or status differs; empty when
        the record is current.
    """
    out = []
    for option, stored in record.get("catalogue", {}).items():
        s = get_scheme(option)
        now = {"sequence": s.sequence, "inner_axis": s.inner_axis, "status": s.status}
        diff = [k for k in now if stored.get(k) != now[k]]
        if diff:
            out.append(f"{option}: {', '.join(diff)} changed")
    if not record.get("catalogue"):
        out.append("the record names no catalogue")
    return out


@dataclass
class StoredEnvelope:
    """The stored envelope summary with the interface of the chapter's tables.

    Parameters
    ----------
    record : dict
        The record of :data:`SHARES_FILE`.

    Attributes
    ----------
    options, presets, cases : tuple of str
    timings : tuple of (str, float)
    """

    record: dict

    def __post_init__(self):
        cfg = self.record["configuration"]
        self.options = tuple(cfg["options"])
        self.presets = tuple(cfg["presets"])
        self.timings = tuple((m, float(v)) for m, v in cfg["timings"])
        self.cases = tuple(cfg["cases"])

    def summary(self) -> dict:
        """Minimum, weighted median and maximum per option and setting.

        Returns
        -------
        dict
            ``{option: {"min", "median", "max": (P, G, K, 7)}}`` SI, as
            :meth:`rinslib.envelope.Envelope.summary`.
        """
        out = {}
        keys = [f"{m} {v:g}" for m, v in self.timings]
        for o in self.options:
            s = self.record["summary"][o]
            out[o] = {k: np.array([[[[s[p][t][c][k][n] for n in INDICATOR_NAMES]
                                     for c in self.cases] for t in keys]
                                   for p in self.presets]) for k in ("min", "median", "max")}
        return out
