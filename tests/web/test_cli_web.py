"""`stancelab web` is registered; a bad scene is one stderr line and exit 2 (no server starts)."""

from __future__ import annotations

import subprocess
import sys

from typer.testing import CliRunner

from cli.main import app


def test_web_help_lists_its_options() -> None:
    """The command exists and documents --port, --host, --save-dir and --graphics."""
    result = CliRunner().invoke(app, ["web", "--help"])
    assert result.exit_code == 0
    for option in ("--port", "--host", "--save-dir", "--graphics"):
        assert option in result.stdout


def test_web_bad_options_are_one_line_exit_2(tmp_path) -> None:
    """A missing save folder or an unknown graphics mode fails before any server starts."""
    result = CliRunner().invoke(app, ["web", "--save-dir", str(tmp_path / "no")])
    assert (result.exit_code, result.stderr) == (
        2, f"error: --save-dir {tmp_path / 'no'}: not an existing folder\n")
    result = CliRunner().invoke(app, ["web", "--graphics", "fancy"])
    assert (result.exit_code, result.stderr) == (
        2, "error: --graphics: must be one of auto, light, full, got 'fancy'\n")


def test_web_with_unknown_scene_exits_2() -> None:
    """An unknown scene fails before the server binds a port, with the scene layer's message."""
    result = subprocess.run([sys.executable, "-m", "cli.main", "web", "no_such_scene", "--port",
                             "0"], capture_output=True, text=True, timeout=60, check=False)
    assert result.returncode == 2
    assert result.stderr == ("error: no_such_scene: file not found, and no built-in scene has "
                             "that name (`stancelab scenes` lists them)\n")
    assert "http://" not in result.stdout + result.stderr
