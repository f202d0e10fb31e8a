"""Fixtures for the command-line tests: an in-process runner with a fixed, cleared environment."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path

import pytest
from typer.testing import CliRunner, Result

CLI_ENV = {"COLUMNS": "80", "NO_COLOR": "1", "TERM": "dumb", "FORCE_COLOR": None,
           "CLICOLOR_FORCE": None, "LINES": None}
GOLDEN = Path(__file__).resolve().parent / "golden"
CDD_DIR = Path(__file__).resolve().parents[1] / "data" / "cdd"


@pytest.fixture
def run_cli() -> Callable[..., Result]:
    """Run `stancelab ARGS...` in-process and return the result (exit code, stdout, stderr)."""
    from cli.main import app

    def run(*args: str) -> Result:
        return CliRunner().invoke(app, [str(a) for a in args], env=CLI_ENV)

    return run


@pytest.fixture
def redact(tmp_path: Path) -> Callable[[str], str]:
    """Replace the test's temporary directory by [TMP] and the timings line by [TIMINGS]."""

    def apply(text: str) -> str:
        text = text.replace(str(tmp_path), "[TMP]")
        return re.sub(r"timings \[s\]: .*", "timings [s]: [TIMINGS]", text)

    return apply


@pytest.fixture
def cdd_dir() -> Path:
    """The cddlib example corpus in tests/data/cdd (with exact answers in its README)."""
    return CDD_DIR
