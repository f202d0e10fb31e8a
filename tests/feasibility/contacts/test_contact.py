"""Contract tests for every contact model: face and span agree, frames map exactly, inputs checked.

These run over every member of the family (rectangle thesis/corners, point, polygon), several
pyramids, with and without friction, and with every combination of fmin and fmax.
"""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import (
    Contact,
    ContactWrenchCone,
    PointContact,
    PolygonContact,
    PyramidSpec,
    RectangleContact,
)
from feasibility.exceptions import InvalidInputError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra.double_description import h_to_v, v_to_h
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.spatial import ReferenceFrame, Transform
from feasibility.wrench import wrench_to_contact_matrix, wrench_to_world_matrix

TOL = 1e-9
POSE = Transform.from_rpy(translation=[0.31, -0.22, 0.47], rpy=[0.4, -0.7, 2.1])
PAD = [[0.0, 0.0], [0.12, -0.02], [0.10, 0.08], [-0.02, 0.05]]  # convex ccw, not a rectangle
BOUNDS = [(0.0, None), (25.0, None), (0.0, 400.0), (25.0, 400.0)]


def _rect(model: str):
    def make(pyramid, friction, fmin, fmax):
        return RectangleContact("foot", POSE, extent_x=(-0.08, 0.13), extent_y=(-0.045, 0.05),
                                friction=friction, pyramid=pyramid, model=model, fmin=fmin,
                                fmax=fmax)
    return make


def _point(pyramid, friction, fmin, fmax):
    return PointContact("hand", POSE, friction=friction, pyramid=pyramid, fmin=fmin, fmax=fmax)


def _polygon(pyramid, friction, fmin, fmax):
    return PolygonContact("pad", POSE, vertices=PAD, friction=friction, pyramid=pyramid,
                          fmin=fmin, fmax=fmax)


FOUR_EDGE = [PyramidSpec("inner", 4), PyramidSpec("outer", 4)]
ANY_EDGE = [*FOUR_EDGE, PyramidSpec("inner", 3), PyramidSpec("outer", 6)]
FAMILY = [("rectangle-thesis", _rect("thesis"), FOUR_EDGE),
          ("rectangle-corners", _rect("corners"), ANY_EDGE),
          ("point", _point, ANY_EDGE),
          ("polygon", _polygon, ANY_EDGE)]
CASES = [
    pytest.param((make, pyr, mu, fmin, fmax),
                 id=f"{label}-{pyr.kind}{pyr.edges}-mu{mu}-fmin{fmin:g}-fmax{fmax}")
    for label, make, pyramids in FAMILY for pyr in pyramids for mu in (0.0, 0.7)
    for fmin, fmax in BOUNDS
]
POINT_FORCE_CASES = [case for case in CASES if not case.id.startswith("rectangle-thesis")]


@pytest.fixture(params=CASES)
def contact(request) -> Contact:
    make, pyramid, friction, fmin, fmax = request.param
    return make(pyramid, friction, fmin, fmax)


def irredundant_count(h: HPolyhedron) -> int:
    """Number of inequality rows left after LP-based redundancy removal, one row at a time.

    Row i is redundant when max a_i x over the other kept rows (and the equalities), capped by
    a_i x <= b_i + 1, does not exceed b_i.
    """
    n = h.normalized()
    keep = list(range(n.n_inequalities))
    for i in range(n.n_inequalities):
        others = [j for j in keep if j != i]
        a = np.vstack([n.A[others], n.A[i]])
        b = np.concatenate([n.b[others], [n.b[i] + 1.0]])
        res = solve_lp(-n.A[i], A_ub=a, b_ub=b, A_eq=n.A_eq, b_eq=n.b_eq)
        assert res.status is LpStatus.OPTIMAL
        if -res.objective <= n.b[i] + TOL:
            keep.remove(i)
    return len(keep)


def _unit(rows: np.ndarray) -> np.ndarray:
    return rows / np.linalg.norm(rows, axis=1, keepdims=True)


def _assert_same_rows_up_to_scale(got: np.ndarray, expected: np.ndarray) -> None:
    assert got.shape == expected.shape
    distance = np.linalg.norm(_unit(got)[:, None, :] - _unit(expected)[None, :, :], axis=2)
    assert np.all(distance.min(axis=1) < 1e-9)
    assert np.all(distance.min(axis=0) < 1e-9)


def _assert_same_points(got: np.ndarray, expected: np.ndarray) -> None:
    assert got.shape == expected.shape
    distance = np.linalg.norm(got[:, None, :] - expected[None, :, :], axis=2)
    assert np.all(distance.min(axis=1) < 1e-9)
    assert np.all(distance.min(axis=0) < 1e-9)


