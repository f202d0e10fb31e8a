"""The top-view figure: nearest boundary point, what is drawn, axes in metres at equal aspect."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.patches import Polygon as PolygonPatch

from cli.figures.polygon_figure import nearest_boundary_point, polygon_figure
from scenes import load_library_scene
from scenes.evaluation import AnalysisOptions, analyse

SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])


@pytest.mark.parametrize(("point", "expected"), [
    ((0.5, 0.2), (0.5, 0.0)),     # inside: nearest edge is the bottom one
    ((2.0, 0.5), (1.0, 0.5)),     # outside, beside an edge
    ((2.0, 2.0), (1.0, 1.0)),     # outside, nearest to a corner
])
def test_nearest_boundary_point_of_a_square(point, expected):
    """The closest boundary point of the unit square, inside and outside, corners included."""
    assert nearest_boundary_point(SQUARE, np.array(point)) == pytest.approx(expected)


def test_nearest_point_of_degenerate_polygons():
    """A single vertex is its own nearest point; a segment projects; no vertex gives None."""
    assert nearest_boundary_point(SQUARE[:1], np.array([3.0, 4.0])).tolist() == [0.0, 0.0]
    assert nearest_boundary_point(SQUARE[:2], np.array([0.3, 5.0])) == pytest.approx([0.3, 0.0])
    assert nearest_boundary_point(np.zeros((0, 2)), np.array([0.0, 0.0])) is None


def test_figure_draws_contacts_polygon_and_com():
    """Flat feet: two contact patches from their world corners plus the filled polygon."""
    evaluation = analyse(load_library_scene("flat-double-support"),
                         AnalysisOptions(robustness=False))
    figure = polygon_figure(evaluation)
    (ax,) = figure.axes
    patches = [p for p in ax.patches if isinstance(p, PolygonPatch)]
    assert len(patches) == 3
    corners = {tuple(np.round(p.get_xy()[:4], 6).ravel()) for p in patches}
    left = evaluation.scene.contact("left_foot").outline_world()[:, :2]
    assert tuple(np.round(left, 6).ravel()) in corners
    assert ax.get_xlabel() == "x [m]" and ax.get_ylabel() == "y [m]"
    assert ax.get_aspect() == 1.0
    assert ax.get_title() == "flat-double-support: feasible"
    assert any("margin +0.100 m" == t.get_text() for t in ax.texts)


CHIMNEY = """\
name: chimney
mass: 30
com: [0.0, 0.0, 1.0]
contacts:
  - {name: left, type: rectangle, position: [0.0, 0.5, 1.0], size: [0.2, 0.1], friction: 0.8,
     rpy: [1.5707963267948966, 0.0, 0.0]}
  - {name: right, type: rectangle, position: [0.0, -0.5, 1.0], size: [0.2, 0.1], friction: 0.8,
     rpy: [-1.5707963267948966, 0.0, 0.0]}
"""


def test_unbounded_polygon_frames_the_stance():
    """Pushing on two opposite walls balances any CoM: the view frames the contacts (+0.5 m),
    not the arbitrary clipping box, and no infinite margin is annotated."""
    from scenes import scene_from_text

    evaluation = analyse(scene_from_text(CHIMNEY), AnalysisOptions(method="lp", robustness=False))
    assert not evaluation.polygon.bounded
    (ax,) = polygon_figure(evaluation).axes
    assert ax.get_xlim() == pytest.approx((-0.6, 0.6))
    assert ax.get_ylim() == pytest.approx((-1.0, 1.0))
    assert not any(t.get_text().startswith("margin") for t in ax.texts)
