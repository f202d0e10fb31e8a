"""Robot meshes posed by MuJoCo forward kinematics."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import InvalidInputError
from web.robot_meshes import RobotMeshCache


@pytest.fixture(scope="module")
def g1():
    return RobotMeshCache().get("g1")


def test_visual_geoms_only(g1) -> None:
    """Only visual geoms are drawn (no collision group 3), each a valid triangle mesh."""
    assert len(g1.geoms) > 10
    for geom in g1.geoms:
        assert g1.model.geom_group[geom.geom_id] != 3
        assert geom.vertices.shape[1] == 3 and geom.faces.shape[1] == 3
        assert geom.faces.max() < geom.vertices.shape[0]


def test_base_translation_moves_every_geom(g1) -> None:
    """Translating the floating base by d moves every geom by d and keeps orientations."""
    q0 = g1.qpos0
    q1 = q0.copy()
    q1[:3] += [0.3, -0.2, 0.1]
    for (p0, r0), (p1, r1) in zip(g1.geom_poses(q0), g1.geom_poses(q1), strict=True):
        assert np.allclose(p1 - p0, [0.3, -0.2, 0.1], atol=1e-9)
        assert np.allclose(np.abs(r0 @ r1), 1.0, atol=1e-9)  # same rotation (q or -q)


def test_bad_qpos_shape(g1) -> None:
    """A qpos of the wrong length is refused with expected and actual shapes."""
    with pytest.raises(InvalidInputError,
                       match=rf"^Expected qpos to have shape \({g1.model.nq},\) but got \(3,\)$"):
        g1.geom_poses(np.zeros(3))


def test_talos_urdf_draws_its_visual_meshes() -> None:
    """Talos (a URDF, optional extra) is drawn with its visual meshes, not the collision hulls,
    with the simulator's qpos layout (free root joint, 32 joints)."""
    from tests.balance.robot_params import require_robot

    require_robot("talos")
    talos = RobotMeshCache().get("talos")
    assert talos.model.nq == 7 + 32
    assert len(talos.geoms) > 30
    for geom in talos.geoms:
        assert talos.model.geom_group[geom.geom_id] != 3
        assert talos.model.geom_contype[geom.geom_id] == 0
    assert len(talos.geom_poses(talos.qpos0)) == len(talos.geoms)
