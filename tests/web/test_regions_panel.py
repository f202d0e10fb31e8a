"""The regions panel: its numbers are the library's, and a tab draws the outlines on request."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from feasibility.exceptions import InvalidInputError
from feasibility.regions import AccelerationBox, robust_region
from scenes import load_scene_reference
from scenes.to_stance import scene_to_stance
from tests.web.test_server import FAST, _tab
from web.app import start_app
from web.panels.regions_panel import compute_scene_regions, regions_markdown


def test_panel_regions_are_the_library_regions() -> None:
    scene = load_scene_reference("hand_on_wall")
    regions = compute_scene_regions(scene, accel_bound=0.5, torque_limits=True)
    expected = robust_region(scene_to_stance(scene), AccelerationBox.cube(0.5),
                             height=scene.com[2])
    assert np.allclose(regions.robust.vertices, expected.vertices)
    assert regions.binding == ("right_wrist_yaw_joint",)
    text = regions_markdown(regions, 0.5)
    assert f"area {expected.area:.4f} m²" in text and "right_wrist_yaw_joint" in text


def test_regions_need_a_com() -> None:
    scene = dataclasses.replace(load_scene_reference("flat_double_support"), com=None)
    with pytest.raises(InvalidInputError, match="the regions need a CoM"):
        compute_scene_regions(scene, accel_bound=0.5, torque_limits=False)


def test_a_tab_draws_the_robust_outline() -> None:
    app = start_app("flat_double_support", settings=FAST)
    try:
        with _tab(app):
            session = app.wait_for_sessions(1)[0]
            panel = session.regions_panel
            assert not panel.lines["robust"].visible
            panel.update(session.scene)
            assert panel.lines["robust"].visible and not panel.lines["torque"].visible
            assert "Robust" in panel.result.content
    finally:
        app.stop()
