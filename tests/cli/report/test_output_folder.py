"""`stancelab report` never loses the user's data: each case of issue 21's data-loss list.

A report folder is recognised by its marker only, files not in its manifest are never rewritten
or deleted, inputs inside it are refused and links inside it are never followed. Each refusal is
one line on stderr, exit 2, with the folder's files unchanged.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cli.report.output_folder import MANIFEST_NAME, MARKER_NAME
from scenes.library import library_path
from tests.cli.conftest import CLI_ENV

FAST = ("--no-images", "--no-robustness", "--workers", "1")


def _run(*args: object):
    from typer.testing import CliRunner

    from cli.main import app

    return CliRunner().invoke(app, [str(a) for a in args], env=CLI_ENV)


def _snapshot(root: Path) -> dict[str, bytes | str]:
    """Every entry under `root`: file bytes, or the target of a link."""
    return {p.relative_to(root).as_posix(): (f"-> {p.readlink()}" if p.is_symlink()
                                             else p.read_bytes() if p.is_file() else "dir")
            for p in sorted(root.rglob("*"))}


@pytest.fixture(scope="module")
def earlier(tmp_path_factory) -> Path:
    """A finished report of toe-off (no images, no robustness)."""
    out = tmp_path_factory.mktemp("earlier") / "report"
    result = _run("report", "toe-off", "-o", out, *FAST)
    assert result.exit_code == 0, result.output
    return out


def _copy(earlier: Path, tmp_path: Path) -> Path:
    import shutil

    copy = tmp_path / "report"
    shutil.copytree(earlier, copy, symlinks=True)
    return copy


def test_the_report_writes_its_marker_and_lists_every_file(earlier):
    """The marker names the version; the manifest lists exactly the files written (not itself)."""
    marker = json.loads((earlier / MARKER_NAME).read_text())
    assert marker["format"] == 1 and marker["stancelab"]
    listed = {line for line in (earlier / MANIFEST_NAME).read_text().splitlines()
              if not line.startswith("#")}
    on_disk = {p.relative_to(earlier).as_posix() for p in earlier.rglob("*") if p.is_file()}
    assert listed == on_disk - {MARKER_NAME, MANIFEST_NAME}
    assert {"index.html", "results.json", "results.csv", "scenes/toe_off.html",
            "figures/toe_off-polygon.svg"} <= listed
    assert any(name.startswith(".cache/") for name in listed)


def test_a_users_results_json_scenes_and_figures_are_not_a_report(tmp_path):
    """The user's own results.json, scenes/ and figures/: refused, nothing touched."""
    (tmp_path / "results.json").write_text('{"mine": true}')
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "walk.yaml").write_text(library_path("toe-off").read_text())
    (tmp_path / "figures").mkdir()
    (tmp_path / "figures" / "plot.png").write_bytes(b"\x89PNG mine")
    before = _snapshot(tmp_path)
    result = _run("report", "toe-off", "-o", tmp_path, *FAST)
    assert result.exit_code == 2
    assert result.stderr == (f"error: {tmp_path}: is not empty and holds no stancelab report "
                             f"(no {MARKER_NAME}); choose a new or empty folder\n")
    assert _snapshot(tmp_path) == before


def test_an_input_inside_an_earlier_reports_scenes_is_refused_and_kept(earlier, tmp_path):
    """A scene put in an earlier report's scenes/ and given as input: exit 2, the file kept."""
    out = _copy(earlier, tmp_path)
    mine = out / "scenes" / "mine.yaml"
    mine.write_text(library_path("toe-off").read_text())
    before = _snapshot(out)
    result = _run("report", mine, "-o", out, *FAST)
    assert result.exit_code == 2
    assert result.stderr == (f"error: {mine}: lies inside the report folder {out}; move it out "
                             "or choose another folder (a report never reads its own folder)\n")
    assert _snapshot(out) == before


def test_a_folder_argument_holding_the_report_skips_only_the_reports_own_files(earlier,
                                                                              tmp_path):
    """A parent folder given as input: the report's files are not scenes, a user scene inside
    the report folder is refused."""
    out = _copy(earlier, tmp_path)
    (tmp_path / "walk.yaml").write_text(library_path("toe-off").read_text())
    result = _run("report", tmp_path, "-o", out, *FAST)
    assert result.exit_code == 0, result.output
    ids = [r["id"] for r in json.loads((out / "results.json").read_text())["scenes"]]
    assert ids == ["walk"]
    (out / "figures" / "mine.json").write_text("{}")
    result = _run("report", tmp_path, "-o", out, *FAST)
    assert result.exit_code == 2
    assert result.stderr.startswith(f"error: {out / 'figures' / 'mine.json'}: lies inside")
    assert (out / "figures" / "mine.json").read_text() == "{}"


