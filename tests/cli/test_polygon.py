"""`stancelab polygon`: writes SVG/PNG figures, exit codes, never writes over an input."""

from __future__ import annotations

import pytest


def test_writes_an_svg_and_exits_0_when_feasible(run_cli, tmp_path):
    """An .svg output is an SVG document; the note goes to stderr, stdout stays empty."""
    out = tmp_path / "p.svg"
    result = run_cli("polygon", "flat-double-support", "-o", out)
    assert result.exit_code == 0, result.output
    text = out.read_text()
    assert text.startswith("<?xml") and "<svg" in text
    assert "x [m]" in text and "y [m]" in text
    assert result.stdout == "" and result.stderr.strip() == f"wrote {out}"


def test_writes_a_png_and_exits_1_when_infeasible(run_cli, tmp_path):
    """An infeasible stance still gets its figure (PNG signature), but exit status 1."""
    out = tmp_path / "p.png"
    result = run_cli("polygon", "lean-too-far", "-o", out)
    assert result.exit_code == 1
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_empty_polygon_still_draws(run_cli, tmp_path):
    """A scene with an empty polygon draws its contacts and says so; exit 1."""
    out = tmp_path / "p.svg"
    assert run_cli("polygon", "infeasible-slope", "-o", out).exit_code == 1
    assert "empty support polygon" in out.read_text()


@pytest.mark.parametrize(("name", "message"), [
    ("p.pdf", "the output must end in .svg or .png"),
    ("exists.svg", "already exists; pass --force to overwrite it"),
])
def test_bad_outputs_exit_2(run_cli, tmp_path, name, message):
    """A wrong suffix or an existing file (without --force) exits 2 with one line."""
    out = tmp_path / name
    if name == "exists.svg":
        out.write_text("keep")
    result = run_cli("polygon", "flat-double-support", "-o", out)
    assert result.exit_code == 2
    assert result.stderr == f"error: {out}: {message}\n"
    if name == "exists.svg":
        assert out.read_text() == "keep"


def test_force_overwrites_an_existing_figure(run_cli, tmp_path):
    """With --force an existing output is replaced."""
    out = tmp_path / "p.svg"
    out.write_text("old")
    assert run_cli("polygon", "flat-double-support", "-o", out, "--force").exit_code == 0
    assert "<svg" in out.read_text()


def test_never_writes_over_the_scene_file(run_cli, tmp_path):
    """Asking to write the figure over the scene itself is refused even with --force."""
    scene = tmp_path / "scene.svg"
    scene.write_text("name: s\nmass: 10\ncom: [0, 0, 0.5]\ncontacts:\n  - {name: p, "
                     "type: rectangle, position: [0, 0, 0], size: [0.2, 0.1], friction: 0.5}\n")
    before = scene.read_bytes()
    result = run_cli("polygon", scene, "-o", scene, "--force")
    assert result.exit_code == 2
    assert result.stderr == f"error: {scene}: is an input file; refusing to write over it\n"
    assert scene.read_bytes() == before


def test_missing_output_option_is_a_usage_error(run_cli):
    """`-o` is required: exit 2."""
    assert run_cli("polygon", "flat-double-support").exit_code == 2


def test_exit_101_on_an_internal_error(run_cli, tmp_path, monkeypatch):
    """A bug while drawing exits 101 with a traceback."""
    import cli.figures.polygon_figure as polygon_module  # imported by the command as it runs

    def broken(*args, **kwargs):
        raise ZeroDivisionError("x")

    monkeypatch.setattr(polygon_module, "save_polygon_figure", broken)
    result = run_cli("polygon", "flat-double-support", "-o", tmp_path / "p.svg")
    assert result.exit_code == 101 and "Traceback" in result.stderr
