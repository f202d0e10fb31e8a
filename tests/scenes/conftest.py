"""Fixtures for the scene tests: a CLI runner with a cleared, fixed environment."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from typer.testing import CliRunner, Result

CLI_ENV = {"COLUMNS": "80", "NO_COLOR": "1", "TERM": "dumb", "FORCE_COLOR": None,
           "CLICOLOR_FORCE": None, "LINES": None}


@pytest.fixture
def run_cli() -> Callable[..., Result]:
    """Run `stancelab ARGS...` in-process and return the result (exit code, stdout, stderr)."""
    from cli.main import app

    def run(*args: str) -> Result:
        return CliRunner().invoke(app, list(args), env=CLI_ENV)

    return run
