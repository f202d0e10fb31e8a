"""`make demo` (python -m cli.demo --report DIR): the library through `stancelab report`."""

from __future__ import annotations

import json

import typer
from typer.testing import CliRunner

import cli.demo as demo_module
from scenes import list_library


def test_demo_report_builds_the_table_from_the_report(monkeypatch, tmp_path):
    """Two scenes: both rows as expected, exit 0, the index page's path on the last line."""
    entries = tuple(e for e in list_library() if e.name in ("toe-off", "lean-too-far"))
    monkeypatch.setattr(demo_module, "list_library", lambda: entries)
    app = typer.Typer()
    app.command()(demo_module.demo)
    result = CliRunner().invoke(app, ["--report", str(tmp_path / "r")],
                                env={"COLUMNS": "100", "NO_COLOR": "1"})
    assert result.exit_code == 0, result.output
    lines = result.stdout.strip().splitlines()
    assert lines[-1] == f"index page: {tmp_path / 'r' / 'index.html'}"
    assert "every verdict as expected" in result.stdout
    rows = [line.split() for line in lines if line.startswith(("toe-off", "lean-too-far"))]
    assert [row[:3] for row in rows] == [["lean-too-far", "infeasible", "yes"],
                                         ["toe-off", "feasible", "yes"]]
    scenes = json.loads((tmp_path / "r" / "results.json").read_text())["scenes"]
    assert rows[0][3] == f"{scenes[0]['check']['com_margin']:+.3f}"