@pytest.mark.parametrize("name", ["scenes", "figures", ".cache"])
def test_a_linked_folder_inside_the_report_is_refused(earlier, tmp_path, name):
    """scenes/, figures/ or .cache/ replaced by a link to another folder: refused, and nothing
    is written through it."""
    out = _copy(earlier, tmp_path)
    outside = tmp_path / "outside"
    outside.mkdir()
    (outside / "precious.txt").write_text("keep")
    for path in sorted((out / name).rglob("*"), reverse=True):
        path.unlink()
    (out / name).rmdir()
    (out / name).symlink_to(outside, target_is_directory=True)
    before, before_outside = _snapshot(out), _snapshot(outside)
    result = _run("report", "toe-off", "-o", out, *FAST)
    assert result.exit_code == 2
    assert result.stderr == (f"error: {out / name}: is a symbolic link; a report never writes "
                             "through links in its folder\n")
    assert (_snapshot(out), _snapshot(outside)) == (before, before_outside)


def test_a_linked_file_of_the_report_is_not_written_through(earlier, tmp_path):
    """results.json replaced by a link to a file outside: refused, the target unchanged."""
    out = _copy(earlier, tmp_path)
    target = tmp_path / "notes.json"
    target.write_text("mine")
    (out / "results.json").unlink()
    (out / "results.json").symlink_to(target)
    result = _run("report", "toe-off", "-o", out, *FAST)
    assert result.exit_code == 2
    assert result.stderr == (f"error: {out / 'results.json'}: is a symbolic link; a report "
                             "never writes through links in its folder\n")
    assert target.read_text() == "mine"
    assert (out / "results.json").is_symlink()


def test_a_file_the_report_did_not_write_is_neither_replaced_nor_deleted(earlier, tmp_path):
    """A user file where the report would write is refused; a user file beside the report's
    files survives a rerun that deletes the report's own stale figures."""
    out = _copy(earlier, tmp_path)
    (out / "figures" / "notes.txt").write_text("mine")
    result = _run("report", "lean-too-far", "-o", out, *FAST)
    assert result.exit_code == 0, result.output
    assert (out / "figures" / "notes.txt").read_text() == "mine"
    assert not (out / "figures" / "toe_off-polygon.svg").exists()  # ours, no longer named
    assert not (out / "scenes" / "toe_off.html").exists()
    assert (out / "figures" / "lean_too_far-polygon.svg").is_file()
    listed = (out / MANIFEST_NAME).read_text()
    assert "figures/toe_off-polygon.svg" not in listed and "notes.txt" not in listed
    squatter = out / "figures" / "toe_off-polygon.svg"
    squatter.write_text("mine too")
    result = _run("report", "toe-off", "-o", out, *FAST)
    assert result.exit_code == 2
    assert result.stderr.count("error:") == 1  # found when the figure is due: after the bar
    assert result.stderr.endswith(f"\nerror: {squatter}: was not written by stancelab report; "
                                  "refusing to overwrite it\n")
    assert squatter.read_text() == "mine too"


def test_a_broken_marker_is_refused(tmp_path):
    """A marker that is not ours (not JSON of format 1): refused, nothing written."""
    (tmp_path / MARKER_NAME).write_text("hello")
    result = _run("report", "toe-off", "-o", tmp_path, *FAST)
    assert result.exit_code == 2
    assert result.stderr.startswith(f"error: {tmp_path / MARKER_NAME}: is not a stancelab "
                                    "report marker")
    assert sorted(p.name for p in tmp_path.iterdir()) == [MARKER_NAME]


def test_an_interrupted_report_is_resumed(earlier, tmp_path):
    """A folder with the marker and the cache but no pages yet (a run killed before the end)
    is accepted: the rerun takes the finished scene from the cache and writes the pages."""
    out = _copy(earlier, tmp_path)
    for name in ("index.html", "results.json", "results.csv"):
        (out / name).unlink()
    for path in (*(out / "figures").iterdir(), *(out / "scenes").iterdir()):
        path.unlink()
    result = _run("report", "toe-off", "-o", out, *FAST)
    assert result.exit_code == 0, result.output
    assert "1 scene: 1 done (1 from the cache), 0 failed" in result.stdout
    assert (out / "figures" / "toe_off-polygon.svg").is_file()
    document = json.loads((out / "results.json").read_text())
    assert all((out / path).is_file() for r in document["scenes"]
               for path in r["figures"].values())
