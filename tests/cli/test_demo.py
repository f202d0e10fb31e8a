"""`make demo` (python -m cli.demo): one table over the library, exit 0 iff all as expected."""

from __future__ import annotations

import dataclasses

import pytest
from typer.testing import CliRunner

import cli.demo as demo_module
from scenes import list_library, load_scene

ENV = {"COLUMNS": "80", "NO_COLOR": "1"}


def _entries(*names):
    return tuple(e for e in list_library() if e.name in names)


def _run(*args):
    import typer

    app = typer.Typer()
    app.command()(demo_module.demo)
    return CliRunner().invoke(app, list(args), env=ENV)


def test_demo_reports_each_scene_and_exits_0(monkeypatch, tmp_path):
    """Two scenes (one feasible, one infeasible, both as expected): both rows, exit 0, figures."""
    monkeypatch.setattr(demo_module, "list_library",
                        lambda: _entries("flat-double-support", "lean-too-far"))
    result = _run("--figures", str(tmp_path))
    assert result.exit_code == 0, result.output
    assert "flat-double-support" in result.stdout and "lean-too-far" in result.stdout
    assert "every verdict as expected" in result.stdout
    assert sorted(p.name for p in tmp_path.iterdir()) == ["flat_double_support.svg",
                                                          "lean_too_far.svg"]


def test_demo_exits_1_on_an_unexpected_verdict(monkeypatch):
    """A scene whose expected verdict is wrong makes the demo exit 1."""
    (entry,) = _entries("lean-too-far")
    monkeypatch.setattr(demo_module, "list_library",
                        lambda: (dataclasses.replace(entry, expect="feasible"),))
    monkeypatch.setattr(demo_module, "load_scene",
                        lambda path: dataclasses.replace(load_scene(path), expect="feasible"))
    result = _run()
    assert result.exit_code == 1
    assert "some verdicts NOT as expected" in result.stdout


@pytest.mark.parametrize("entry", list_library(), ids=lambda e: e.name)
def test_every_library_scene_has_an_expectation(entry):
    """The demo's pass/fail is meaningful: every built-in scene states its expected verdict."""
    assert entry.expect in ("feasible", "infeasible")
