"""Bad scene input through the command line: one exact stderr line, exit status 2, no traceback."""

from __future__ import annotations

import pytest

BASE = """\
name: t
mass: 30.0
com: [0.0, 0.0, 0.7]
contacts:
  - name: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    size: [0.2, 0.07]
    friction: 0.7
"""
POLYGON = BASE.replace("type: rectangle", "type: polygon")
POINT = BASE.replace("type: rectangle", "type: point").replace("    size: [0.2, 0.07]\n", "")
LOAD = "loads:\n  - {name: box, point: [0, 0, 1], wrench: [0, 0, -10, 0, 0, 0]}\n"


def _vertices(text: str) -> str:
    return POLYGON.replace("size: [0.2, 0.07]", f"vertices: {text}")


# (id, file name, file content or None for no file, exact message after "error: [TMP]/").
CASES = [
    ("unknown_top_key", "s.yaml", BASE + "colour: red\n",
     "s.yaml: colour: unknown key (valid keys: name, description, source, robot, mass, com, "
     "gravity, expect, contacts, loads, controller, ground, motion, table)"),
    ("unknown_key_close", "s.yaml", BASE.replace("com:", "comm:"),
     "s.yaml: comm: unknown key (did you mean 'com'?)"),
    ("unknown_contact_key", "s.yaml", BASE + "    frction: 0.7\n",
     "s.yaml: contacts[0].frction: unknown key (did you mean 'friction'?)"),
    ("friction_string", "s.yaml", BASE.replace("friction: 0.7", "friction: high"),
     "s.yaml: contacts[0].friction: must be a number, got 'high'"),
    ("friction_bool", "s.yaml", BASE.replace("friction: 0.7", "friction: yes"),
     "s.yaml: contacts[0].friction: must be a number, got true"),
    ("friction_nan", "s.yaml", BASE.replace("friction: 0.7", "friction: .nan"),
     "s.yaml: contacts[0].friction: must be a finite number, got nan"),
    ("friction_negative", "s.yaml", BASE.replace("friction: 0.7", "friction: -0.1"),
     "s.yaml: contacts[0].friction: must be >= 0, got -0.1"),
    ("position_scalar", "s.yaml", BASE.replace("[0.0, 0.1, 0.0]", "5"),
     "s.yaml: contacts[0].position: must be a list, got 5"),
    ("position_short", "s.yaml", BASE.replace("[0.0, 0.1, 0.0]", "[0.0, 0.1]"),
     "s.yaml: contacts[0].position: must have exactly 3 entries, got 2"),
    ("name_int", "s.yaml", BASE.replace("name: t", "name: 12"),
     "s.yaml: name: must be a string, got 12"),
    ("name_empty", "s.yaml", BASE.replace("name: t", "name: ''"),
     "s.yaml: name: must not be empty"),
    ("mass_negative", "s.yaml", BASE.replace("mass: 30.0", "mass: -3"),
     "s.yaml: mass: must be > 0, got -3"),
    ("type_circle", "s.yaml", BASE.replace("type: rectangle", "type: circle"),
     "s.yaml: contacts[0].type: must be one of 'rectangle', 'point' or 'polygon', got 'circle'"),
    ("quaternion_not_unit", "s.yaml", BASE + "    orientation: [1, 1, 0, 0]\n",
     "s.yaml: contacts[0].orientation: must be a unit quaternion (w, x, y, z), got norm 1.41421"),
    ("quaternion_and_rpy", "s.yaml", BASE + "    orientation: [1, 0, 0, 0]\n    rpy: [0, 0, 0]\n",
     "s.yaml: contacts[0].rpy: give either orientation (a quaternion) or rpy, not both"),
    ("size_negative", "s.yaml", BASE.replace("[0.2, 0.07]", "[0.2, -0.07]"),
     "s.yaml: contacts[0].size[1]: must be > 0, got -0.07"),
    ("size_zero", "s.yaml", BASE.replace("[0.2, 0.07]", "[0, 0.07]"),
     "s.yaml: contacts[0].size[0]: must be > 0, got 0"),
    ("fmin_above_fmax", "s.yaml", BASE + "    fmin: 50\n    fmax: 20\n",
     "s.yaml: contacts[0].fmax: must be >= fmin (50 N), got 20"),
    ("fmin_negative", "s.yaml", BASE + "    fmin: -5\n",
     "s.yaml: contacts[0].fmin: must be >= 0, got -5"),
    ("fmax_zero", "s.yaml", BASE + "    fmax: 0\n",
     "s.yaml: contacts[0].fmax: must be > 0, got 0"),
    ("rectangle_without_size", "s.yaml", BASE.replace("    size: [0.2, 0.07]\n", ""),
     "s.yaml: contacts[0]: a rectangle needs size: [length, width] or extent: {x: [..], y: [..]}"),
    ("size_and_extent", "s.yaml", BASE + "    extent: {x: [-0.1, 0.1], y: [-0.03, 0.03]}\n",
     "s.yaml: contacts[0].extent: give either size or extent, not both"),
    ("extent_reversed", "s.yaml",
     BASE.replace("size: [0.2, 0.07]", "extent: {x: [0.1, -0.1], y: [-0.03, 0.03]}"),
     "s.yaml: contacts[0].extent.x: must be [min, max] with min < max, got [0.1, -0.1]"),
    ("extent_without_y", "s.yaml", BASE.replace("size: [0.2, 0.07]", "extent: {x: [-0.1, 0.1]}"),
     "s.yaml: contacts[0].extent.y: is required"),
    ("point_with_size", "s.yaml", BASE.replace("type: rectangle", "type: point"),
     "s.yaml: contacts[0].size: a point contact takes no size"),
    ("model_on_point", "s.yaml", POINT + "    model: thesis\n",
     "s.yaml: contacts[0].model: only a rectangle takes a model, this contact is a point"),
    ("model_unknown", "s.yaml", BASE + "    model: fancy\n",
     "s.yaml: contacts[0].model: must be one of 'thesis' or 'corners', got 'fancy'"),
    ("polygon_not_convex", "s.yaml",
     _vertices("[[0, 0], [0.1, 0], [0.05, 0.02], [0.1, 0.1], [0, 0.1]]"),
     "s.yaml: contacts[0].vertices: polygon is not convex: vertex 2 turns right"),
    ("polygon_clockwise", "s.yaml", _vertices("[[0, 0], [0, 0.1], [0.1, 0.1], [0.1, 0]]"),
     "s.yaml: contacts[0].vertices: vertices must be counter-clockwise seen from the contact "
     "normal, got clockwise"),
    ("polygon_collinear", "s.yaml", _vertices("[[0, 0], [0.05, 0], [0.1, 0], [0.1, 0.1]]"),
     "s.yaml: contacts[0].vertices: polygon is not convex: vertex 1 is collinear with its "
     "neighbours"),
    ("polygon_star", "s.yaml", _vertices(
        "[[0.1, 0.0], [-0.0809, 0.0588], [0.0309, -0.0951], [0.0309, 0.0951], [-0.0809, -0.0588]]"),
     "s.yaml: contacts[0].vertices: polygon is not simple: its boundary winds 2 times"),
    ("polygon_two_vertices", "s.yaml", _vertices("[[0, 0], [0.1, 0]]"),
     "s.yaml: contacts[0].vertices: a polygon needs at least 3 vertices, got 2"),
    ("polygon_without_vertices", "s.yaml", POLYGON.replace("    size: [0.2, 0.07]\n", ""),
     "s.yaml: contacts[0]: a polygon needs vertices: [[x, y], ...] in the contact frame"),
    ("polygon_vertex_3d", "s.yaml", _vertices("[[0, 0, 0], [0.1, 0], [0.1, 0.1]]"),
     "s.yaml: contacts[0].vertices[0]: must have exactly 2 entries, got 3"),
    ("duplicate_contact_names", "s.yaml",
     BASE + "  - name: left_foot\n    type: point\n    position: [0, 0, 0]\n    friction: 0.5\n",
     "s.yaml: contacts[1].name: duplicate contact name 'left_foot' (also contacts[0])"),
    ("duplicate_load_names", "s.yaml",
     BASE + LOAD + "  - {name: box, point: [0, 0, 1], wrench: [0, 0, -10, 0, 0, 0]}\n",
     "s.yaml: loads[1].name: duplicate load name 'box' (also loads[0])"),
    ("load_wrench_short", "s.yaml", BASE + LOAD.replace("-10, 0, 0, 0]", "-10, 0, 0]"),
     "s.yaml: loads[0].wrench: must have exactly 6 entries, got 5"),
    ("missing_file", "missing.yaml", None, "missing.yaml: file not found"),
    ("invalid_yaml_indent", "s.yaml", BASE.replace("    type: rectangle", "   type: rectangle"),
     "s.yaml: line 6, column 4: invalid YAML: expected <block end>, but found "
     "'<block mapping start>'"),
    ("invalid_yaml_bracket", "s.yaml", "name: [t\n",
     "s.yaml: line 2, column 1: invalid YAML: expected ',' or ']', but got '<stream end>'"),
    ("duplicate_yaml_key", "s.yaml", BASE + "    friction: 0.5\n",
     "s.yaml: line 10, column 5: duplicate key 'friction' (first at line 9)"),
    ("empty_file", "s.yaml", "", "s.yaml: the file is empty"),
    ("top_level_list", "s.yaml", "- a\n- b\n",
     "s.yaml: a scene must be a mapping with keys such as name and contacts, got a list of 2"),
    ("contacts_missing", "s.yaml", "name: t\nmass: 30\n", "s.yaml: contacts: is required"),
    ("contacts_empty", "s.yaml", "name: t\nmass: 30\ncontacts: []\n",
     "s.yaml: contacts: must have at least 1 entry, got 0"),
    ("contact_not_mapping", "s.yaml", "name: t\nmass: 30\ncontacts:\n  - left_foot\n",
     "s.yaml: contacts[0]: must be a mapping, got 'left_foot'"),
    ("mass_without_robot", "s.yaml", BASE.replace("mass: 30.0\n", ""),
     "s.yaml: mass: is required when no robot is given"),
    ("unknown_robot", "s.yaml", BASE.replace("mass: 30.0", "robot: r2d2"),
     "s.yaml: robot: unknown robot 'r2d2'; built-in robots are apollo, berkeley_humanoid, g1, "
     "g1_with_hands, h1, op3, t1, talos, or give a path to an .xml or .urdf file"),
    ("robot_file_missing", "s.yaml", BASE.replace("mass: 30.0", "robot: models/r2d2.urdf"),
     "s.yaml: robot: robot file 'models/r2d2.urdf' not found"),
    ("unknown_link", "s.yaml", BASE.replace("mass: 30.0", "robot: g1") + "    link: left_foo\n",
     "s.yaml: contacts[0].link: 'left_foo' is not a body or site of robot 'g1' (did you mean "
     "'left_foot'?)"),
    ("gravity_up", "s.yaml", BASE + "gravity: [0, 0, 9.81]\n",
     "s.yaml: gravity: must point along -z (world z is up), got [0, 0, 9.81]"),
    ("pyramid_kind", "s.yaml", BASE + "    pyramid: {kind: middle, edges: 4}\n",
     "s.yaml: contacts[0].pyramid.kind: must be one of 'inner' or 'outer', got 'middle'"),
    ("pyramid_two_edges", "s.yaml", BASE + "    pyramid: {kind: inner, edges: 2}\n",
     "s.yaml: contacts[0].pyramid.edges: must be >= 3, got 2"),
    ("pyramid_fractional_edges", "s.yaml", BASE + "    pyramid: {kind: inner, edges: 4.5}\n",
     "s.yaml: contacts[0].pyramid.edges: must be an integer, got 4.5"),
    ("pyramid_without_kind", "s.yaml", BASE + "    pyramid: {edges: 4}\n",
     "s.yaml: contacts[0].pyramid.kind: is required"),
    ("thesis_model_six_edges", "s.yaml", BASE + "    pyramid: {kind: inner, edges: 6}\n",
     "s.yaml: contacts[0].pyramid.edges: the thesis rectangle model (3.42) needs 4 edges, got 6 "
     "(use model: corners)"),
    ("expect_unknown", "s.yaml", BASE + "expect: maybe\n",
     "s.yaml: expect: must be one of 'feasible' or 'infeasible', got 'maybe'"),
    ("com_strings", "s.yaml", BASE.replace("[0.0, 0.0, 0.7]", "[a, b, c]"),
     "s.yaml: com[0]: must be a number, got 'a'"),
    ("json_invalid", "s.json", '{"name": "t",}',
     "s.json: line 1, column 14: invalid JSON: Expecting property name enclosed in double quotes"),
    ("pymanoid_without_mass", "s.json",
     '{"com": {"pos": [0, 0, 0.9]}, "left_foot": {"pos": [0, 0.1, 0], "shape": [0.1, 0.05], '
     '"friction": 0.5}}',
     "s.json: com.mass: is required (a pymanoid stance without mass)"),
    ("pymanoid_negative_friction", "s.json",
     '{"com": {"pos": [0, 0, 0.9], "mass": 30}, "left_foot": {"pos": [0, 0.1, 0], '
     '"shape": [0.1, 0.05], "friction": -1}}',
     "s.json: left_foot.friction: must be >= 0, got -1"),
]


