"""Command line: ``python -m rinslib COMMAND ...``.

The commands are listed once, in :data:`COMMANDS` (name -> (module inside ``rinslib.cli``,
help text)); each command module defines ``add_arguments(parser)`` and ``run(args) -> int``
(or, for a family of commands in one module, the pair of names in :data:`ENTRY_POINTS`).
Only the chosen command's module is imported, and the modules import the models (numba,
sympy, scipy) inside ``run``: ``python -m rinslib --help`` stays light. The shared options
are defined in :mod:`rinslib.cli.options`. Wherever a command takes ``--scheme`` it accepts
a catalogue name or alias, a CSV path, or an inline sequence string.

Errors: a ``ValueError`` raised by a command (bad input, infeasible constraints) prints one
line ``error: ...`` on stderr and exits with status 2; argparse's own usage errors exit
with status 2 too.
"""
from __future__ import annotations

import argparse
import sys

__all__ = ["COMMANDS", "ENTRY_POINTS", "build_parser", "load_command", "main"]

COMMANDS: dict[str, tuple[str, str]] = {
    "schemes": ("schemes", "the scheme catalogue and its properties"),
    "residuals": ("residuals", "attitude residuals of a scheme for a unit gyro drift, scale "
                               "factor or installation error"),
    "velocity": ("residuals", "east/north velocity errors of a scheme (scale factor, "
                              "installation)"),
    "simulate": ("simulate", "Monte Carlo navigation simulation of a scheme"),
    "covariance": ("covariance", "exact Monte Carlo statistics of the linear error model"),
    "budget": ("covariance", "error budget: share of each sensor error term"),
    "design": ("design", "constrained search over rotation schemes"),
}
"""Command name -> (module inside ``rinslib.cli``, one-line help)."""

ENTRY_POINTS: dict[str, tuple[str, str]] = {
    "residuals": ("add_residuals_arguments", "run_residuals"),
    "velocity": ("add_velocity_arguments", "run_velocity"),
    "covariance": ("add_covariance_arguments", "run_covariance"),
    "budget": ("add_budget_arguments", "run_budget"),
}
"""Commands whose module holds a family: name -> (add_arguments name, run name); the other
commands use ``add_arguments`` and ``run``."""

DESCRIPTION = ("rinslib: dual-axis rotation modulation schemes for rotational INS, "
               "the companion to Chen et al., Sensors 2026, 26(6), 1796.")


def _module(path: str):
    """The command module ``rinslib.cli.<path>`` (imported here, on dispatch only)."""
    if path == "schemes":
        from . import schemes as module
    elif path == "residuals":
        from . import residuals as module
    elif path == "simulate":
        from . import simulate as module
    elif path == "covariance":
        from . import covariance as module
    elif path == "design":
        from . import design as module
    else:
        raise KeyError(f"no command module {path!r} in rinslib.cli")
    return module


def load_command(name: str):
    """Import the module of command ``name`` and return its two entry points.

    Parameters
    ----------
    name : str
        A key of :data:`COMMANDS`.

    Returns
    -------
    tuple
        ``(add_arguments, run)``: ``add_arguments(parser)`` adds the command's options to
        an ``argparse.ArgumentParser``; ``run(args) -> int`` runs it on the parsed
        ``argparse.Namespace`` and returns the exit status.
    """
    module = _module(COMMANDS[name][0])
    add, run = ENTRY_POINTS.get(name, ("add_arguments", "run"))
    return getattr(module, add), getattr(module, run)


def build_parser(command: str | None = None):
    """The argument parser, with the options of ``command`` only.

    Parameters
    ----------
    command : str, optional
        The chosen command (a key of :data:`COMMANDS`): its module is imported and its
        options added. The other commands get an empty sub-parser (name and help only),
        so the top-level ``--help`` imports no command module.

    Returns
    -------
    tuple
        ``(parser, run)``: the ``argparse.ArgumentParser`` and the chosen command's ``run``
        (None without a command).
    """
    parser = argparse.ArgumentParser(prog="python -m rinslib", description=DESCRIPTION)
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                title="commands")
    run = None
    for name, (_, help_) in COMMANDS.items():
        p = sub.add_parser(name, help=help_, description=help_)
        if name == command:
            add, run = load_command(name)
            add(p)
    return parser, run


def _chosen(argv: list[str]) -> str | None:
    """The command named in ``argv``: the first word that is not an option (the top-level
    parser has no option taking a value), if it is a known command."""
    for word in argv:
        if not word.startswith("-"):
            return word if word in COMMANDS else None
    return None


def main(argv=None) -> int:
    """Run ``python -m rinslib`` on ``argv``.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after the program name (default ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit status: 0 on success, 2 on a ``ValueError`` (one line ``error: ...`` on
        stderr). Usage errors and ``--help`` exit through argparse (``SystemExit``, status
        2 and 0).
    """
    argv = sys.argv[1:] if argv is None else list(argv)
    parser, run = build_parser(_chosen(argv))
    args = parser.parse_args(argv)
    try:
        return run(args)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
