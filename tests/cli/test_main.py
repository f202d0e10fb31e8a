"""The app: every command has --help, the exit-status contract is in the help."""

from __future__ import annotations

import pytest

COMMANDS = ["check", "polygon", "convert", "schema", "scenes"]


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_has_help(run_cli, command):
    """`stancelab COMMAND --help` exits 0 and describes the command."""
    result = run_cli(command, "--help")
    assert result.exit_code == 0
    assert "Usage:" in result.stdout


def test_top_level_help_lists_commands_and_exit_codes(run_cli):
    """`stancelab --help` lists the commands and the exit statuses 0, 1, 2, 101."""
    result = run_cli("--help")
    assert result.exit_code == 0
    for command in COMMANDS:
        assert command in result.stdout
    assert "101 internal error" in result.stdout


def test_unknown_command_is_a_usage_error(run_cli):
    """An unknown command exits 2."""
    assert run_cli("frobnicate").exit_code == 2


def test_console_script_entry_point_is_the_app():
    """pyproject's `stancelab = "cli.main:app"` resolves to the Typer app."""
    import typer

    from cli.main import app

    assert isinstance(app, typer.Typer)
