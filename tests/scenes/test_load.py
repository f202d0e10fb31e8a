"""Loading scene files: values, defaults, robot masses, YAML details and the error type."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import StancelabError
from scenes import DEFAULT_PYRAMID, SceneError, load_scene, scene_from_text
from scenes.contacts import DEFAULT_RECTANGLE_MODEL
from scenes.library import library_path

MINIMAL = """\
name: minimal
mass: 30.0
contacts:
  - name: foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    size: [0.2, 0.07]
    friction: 0.7
"""


def test_minimal_scene_gets_the_documented_defaults():
    """Omitted keys take their documented defaults: gravity, pyramid, model, fmin, orientation."""
    scene = scene_from_text(MINIMAL)
    contact = scene.contacts[0]
    assert scene.gravity == (0.0, 0.0, -9.81)
    assert scene.com is None and scene.loads == () and scene.robot is None
    assert contact.pyramid == DEFAULT_PYRAMID
    assert (contact.pyramid.kind, contact.pyramid.edges) == ("inner", 4)
    assert contact.pyramid_is_default is True
    assert contact.model == DEFAULT_RECTANGLE_MODEL == "thesis"  # resolved once, at load
    assert contact.fmin == 0.0 and contact.fmax is None
    assert contact.transform_contact_to_world.rotation.tolist() == [[1, 0, 0], [0, 1, 0],
                                                                     [0, 0, 1]]


def test_explicit_pyramid_is_not_marked_default():
    """A pyramid given in the file is kept and not flagged as the default."""
    scene = scene_from_text(MINIMAL + "    pyramid: {kind: outer, edges: 6}\n    model: corners\n")
    contact = scene.contacts[0]
    assert (contact.pyramid.kind, contact.pyramid.edges) == ("outer", 6)
    assert contact.pyramid_is_default is False


def test_yaml_12_exponent_floats_are_numbers():
    """`mass: 3e1` is the number 30 (PyYAML alone would read the string '3e1')."""
    scene = scene_from_text(MINIMAL.replace("mass: 30.0", "mass: 3e1"))
    assert scene.mass == 30.0


def test_rpy_orientation_follows_rz_ry_rx():
    """rpy = (0, 0, pi/2) turns the contact x axis onto world +y (R = Rz Ry Rx)."""
    scene = scene_from_text(MINIMAL + "    rpy: [0.0, 0.0, 1.5707963267948966]\n")
    rotation = scene.contacts[0].transform_contact_to_world.rotation
    assert rotation[:, 0] == pytest.approx([0.0, 1.0, 0.0], abs=1e-15)
    assert rotation[:, 2] == pytest.approx([0.0, 0.0, 1.0], abs=1e-15)


def test_nearly_unit_quaternion_is_normalised():
    """A hand-typed quaternion within 1e-3 of unit norm is accepted and normalised exactly."""
    scene = scene_from_text(MINIMAL + "    orientation: [0.7071, 0.7071, 0.0, 0.0]\n")
    rotation = scene.contacts[0].transform_contact_to_world.rotation
    assert rotation @ rotation.T == pytest.approx(np.eye(3), abs=1e-12)
    assert rotation[:, 2] == pytest.approx([0.0, -1.0, 0.0], abs=1e-12)  # Rx(+90deg) z = -y


def test_robot_mass_is_the_sum_of_the_model_masses():
    """With `robot: g1` and no mass, the mass is the G1 MJCF's summed inertial mass."""
    scene = load_scene(library_path("flat-double-support"))
    assert scene.robot == "g1"
    assert scene.mass_from_robot is True
    assert scene.mass == pytest.approx(33.341142, abs=1e-9)


def test_explicit_mass_wins_over_the_robot():
    """A scene that gives both robot and mass uses its own mass."""
    scene = scene_from_text(MINIMAL.replace("mass: 30.0", "robot: g1\nmass: 35.0"))
    assert scene.mass == 35.0 and scene.mass_from_robot is False


def test_robot_path_is_relative_to_the_scene_file(tmp_path):
    """`robot: model.urdf` is found next to the scene; its link masses are summed."""
    (tmp_path / "model.urdf").write_text(
        '<robot name="r"><link name="base"><inertial><mass value="2.5"/></inertial></link>'
        '<link name="foot"><inertial><mass value="0.5"/></inertial></link></robot>')
    scene_file = tmp_path / "s.yaml"
    scene_file.write_text(MINIMAL.replace("mass: 30.0", "robot: model.urdf")
                          + "    link: foot\n")
    scene = load_scene(scene_file)
    assert scene.mass == pytest.approx(3.0) and scene.contacts[0].link == "foot"


def test_json_file_in_our_format(tmp_path):
    """A .json file with `contacts` is read as a Stancelab scene, not as pymanoid."""
    path = tmp_path / "s.json"
    path.write_text('{"name": "j", "mass": 10, "contacts": [{"name": "p", "type": "point", '
                    '"position": [0, 0, 0], "friction": 0.3}]}')
    scene = load_scene(path)
    assert scene.name == "j" and scene.contacts[0].kind == "point"


def test_scene_error_is_a_stancelab_error_with_its_parts():
    """SceneError keeps file, field path and problem, and str() is the one line."""
    with pytest.raises(SceneError) as info:
        scene_from_text(MINIMAL.replace("friction: 0.7", "friction: -1"), file="f.yaml")
    error = info.value
    assert isinstance(error, StancelabError)
    assert (error.file, error.field_path, error.problem) == (
        "f.yaml", "contacts[0].friction", "must be >= 0, got -1")
    assert str(error) == "f.yaml: contacts[0].friction: must be >= 0, got -1"


def test_typed_right_angle_is_snapped_and_evaluates():
    """A wall at rpy 1.5707963 (pi/2 typed to 7 decimals) is read as exactly pi/2 and evaluates."""
    import numpy as np

    from scenes.evaluation import AnalysisOptions, analyse

    text = library_path("hand-on-wall").read_text()
    scene = scene_from_text(text.replace("-1.5707963267948966", "-1.5707963"))
    rotation = scene.contact("right_hand").transform_contact_to_world.rotation
    np.testing.assert_array_equal(rotation, [[1, 0, 0], [0, 0, 1], [0, -1, 0]])
    assert analyse(scene, AnalysisOptions(method="slice", robustness=False)).polygon.area > 0