def test_every_span_generator_satisfies_every_face_row(contact: Contact) -> None:
    """Each span vertex satisfies A v <= b, A_eq v = b_eq and each ray A r <= 0, A_eq r = 0."""
    h, v = contact.face_matrix().normalized(), contact.span_matrix()
    assert np.all(h.violations(v.vertices) <= TOL)
    if v.rays.shape[0]:
        assert np.all(v.rays @ h.A.T <= TOL)
        assert np.all(np.abs(v.rays @ h.A_eq.T) <= TOL)


def test_face_converts_to_the_span_generators(contact: Contact) -> None:
    """h_to_v(face) has exactly the span's vertices and, up to positive scaling, its rays."""
    v = contact.span_matrix()
    got = h_to_v(contact.face_matrix())
    assert got.lines.shape[0] == 0
    _assert_same_points(got.vertices, v.vertices)
    assert got.rays.shape == v.rays.shape
    if v.rays.shape[0]:
        _assert_same_rows_up_to_scale(got.rays, v.rays)


def test_span_converts_to_the_canonical_face(contact: Contact) -> None:
    """v_to_h(span) has as many facets as the face without its redundant rows, the same
    equality space, and all its facets hold on every span generator."""
    h, v = contact.face_matrix(), contact.span_matrix()
    got = v_to_h(v)
    assert got.n_inequalities == irredundant_count(h)
    assert got.n_equalities == h.n_equalities  # the face's equality rows are independent
    if h.n_equalities:  # and span the same space
        assert np.linalg.matrix_rank(np.vstack([got.A_eq, h.A_eq])) == h.n_equalities
    assert np.all(got.violations(v.vertices) <= TOL)


def test_span_rays_are_normalised_to_unit_normal_force(contact: Contact) -> None:
    """Span rays have f_z = 1 and every vertex has fmin <= f_z <= fmax (or f_z = 0 for the
    origin of a cone)."""
    v = contact.span_matrix()
    assert np.array_equal(v.rays[:, 2], np.ones(v.rays.shape[0]))
    fz = v.vertices[:, 2]
    upper = contact.fmax if contact.fmax is not None else contact.fmin
    assert np.all(np.isclose(fz, contact.fmin) | np.isclose(fz, upper))


def test_contact_frame_cone_is_the_local_forms(contact: Contact) -> None:
    """wrench_cone(CONTACT) returns face_matrix() and span_matrix() with frame CONTACT."""
    cone = contact.wrench_cone(ReferenceFrame.CONTACT)
    assert isinstance(cone, ContactWrenchCone)
    assert cone.frame is ReferenceFrame.CONTACT
    assert np.array_equal(cone.h.A, contact.face_matrix().A)
    assert np.array_equal(cone.v.rays, contact.span_matrix().rays)


def test_world_cone_maps_back_to_the_local_cone(contact: Contact) -> None:
    """World generators are Ad^{-T} of the local ones, map back exactly with Ad^T, lie in the
    world H-form, and world rows are the local rows times Ad(R, x)^T with b unchanged."""
    local = contact.wrench_cone(ReferenceFrame.CONTACT)
    world = contact.wrench_cone()
    assert world.frame is ReferenceFrame.WORLD
    to_contact = wrench_to_contact_matrix(POSE)
    assert np.allclose(world.v.vertices @ to_contact.T, local.v.vertices, atol=1e-12)
    assert np.allclose(world.v.rays @ to_contact.T, local.v.rays, atol=1e-12)
    assert np.allclose(world.h.A, local.h.A @ to_contact, atol=1e-15)
    assert np.array_equal(world.h.b, local.h.b)
    assert np.all(world.h.normalized().violations(world.v.vertices) <= TOL)
    rng = np.random.default_rng(7)
    gens = np.vstack([local.v.vertices, local.v.rays])
    weights = rng.uniform(0, 1, size=(50, gens.shape[0]))
    weights[:, : local.v.vertices.shape[0]] /= weights[:, : local.v.vertices.shape[0]].sum(
        axis=1, keepdims=True
    )
    members = weights @ gens  # convex combination of vertices plus a conic one of rays
    mapped = members @ wrench_to_world_matrix(POSE).T
    assert np.all(world.h.normalized().violations(mapped) <= 1e-8)
    assert np.allclose(mapped @ to_contact.T, members, atol=1e-10)


