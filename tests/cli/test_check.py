"""`stancelab check`: golden text and JSON output, every exit code, options that change results."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest

GOLDEN = Path(__file__).resolve().parent / "golden"

REQUIRED_KEYS = {"scene", "feasible", "support_polygon", "com", "com_margin", "robustness", "cwc",
                 "timings"}


def _normalise_json(document: dict) -> dict:
    """Round floats (6 decimals; the SOCP's robustness to 3) and keep only the timing keys."""

    def walk(value):
        if isinstance(value, dict):
            return {k: walk(v) for k, v in value.items()}
        if isinstance(value, list):
            return [walk(v) for v in value]
        if isinstance(value, float):
            return round(value, 6) + 0.0
        return value

    out = walk(document)
    if out["robustness"] is not None:
        out["robustness"] = round(out["robustness"], 3)
    out["timings"] = sorted(out["timings"])
    return out


def _golden(name: str, actual: str) -> str:
    path = GOLDEN / name
    if os.environ.get("STANCELAB_UPDATE_GOLDEN") == "1":
        path.write_text(actual, encoding="utf-8")
    return path.read_text(encoding="utf-8")


def test_check_text_matches_golden(run_cli, redact):
    """The readable summary of flat-double-support is exactly the golden file (timings redacted)."""
    result = run_cli("check", "flat-double-support")
    assert result.exit_code == 0, result.output
    actual = redact(result.stdout)
    assert actual == _golden("check_flat_double_support.txt", actual)
    assert result.stderr == ""


def test_check_json_matches_golden(run_cli):
    """`--json` prints one JSON document equal to the golden one (floats to 1e-6, no timings)."""
    result = run_cli("check", "flat-double-support", "--json")
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    actual = json.dumps(_normalise_json(document), indent=2) + "\n"
    assert actual == _golden("check_flat_double_support.json", actual)
    assert "\x1b[" not in result.stdout


def test_json_has_the_required_keys_and_closed_form_polygon(run_cli):
    """The JSON keys are there and the polygon is the hull of the two feet (fmin = 0, Fig. 3.10)."""
    document = json.loads(run_cli("check", "flat-double-support", "--json",
                                  "--no-robustness").stdout)
    assert REQUIRED_KEYS <= set(document)
    polygon = document["support_polygon"]
    assert set(polygon) >= {"vertices", "area", "bounded", "empty"}
    corners = [(-0.1, -0.135), (0.1, -0.135), (0.1, 0.135), (-0.1, 0.135)]
    assert len(polygon["vertices"]) == 4
    for corner in corners:
        assert min(math.dist(corner, v) for v in polygon["vertices"]) <= 1e-9
    assert polygon["area"] == pytest.approx(0.2 * 0.27, abs=1e-12)
    assert polygon["bounded"] is True and polygon["empty"] is False
    assert document["com_margin"] == pytest.approx(0.1, abs=1e-9)
    assert document["feasible"] is True and document["verdict"] == "feasible"
    assert document["cwc"]["facets"] > 0 and document["cwc"]["generators"] > 0
    assert all(isinstance(v, float) and v >= 0 for v in document["timings"].values())


def test_vertices_are_counter_clockwise(run_cli):
    """The JSON vertices of a multi-contact polygon have a positive shoelace area."""
    document = json.loads(run_cli("check", "hand-on-wall", "--json", "--no-robustness").stdout)
    v = document["support_polygon"]["vertices"]
    assert len(v) >= 3
    shoelace = 0.5 * sum(v[i][0] * v[(i + 1) % len(v)][1] - v[(i + 1) % len(v)][0] * v[i][1]
                         for i in range(len(v)))
    assert shoelace == pytest.approx(document["support_polygon"]["area"], rel=1e-9)
    assert shoelace > 0


def test_exit_1_when_infeasible(run_cli):
    """A CoM 10 cm in front of the toes: exit 1, negative margin of -0.1 m, feasible false."""
    result = run_cli("check", "lean-too-far", "--json", "--no-robustness")
    assert result.exit_code == 1
    document = json.loads(result.stdout)
    assert document["feasible"] is False and document["verdict"] == "infeasible"
    assert document["com_margin"] == pytest.approx(-0.1, abs=1e-6)


def test_empty_polygon_gives_null_margin_and_exit_1(run_cli):
    """On a slope steeper than the friction cone the polygon is empty; the margin is null."""
    result = run_cli("check", "infeasible-slope", "--json", "--no-robustness")
    assert result.exit_code == 1
    document = json.loads(result.stdout)
    assert document["support_polygon"]["empty"] is True
    assert document["support_polygon"]["vertices"] == []
    assert document["com_margin"] is None and document["com_inside"] is False


def test_exit_2_on_bad_input(run_cli, tmp_path):
    """A scene with a negative friction exits 2 with one line on stderr and nothing on stdout."""
    path = tmp_path / "bad.yaml"
    path.write_text("name: b\nmass: 1\ncontacts:\n  - {name: p, type: point, "
                    "position: [0, 0, 0], friction: -1}\n")
    result = run_cli("check", path, "--json")
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr


def test_exit_2_on_unknown_method(run_cli):
    """An unknown --method is a usage error, exit 2."""
    assert run_cli("check", "flat-double-support", "--method", "magic").exit_code == 2


def test_exit_101_on_an_internal_error(run_cli, monkeypatch):
    """A bug (any non-Stancelab exception) exits 101 and keeps the traceback on stderr."""
    import scenes.evaluation as check_module  # check imports analyse when it runs

    def broken(*args, **kwargs):
        raise RuntimeError("boom")

    monkeypatch.setattr(check_module, "analyse", broken)
    result = run_cli("check", "flat-double-support")
    assert result.exit_code == 101
    assert "Traceback" in result.stderr and "RuntimeError: boom" in result.stderr
    assert result.stderr.rstrip().endswith(
        "error: internal error (RuntimeError); this is a bug in stancelab")


def test_com_option_overrides_the_scene(run_cli):
    """`--com 0.05,0,0.7` on flat feet: margin 0.05 m; `--com 0.3,0,0.7`: -0.2 m, exit 1."""
    inside = json.loads(run_cli("check", "flat-double-support", "--com", "0.05,0,0.7", "--json",
                                "--no-robustness").stdout)
    assert inside["com"] == [0.05, 0.0, 0.7]
    assert inside["com_margin"] == pytest.approx(0.05, abs=1e-9)
    outside = run_cli("check", "flat-double-support", "--com", "0.3,0,0.7", "--json",
                      "--no-robustness")
    assert outside.exit_code == 1
    assert json.loads(outside.stdout)["com_margin"] == pytest.approx(-0.2, abs=1e-9)


@pytest.mark.parametrize("method", ["ray_shooting", "bretl", "lp"])
def test_other_methods_agree_with_the_slice(run_cli, method):
    """Ray shooting (also by its old name bretl) and the LP oracle find the slice's area."""
    slice_doc = json.loads(run_cli("check", "lift-box", "--json", "--no-robustness",
                                   "--method", "slice").stdout)
    assert slice_doc["method"] == "slice"
    other = json.loads(run_cli("check", "lift-box", "--json", "--no-robustness",
                               "--method", method).stdout)
    assert other["method"] == {"bretl": "ray_shooting"}.get(method, method)
    assert other["support_polygon"]["area"] == pytest.approx(
        slice_doc["support_polygon"]["area"], rel=1e-4)
    assert other["feasible"] is slice_doc["feasible"] is True


def test_loads_report_capacity(run_cli):
    """lift-box: the 12.2 kg box, half in each hand, is carried, each half with a capacity
    factor above 1."""
    document = json.loads(run_cli("check", "lift-box", "--json", "--no-robustness").stdout)
    assert [box["name"] for box in document["loads"]] == ["box_left", "box_right"]
    for box in document["loads"]:
        assert box["carried"] is True
        assert box["factor"] > 1 and math.isfinite(box["factor"])


def test_text_names_the_pyramid_of_each_contact(run_cli, tmp_path):
    """A contact without `pyramid` is printed with "(default)"; an explicit one without it."""
    path = tmp_path / "s.yaml"
    path.write_text("name: s\nmass: 10\ncom: [0, 0, 0.5]\ncontacts:\n"
                    "  - {name: a, type: rectangle, position: [0, 0.1, 0], size: [0.2, 0.1], "
                    "friction: 0.7}\n"
                    "  - {name: b, type: rectangle, position: [0, -0.1, 0], size: [0.2, 0.1], "
                    "friction: 0.7, pyramid: {kind: outer, edges: 8}, model: corners}\n")
    result = run_cli("check", path, "--no-robustness")
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert any(line.startswith("a ") and "inner/4 (default)" in line for line in lines)
    assert any(line.startswith("b ") and "outer/8" in line and "default" not in line
               for line in lines)


def test_a_pipeline_failure_names_the_scene_and_exits_2(run_cli, monkeypatch):
    """A NumericalError inside the pipeline becomes one line naming the scene file, exit 2."""
    import scenes.evaluation as evaluation_module
    from feasibility.exceptions import NumericalError

    def ambiguous(*args, **kwargs):
        raise NumericalError("double description: input row 4 is ambiguous")

    monkeypatch.setattr(evaluation_module, "build_stance_wrench_set", ambiguous)
    result = run_cli("check", "hand-on-wall")
    assert result.exit_code == 2
    line = result.stderr.strip()
    assert line.startswith("error: ") and line.endswith(
        "hand_on_wall.yaml: cannot evaluate the scene: double description: input row 4 is "
        "ambiguous")
    assert "Traceback" not in result.stderr


def test_optimal_com_and_the_robots_soles(run_cli):
    """flat-double-support names the G1, whose soles (x -0.05..0.12) are shorter than the
    scene's 20 cm feet: by default check evaluates the scene's rectangles and says so; with
    --soles robot it evaluates the clipped soles (the polygon's x from -0.05 to 0.10 here, the
    clipped feet's extent) and says that. The optimal CoM (min sum 1/d_k) lies strictly inside
    the polygon in both, at the symmetric scene's centre (0, 0) as written."""
    scene = json.loads(run_cli("check", "flat-double-support", "--json",
                               "--no-robustness").stdout)
    assert scene["soles"] == "scene" and "extend beyond robot g1's soles" in scene["notes"][0]
    assert scene["optimal_com"] == pytest.approx([0.0, 0.0], abs=1e-9)
    robot = json.loads(run_cli("check", "flat-double-support", "--json", "--no-robustness",
                               "--soles", "robot").stdout)
    assert robot["soles"] == "robot" and "clipped" in robot["notes"][0]
    xs = [v[0] for v in robot["support_polygon"]["vertices"]]
    assert min(xs) == pytest.approx(-0.05) and max(xs) == pytest.approx(0.10)
    best = robot["optimal_com"]
    assert -0.05 < best[0] < 0.10 and abs(best[1]) < 1e-9
    bare = json.loads(run_cli("check", "lift-box", "--json", "--no-robustness").stdout)
    assert bare["soles"] is None and bare["notes"] == []
