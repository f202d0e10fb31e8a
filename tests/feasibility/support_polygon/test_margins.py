"""Tests of the CoM margin: signed distance [m] to the support polygon and its verdict band."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import InvalidInputError
from feasibility.support_polygon import ray_shooting
from feasibility.support_polygon.margins import com_margin
from feasibility.support_polygon.support_polygon import PolygonKind, SupportPolygon
from feasibility.tolerances import Tolerances
from feasibility.verdict import Verdict
from tests.known_answers import four_flat_points, four_points_and_ceiling


@pytest.fixture(scope="module")
def square():
    stance, _ = four_flat_points()
    return ray_shooting.compute(stance)


@pytest.mark.parametrize(
    ("com", "distance", "verdict"),
    [
        ((0.0, 0.0, 0.9), 1.0, Verdict.FEASIBLE),
        ((0.7, -0.2, 0.9), 0.3, Verdict.FEASIBLE),
        ((1.0, 0.5, 0.9), 0.0, Verdict.UNCERTAIN),
        ((1.0 + 5e-7, 0.5, 0.9), -5e-7, Verdict.UNCERTAIN),
        ((1.3, 0.0, 0.9), -0.3, Verdict.INFEASIBLE),
        ((4.0, 5.0, 0.9), -5.0, Verdict.INFEASIBLE),  # nearest point: the corner (1, 1)
    ],
)
def test_signed_distance_and_verdict_on_the_square(square, com, distance, verdict):
    """Closed-form distances to [-1, 1]^2 (positive inside) and the 1e-6 m UNCERTAIN band."""
    margin = com_margin(square, com)
    assert margin.distance == pytest.approx(distance, abs=1e-9)
    assert margin.verdict is verdict
    assert margin.method == "ray_shooting"


def test_band_follows_the_tolerances(square):
    """A 1 cm band makes a CoM 5 mm inside UNCERTAIN."""
    margin = com_margin(square, (0.995, 0.0), tolerances=Tolerances(margin_band=1e-2))
    assert margin.distance == pytest.approx(0.005)
    assert margin.verdict is Verdict.UNCERTAIN


def test_empty_and_whole_plane():
    """EMPTY gives -inf (INFEASIBLE); the whole plane (force closure) gives +inf (FEASIBLE)."""
    empty = SupportPolygon(PolygonKind.EMPTY, np.zeros((0, 2)), method="m")
    assert com_margin(empty, (0.0, 0.0, 1.0)).distance == -np.inf
    assert com_margin(empty, (0.0, 0.0, 1.0)).verdict is Verdict.INFEASIBLE
    stance, _ = four_points_and_ceiling()
    plane = ray_shooting.compute(stance)
    margin = com_margin(plane, (30.0, -40.0, 1.0))  # outside the clipping box, still inside
    assert margin.distance == np.inf and margin.verdict is Verdict.FEASIBLE


@pytest.mark.parametrize(
    ("com", "message"),
    [
        ((0.0, 0.0, 0.0, 1.0), "Expected com to have shape (3,) but got (4,)"),
        ((0.0, np.inf, 1.0), "com must be finite, got [0.0, inf, 1.0]"),
    ],
)
def test_bad_com_is_rejected(square, com, message):
    """Wrong shapes and non-finite CoMs raise InvalidInputError, message verbatim."""
    with pytest.raises(InvalidInputError) as info:
        com_margin(square, com)
    assert str(info.value) == message
