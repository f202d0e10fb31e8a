"""Tests of RectangleContact: the consistent (3.42), its 16-ray span, TORO's foot, corners CWC."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from feasibility.contacts import PyramidSpec, RectangleContact
from feasibility.contacts.rectangle_contact import thesis_printed_face_matrix
from feasibility.exceptions import InvalidInputError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra.double_description import h_to_v, v_to_h
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.spatial import Transform

TORO_X, TORO_Y = (-0.08, 0.13), (-0.045, 0.05)  # thesis-ch3.md sections 4 and 13
OUTER, INNER = PyramidSpec("outer", 4), PyramidSpec("inner", 4)
# mu~ = 0.4 both ways: outer with mu = 0.4, inner with mu = 0.4 sqrt 2.
TORO_PYRAMIDS = [pytest.param(OUTER, 0.4, id="outer"),
                 pytest.param(INNER, 0.4 * np.sqrt(2), id="inner")]


def toro_foot(pyramid=OUTER, friction=0.4, *, model="thesis", fmin=0.0, fmax=None):
    return RectangleContact("left_foot", Transform.identity(), extent_x=TORO_X, extent_y=TORO_Y,
                            friction=friction, pyramid=pyramid, model=model, fmin=fmin,
                            fmax=fmax)


def fz_section(h: HPolyhedron, fz: float = 1.0) -> HPolyhedron:
    """The face form with f_z = fz added as an equality row."""
    return HPolyhedron(h.A, h.b, np.vstack([h.A_eq, np.eye(6)[2]]),
                       np.concatenate([h.b_eq, [fz]]), dim=6)


def lp_range(h: HPolyhedron, c: np.ndarray) -> tuple[float, float]:
    """(min, max) of c . w over h (both LPs must be optimal)."""
    low = solve_lp(c, A_ub=h.A, b_ub=h.b, A_eq=h.A_eq, b_eq=h.b_eq)
    high = solve_lp(-c, A_ub=h.A, b_ub=h.b, A_eq=h.A_eq, b_eq=h.b_eq)
    assert low.status is LpStatus.OPTIMAL and high.status is LpStatus.OPTIMAL
    return low.objective, -high.objective


def test_thesis_rows_are_the_consistent_matrix_for_toro() -> None:
    """face_matrix is (3.42) with rows 2-5 of thesis-ch3.md's "Recommended consistent matrix"
    and rows 8-11 of (3.41), for TORO's foot with mu~ = 0.4 and fmin = 50 N."""
    x0, x1, y0, y1, m = -0.08, 0.13, -0.045, 0.05, 0.4
    expected = np.array([
        [0, 0, -1, 0, 0, 0],
        [0, 0, x0, 0, 1, 0], [0, 0, -x1, 0, -1, 0],
        [0, 0, y0, -1, 0, 0], [0, 0, -y1, 1, 0, 0],
        [1, 0, -m, 0, 0, 0], [-1, 0, -m, 0, 0, 0],
        [0, -x0, m * x0, 0, m, 1], [0, x0, m * x0, 0, m, -1],
        [0, x1, -m * x1, 0, -m, -1], [0, -x1, -m * x1, 0, -m, 1],
    ])
    h = toro_foot(fmin=50.0).face_matrix()
    assert np.allclose(h.A, expected, rtol=0, atol=1e-15)
    assert np.array_equal(h.b, np.array([-50.0] + [0.0] * 10))
    assert h.n_equalities == 0