@pytest.mark.parametrize("case", POINT_FORCE_CASES)
def test_world_rays_of_point_force_models_are_physical(case) -> None:
    """For the point-force models (corners, point, polygon) each world ray is the wrench
    (R g, (R p + t) x R g) of its edge force g at its force point p (the thesis model is not
    one: its tau_z = x_e f_y drops the -y_e f_x term)."""
    make, pyramid, friction, fmin, fmax = case
    contact = make(pyramid, friction, fmin, fmax)
    points = contact.force_points()
    local_rays = contact.span_matrix().rays
    n_per_point = local_rays.shape[0] // points.shape[0]
    world_rays = contact.wrench_cone().v.rays
    r, t = POSE.rotation, POSE.translation
    for k, ray in enumerate(local_rays):
        p_world = r @ points[k // n_per_point] + t
        f_world = r @ ray[:3]
        assert np.allclose(world_rays[k], np.concatenate([f_world, np.cross(p_world, f_world)]),
                           atol=1e-12)


def test_contact_exposes_its_pose() -> None:
    """position and normal are the frame origin and z axis in the world, returned as copies."""
    c = _point(PyramidSpec("inner"), 0.5, 0.0, None)
    assert np.array_equal(c.position, POSE.translation)
    assert np.array_equal(c.normal, POSE.rotation[:, 2])
    c.position[0] = 99.0
    assert c.position[0] == POSE.translation[0]
    assert c.transform_contact_to_world is POSE


@pytest.mark.parametrize("case", POINT_FORCE_CASES)
def test_world_force_points_are_the_posed_force_points(case) -> None:
    """world_force_points() is R p + t of every force point (1e-15 m), read-only, and the same
    array on each call (computed once per contact)."""
    make, pyramid, friction, fmin, fmax = case
    contact = make(pyramid, friction, fmin, fmax)
    world = contact.world_force_points()
    expected = contact.force_points() @ POSE.rotation.T + POSE.translation
    assert np.allclose(world, expected, rtol=0.0, atol=1e-15)
    assert not world.flags.writeable
    assert contact.world_force_points() is world


def test_base_class_is_abstract() -> None:
    """Contact cannot be instantiated: force_points and the cone hooks are abstract."""
    with pytest.raises(TypeError):
        Contact("x", POSE, friction=0.5, pyramid=PyramidSpec("inner"))  # type: ignore[abstract]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"friction": -0.1}, "friction must be >= 0, got -0.1"),
        ({"friction": float("inf")}, "friction must be finite, got inf"),
        ({"friction": "0.5"}, "friction must be a number, got '0.5'"),
        ({"fmax": True}, "fmax must be a number, got True"),
        ({"fmin": -1.0}, "fmin must be >= 0, got -1.0"),
        ({"fmin": float("nan")}, "fmin must be >= 0, got nan"),
        ({"fmin": 20.0, "fmax": 10.0}, "fmax must be > fmin, got fmax=10.0 <= fmin=20.0"),
        ({"fmax": 0.0}, "fmax must be > fmin, got fmax=0.0 <= fmin=0.0"),
        ({"fmax": float("inf")}, "fmax must be finite or None, got inf"),
        ({"pyramid": "inner"}, "pyramid must be a PyramidSpec, got 'inner'"),
        ({"name": ""}, "name must be a non-empty string, got ''"),
        ({"transform": np.eye(4)}, "transform_contact_to_world must be a Transform, got ndarray"),
    ],
)
@pytest.mark.parametrize("make", [_rect("thesis"), _point, _polygon])
def test_constructor_rejects_bad_common_arguments(make, kwargs, message) -> None:
    """Every contact type checks the common arguments at construction, message verbatim."""
    args = {"name": "c", "transform": POSE, "friction": 0.5, "pyramid": PyramidSpec("inner"),
            "fmin": 0.0, "fmax": None}
    args.update(kwargs)
    with pytest.raises(InvalidInputError) as err:
        if make is _point:
            PointContact(args["name"], args["transform"], friction=args["friction"],
                         pyramid=args["pyramid"], fmin=args["fmin"], fmax=args["fmax"])
        elif make is _polygon:
            PolygonContact(args["name"], args["transform"], vertices=PAD,
                           friction=args["friction"], pyramid=args["pyramid"],
                           fmin=args["fmin"], fmax=args["fmax"])
        else:
            RectangleContact(args["name"], args["transform"], extent_x=(-0.1, 0.1),
                             extent_y=(-0.05, 0.05), friction=args["friction"],
                             pyramid=args["pyramid"], fmin=args["fmin"], fmax=args["fmax"])
    assert str(err.value) == message


def test_wrench_cone_rejects_a_non_frame() -> None:
    """wrench_cone needs a ReferenceFrame member, not a string."""
    c = _point(PyramidSpec("inner"), 0.5, 0.0, None)
    with pytest.raises(InvalidInputError) as err:
        c.wrench_cone("world")  # type: ignore[arg-type]
    assert str(err.value) == "frame must be a ReferenceFrame (CONTACT or WORLD), got 'world'"
