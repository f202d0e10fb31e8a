"""The thesis's knee experiments on the G1 (7.3.2 E1 = V5, E4 = V8), scaled by mass, under the
HMCB with the confined-space hierarchy (Support; CoM + Int; Posture, Table 7.2) and the MCB.

V5 (knees-confined-space): feet plus frictionless knee points normal to the shins, f_min 20 N
(TORO's 50 N x 33.3 / 76.4). The posture puts the CoM over the feet (x = 0.08 m, inside the
foot hull, whose front edge is x = 0.12 m); the CoM set point then moves to x = 0.17 m, beyond
the foot hull but inside the stance's support polygon, and is held.
V8 (knees-only): both shins on 6-D plates (13.6 x 2.3 cm), feet in the air; a push on the back.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.sim.pushes import Push
from balance.validate import Outcome, ValidationSettings, validate_scene
from feasibility.support_polygon import com_margin
from scenes import load_library_scene
from scenes.evaluation import AnalysisOptions, analyse

V5_START, V5_GOAL = 0.08, 0.17
FOOT_FRONT = 0.12
CONTROLLERS = [("hmcb", "confined"), ("mcb", None)]
"""(controller, hierarchy) pairs: HMCB as the thesis ran these experiments, and the MCB."""


def _ramp_to(goal_x: float, start: float, duration: float):
    """schedule(t, controller): smoothstep of the CoM set point's x to `goal_x` [m]."""
    initial: list[np.ndarray] = []

    def schedule(t: float, controller) -> None:
        if not initial:
            initial.append(np.array(controller.com_target, dtype=float))
        a = float(np.clip((t - start) / duration, 0.0, 1.0))
        target = initial[0].copy()
        target[0] += (3 * a * a - 2 * a ** 3) * (goal_x - target[0])
        controller.set_com_target(target)

    return schedule


def _polygon_x(scene, **changes):
    """(front x, rear x, area) [m, m, m^2] of the support polygon with contacts changed."""
    contacts = tuple(
        dataclasses.replace(c, **changes[kind]) if (kind := c.name.split("_")[1]) in changes
        else c for c in scene.contacts)
    polygon = analyse(dataclasses.replace(scene, contacts=contacts),
                      AnalysisOptions(robustness=False)).polygon
    return (float(polygon.vertices[:, 0].max()), float(polygon.vertices[:, 0].min()),
            float(polygon.area))


def test_v5_offline_the_knees_extend_the_polygon_and_f_min_shrinks_it() -> None:
    """7.3.2 E1 offline on the G1 scene. Feet only: the polygon ends at the toes (x = 0.12 m);
    with the knees its front edge is 8 cm further (0.2017 m). The front edge grows with the
    feet's friction (mu 0.3 / 0.5657 / 0.8: 0.170 / 0.202 / 0.223 m) and passes the knees'
    x = 0.2199 m at mu = 0.8, as TORO's went beyond its knees through foot friction. The knees'
    f_min pushes the rear edge forward and shrinks the area (f_min 0 / 20 / 40 N: rear
    -0.050 / -0.011 / +0.029 m, area 0.064 / 0.049 / 0.033 m^2); all to 1 mm (1e-3 m^2)."""
    scene = load_library_scene("knees_confined_space")
    feet_only = dataclasses.replace(scene, contacts=scene.contacts[:2])
    assert _polygon_x(feet_only)[0] == pytest.approx(FOOT_FRONT, abs=1e-3)
    fronts = [_polygon_x(scene, foot={"friction": mu})[0] for mu in (0.3, 0.5657, 0.8)]
    np.testing.assert_allclose(fronts, [0.170, 0.2017, 0.2234], atol=1e-3)
    assert fronts[2] > scene.contacts[2].position[0] > fronts[1]
    rears, areas = zip(*[_polygon_x(scene, knee={"fmin": f})[1:] for f in (0.0, 20.0, 40.0)],
                       strict=True)
    np.testing.assert_allclose(rears, [-0.050, -0.0106, 0.0289], atol=1e-3)
    np.testing.assert_allclose(areas, [0.0643, 0.0489, 0.0330], atol=1e-3)


@pytest.fixture(scope="module", params=CONTROLLERS, ids=lambda p: p[0])
def v5(request):
    controller, hierarchy = request.param
    scene = load_library_scene("knees_confined_space")
    settings = ValidationSettings(duration=3.0, com_target=(V5_START, 0.0, 0.6),
                                  schedule=_ramp_to(V5_GOAL, 0.3, 1.2), controller=controller,
                                  hierarchy=hierarchy)
    return scene, validate_scene(scene, settings=settings)


