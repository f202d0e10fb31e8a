"""The margin plot: CoM margins are the signed distances to the predicted polygon."""

from __future__ import annotations

import numpy as np
import pytest

from cli.report.margin_plot import com_margins
from feasibility.support_polygon import PolygonKind, SupportPolygon

SQUARE = SupportPolygon(PolygonKind.BOUNDED, np.array([[-0.1, -0.1], [0.1, -0.1],
                                                       [0.1, 0.1], [-0.1, 0.1]]))


def test_margins_of_points_inside_on_and_outside_a_square():
    """Square of half-side 0.1 m: centre +0.1, edge 0, 0.05 m outside -0.05 (closed forms)."""
    margins = com_margins(SQUARE, np.array([[0.0, 0.0], [0.1, 0.0], [0.15, 0.0], [0.05, 0.02]]))
    assert margins == pytest.approx([0.1, 0.0, -0.05, 0.05], abs=1e-12)