@pytest.mark.parametrize(("pyramid", "friction"), TORO_PYRAMIDS)
def test_toro_span_is_the_derived_16_rays(pyramid, friction) -> None:
    """The span rays are thesis-ch3.md's fixture: (f_x, f_y, tau_x, tau_y, tau_z) =
    (+-0.4, +-0.4, {-0.045, 0.05}, -0.13, 0.13 f_y) and (..., 0.08, -0.08 f_y) at f_z = 1."""
    rays = toro_foot(pyramid, friction).span_matrix().rays
    expected = [
        [fx, fy, 1.0, tx, -xe, xe * fy]
        for fx, fy, tx, xe in itertools.product((-0.4, 0.4), (-0.4, 0.4), (-0.045, 0.05),
                                                (0.13, -0.08))
    ]
    assert rays.shape == (16, 6)
    assert sorted(map(tuple, np.round(rays, 12))) == sorted(map(tuple, np.round(expected, 12)))
    assert any(np.allclose(r, [-0.4, -0.4, 1.0, -0.045, -0.13, -0.052]) for r in rays)


@pytest.mark.parametrize(("pyramid", "friction"), TORO_PYRAMIDS)
def test_toro_section_at_unit_normal_force_has_the_16_fixture_vertices(pyramid, friction):
    """h_to_v of the face cut at f_z = 1 gives exactly the 16 fixture vertices (our DD on the
    face rows, independent of the span code)."""
    foot = toro_foot(pyramid, friction)
    section = h_to_v(fz_section(foot.face_matrix()))
    assert section.vertices.shape == (16, 6) and section.rays.shape[0] == 0
    rays = foot.span_matrix().rays
    d = np.linalg.norm(section.vertices[:, None] - rays[None], axis=2)
    assert np.all(d.min(axis=1) < 1e-12)


def test_toro_cop_range_is_the_foot_not_its_mirror() -> None:
    """LP max/min of p_x = -tau_y/f_z at f_z = 1 is [-0.08, 0.13], and p_y = tau_x/f_z is
    [-0.045, 0.05] (A1: not [-0.08, 0.08])."""
    h = fz_section(toro_foot().face_matrix())
    assert np.allclose(lp_range(h, -np.eye(6)[4]), TORO_X, atol=1e-12)
    assert np.allclose(lp_range(h, np.eye(6)[3]), TORO_Y, atol=1e-12)


def test_printed_convention_shrinks_toro_cop_and_has_24_section_vertices() -> None:
    """The printed rows 2-5 (A1) cut TORO's x-CoP to [-0.08, 0.08] and the f_z = 1 section has
    24 vertices instead of 16, as thesis-ch3.md section 4 reports."""
    printed = thesis_printed_face_matrix(extent_x=TORO_X, extent_y=TORO_Y, mu_tilde=0.4)
    section = fz_section(printed)
    assert np.allclose(lp_range(section, -np.eye(6)[4]), (-0.08, 0.08), atol=1e-12)
    assert h_to_v(section).vertices.shape[0] == 24
    consistent = toro_foot().face_matrix()
    assert np.array_equal(printed.A[[0, *range(5, 11)]], consistent.A[[0, *range(5, 11)]])


def test_printed_and_consistent_agree_for_a_centred_rectangle() -> None:
    """For p_min = -p_max both conventions describe the same cone (same rays)."""
    printed = thesis_printed_face_matrix(extent_x=(-0.1, 0.1), extent_y=(-0.05, 0.05),
                                         mu_tilde=0.4)
    centred = RectangleContact.centred("f", Transform.identity(), size=(0.2, 0.1),
                                       friction=0.4, pyramid=OUTER)
    got = h_to_v(printed).rays
    expected = h_to_v(centred.face_matrix()).rays
    assert got.shape == expected.shape == (16, 6)
    assert np.all(np.linalg.norm(got[:, None] - expected[None], axis=2).min(axis=1) < 1e-12)


def test_cop_x_rows_are_implied_by_the_rotational_friction_rows() -> None:
    """Rows 2-3 are redundant (thesis-ch3.md): without them the cone has the same 16 rays, and
    |f_y| <= mu~ f_z holds though no row states it (the dropped line 2 of (3.37))."""
    h = toro_foot().face_matrix()
    keep = [0, *range(3, 11)]
    without = h_to_v(HPolyhedron(h.A[keep], h.b[keep]))
    assert without.rays.shape == (16, 6)
    assert np.allclose(lp_range(fz_section(h), np.eye(6)[1]), (-0.4, 0.4), atol=1e-12)


