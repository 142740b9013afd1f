"""Exit codes and the one exception that means "bad input", shared by every command.

Stage code raises `BadInput` when a value the user chose (an option, a configuration key, a player
name) cannot be used; the command line turns it into one line on stderr and exit code 2. Any
other exception is a bug and keeps its traceback (exit code 1). Nothing here imports typer.
"""

from __future__ import annotations

import functools
import sys

EXIT_OK = 0
EXIT_INTERNAL_ERROR = 1
EXIT_BAD_INPUT = 2
EXIT_INTERRUPTED = 130


class BadInput(ValueError):
    """A value the user gave cannot be used; the message names the option or key and the value."""


def fail(message: str) -> None:
    """Reject the user's input: raises BadInput, which the command line prints and exits 2 on."""
    raise BadInput(message)


def reports_bad_input(command):
    """Wrap a command: BadInput becomes one line on stderr and exit code 2 (no traceback)."""

    @functools.wraps(command)
    def run(*args, **kwargs):
        try:
            return command(*args, **kwargs)
        except BadInput as exc:
            print(f"error: {exc}", file=sys.stderr)
            raise SystemExit(EXIT_BAD_INPUT) from None

    run.reports_bad_input = True
    return run


def _terminate(signum: int, _frame: object) -> None:
    raise KeyboardInterrupt(f"signal {signum}")


def sigterm_interrupts() -> None:
    """A kill (SIGTERM) stops a command as Ctrl-C does: summaries say "interrupted", files are kept."""
    import signal

    signal.signal(signal.SIGTERM, _terminate)


def report_bad_input_in(app) -> None:
    """Wrap every command registered in a typer app (and its sub-apps) with `reports_bad_input`.

    Read duck-typed, so that this module needs no typer."""
    for info in getattr(app, "registered_commands", ()):
        if info.callback is not None and not getattr(info.callback, "reports_bad_input", False):
            info.callback = reports_bad_input(info.callback)
    for group in getattr(app, "registered_groups", ()):
        report_bad_input_in(group.typer_instance)


__all__ = ["BadInput", "fail", "sigterm_interrupts", "reports_bad_input", "report_bad_input_in", "EXIT_OK", "EXIT_INTERNAL_ERROR", "EXIT_BAD_INPUT", "EXIT_INTERRUPTED"]
