"""Rich consoles: results on stdout, messages on stderr; ``--json`` output never goes through Rich.

Consoles are made per call (no module-level state), so they always write to the current
``sys.stdout``/``sys.stderr`` (which the test runner swaps).
"""

from __future__ import annotations

from rich.console import Console
from rich.text import Text

__all__ = ["print_error", "print_note", "stderr_console", "stdout_console"]


def stdout_console() -> Console:
    """Console for human-readable results (colour only on a terminal; NO_COLOR respected)."""
    return Console(highlight=False, markup=False, emoji=False)


def stderr_console() -> Console:
    """Console for messages, warnings and progress."""
    return Console(stderr=True, highlight=False, markup=False, emoji=False)


def print_error(message: str) -> None:
    """Print ``error: <message>`` as exactly one line on stderr (never wrapped)."""
    line = Text("error: ", style="bold red") + Text(" ".join(message.split()))
    stderr_console().print(line, soft_wrap=True)


def print_note(message: str) -> None:
    """Print a one-line note (e.g. "wrote polygon.svg") on stderr."""
    stderr_console().print(Text(message, style="dim"), soft_wrap=True)
