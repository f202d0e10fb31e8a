"""`stancelab schema`: prints the scene JSON Schema; -o writes it without clobbering."""

from __future__ import annotations

import json

from scenes import scene_json_schema


def test_prints_the_schema_as_one_json_document(run_cli):
    """stdout is exactly the schema of scenes.scene_json_schema(), exit 0."""
    result = run_cli("schema")
    assert result.exit_code == 0
    assert json.loads(result.stdout) == scene_json_schema()
    assert result.stderr == ""


def test_output_file_and_overwrite_rules(run_cli, tmp_path):
    """-o writes the file; a second run exits 2 unless --force; a non-.json name exits 2."""
    out = tmp_path / "scene.schema.json"
    assert run_cli("schema", "-o", out).exit_code == 0
    assert json.loads(out.read_text()) == scene_json_schema()
    again = run_cli("schema", "-o", out)
    assert again.exit_code == 2
    assert again.stderr == f"error: {out}: already exists; pass --force to overwrite it\n"
    assert run_cli("schema", "-o", out, "--force").exit_code == 0
    wrong = run_cli("schema", "-o", tmp_path / "schema.txt")
    assert wrong.exit_code == 2 and "must end in .json" in wrong.stderr


def test_exit_101_on_an_internal_error(run_cli, monkeypatch):
    """A bug while building the schema exits 101."""
    import scenes as schema_module  # schema imports scene_json_schema when it runs

    monkeypatch.setattr(schema_module, "scene_json_schema", lambda: {"x": object()})
    result = run_cli("schema")
    assert result.exit_code == 101 and "TypeError" in result.stderr