def test_thesis_model_allows_less_yaw_torque_than_corners() -> None:
    """At f_z = 1 and mu~ = 0.4: thesis max tau_z = 0.13 * 0.4 = 0.052 N·m; the corner model
    reaches 0.13 * 0.4 + 0.05 * 0.4 = 0.072 N·m (its -y_e f_x term)."""
    tau_z = np.eye(6)[5]
    assert np.isclose(lp_range(fz_section(toro_foot().face_matrix()), tau_z)[1], 0.052)
    corners = toro_foot(model="corners").face_matrix()
    assert np.isclose(lp_range(fz_section(corners), tau_z)[1], 0.072)


@pytest.mark.parametrize("pyramid", [INNER, OUTER], ids=["inner", "outer"])
@pytest.mark.parametrize("extent", [((-0.1, 0.1), (-0.05, 0.05)), (TORO_X, TORO_Y)],
                         ids=["centred", "toro"])
def test_corners_model_has_16_rays_and_16_facets(pyramid, extent) -> None:
    """Caron et al. 2015: 4 corner pyramids give exactly 16 generators and 16 facets; our
    closed-form rows equal v_to_h(span) up to scale and h_to_v(face) gives the 16 rays."""
    c = RectangleContact("f", Transform.identity(), extent_x=extent[0], extent_y=extent[1],
                         friction=0.8, pyramid=pyramid, model="corners")
    span, face = c.span_matrix(), c.face_matrix()
    facets = v_to_h(span)
    assert span.rays.shape == (16, 6) and facets.n_inequalities == 16
    rows = face.A[1:] / np.linalg.norm(face.A[1:], axis=1, keepdims=True)  # drop -f_z <= 0
    assert rows.shape == (16, 6)
    assert np.all(np.linalg.norm(rows[:, None] - facets.A[None], axis=2).min(axis=1) < 1e-12)
    assert h_to_v(face).rays.shape == (16, 6)


def test_corner_rays_are_point_forces_at_the_corners() -> None:
    """A corners ray is (g, p x g) for a pyramid edge g at a corner p: e.g. (mu~, mu~, 1) at
    (x_max, y_min) has tau = (y f_z, -x f_z, x f_y - y f_x) = (-0.045, -0.13, 0.07)."""
    rays = toro_foot(model="corners").span_matrix().rays
    assert any(np.allclose(r, [0.4, 0.4, 1.0, -0.045, -0.13, 0.13 * 0.4 + 0.045 * 0.4])
               for r in rays)


def test_corners_with_other_edge_counts_use_double_description() -> None:
    """Corners with 6-edge pyramids: 24 rays; the face has v_to_h(span)'s facets plus row 0."""
    c = toro_foot(PyramidSpec("inner", 6), 0.5, model="corners")
    assert c.span_matrix().rays.shape == (24, 6)
    assert c.face_matrix().n_inequalities == v_to_h(c.span_matrix()).n_inequalities + 1


def test_frictionless_rectangle_is_the_cop_box_with_equalities() -> None:
    """friction 0: A_eq fixes f_x = f_y = tau_z = 0; the rays are the 4 corner normal forces."""
    c = toro_foot(friction=0.0, fmin=10.0)
    h = c.face_matrix()
    assert np.array_equal(h.A_eq, np.eye(6)[[0, 1, 5]])
    assert h.n_inequalities == 5
    expected = [[0, 0, 1, y, -x, 0] for x, y in c.corners()]
    assert np.allclose(np.sort(c.span_matrix().rays, axis=0), np.sort(expected, axis=0))
    assert np.allclose(c.span_matrix().vertices, 10.0 * c.span_matrix().rays)


