"""Tests of the friction pyramids (thesis (3.37), Fig. 3.6): closed-form boundary points."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from feasibility.contacts import PyramidSpec
from feasibility.exceptions import InvalidInputError
from feasibility.polyhedra.double_description import h_to_v, v_to_h
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.v_polyhedron import VPolyhedron

MU = 0.7
EDGES = [3, 4, 5, 6, 8, 16]


def test_inner_four_edge_rows_are_the_thesis_pyramid() -> None:
    """inner/4 is |f_x|, |f_y| <= (mu/sqrt2) f_z: rows (+-1, 0, -mu~), (0, +-1, -mu~) (3.37)."""
    mt = MU / np.sqrt(2)
    expected = [[1, 0, -mt], [0, 1, -mt], [-1, 0, -mt], [0, -1, -mt]]
    assert np.array_equal(PyramidSpec("inner", 4).face_rows(MU), np.array(expected))
    assert PyramidSpec("inner", 4).mu_tilde(MU) == mt


def test_inner_four_edge_corner_lies_on_two_faces_and_the_cone() -> None:
    """(mu/sqrt2, mu/sqrt2, 1) is an edge: on faces +x and +y, inside the others, |f_t| = mu."""
    p = PyramidSpec("inner", 4)
    corner = np.array([MU / np.sqrt(2), MU / np.sqrt(2), 1.0])
    values = p.face_rows(MU) @ corner
    assert np.allclose(values[[0, 1]], 0.0, atol=1e-15)
    assert np.allclose(values[[2, 3]], -np.sqrt(2) * MU, rtol=1e-15)
    assert any(np.allclose(g, corner, atol=1e-15) for g in p.generators(MU))
    assert np.isclose(np.hypot(*corner[:2]), MU, rtol=1e-15)


def test_outer_four_edge_touches_the_cone_at_mu_zero_one() -> None:
    """outer/4 is |f_x|, |f_y| <= mu f_z: (mu, 0, 1) is on face +x only; the edges have
    |f_t| = mu sqrt2."""
    p = PyramidSpec("outer", 4)
    values = p.face_rows(MU) @ np.array([MU, 0.0, 1.0])
    assert values[0] == 0.0
    assert np.all(values[1:] < 0)
    assert np.array_equal(p.face_rows(MU), np.array(
        [[1, 0, -MU], [0, 1, -MU], [-1, 0, -MU], [0, -1, -MU]]))
    assert np.allclose(np.hypot(*p.generators(MU)[:, :2].T), MU * np.sqrt(2), rtol=1e-15)


@pytest.mark.parametrize("edges", EDGES)
def test_inner_edges_lie_on_the_coulomb_cone(edges: int) -> None:
    """inner/n: every edge has |f_t| = mu f_z exactly and lies on exactly two faces."""
    p = PyramidSpec("inner", edges)
    g = p.generators(MU)
    assert g.shape == (edges, 3)
    assert np.allclose(np.hypot(g[:, 0], g[:, 1]), MU, rtol=1e-14, atol=0)
    values = g @ p.face_rows(MU).T
    assert np.all(values <= 1e-15)
    assert np.all(np.sum(np.abs(values) <= 1e-14, axis=1) == 2)


@pytest.mark.parametrize("edges", EDGES)
def test_outer_faces_are_tangent_to_the_coulomb_cone(edges: int) -> None:
    """outer/n: face j touches the cone along (mu cos theta_j, mu sin theta_j, 1), a point
    strictly inside every other face, and 720 points of the cone's rim satisfy all faces."""
    p = PyramidSpec("outer", edges)
    rows = p.face_rows(MU)
    theta = 2 * np.pi * np.arange(edges) / edges
    touch = np.column_stack([MU * np.cos(theta), MU * np.sin(theta), np.ones(edges)])
    values = touch @ rows.T
    assert np.allclose(np.diag(values), 0.0, atol=1e-15)
    assert np.all(values[~np.eye(edges, dtype=bool)] < -1e-3)
    phi = np.linspace(0, 2 * np.pi, 720, endpoint=False)
    rim = np.column_stack([MU * np.cos(phi), MU * np.sin(phi), np.ones(phi.size)])
    assert np.all(rim @ rows.T <= 1e-15)
    distance = -rows[:, 2] / np.hypot(rows[:, 0], rows[:, 1])  # face distance from the axis
    assert np.allclose(distance, MU, rtol=1e-15)


