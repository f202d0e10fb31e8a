"""Tests of PointContact: the frictionless (3.44) and the pyramid point contact."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PointContact, PyramidSpec
from feasibility.polyhedra.double_description import h_to_v, v_to_h
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.spatial import ReferenceFrame, Transform


def thesis_3_44(fmin: float) -> HPolyhedron:
    """(3.44) as printed: row 1 -f_z <= -fmin, rows 2-11 +-e_1, +-e_2, +-e_4, +-e_5, +-e_6 <= 0."""
    rows = [-np.eye(6)[2]]
    for i in (0, 1, 3, 4, 5):
        rows += [np.eye(6)[i], -np.eye(6)[i]]
    b = np.zeros(11)
    b[0] = -fmin
    return HPolyhedron(np.array(rows), b)


@pytest.mark.parametrize("fmin", [0.0, 30.0])
def test_frictionless_point_contact_equals_3_44(fmin: float) -> None:
    """friction 0 gives the same set as (3.44): f_z >= fmin, the other five components zero as
    five equality rows (not pairs); both convert to vertex (0, 0, fmin, 0, 0, 0) and ray e_3."""
    c = PointContact("hand", Transform.identity(), friction=0.0, pyramid=PyramidSpec("inner"),
                     fmin=fmin)
    h = c.face_matrix()
    assert h.n_equalities == 5 and h.n_inequalities == 1
    assert np.array_equal(h.A_eq, np.eye(6)[[0, 1, 3, 4, 5]])
    assert np.array_equal(h.b_eq, np.zeros(5))
    assert np.array_equal(h.A, -np.eye(6)[[2]]) and np.array_equal(h.b, [-fmin])
    ours, theirs = h_to_v(h), h_to_v(thesis_3_44(fmin))
    for v in (ours, theirs, c.span_matrix()):
        assert np.allclose(v.vertices, [[0, 0, fmin, 0, 0, 0]], atol=1e-12)
        assert np.allclose(v.rays / np.linalg.norm(v.rays), [np.eye(6)[2]], atol=1e-12)
    back = v_to_h(c.span_matrix())
    assert back.n_equalities == 5 and back.n_inequalities == 1


def test_pyramid_point_contact_transmits_force_but_no_torque() -> None:
    """With friction: rays are the pyramid edges with tau = 0; the face holds the pyramid
    rows on f and tau = 0 as three equality rows."""
    p = PyramidSpec("outer", 6)
    c = PointContact("knee", Transform.identity(), friction=0.5, pyramid=p)
    v, h = c.span_matrix(), c.face_matrix()
    assert np.array_equal(v.rays[:, :3], p.generators(0.5))
    assert np.array_equal(v.rays[:, 3:], np.zeros((6, 3)))
    assert np.array_equal(h.A[1:, :3], p.face_rows(0.5)) and not np.any(h.A[:, 3:])
    assert np.array_equal(h.A_eq, np.eye(6)[3:])


def test_point_contact_on_a_wall_pushes_along_its_normal_only() -> None:
    """A frictionless hand on a wall (contact z = world -x, at (0.5, 0, 1)) gives world
    wrenches f = -f_z e_x with tau = x x f, and nothing else (thesis-ch3.md section 8 case 5)."""
    pose = Transform.from_rpy(translation=[0.5, 0.0, 1.0], rpy=[0.0, -np.pi / 2, 0.0])
    c = PointContact("hand", pose, friction=0.0, pyramid=PyramidSpec("inner"), fmin=20.0)
    world = c.wrench_cone(ReferenceFrame.WORLD)
    assert np.allclose(c.normal, [-1.0, 0.0, 0.0], atol=1e-15)
    f = np.array([-20.0, 0.0, 0.0])
    assert np.allclose(world.v.vertices, [np.concatenate([f, np.cross([0.5, 0, 1.0], f)])])
    assert np.all(world.h.contains(world.v.vertices))
    assert not world.h.contains(world.v.vertices + np.array([0, 1.0, 0, 0, 0, 0]))[0]


def test_force_point_is_the_origin() -> None:
    """force_points() is the contact-frame origin, shape (1, 3)."""
    c = PointContact("toe", Transform.identity(), friction=0.3, pyramid=PyramidSpec("outer"))
    assert np.array_equal(c.force_points(), np.zeros((1, 3)))