def test_v5_the_goal_is_beyond_the_foot_hull_and_inside_the_support_polygon() -> None:
    """Offline: x = 0.17 m is 5 cm beyond the soles' front edge and at least 1 cm inside the
    feet-plus-knees support polygon; the start x = 0.08 m is over the feet."""
    scene = load_library_scene("knees_confined_space")
    polygon = analyse(scene, AnalysisOptions(robustness=False)).polygon
    assert V5_GOAL - FOOT_FRONT == pytest.approx(0.05)
    assert com_margin(polygon, [V5_GOAL, 0.0]).distance > 0.01
    assert com_margin(polygon, [V5_START, 0.0]).distance > 0.0 and V5_START < FOOT_FRONT


def test_v5_the_com_reaches_the_goal_and_holds_on_feet_and_knees(v5) -> None:
    """Sim: the CoM is within 5 mm of x = 0.17 m over the last second (measured 1.8 mm with
    both), no fall, every knee's simulated normal force stays at or above f_min = 20 N
    (measured > 54 N), and each contact's mean simulated force over the hold is within 10 % or
    15 N of the commanded one (measured: HMCB 0.7 N feet, 2.4 N knees; MCB 8 N, 11 N)."""
    scene, report = v5
    assert report.outcome is Outcome.PASSED and not report.metrics.fell
    tr = report.trajectory
    hold = tr.time >= 2.0
    assert np.abs(tr.com[hold, 0] - V5_GOAL).max() < 5e-3
    for knee in ("left_knee", "right_knee"):
        assert report.metrics.min_normal_force[knee] >= 20.0
    for k, name in enumerate(tr.support_names):
        commanded = tr.commanded[hold, k, :3].mean(axis=0)
        measured = tr.measured[hold, k, :3].mean(axis=0)
        gap = float(np.linalg.norm(measured - commanded))
        assert gap < max(0.1 * float(np.linalg.norm(commanded)), 15.0), (name, gap)


@pytest.mark.parametrize("v5", [c for c in CONTROLLERS if c[0] == "hmcb"], indirect=True,
                         ids=lambda p: p[0])
def test_v5_under_hmcb_no_task_gives_way(v5) -> None:
    """The HMCB's CoM task (level 2) and posture (level 3) are never sacrificed: the set point
    is feasible; the CoM residual stays below 0.1 N (measured 0.007 N)."""
    _, report = v5
    residuals = report.task_residuals
    assert {task: entry["level"] for task, entry in residuals.items()} == {"com": 2,
                                                                           "posture": 3}
    assert not any(entry["sacrificed"] for entry in residuals.values())
    assert residuals["com"]["max_force"] < 0.1


@pytest.fixture(scope="module", params=CONTROLLERS, ids=lambda p: p[0])
def v8(request):
    controller, hierarchy = request.param
    scene = load_library_scene("knees_only")
    push = Push("torso_link", start=0.5, duration=0.1, impulse=[5.0, 0.0, 0.0])
    settings = ValidationSettings(duration=3.0, pushes=(push,), controller=controller,
                                  hierarchy=hierarchy)
    return scene, validate_scene(scene, settings=settings)


def test_v8_kneeling_on_the_shins_recovers_from_a_push_on_the_back(v8) -> None:
    """E4 on the G1: a 5 N·s forward push on the torso's back. No fall; the shin frames slip less
    than 2 mm (measured < 0.1 mm); each shin's CoP stays inside its 13.6 x 2.3 cm plate (1 mm)
    and the front one swings past 60 % of the half-length (the thesis: the motion uses the CoP
    range; measured 95-98 %); the CoM returns within 5 mm of its set point by the end; the shins
    alone carry the weight over the last 0.5 s (within 2 %: the feet touch nothing)."""
    scene, report = v8
    m = report.metrics
    assert report.outcome is Outcome.PASSED and not m.fell
    assert max(m.slip.values()) < 2e-3
    tr = report.trajectory
    cop = tr.cop_local("measured")
    for k, contact in enumerate(scene.contacts):
        (x0, x1), (y0, y1) = contact.rectangle_extent
        assert cop[:, k, 0].min() >= x0 - 1e-3 and cop[:, k, 0].max() <= x1 + 1e-3
        assert cop[:, k, 1].min() >= y0 - 1e-3 and cop[:, k, 1].max() <= y1 + 1e-3
    assert cop[:, :, 0].max() > 0.6 * 0.068
    assert np.linalg.norm(tr.com[-1, :2] - tr.com_target[-1, :2]) < 5e-3
    weight = report.model.body_subtreemass[1] * 9.81
    assert tr.measured[tr.time >= 2.5, :, 2].sum(axis=1).mean() == pytest.approx(weight, rel=0.02)