@pytest.mark.parametrize("edges", EDGES)
def test_inner_pyramid_is_inside_the_outer_one(edges: int) -> None:
    """Inner edges satisfy the outer faces strictly; inner face distance is mu cos(pi/n)."""
    inner, outer = PyramidSpec("inner", edges), PyramidSpec("outer", edges)
    assert np.all(inner.generators(MU) @ outer.face_rows(MU).T < 0)
    assert np.isclose(inner.mu_tilde(MU), MU * np.cos(np.pi / edges), rtol=1e-15)


@pytest.mark.parametrize("kind", ["inner", "outer"])
@pytest.mark.parametrize("edges", EDGES)
def test_face_rows_and_generators_describe_the_same_cone(kind: str, edges: int) -> None:
    """h_to_v of the face rows gives the generators (up to scale), and v_to_h of the generators
    gives n facets parallel to the rows; the first face is normal to +x."""
    p = PyramidSpec(kind, edges)  # type: ignore[arg-type]
    rows, gens = p.face_rows(MU), p.generators(MU)
    assert rows[0, 1] == 0.0 and rows[0, 0] == 1.0
    v = h_to_v(HPolyhedron(rows, np.zeros(edges)))
    unit = gens / np.linalg.norm(gens, axis=1, keepdims=True)
    assert v.rays.shape == (edges, 3)
    assert np.all(np.min(np.linalg.norm(v.rays[:, None] - unit[None], axis=2), axis=1) < 1e-12)
    h = v_to_h(VPolyhedron.cone(gens))
    unit_rows = rows / np.linalg.norm(rows, axis=1, keepdims=True)
    assert h.n_inequalities == edges
    assert np.all(np.min(np.linalg.norm(h.A[:, None] - unit_rows[None], axis=2), axis=1) < 1e-12)


def test_zero_friction_collapses_to_the_normal() -> None:
    """mu = 0: every edge is (0, 0, 1) and every face row is (n_j, 0)."""
    p = PyramidSpec("inner", 5)
    assert np.array_equal(p.generators(0.0), np.tile([0.0, 0.0, 1.0], (5, 1)))
    assert np.array_equal(p.face_rows(0.0)[:, 2], np.zeros(5))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"kind": "middle"}, "pyramid kind must be one of ['inner', 'outer'], got 'middle'"),
        ({"kind": "inner", "edges": 2}, "pyramid edges must be >= 3, got 2"),
        ({"kind": "inner", "edges": 4.0}, "pyramid edges must be an integer, got 4.0"),
        ({"kind": "outer", "edges": True}, "pyramid edges must be an integer, got True"),
    ],
)
def test_spec_rejects_bad_input(kwargs, message) -> None:
    """PyramidSpec validates kind and edges with the exact message."""
    with pytest.raises(InvalidInputError) as err:
        PyramidSpec(**kwargs)
    assert str(err.value) == message


def test_methods_reject_negative_friction() -> None:
    """generators/face_rows/mu_tilde name the bad friction."""
    p = PyramidSpec("outer")
    for method in (p.generators, p.face_rows, p.mu_tilde, p.edge_slope):
        with pytest.raises(InvalidInputError) as err:
            method(-0.1)
        assert str(err.value) == "friction must be >= 0, got -0.1"


def test_spec_is_frozen_and_defaults_to_four_edges() -> None:
    """PyramidSpec is an immutable value with edges = 4 unless given."""
    p = PyramidSpec("inner")
    assert p.edges == 4
    assert p == PyramidSpec("inner", 4)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.edges = 6  # type: ignore[misc]
