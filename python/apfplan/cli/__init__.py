"""The ``apfplan`` command line.

Exit status: 0 when the goal is reached or the command succeeded, 1 when a plan ended
without reaching the goal, 2 for bad input or usage (one line on stderr, no traceback).
Each command is a module of this package with ``add_parser`` and ``run``; what they share
is in :mod:`._common`.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import threading
from collections.abc import Sequence
from typing import Any

from . import animate, bench, demo, examples, generate, importer, plan, playground, plot, scen, simulate, validate
from . import map as map_command
from ._common import (
    EXIT_NOT_REACHED,
    EXIT_OK,
    EXIT_PIPE,
    EXIT_USAGE,
    TERMINATED,
    Parser,
    Terminated,
    UsageError,
    error_line,
    normalize_argv,
)

__all__ = ["EXIT_NOT_REACHED", "EXIT_OK", "EXIT_USAGE", "UsageError", "build_parser", "main"]

#: The commands, in the order of ``apfplan --help``.
COMMANDS = (plan, simulate, plot, animate, validate, scen, map_command, importer, examples, generate, bench, demo, playground)


def build_parser() -> argparse.ArgumentParser:
    from .. import __version__

    p = Parser(prog="apfplan", description="Artificial potential field path planning for 2-D mobile robots.")
    p.add_argument("--version", action="version", version=f"apfplan {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    for command in COMMANDS:
        command.add_parser(sub)
    return p


def _on_sigterm(signum: int, frame: Any) -> None:
    TERMINATED.set()
    raise Terminated()


class _Signals:
    """SIGTERM raises :class:`Terminated` while a command runs (main thread only)."""

    def __enter__(self) -> None:
        self.previous = None
        if threading.current_thread() is threading.main_thread():
            self.previous = signal.signal(signal.SIGTERM, _on_sigterm)

    def __exit__(self, *exc: Any) -> None:
        if self.previous is not None:
            signal.signal(signal.SIGTERM, self.previous)


def _tolerant_streams() -> None:
    """A terminal or pipe that cannot encode a character (``PYTHONIOENCODING=ascii``) gets an
    escape, not an error that loses a finished result."""
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            try:
                reconfigure(errors="backslashreplace")
            except (ValueError, OSError):  # pragma: no cover - a stream that cannot be changed
                pass


def _quiet_stdout() -> None:
    """After a closed pipe: send what is still buffered nowhere, so the interpreter does not
    complain at exit."""
    try:
        fd = sys.stdout.fileno()
    except (AttributeError, ValueError, OSError):
        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, fd)
    os.close(devnull)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``apfplan`` console script."""
    import warnings

    _tolerant_streams()
    TERMINATED.clear()
    try:
        with _Signals():
            args = build_parser().parse_args(normalize_argv(sys.argv[1:] if argv is None else [str(a) for a in argv]))
            with warnings.catch_warnings():
                # Layout advice from matplotlib (e.g. for tiny --size) is not the user's problem.
                warnings.filterwarnings("ignore", category=UserWarning, module=r"matplotlib(\..*)?|apfplan\.plotting")
                code: int = args.run(args)
            sys.stdout.flush()
    except SystemExit:
        raise
    except BaseException as e:
        return _failure(e)
    if TERMINATED.is_set():
        # The handler's exception was swallowed by the code it interrupted (a finaliser, a C
        # extension's callback): the status still says so.
        return fail("terminated", 128 + signal.SIGTERM)
    return code


def _failure(e: BaseException) -> int:
    """The error line and exit status for what a command raised."""
    if TERMINATED.is_set() or isinstance(e, Terminated):
        # After SIGTERM, whatever the code it interrupted made of the handler's exception (a C
        # extension's callback turns it into its own TypeError or ValueError) is a termination.
        return fail("terminated", 128 + signal.SIGTERM)
    if isinstance(e, BrokenPipeError):
        _quiet_stdout()
        return EXIT_PIPE
    if isinstance(e, (UsageError, ValueError)):  # ScenarioError is a ValueError
        return fail(str(e))
    if isinstance(e, OSError):
        return fail(f"{getattr(e, 'filename', '') or ''}: {e.strerror or e}".lstrip(": "))
    if isinstance(e, KeyboardInterrupt):
        return fail("interrupted")
    # A Rust panic surfaces as PanicException (a BaseException).
    return fail(f"internal error: {type(e).__name__}: {e} (please report this with the scenario file)")


def fail(message: str, code: int = EXIT_USAGE) -> int:
    """Print the one error line on stderr and return the exit status."""
    try:
        print(error_line(message), file=sys.stderr)
    except (BrokenPipeError, OSError):  # pragma: no cover - stderr gone
        pass
    return code


