"""Errors of the command layer (bad options, output files); one line each, exit status 2."""

from __future__ import annotations

from feasibility.exceptions import StancelabError

__all__ = ["CliInputError", "Interrupted"]


class CliInputError(StancelabError):
    """A command-line value or an output path is unusable.

    ``str(error)`` is ``"<what>: <problem>"``, e.g. ``"--com: expected x,y,z [m], got '1,2'"``.

    Attributes:
        what: the option or file concerned.
        problem: what is wrong with it.
    """

    def __init__(self, what: str, problem: str) -> None:
        self.what = str(what)
        self.problem = str(problem)
        super().__init__(f"{self.what}: {self.problem}")


class Interrupted(KeyboardInterrupt):
    """Ctrl-C during a command, with the one line saying what was kept (exit status 130)."""
