"""The batch: arguments to files, sweeps into rows, and a rerun that redoes only what changed."""

from __future__ import annotations

from pathlib import Path

from cli.report.batch import BatchOptions, expand_arguments, run_batch
from cli.report.output_folder import ReportFolder
from cli.report.scene_job import JobSettings
from scenes.library import library_path

FAST = JobSettings(robustness=False, posture_image=False)


def test_expand_folders_globs_names_and_misses(tmp_path: Path):
    """A folder gives its scene files sorted, a glob its matches, a name its library file,
    repeats and the output folder are dropped, and an argument matching nothing is reported."""
    (tmp_path / "sub").mkdir()
    for name in ("b.yaml", "a.yml", "sub/c.json", "notes.txt"):
        (tmp_path / name).write_text("x")
    out = tmp_path / "out"
    ReportFolder.open(out, version="test").claim(["results.json"])
    (out / "results.json").write_text("{}")  # the report's own output: skipped
    found = expand_arguments([str(tmp_path), str(tmp_path / "*.yaml"), "toe-off",
                              str(tmp_path / "none*.yaml"), "no-such-scene"], output=out)
    assert [(arg, p.name if p else None, err) for arg, p, err in found] == [
        (str(tmp_path), "a.yml", None), (str(tmp_path), "b.yaml", None),
        (str(tmp_path), "c.json", None),
        ("toe-off", "toe_off.yaml", None),
        (str(tmp_path / "none*.yaml"), None, "no file matches this pattern"),
        ("no-such-scene", None, "file not found, and no built-in scene has that name")]


def test_sweep_rows_and_rerun_redoes_only_the_changed_scene(tmp_path: Path):
    """A 2-point friction sweep gives 2 rows; after editing the other scene's CoM, a rerun takes
    the sweep rows from the cache and recomputes only the edited scene."""
    swept = tmp_path / "lean.yaml"
    swept.write_text(library_path("lean-too-far").read_text()
                     + "sweep:\n  friction: {values: [0.3, 0.9]}\n")
    toe = tmp_path / "toe.yaml"
    toe.write_text(library_path("toe-off").read_text())
    options = BatchOptions(output=tmp_path / "out", settings=FAST)
    first = run_batch([str(swept), str(toe)], options)
    assert [r["id"] for r in first.records] == ["lean--001", "lean--002", "toe"]
    assert [r["parameters"] for r in first.records[:2]] == [{"friction": 0.3},
                                                           {"friction": 0.9}]
    assert [c["friction"] for c in first.records[1]["check"]["contacts"]] == [0.9, 0.9]
    assert [r["check"]["verdict"] for r in first.records] == ["infeasible"] * 2 + ["feasible"]
    assert first.summary["cached"] == 0
    toe.write_text(toe.read_text().replace("com: [0.1, 0.04, 0.68]", "com: [0.08, 0.04, 0.68]"))
    second = run_batch([str(swept), str(toe)], options)
    assert [r["cached"] for r in second.records] == [True, True, False]
    assert second.records[2]["check"]["com"] == [0.08, 0.04, 0.68]
    assert second.records[0]["check"] == first.records[0]["check"]