@pytest.mark.parametrize(("name", "content", "message"),
                         [(c[1], c[2], c[3]) for c in CASES], ids=[c[0] for c in CASES])
def test_bad_scene_gives_one_line_and_exit_2(run_cli, tmp_path, name, content, message):
    """Each bad scene gives exactly `error: <file>: <field>: <problem>`, exit 2, no traceback."""
    path = tmp_path / name
    if content is not None:
        path.write_text(content, encoding="utf-8")
    result = run_cli("check", str(path), "--no-robustness")
    stderr = result.stderr.replace(str(tmp_path), "[TMP]")
    assert result.exit_code == 2, result.output
    assert stderr == f"error: [TMP]/{message}\n"
    assert "Traceback" not in result.output
    assert result.stdout == ""


def test_the_table_has_at_least_30_distinct_cases():
    """The bad-input table is large enough and its cases are distinct."""
    assert len(CASES) >= 30
    assert len({c[0] for c in CASES}) == len(CASES)
    assert len({(c[1], c[2]) for c in CASES}) == len(CASES)


def test_a_directory_is_not_a_scene(run_cli, tmp_path):
    """A directory given as the scene is reported as such, exit 2."""
    result = run_cli("check", str(tmp_path))
    assert result.exit_code == 2
    assert result.stderr.replace(str(tmp_path), "[TMP]") == (
        "error: [TMP]: is a directory, not a scene file\n")


