"""The progress bar of the chapters' long cells: on a terminal only, never in the book.

``progress_bar`` draws a tqdm bar on stderr when stderr is a terminal (a chapter run with
``python``/``ipython`` in a shell); under a notebook kernel (the book's executor, nbval,
``make notebooks``, JupyterLab) stderr is not a terminal, and it writes nothing at all, so
that no bar line and no empty output box reaches the built pages or the stored notebooks.
"""
from __future__ import annotations

import sys
from contextlib import contextmanager

__all__ = ["progress_bar"]


class _Steps:
    """The callback of :func:`progress_bar`: ``to(done)`` moves the bar to ``done`` steps,
    ``to.step(...)`` advances it by one (any arguments are ignored)."""

    def __init__(self, bar):
        self.bar = bar

    def __call__(self, done, total=None):
        if self.bar is not None:
            if total is not None:
                self.bar.total = total
            self.bar.update(done - self.bar.n)

    def step(self, *_):
        if self.bar is not None:
            self.bar.update(1)


@contextmanager
def progress_bar(desc: str, total: int):
    """A progress bar on stderr for a long computation, shown only on a terminal.

    Parameters
    ----------
    desc : str
        The label.
    total : int
        Steps.

    Yields
    ------
    callable
        ``to(done, total=None)``: move the bar to ``done`` steps (the ``progress`` callback
        of :func:`rinslib.studies.experiment.campaign`, :func:`rinslib.experiment.rankings`,
        :func:`rinslib.envelope.evaluate_envelope`, ...); ``to.step(*args)`` advances it by
        one step (a callback called once per finished item). Without a terminal both do
        nothing and nothing is written.
    """
    bar = None
    if sys.stderr.isatty():
        from tqdm import tqdm

        bar = tqdm(total=total, desc=desc, file=sys.stderr, leave=False, ncols=72,
                   mininterval=1.0)
    try:
        yield _Steps(bar)
    finally:
        if bar is not None:
            bar.close()
