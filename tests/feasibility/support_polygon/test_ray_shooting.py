"""Tests of Bretl-Lall ray shooting: the refinement, the polygon clean-up and the LP backends.

Known-answer and cross-method tests are in test_known_polygons.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import InvalidInputError, NumericalError
from feasibility.support_polygon import ray_shooting
from feasibility.support_polygon.span_lp import SupportShot
from feasibility.support_polygon.support_polygon import PolygonKind
from feasibility.tolerances import Tolerances
from tests.known_answers import TILTED_SCENES, four_points_and_ceiling, hausdorff


def support_of(vertices: np.ndarray):
    """Exact support oracle of a convex polygon: the vertex maximising d . x (no range)."""

    def support(angle, _hint):
        d = np.array([np.cos(angle), np.sin(angle)])
        return SupportShot(point=vertices[int(np.argmax(vertices @ d))], lo=angle, hi=angle,
                           state=None)

    return support


def disc(radius):
    """Support oracle of a disc: every boundary point is a vertex."""
    return lambda angle, _: SupportShot(point=radius * np.array([np.cos(angle), np.sin(angle)]),
                                        lo=angle, hi=angle, state=None)


HEXAGON = np.array([[np.cos(a), np.sin(a)] for a in np.arange(6) * np.pi / 3 + 0.1])
OBTUSE = np.array([[0.0, 0.0], [2.0, 0.0], [1.0, 0.02]])  # a 177.7 deg vertex at the top


@pytest.mark.parametrize("vertices", [HEXAGON, OBTUSE, HEXAGON * 1e-3 + 5.0])
def test_refinement_finds_every_vertex_of_a_known_polygon(vertices):
    """With an exact support function the hull of the shots is the polygon itself."""
    points, _ = ray_shooting.shoot_polygon(support_of(vertices), tol=1e-9)
    assert hausdorff(ray_shooting._convex_hull(points, 1e-12), vertices) <= 1e-12


def test_refinement_stops_within_the_tolerance_on_a_disc():
    """A disc has infinitely many vertices: every outer apex ends within tol of the inner hull,
    so the hull's edges are within tol of the circle (sagitta <= tol)."""
    radius, tol = 0.5, 1e-4
    points, _ = ray_shooting.shoot_polygon(disc(radius), tol=tol)
    hull = ray_shooting._convex_hull(points, 1e-12)
    mids = 0.5 * (hull + np.roll(hull, -1, axis=0))
    assert float(np.max(radius - np.linalg.norm(mids, axis=1))) <= tol
    np.testing.assert_allclose(np.linalg.norm(points, axis=1), radius)


def test_refinement_gives_up_after_max_shots():
    """A disc to 1e-12 m needs more than 50 LPs: NumericalError names the gap."""
    with pytest.raises(NumericalError, match="ray shooting did not converge in 50 LPs"):
        ray_shooting.shoot_polygon(disc(1.0), tol=1e-12, max_shots=50)


def test_first_shot_is_along_plus_x():
    """The start is deterministic: the first support direction is +x."""
    seen = []

    def support(angle, hint):
        seen.append(angle)
        return support_of(HEXAGON)(angle, hint)

    ray_shooting.shoot_polygon(support, tol=1e-9)
    assert seen[:3] == [0.0, 2 * np.pi / 3, 4 * np.pi / 3]


def test_finish_polygon_merges_and_classifies():
    """Near-duplicates and collinear points go; 1 point is a POINT, 2 a SEGMENT; ccw output."""
    tol = 1e-6
    square = np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0.5, 0], [1, 1 + 1e-8], [0.5, 1e-7]],
                      dtype=float)
    kwargs = {"tol": tol, "centre": np.zeros(2), "box": 10.0, "method": "m", "start": 0.0,
              "extras": {}}
    poly = ray_shooting.finish_polygon(square, **kwargs)
    assert poly.kind is PolygonKind.BOUNDED
    assert poly.vertices.shape == (4, 2) and poly.area == pytest.approx(1.0, abs=1e-7)
    np.testing.assert_allclose(poly.A @ np.array([0.5, 0.5]) - poly.b, -0.5, atol=1e-7)
    point = ray_shooting.finish_polygon(np.array([[2.0, 3.0], [2.0, 3.0 + 1e-7]]), **kwargs)
    assert point.kind is PolygonKind.POINT and point.vertices.shape == (1, 2)
    line = ray_shooting.finish_polygon(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0 + 1e-7]]),
                                       **kwargs)
    assert line.kind is PolygonKind.SEGMENT
    np.testing.assert_allclose(line.vertices, [[0.0, 0.0], [2.0, 2.0]], atol=1e-7)