def test_unknown_name_without_a_suffix_mentions_the_library(run_cli):
    """A bare name that is neither a file nor a built-in scene points to `stancelab scenes`."""
    result = run_cli("check", "no-such-scene")
    assert result.exit_code == 2
    assert result.stderr == ("error: no-such-scene: file not found, and no built-in scene has "
                             "that name (`stancelab scenes` lists them)\n")


@pytest.mark.parametrize("com", ["1,2", "a,b,c", "1,2,3,4", "nan,0,0"])
def test_bad_com_option_gives_one_line(run_cli, com):
    """`--com` must be three finite numbers; otherwise one line naming the option, exit 2."""
    result = run_cli("check", "flat-double-support", "--com", com)
    assert result.exit_code == 2
    assert result.stderr == (f"error: --com: expected three numbers X,Y,Z in metres, got "
                             f"{com!r}\n")


def test_the_input_file_is_left_unchanged(run_cli, tmp_path):
    """Checking a scene (good or bad) never writes to it."""
    path = tmp_path / "s.yaml"
    path.write_text(BASE + "    fmin: -5\n", encoding="utf-8")
    before = path.read_bytes(), path.stat().st_mtime_ns
    run_cli("check", str(path))
    assert (path.read_bytes(), path.stat().st_mtime_ns) == before
