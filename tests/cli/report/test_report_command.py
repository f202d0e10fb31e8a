"""`stancelab report` end to end on two library scenes and a broken file, with validation.

One report is built per module (scenes: toe-off, feasible; lean-too-far, infeasible; a file
with a negative friction), then checked: the files, the JSON against `stancelab check --json`,
the HTML in headless chromium, the cache on a rerun, and the Dask executor against the local one.
"""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from scenes import load_scene
from scenes.exceptions import SceneError
from scenes.library import library_path
from tests.cli.conftest import CLI_ENV

SCENES = ("toe-off", "lean-too-far")
CHROMIUM = "/usr/bin/chromium"
BROKEN = re.sub(r"friction: [0-9.]+", "friction: -0.5", library_path("toe-off").read_text(),
                count=1)


def _run(*args: str):
    from cli.main import app

    return CliRunner().invoke(app, [str(a) for a in args], env=CLI_ENV)


def _without_timings(document: dict) -> dict:
    return {k: v for k, v in document.items() if k != "timings"}


@pytest.fixture(scope="module")
def validated(tmp_path_factory) -> tuple[Path, object, Path]:
    """(report folder, CLI result, broken file) of the validated two-worker run."""
    root = tmp_path_factory.mktemp("report")
    broken = root / "broken.yaml"
    broken.write_text(BROKEN)
    out = root / "out"
    result = _run("report", *SCENES, str(broken), "-o", str(out), "--validate",
                  "--duration", "0.5", "--workers", "2")
    return out, result, broken


def _records(out: Path) -> dict[str, dict]:
    document = json.loads((out / "results.json").read_text())
    return {r["id"]: r for r in document["scenes"]}


def test_broken_scene_is_reported_and_the_rest_done(validated):
    """Exit 1; the broken file is a failed row with load_scene's exact message; the others ok."""
    out, result, broken = validated
    assert BROKEN != library_path("toe-off").read_text()
    assert result.exit_code == 1, result.output
    with pytest.raises(SceneError) as info:
        load_scene(broken)
    records = _records(out)
    assert records["broken"]["status"] == "failed"
    assert records["broken"]["error"] == str(info.value)
    assert f"failed: {info.value}" in result.stderr
    assert [records[i]["status"] for i in ("toe_off", "lean_too_far")] == ["ok", "ok"]
    assert f"index page: {out / 'index.html'}" in result.stdout


def test_files_exist(validated):
    """Index, one page per scene, results.json/csv and every figure of each analysed scene."""
    out, _, _ = validated
    for name in ("index.html", "results.json", "results.csv", "scenes/broken.html"):
        assert (out / name).is_file(), name
    for scene_id in ("toe_off", "lean_too_far"):
        assert (out / "scenes" / f"{scene_id}.html").is_file()
        for figure in ("polygon.svg", "posture.png", "validation.png", "margins.png"):
            path = out / "figures" / f"{scene_id}-{figure}"
            assert path.stat().st_size > 1000, path
    assert len((out / "results.csv").read_text().splitlines()) == 4  # header + 3 rows


@pytest.mark.parametrize("scene", SCENES)
def test_json_agrees_with_check_json(validated, scene):
    """Each record's `check` equals `stancelab check --json` for that scene (timings aside)."""
    out, _, _ = validated
    record = _records(out)[scene.replace("-", "_")]
    check = _run("check", scene, "--json")
    assert check.exit_code in (0, 1)
    assert _without_timings(record["check"]) == _without_timings(json.loads(check.stdout))


def test_prediction_versus_physics(validated):
    """toe-off is feasible and holds; lean-too-far is infeasible and falls: 2 of 2 agree."""
    out, result, _ = validated
    records = _records(out)
    assert records["toe_off"]["check"]["verdict"] == "feasible"
    assert records["toe_off"]["validation"]["outcome"] == "passed"
    assert records["lean_too_far"]["check"]["verdict"] == "infeasible"
    assert records["lean_too_far"]["validation"]["passed"] is False
    assert records["toe_off"]["agreement"] is records["lean_too_far"]["agreement"] is True
    summary = json.loads((out / "results.json").read_text())["summary"]
    assert (summary["compared"], summary["agreed"], summary["agreement_rate"]) == (2, 2, 1.0)
    assert "prediction agrees with simulation: 2 of 2 (100 %)" in result.stdout


@pytest.mark.skipif(not Path(CHROMIUM).exists(), reason="no chromium at /usr/bin/chromium")
def test_html_opens_in_chromium_without_errors_and_sorts(validated):
    """The index loads from disk with no console errors, shows 3 rows, and sorts on click."""
    from playwright.sync_api import sync_playwright

    out, _, _ = validated
    errors: list[str] = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=[
            "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
            "--disable-component-update", "--disable-sync"])
        try:
            page = browser.new_page()
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.goto((out / "index.html").as_uri())
            rows = page.locator("#scenes tbody tr")
            assert rows.count() == 3
            page.locator("#scenes th", has_text="CoM margin").click()  # ascending
            first = rows.nth(0).locator("td").nth(0).inner_text()
            page.locator("#scenes th", has_text="CoM margin").click()  # descending
            top = rows.nth(0).locator("td").nth(0).inner_text()
            page.goto((out / "scenes" / "toe_off.html").as_uri())
            loaded = page.evaluate("Array.from(document.images).every(i => i.naturalWidth > 0)")
        finally:
            browser.close()
    assert errors == []
    assert first.endswith("broken.yaml")  # a failed scene has no margin: sorts first
    assert top == "toe-off"  # +margin above -margin
    assert loaded is True


def test_rerun_hits_the_cache(validated, tmp_path):
    """A rerun of the same scenes and options takes both analysed scenes from the cache."""
    out, _, broken = validated
    copy = tmp_path / "out"
    shutil.copytree(out, copy)
    before = _records(copy)
    result = _run("report", *SCENES, str(broken), "-o", str(copy), "--validate",
                  "--duration", "0.5", "--workers", "1")
    assert result.exit_code == 1
    after = _records(copy)
    assert [after[i]["cached"] for i in ("toe_off", "lean_too_far", "broken")] == [
        True, True, False]
    for scene_id in ("toe_off", "lean_too_far"):
        assert after[scene_id]["check"] == before[scene_id]["check"]
        assert after[scene_id]["validation"] == before[scene_id]["validation"]
    assert "3 scenes: 2 done (2 from the cache), 1 failed" in result.stdout


def test_dask_cluster_gives_the_local_results(validated, tmp_path):
    """On a local Dask cluster of two worker processes the analysis equals the local run's."""
    pytest.importorskip("distributed")
    out, _, _ = validated
    result = _run("report", *SCENES, "-o", str(tmp_path / "dask"), "--executor", "dask",
                  "--workers", "2", "--no-images")
    assert result.exit_code == 0, result.output
    local, dask = _records(out), _records(tmp_path / "dask")
    for scene_id in ("toe_off", "lean_too_far"):
        assert dask[scene_id]["cached"] is False
        assert _without_timings(dask[scene_id]["check"]) == _without_timings(
            local[scene_id]["check"])


def test_an_unrelated_non_empty_folder_is_refused(tmp_path):
    """-o on a non-empty folder without the report marker: exit 2 and one line, nothing
    written."""
    (tmp_path / "keep.txt").write_text("mine")
    result = _run("report", "toe-off", "-o", str(tmp_path))
    assert result.exit_code == 2
    assert result.stderr == (f"error: {tmp_path}: is not empty and holds no stancelab report "
                             "(no .stancelab-report); choose a new or empty folder\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.txt"]
