"""URDF -> MuJoCo spec: package:// meshes resolved locally, unsupported meshes converted into the
cache, joints numbered as Pinocchio numbers them, a free root, effort limits on the motors."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin
import pytest
import trimesh

from balance.exceptions import RobotModelError
from balance.robots.torque_motors import load_spec_with_torque_motors
from balance.robots.urdf_model import load_urdf_spec, mesh_cache_dir

_LINK = """<link name="{name}"><inertial><origin xyz="0 0 -0.1"/><mass value="{mass}"/>
<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.015"/></inertial>{geometry}</link>"""
_JOINT = """<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>
<origin xyz="{xyz}"/><axis xyz="0 1 0"/><limit effort="{effort}" lower="-1" upper="1"
velocity="5"/></joint>"""


def _write_robot(folder: Path, mesh_uri: str) -> Path:
    """A base with two legs; the joints are listed in an order urdfdom does not use (z before a)."""
    links = [_LINK.format(name="base", mass=5.0, geometry=(
        f'<collision><geometry><mesh filename="{mesh_uri}"/></geometry></collision>'))]
    links += [_LINK.format(name=n, mass=1.0, geometry="") for n in ("leg_z", "leg_a", "foot_a")]
    joints = [_JOINT.format(name="z_hip", parent="base", child="leg_z", xyz="0 -0.1 0",
                            effort=30),
              _JOINT.format(name="a_hip", parent="base", child="leg_a", xyz="0 0.1 0",
                            effort=40),
              _JOINT.format(name="a_knee", parent="leg_a", child="foot_a", xyz="0 0 -0.3",
                            effort=50)]
    urdf = folder / "robots" / "toy.urdf"
    urdf.parent.mkdir(parents=True)
    urdf.write_text(f'<robot name="toy">{"".join(links)}{"".join(joints)}</robot>')
    return urdf


@pytest.fixture
def toy(tmp_path, monkeypatch) -> Path:
    """A toy URDF in a package folder ``toy_pkg`` whose base mesh is a PLY (not MuJoCo's)."""
    monkeypatch.setenv("STANCELAB_CACHE", str(tmp_path / "cache"))
    package = tmp_path / "share" / "toy_pkg"
    (package / "meshes").mkdir(parents=True)
    trimesh.creation.box(extents=(0.2, 0.1, 0.3)).export(package / "meshes" / "base.ply")
    return _write_robot(package, "package://toy_pkg/meshes/base.ply")


def test_joint_order_mass_and_limits_match_pinocchio(toy) -> None:
    """MuJoCo numbers the joints as Pinocchio (by name), the root stands on z = 0 (the 0.3 m
    base box's bottom), the masses and M agree, and the motors carry the URDF's effort limits."""
    spec, limits = load_spec_with_torque_motors(toy)
    model = spec.compile()
    pinocchio = pin.buildModelFromUrdf(str(toy), pin.JointModelFreeFlyer())
    names = tuple(model.joint(i).name for i in range(model.njnt))
    assert names == ("root_joint", "a_hip", "a_knee", "z_hip") == tuple(pinocchio.names[1:])
    assert model.jnt_type[0] == mujoco.mjtJoint.mjJNT_FREE
    np.testing.assert_allclose(model.qpos0[:7], [0, 0, 0.15, 1, 0, 0, 0], atol=1e-9)  # box on z=0
    assert float(model.body_mass.sum()) == pytest.approx(8.0, rel=1e-12)
    assert limits == {"a_hip": 40.0, "a_knee": 50.0, "z_hip": 30.0}
    q = pin.neutral(pinocchio)
    q[2] = 0.15
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    m_mj = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, m_mj)
    m_pin = pin.crba(pinocchio, pinocchio.createData(), q)
    m_pin = np.triu(m_pin) + np.triu(m_pin, 1).T
    np.testing.assert_allclose(m_mj, m_pin, atol=1e-12)  # identity base rotation: P = I


def test_unsupported_mesh_is_converted_once_into_the_cache(toy) -> None:
    """The PLY mesh becomes an STL under $STANCELAB_CACHE/meshes with the box's extents; a
    second load reuses the file."""
    model = load_urdf_spec(toy).compile()
    converted = list(mesh_cache_dir().glob("base-*.stl"))
    assert len(converted) == 1
    np.testing.assert_allclose(trimesh.load(converted[0]).extents, (0.2, 0.1, 0.3), atol=1e-9)
    mesh_geoms = [g for g in range(model.ngeom) if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
    assert len(mesh_geoms) == 1
    assert model.geom_contype[mesh_geoms[0]] == 1 and model.geom_conaffinity[mesh_geoms[0]] == 0
    stamp = converted[0].stat().st_mtime_ns
    load_urdf_spec(toy)
    assert converted[0].stat().st_mtime_ns == stamp


def test_missing_package_or_mesh_is_named(tmp_path) -> None:
    """A package that is not a folder above the URDF, or a missing mesh file, raises clearly."""
    urdf = _write_robot(tmp_path / "a", "package://nowhere_pkg/meshes/base.stl")
    with pytest.raises(RobotModelError, match="mesh package 'nowhere_pkg'"):
        load_urdf_spec(urdf)
    urdf = _write_robot(tmp_path / "b", "../meshes/missing.stl")
    with pytest.raises(RobotModelError, match="mesh '../meshes/missing.stl' not found"):
        load_urdf_spec(urdf)