def test_unbounded_polygon_keeps_only_its_own_halfplanes():
    """A half-plane y <= 1 clipped to the box: UNBOUNDED, one half-plane left (the box's go)."""
    box = ray_shooting.CLIP_BOX_HALF_WIDTH
    clipped = np.array([[-box, -box], [box, -box], [box, 1.0], [-box, 1.0]])
    poly = ray_shooting.finish_polygon(clipped, tol=1e-9, centre=np.zeros(2), box=box,
                                       method="m", start=0.0, extras={})
    assert poly.kind is PolygonKind.UNBOUNDED and poly.clip_box == box
    np.testing.assert_allclose(poly.A, [[0.0, 1.0]])
    np.testing.assert_allclose(poly.b, [1.0])
    assert poly.signed_distance((50.0, -70.0)) == pytest.approx(71.0)


@pytest.mark.parametrize("scene", sorted(TILTED_SCENES))
def test_span_simplex_and_face_linprog_backends_agree(scene):
    """Span form on our simplex and face form on HiGHS (independent LPs): the same polygon.

    The simplex backend confirms edges from its optimality ranges, so it needs fewer LPs.
    """
    stance = TILTED_SCENES[scene]()
    span = ray_shooting.compute(stance, lp_backend="simplex")
    face = ray_shooting.compute(stance, lp_backend="linprog")
    assert span.extras["lp_backend"] == "simplex" and face.extras["lp_backend"] == "linprog"
    assert hausdorff(span.vertices, face.vertices) <= 1e-9
    assert span.extras["lps"] < face.extras["lps"]


def test_repeated_runs_are_identical():
    """Deterministic: no randomness, the same vertices twice."""
    stance = TILTED_SCENES["slope_and_wall"]()
    first, second = ray_shooting.compute(stance), ray_shooting.compute(stance)
    np.testing.assert_array_equal(first.vertices, second.vertices)


def test_accuracy_follows_the_margin_band():
    """Bretl-Lall shots (linprog backend) with a coarse margin band (1 cm) need fewer LPs and
    stay within 1 cm of the fine polygon; the simplex walk is exact whatever the band, a coarse
    band only merges more of its vertices (still within 1 cm)."""
    stance = TILTED_SCENES["two_hands_on_walls"]()
    coarse_band = Tolerances(margin_band=1e-2)
    fine = ray_shooting.compute(stance)
    shots = ray_shooting.compute(stance, lp_backend="linprog")
    coarse_shots = ray_shooting.compute(stance, tolerances=coarse_band, lp_backend="linprog")
    assert coarse_shots.extras["lps"] < shots.extras["lps"]
    assert hausdorff(coarse_shots.vertices, fine.vertices) <= 1e-2
    coarse_walk = ray_shooting.compute(stance, tolerances=coarse_band)
    assert coarse_walk.extras["lps"] == fine.extras["lps"] == 1
    assert coarse_walk.vertices.shape[0] < fine.vertices.shape[0]
    assert hausdorff(coarse_walk.vertices, fine.vertices) <= 1e-2


def test_a_smaller_clip_box_clips_the_unbounded_polygon():
    """With force closure the polygon is the clipping box, whatever its size."""
    stance, _ = four_points_and_ceiling()
    poly = ray_shooting.compute(stance, clip_box=2.5)
    assert poly.kind is PolygonKind.UNBOUNDED
    assert poly.area == pytest.approx(25.0, rel=1e-9)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"clip_box": 0.0}, "clip_box must be > 0, got 0.0"),
        ({"lp_backend": "gurobi"},
         "lp_backend must be one of ['linprog', 'simplex'], got 'gurobi'"),
    ],
)
def test_bad_options_are_rejected(kwargs, message):
    """Bad options raise InvalidInputError with the message verbatim."""
    with pytest.raises(InvalidInputError) as info:
        ray_shooting.compute(TILTED_SCENES["ridge"](), **kwargs)
    assert str(info.value) == message


def test_a_failed_walk_falls_back_to_bretl_lall_shots(monkeypatch):
    """If the parametric walk raises (round-off), the same polygon comes from warm-started
    Bretl-Lall shots on the same span LP, and extras say so."""
    stance = TILTED_SCENES["knee_foot_hand"]()
    walked = ray_shooting.compute(stance)

    def broken(self):
        raise NumericalError("support polygon walk did not close in 3 pivots")

    monkeypatch.setattr(ray_shooting.SpanLp, "walk", broken)
    shot = ray_shooting.compute(stance)
    assert "walk_failed" not in walked.extras and walked.extras["lps"] == 1
    assert shot.extras["walk_failed"] == "support polygon walk did not close in 3 pivots"
    assert shot.extras["lps"] > 3
    assert shot.kind is walked.kind
    assert hausdorff(shot.vertices, walked.vertices) <= 1e-9
