"""Hostile scene files through `stancelab check`: one exact line, exit 2, no warning on stderr.

One table, run in one child process with bounded memory and a CPU budget per case
(tests/cli/bounded.py), so that a case that hangs or eats memory fails instead of the machine.
Messages are after ``error: <file>: ``.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from scenes.input_limits import LIMITS, MAX_DEPTH, MAX_FILE_BYTES
from tests.cli.bounded import run_bounded
from tests.scenes.test_bad_input import BASE, LOAD, POINT, POLYGON

URDF = """<robot name="r"><link name="base"><inertial><mass value="{mass}"/></inertial></link>
</robot>"""
MJCF = """<mujoco><worldbody><body name="torso"><inertial pos="0 0 0" mass="{mass}"
diaginertia="1 1 1"/></body></worldbody></mujoco>"""
RANGE = "(the documented limit), got"


def _robot(text: str) -> str:
    return BASE.replace("mass: 30.0\n", "robot: robot.{}\n".format(
        "urdf" if text.startswith("<robot") else "xml"))


def _polygon(n: int) -> str:
    import math

    vertices = [[round(0.1 * math.cos(2 * math.pi * k / n), 6),
                 round(0.05 * math.sin(2 * math.pi * k / n), 6)] for k in range(n)]
    return POLYGON.replace("size: [0.2, 0.07]", f"vertices: {vertices}")


def _contacts(n: int) -> str:
    item = BASE.split("contacts:\n")[1]
    return BASE.split("contacts:\n")[0] + "contacts:\n" + "".join(
        item.replace("left_foot", f"c{i}") for i in range(n))


def _bomb() -> str:
    lines = ["a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 9)]
    return "\n".join(lines) + "\n" + BASE


# (id, file name, content: str, bytes, or a callable(path) that makes the file; message)
CASES = [
    ("deep_list", "s.yaml", "x: " + "[" * 5000 + "]" * 5000 + "\n",
     f"line 1, column {MAX_DEPTH + 3}: nested more than {MAX_DEPTH} levels deep"),
    ("deep_map", "s.yaml", "".join("  " * i + f"k{i}:\n" for i in range(200)) + "  " * 200
     + "v: 1\n", f"line {MAX_DEPTH}, column {2 * MAX_DEPTH - 1}: nested more than {MAX_DEPTH} "
     "levels deep"),
    ("deep_json", "s.json", "[" * 100_000 + "]" * 100_000,
     f"nested more than {MAX_DEPTH} levels deep"),
    ("deep_json_under_python_limit", "s.json", '{"x": ' + "[" * 500 + "]" * 500 + "}",
     f"x{'[0]' * (MAX_DEPTH - 1)}: nested more than {MAX_DEPTH} levels deep"),
    ("list_as_key", "s.yaml", BASE + "? [a, b]\n: 1\n",
     "line 10, column 3: a key must be a name, not a list"),
    ("map_as_key", "s.yaml", BASE + "? {a: 1}\n: 1\n",
     "line 10, column 3: a key must be a name, not a mapping"),
    ("yaml_bomb", "s.yaml", _bomb(), "holds more than 100000 values (each use of a YAML alias "
     "counts again)"),
    ("json_5000_digits", "s.json", '{"name": "t", "mass": ' + "7" * 5000 + "}",
     "an integer of 5000 digits; at most 30"),
    ("yaml_5000_digits", "s.yaml", BASE.replace("mass: 30.0", "mass: " + "7" * 5000),
     "line 2, column 7: an integer of 5000 digits; at most 30"),
    ("utf16", "s.yaml", BASE.encode("utf-16"), "is UTF-16 text; save it as UTF-8"),
    ("binary", "s.yaml", bytes(range(256)), "is not UTF-8 text (byte 128)"),
    ("too_large", "s.yaml", lambda p: _sparse(p, MAX_FILE_BYTES + 1),
     "is 10.0 MiB, more than the 10 MiB a scene file may have"),
    ("dev_zero", "/dev/zero", None,
     "is not a regular file (a device, FIFO or socket); give a scene file"),
    ("dev_urandom", "/dev/urandom", None,
     "is not a regular file (a device, FIFO or socket); give a scene file"),
    ("fifo", "s.yaml", os.mkfifo,
     "is not a regular file (a device, FIFO or socket); give a scene file"),
    ("friction_1e308", "s.yaml", BASE.replace("friction: 0.7", "friction: 1e308"),
     f"contacts[0].friction: must be at most 100 in magnitude {RANGE} 1e+308"),
    ("size_1e308", "s.yaml", BASE.replace("[0.2, 0.07]", "[1e308, 0.07]"),
     f"contacts[0].size[0]: must be at most 1000 m in magnitude {RANGE} 1e+308"),
    ("mass_1e308", "s.yaml", BASE.replace("mass: 30.0", "mass: 1e308"),
     f"mass: must be at most 1e+06 kg in magnitude {RANGE} 1e+308"),
    ("mass_tiny", "s.yaml", BASE.replace("mass: 30.0", "mass: 1e-300"),
     f"mass: must be at least 0.001 kg {RANGE} 1e-300"),
    ("com_1e308", "s.yaml", BASE.replace("[0.0, 0.0, 0.7]", "[0.0, 0.0, 1e308]"),
     f"com[2]: must be at most 1000 m in magnitude {RANGE} 1e+308"),
    ("gravity_1e308", "s.yaml", BASE + "gravity: [0, 0, -1e308]\n",
     f"gravity[2]: must be at most 1000 m/s^2 in magnitude {RANGE} -1e+308"),
    ("position_1e308", "s.yaml", BASE.replace("[0.0, 0.1, 0.0]", "[1e308, 0.1, 0.0]"),
     f"contacts[0].position[0]: must be at most 1000 m in magnitude {RANGE} 1e+308"),
    ("vertex_1e308", "s.yaml", POLYGON.replace(
        "size: [0.2, 0.07]", "vertices: [[0, 0], [1e308, 0], [0, 1e308]]"),
     f"contacts[0].vertices[1][0]: must be at most 1000 m in magnitude {RANGE} 1e+308"),
    ("rpy_1e308", "s.yaml", BASE + "    rpy: [0, 0, 1e308]\n",
     f"contacts[0].rpy[2]: must be at most 1000 rad in magnitude {RANGE} 1e+308"),
    ("fmax_1e308", "s.yaml", BASE + "    fmax: 1e308\n",
     f"contacts[0].fmax: must be at most 1e+07 N in magnitude {RANGE} 1e+308"),
    ("load_point_1e308", "s.yaml", BASE + LOAD.replace("[0, 0, 1]", "[0, 0, 1e308]"),
     f"loads[0].point[2]: must be at most 1000 m in magnitude {RANGE} 1e+308"),
    ("load_huge", "s.yaml", BASE + LOAD.replace("-10,", "-1e300,"),
     f"loads[0].wrench[2]: must be at most 1e+07 N or N m in magnitude {RANGE} -1e+300"),
    ("unknown_key_1e308", "s.yaml", BASE + "colour: 1e308\n",
     f"colour: must be at most 1e+07 in magnitude {RANGE} 1e+308"),
    ("friction_inf", "s.yaml", BASE.replace("friction: 0.7", "friction: .inf"),
     "contacts[0].friction: must be a finite number, got inf"),
    ("friction_nan", "s.yaml", BASE.replace("friction: 0.7", "friction: .nan"),
     "contacts[0].friction: must be a finite number, got nan"),
    ("json_1e400", "s.json", '{"name": "t", "mass": 1e400, "contacts": []}',
     "mass: must be a finite number, got inf"),
    ("pyramid_1e5_edges", "s.yaml", POINT + "    pyramid: {kind: inner, edges: 100000}\n",
     f"contacts[0].pyramid.edges: at most {LIMITS['edges']} edges {RANGE} 100000"),
    ("pyramid_1e8_edges", "s.yaml", POINT + "    pyramid: {kind: inner, edges: 100000000}\n",
     f"contacts[0].pyramid.edges: at most {LIMITS['edges']} edges {RANGE} 100000000"),
    ("polygon_1000_vertices", "s.yaml", _polygon(1000),
     f"contacts[0].vertices: at most {LIMITS['vertices']} vertices {RANGE} 1000"),
    ("contacts_100", "s.yaml", _contacts(100),
     f"contacts: at most {LIMITS['contacts']} contacts {RANGE} 100"),
    ("generators", "s.yaml", _polygon(32).replace(
        "friction: 0.7", "friction: 0.7\n    pyramid: {kind: outer, edges: 32}"),
     f"contacts: 1024 friction-pyramid generators in all (contact points x pyramid edges), "
     f"more than the documented limit of {LIMITS['generators']}"),
    *[(f"{kind}_mass_{name}", "s.yaml",
       lambda p, xml=xml, mass=mass: _with_robot(p, xml.format(mass=mass)),
       f"robot: robot file {file!r}: {what} must be {problem}")
      for kind, xml, file, what in (
          ("urdf", URDF, "robot.urdf", "<mass value> of link 'base'"),
          ("mjcf", MJCF, "robot.xml", "<inertial mass> of body 'torso'"))
      for name, mass, problem in (
          ("text", "heavy", "a number, got 'heavy'"),
          ("nan", "nan", "between 0 and 1e+06 kg, got nan"),
          ("negative", "-5", "between 0 and 1e+06 kg, got -5"),
          ("1e308", "1e308", "between 0 and 1e+06 kg, got 1e308"))],
]


def _sparse(path: Path, size: int) -> None:
    with open(path, "wb") as handle:
        handle.truncate(size)


def _with_robot(path: Path, xml: str) -> None:
    robot = path.parent / ("robot.urdf" if xml.startswith("<robot") else "robot.xml")
    robot.write_text(xml)
    path.write_text(_robot(xml))


def _make(folder: Path, name: str, content) -> Path:
    if name.startswith("/dev/"):
        return Path(name)
    path = folder / name
    if callable(content):
        content(path)
    elif isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    return path


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory) -> dict[str, tuple[Path, dict]]:
    paths = {}
    for case_id, name, content, _ in CASES:
        paths[case_id] = _make(tmp_path_factory.mktemp(case_id), name, content)
    results = run_bounded([["check", str(p), "--no-robustness"] for p in paths.values()],
                          cpu_s=5)
    return {case_id: (paths[case_id], result)
            for case_id, result in zip(paths, results, strict=True)}


@pytest.mark.parametrize(("case_id", "message"), [(c[0], c[3]) for c in CASES],
                         ids=[c[0] for c in CASES])
def test_hostile_file_gives_one_line_and_exit_2(outcomes, case_id, message):
    path, result = outcomes[case_id]
    assert not result["out_of_time"], case_id
    assert result["exception"] is None
    assert result["stderr"] == f"error: {path}: {message}\n"
    assert result["exit_code"] == 2
    assert result["stdout"] == ""


def test_yaml_merge_keys_are_standard_yaml(run_cli, tmp_path):
    """``<<: *anchor`` merges a mapping (its keys may be overridden), as YAML 1.1 defines."""
    path = tmp_path / "merge.yaml"
    path.write_text(BASE.replace(
        "  - name: left_foot\n", "  - &foot\n    name: left_foot\n") + """\
  - <<: *foot
    name: right_foot
    position: [0.0, -0.1, 0.0]
""")
    result = run_cli("check", str(path), "--no-robustness", "--json")
    assert result.exit_code == 0, result.output
    import json

    contacts = json.loads(result.stdout)["contacts"]
    assert [c["name"] for c in contacts] == ["left_foot", "right_foot"]
    assert [c["friction"] for c in contacts] == [0.7, 0.7]