def test_fmin_and_fmax_give_a_polytope_of_32_vertices() -> None:
    """fmin = 50, fmax = 800 N: vertices fmin g_k and fmax g_k, no rays; the face gets
    f_z <= 800 as its last row."""
    c = toro_foot(fmin=50.0, fmax=800.0)
    v, h = c.span_matrix(), c.face_matrix()
    assert v.rays.shape[0] == 0 and v.vertices.shape == (32, 6)
    assert np.array_equal(np.unique(v.vertices[:, 2]), [50.0, 800.0])
    assert np.array_equal(h.A[-1], np.eye(6)[2]) and h.b[-1] == 800.0


def test_centred_uses_half_sizes_and_attributes() -> None:
    """centred(size=(L, W)) spans [-L/2, L/2] x [-W/2, W/2]; corners are ccw; force points are
    the corners at z = 0; mu_tilde = mu/sqrt2 for the inner pyramid."""
    c = RectangleContact.centred("f", Transform.identity(), size=(0.21, 0.095), friction=0.6,
                                 pyramid=INNER, model="corners", fmin=5.0)
    assert c.extent_x == (-0.105, 0.105) and c.extent_y == (-0.0475, 0.0475)
    assert c.model == "corners" and c.fmin == 5.0 and c.fmax is None
    assert np.array_equal(c.corners(), [[-0.105, -0.0475], [0.105, -0.0475], [0.105, 0.0475],
                                        [-0.105, 0.0475]])
    assert np.array_equal(c.force_points()[:, :2], c.corners())
    assert np.array_equal(c.force_points()[:, 2], np.zeros(4))
    assert c.mu_tilde == 0.6 / np.sqrt(2)


def test_stores_copies_of_its_inputs() -> None:
    """Mutating the extent arrays after construction does not change the contact."""
    ex, ey = np.array([-0.08, 0.13]), np.array([-0.045, 0.05])
    c = RectangleContact("f", Transform.identity(), extent_x=ex, extent_y=ey, friction=0.4,
                         pyramid=OUTER)
    before = c.face_matrix().A.copy()
    ex[1], ey[0] = 5.0, -5.0
    assert c.extent_x == (-0.08, 0.13) and c.extent_y == (-0.045, 0.05)
    assert np.array_equal(c.face_matrix().A, before)
    assert not c.face_matrix().A.flags.writeable


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"extent_x": (0.1, -0.1)}, "extent_x must be (min, max) with min < max, got (0.1, -0.1)"),
        ({"extent_y": (0.05, 0.05)},
         "extent_y must be (min, max) with min < max, got (0.05, 0.05)"),
        ({"extent_x": (0.0, 0.1, 0.2)}, "Expected extent_x to have shape (2,) but got (3,)"),
        ({"model": "soft"}, "model must be one of ['corners', 'thesis'], got 'soft'"),
        ({"pyramid": PyramidSpec("inner", 6)},
         "model 'thesis' needs a pyramid with 4 edges (mu~ of (3.37)), got 6 edges; "
         "use model='corners'"),
    ],
)
def test_constructor_rejects_bad_rectangles(kwargs, message) -> None:
    """Rectangle-specific arguments are checked at construction, message verbatim."""
    args = {"extent_x": (-0.1, 0.1), "extent_y": (-0.05, 0.05), "friction": 0.5,
            "pyramid": INNER, "model": "thesis"}
    args.update(kwargs)
    with pytest.raises(InvalidInputError) as err:
        RectangleContact("f", Transform.identity(), **args)
    assert str(err.value) == message


@pytest.mark.parametrize(
    ("size", "message"),
    [
        ((0.2, -0.1), "size must be (length_x, width_y) with both > 0, got (0.2, -0.1)"),
        ((0.2,), "Expected size to have shape (2,) but got (1,)"),
    ],
)
def test_centred_rejects_bad_sizes(size, message) -> None:
    """centred() names the bad size."""
    with pytest.raises(InvalidInputError) as err:
        RectangleContact.centred("f", Transform.identity(), size=size, friction=0.5,
                                 pyramid=INNER)
    assert str(err.value) == message
