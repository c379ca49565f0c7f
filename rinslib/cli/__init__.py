"""Command line: ``python -m rinslib COMMAND ...``.

Each command is one module ``rinslib.cli.<command>`` with ``add_arguments(parser)`` and
``run(args) -> int``, listed once in :data:`COMMANDS`. Only the chosen command's module is
imported, and it imports the models inside ``run``: ``python -m rinslib --help`` stays light.
A command parses its options (:mod:`rinslib.cli.options`), builds its validated inputs once
(:mod:`rinslib.cli.inputs`), calls one study of :mod:`rinslib.studies` and renders the result
(:mod:`rinslib.cli.output`, :mod:`rinslib.cli.tables`). Wherever a command takes ``--scheme``
it accepts a catalogue name or alias, a CSV path, or an inline sequence string.

Errors, one path (:func:`main`): a ``ValueError`` raised anywhere by a command (bad input,
infeasible constraints, a :class:`rinslib.validation.ResourceLimitError` refusal, a
non-finite result) and argparse's usage errors print ONE line ``error: <option or file>:
<problem>`` on stderr, status 2. Any other exception is a bug: one line ``error: internal
error (<type>: <message>); rerun with --debug for the traceback``, status 1 (``--debug``,
anywhere on the line, shows the traceback; without it numpy's ``RuntimeWarning`` lines are
hidden). Ctrl-C prints ``interrupted``, status 130; as
``python -m rinslib`` the program leaves by ``os._exit(130)`` after flushing, since worker
threads inside the compiled kernel cannot be stopped and the interpreter's own exit after an
interrupt can end by the signal (status -2). Every JSON printed or written is finite and
strict (``allow_nan=False``, after a check naming the input).
"""
from __future__ import annotations

import argparse
import importlib
import os
import sys
import warnings

__all__ = ["COMMANDS", "build_parser", "main"]

COMMANDS: dict[str, str] = {
    "schemes": "the scheme catalogue and its properties",
    "residuals": "attitude residuals of a scheme for a unit gyro drift, scale factor or "
                 "installation error",
    "velocity": "east/north velocity errors of a scheme (scale factor, installation)",
    "simulate": "Monte Carlo navigation simulation of a scheme",
    "covariance": "exact Monte Carlo statistics of the linear error model",
    "budget": "error budget: share of each sensor error term",
    "design": "constrained search over rotation schemes",
    "report": "self-contained offline HTML report of a scheme (--out FILE)",
    "align": "static alignment (coarse + Kalman filter) at the scheme's first stop",
    "experiment": "emulated laboratory experiment of one scheme: alignment then navigation "
                  "(Table 7 analog)",
    "envelope": "envelope of the 24 h indicators of an option over its reconstructions, start "
                "positions, error signs, presets and timings",
    "scorecard": "the claims scorecard: every sub-claim of the paper with its verdict, "
                 "evidence and chapter",
    "rankings": "emulated one-run-per-scheme experiments: probability that each option comes "
                "out lowest (reconstructed vs null)",
}
"""Command name (also its module in ``rinslib.cli``) -> one-line help."""

_DESCRIPTION = ("rinslib: dual-axis rotation modulation schemes for rotational INS, "
                "the companion to Chen et al., Sensors 2026, 26(6), 1796.")


class _Parser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose usage errors are one line on stderr (status 2)."""

    def error(self, message):  # noqa: D401 - argparse's hook
        from .output import cli_message

        prog = self.prog.replace("python -m rinslib", "").strip()
        hint = f" (see python -m rinslib {prog + ' ' if prog else ''}--help)"
        print(f"error: {cli_message(message)}{hint}", file=sys.stderr)
        raise SystemExit(2)


def build_parser(command: str | None = None):
    """The argument parser, with the options of ``command`` only.

    Parameters
    ----------
    command : str, optional
        The chosen command (a key of :data:`COMMANDS`): its module is imported and its
        options added. The other commands get an empty sub-parser (name and help only), so
        the top-level ``--help`` imports no command module.

    Returns
    -------
    tuple
        ``(parser, run)``: the ``argparse.ArgumentParser`` and the chosen command's
        ``run(args) -> int`` (None without a command).
    """
    parser = _Parser(prog="python -m rinslib", description=_DESCRIPTION)
    parser.add_argument("--debug", action="store_true",
                        help="show the traceback of an unexpected error (accepted anywhere "
                             "on the line)")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                title="commands")
    run = None
    for name, help_ in COMMANDS.items():
        p = sub.add_parser(name, help=help_, description=help_)
        if name == command:
            module = importlib.import_module(f"{__name__}.{name}")
            module.add_arguments(p)
            run = module.run
    return parser, run


def _chosen(argv: list[str]) -> str | None:
    """The first word of ``argv`` that is not an option, if it is a command."""
    for word in argv:
        if not word.startswith("-"):
            return word if word in COMMANDS else None
    return None


def _options(parser, command: str) -> set:
    """The option strings of ``command``'s sub-parser."""
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return {o for a in sub.choices[command]._actions for o in a.option_strings}


def _release() -> None:
    """Remove the ``--out`` files reserved by a run that did not finish."""
    from .output import release

    release()


def _interrupted(hard_exit: bool) -> int:
    """Ctrl-C: one line, status 130; as the program, ``os._exit(130)`` (module docstring)."""
    print("interrupted", file=sys.stderr)
    if hard_exit:
        for stream in (sys.stdout, sys.stderr):
            try:
                stream.flush()
            except (OSError, ValueError):
                pass
        os._exit(130)
    return 130


def main(argv=None) -> int:
    """Run ``python -m rinslib`` on ``argv``.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after the program name (default ``sys.argv[1:]``, the program: then a
        Ctrl-C with worker threads still running leaves through ``os._exit(130)``).

    Returns
    -------
    int
        Exit status: 0 on success; 2 on a ``ValueError`` (one line ``error: ...`` on
        stderr); 1 on an unexpected exception (one line, or the traceback with
        ``--debug``); 130 on Ctrl-C. Usage errors and ``--help`` exit through argparse
        (``SystemExit``, status 2 with one line, and 0).
    """
    hard_exit = argv is None
    argv = sys.argv[1:] if argv is None else [str(a) for a in argv]
    debug = "--debug" in argv
    argv = [a for a in argv if a != "--debug"]
    options = None
    try:
        parser, run = build_parser(_chosen(argv))
        args = parser.parse_args(argv)
        options = _options(parser, args.command)
        with warnings.catch_warnings():
            if not debug:  # overflow warnings: the finite-output check names the input
                warnings.simplefilter("ignore", RuntimeWarning)
            return run(args)
    except KeyboardInterrupt:
        _release()
        return _interrupted(hard_exit)
    except ValueError as exc:
        from .inputs import named
        from .output import cli_message

        if debug:
            import traceback
            traceback.print_exc()
        _release()
        print(f"error: {cli_message(named(exc, given=argv), options, argv)}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader left (``... | head``): nothing more to say
        try:
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        except (OSError, ValueError, AttributeError):
            pass
        return 1
    except (SystemExit, GeneratorExit):
        raise
    except Exception as exc:  # a bug: one line unless --debug
        _release()
        if debug:
            raise
        from .output import cli_message

        what = cli_message(str(exc))[:300]
        print(f"error: internal error ({type(exc).__name__}: {what}); rerun with --debug "
              "for the traceback", file=sys.stderr)
        return 1
