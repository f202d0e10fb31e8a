"""`stancelab web` is registered; a bad scene is one stderr line and exit 2 (no server starts)."""

from __future__ import annotations

from typer.testing import CliRunner

from cli.main import app


def test_web_help_lists_port_and_host() -> None:
    """The command exists and documents --port and --host."""
    result = CliRunner().invoke(app, ["web", "--help"])
    assert result.exit_code == 0
    assert "--port" in result.stdout and "--host" in result.stdout


def test_web_with_unknown_scene_exits_2() -> None:
    """An unknown scene fails before the server starts, with the scene layer's message."""
    result = CliRunner().invoke(app, ["web", "no_such_scene", "--port", "0"])
    assert result.exit_code == 2
    assert result.stderr == ("error: no_such_scene: file not found, and no built-in scene has "
                             "that name (`stancelab scenes` lists them)\n")
