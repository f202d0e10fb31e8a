"""The facet barrier V_P = sum 1/d_k and its minimiser (thesis 6.96-6.99): closed forms and a
cross-check against an independent derivative-free minimiser."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from feasibility.exceptions import EmptySetError, NumericalError
from feasibility.stance import build_stance_wrench_set
from feasibility.stance.optimal_com import facet_barrier, minimise_facet_barrier, optimal_com
from scenes import load_library_scene
from scenes.to_stance import scene_to_stance

EYE2 = np.eye(2)


def test_interval_with_scaled_rows_and_a_duplicate() -> None:
    """0 <= x <= 1 written as -x <= 0, 2x <= 2 and the duplicate 3x <= 3 (y free in a wide box):
    d is the normalised distance, so V = 1/x + 1/(1 - x) + 1/(10 - y) + 1/(10 + y), minimised
    at x = 1/2, y = 0 (V = 4.2) whatever the row scaling, the duplicate counted once."""
    a = np.array([[-1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [0.0, 1.0], [0.0, -1.0]])
    b = np.array([0.0, 2.0, 3.0, 10.0, 10.0])
    result = minimise_facet_barrier(a, b, np.zeros(2), EYE2)
    np.testing.assert_allclose(result.point, [0.5, 0.0], atol=1e-9)
    assert result.distances.size == 4
    assert result.potential == pytest.approx(2.0 + 2.0 + 0.2, rel=1e-12)


def test_triangle_closed_form() -> None:
    """x >= 0, y >= 0, x + y <= 1 (norm sqrt 2): V = 1/x + 1/y + sqrt(2)/(1 - x - y); its
    stationary point is x = y = 1 / (2 + 2^(1/4)), started from the Chebyshev centre."""
    a = np.array([[-1.0, 0.0], [0.0, -1.0], [1.0, 1.0]])
    b = np.array([0.0, 0.0, 1.0])
    result = minimise_facet_barrier(a, b, np.zeros(2), EYE2)
    t = 1.0 / (2.0 + 2.0 ** 0.25)
    np.testing.assert_allclose(result.point, [t, t], atol=1e-10)
    r = 1.0 / (2.0 + np.sqrt(2.0))  # the inscribed circle's centre and radius
    np.testing.assert_allclose(result.start, [r, r], atol=1e-9)


def test_random_polygon_matches_nelder_mead() -> None:
    """A random 6-D polytope sliced along 2 random directions: Newton's minimiser equals a
    Nelder-Mead minimisation of the same V_P (1e-6), and the gradient there is ~0."""
    rng = np.random.default_rng(7)
    a = rng.normal(size=(30, 6))
    b = 1.0 + rng.random(30)
    offset = 0.05 * rng.normal(size=6)
    gain = rng.normal(size=(6, 2))
    result = minimise_facet_barrier(a, b, offset, gain)
    unit = a / np.linalg.norm(a, axis=1)[:, None]
    unit_b = b / np.linalg.norm(a, axis=1)

    def potential(x):
        return facet_barrier(unit, unit_b, offset, gain, x)[0]

    reference = minimize(potential, result.start, method="Nelder-Mead",
                         options={"xatol": 1e-10, "fatol": 1e-14, "maxiter": 20000})
    np.testing.assert_allclose(result.point, reference.x, atol=1e-6)
    assert np.abs(result.gradient).max() < 1e-8 * result.potential
    assert result.potential <= potential(result.start)


def test_empty_and_unbounded_slices_are_refused() -> None:
    """x <= -1 and -x <= -1 (no interior): EmptySetError; a half-plane x <= 1: V_P has no
    minimiser (NumericalError)."""
    with pytest.raises(EmptySetError):
        minimise_facet_barrier(np.array([[1.0, 0.0], [-1.0, 0.0]]), np.array([-1.0, -1.0]),
                               np.zeros(2), EYE2)
    with pytest.raises(NumericalError):
        minimise_facet_barrier(np.array([[1.0, 0.0]]), np.array([1.0]), np.zeros(2), EYE2)


def test_symmetric_stance_has_its_optimum_in_the_middle() -> None:
    """flat-double-support (feet symmetric about the origin in x-z and y): the optimal CoM is at
    the origin (1e-9 m), strictly inside the support polygon, and lower in V_P than 200
    random feasible CoMs."""
    stance = scene_to_stance(load_library_scene("flat_double_support"))
    wrench_set = build_stance_wrench_set(stance)
    result = optimal_com(stance, wrench_set)
    np.testing.assert_allclose(result.point, 0.0, atol=1e-9)
    assert result.distances.min() > 0.0
    w0, w_xy = stance.required_contact_wrench_affine()
    h = wrench_set.h
    rows = np.hstack([h.A, h.b[:, None]]) / np.linalg.norm(h.A, axis=1)[:, None]
    rows = np.unique(np.round(rows, 12), axis=0)  # the faces, each once
    rng = np.random.default_rng(3)
    for x in rng.uniform(-0.1, 0.1, size=(200, 2)):
        value = facet_barrier(rows[:, :6], rows[:, 6], w0, w_xy, x)[0]
        assert value >= result.potential - 1e-12
