"""MCB-ACT on the G1: E-ACT2 (V6), pushing a heavy sliding table, scaled to the G1.

TORO's hand set points went 25 cm forward (G1: 19 cm, by height 1.32 / 1.74 m); its hands pushed
with 79.5 + 60.8 N (G1, by mass: 61 N), and its CoM leaned 16.8 cm forward, out of the static
support polygon. Here the hands' compliance is 160 N/m (19 cm ~ 30 N per hand) and the table is
a 40 kg body with 50 N of Coulomb friction, simulated beside MuJoCo as a 1-D body (it slides
along x) touching the hands through a stiff penalty spring (2e4 N/m): the hands push it until
it slides, then follow it. The G1's joint friction is set to zero, as in test_mcb_act.py.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from feasibility.spatial import Transform
from feasibility.stance import Stance
from feasibility.support_polygon import compute_support_polygon
from scenes.controller_block import SceneController
from scenes.g1_samples import lift_box_scene

HANDS = (0.25, 0.15, 0.75)  # m: x of the table's face, |y|, height
REACH = 0.19  # m: the hands' set points move this far forward
RAMP = (0.3, 3.3)  # s
DURATION = 4.5  # s
FRICTION = 50.0  # N, the table's Coulomb friction


class SlidingTable:
    """A table of `mass` [kg] on the floor, face normal -x at `face` [m], sliding along +x only
    under Coulomb friction [N]; each hand touching the face (its point beyond it) is pushed
    back by a spring of `stiffness` [N/m]. Advanced once per simulator step."""

    def __init__(self, data, bodies, points, *, face: float, mass: float = 40.0,
                 friction: float = FRICTION, stiffness: float = 2e4, dt: float = 0.001) -> None:
        self.data, self.bodies, self.points = data, bodies, points
        self.face, self.speed, self.mass, self.friction = face, 0.0, mass, friction
        self.stiffness, self.dt = stiffness, dt
        self.forces = np.zeros(len(bodies))
        self.time = -1.0
        self.log: list[tuple[float, float, float]] = []  # (t, face, total hand force)

    def advance(self, t: float) -> None:
        if t == self.time:
            return
        self.time = t
        for i, (body, local) in enumerate(zip(self.bodies, self.points, strict=True)):
            point = self.data.xpos[body] + self.data.xmat[body].reshape(3, 3) @ local
            self.forces[i] = self.stiffness * max(0.0, point[0] - self.face)
        total = float(self.forces.sum())
        if self.speed > 0.0 or total > self.friction:  # sliding (it never moves back)
            self.speed = max(0.0, self.speed + (total - self.friction) / self.mass * self.dt)
            self.face += self.speed * self.dt
        self.log.append((t, self.face, total))


class HandOnTable:
    """The table's force on one hand (the harness's push protocol: active(t), then force)."""

    def __init__(self, table: SlidingTable, index: int, body: str) -> None:
        self.table, self.index, self.body = table, index, body

    def active(self, t: float) -> bool:
        self.table.advance(t)
        return True

    @property
    def force(self) -> np.ndarray:
        return np.array([-self.table.forces[self.index], 0.0, 0.0])


@pytest.fixture(scope="module")
def push_run():
    """(prepared, table, trajectory) of the push under MCB-ACT."""
    base = lift_box_scene()
    loads = tuple(dataclasses.replace(load, wrench=(0.0,) * 6,
                                      point=(HANDS[0], np.sign(load.point[1]) * HANDS[1],
                                             HANDS[2])) for load in base.loads)
    gains = (("int_stiffness", (160.0, 160.0, 160.0, 20.0, 20.0, 20.0)),)
    scene = dataclasses.replace(base, loads=loads, com=(0.035, 0.0, 0.66),
                                controller=SceneController(gains=gains))
    prepared = prepare_validation(scene, ValidationSettings(controller="mcb-act"))
    model, data = prepared.world.model, prepared.world.data
    model.dof_frictionloss[:] = 0.0
    table = SlidingTable(data, [model.body(load.body).id for load in prepared.loads],
                         [load.local_point for load in prepared.loads], face=HANDS[0])
    pushes = [HandOnTable(table, i, load.body) for i, load in enumerate(prepared.loads)]
    controller = prepared.controller
    start = {t.name: t.transform_target_to_world for t in controller.interactions}

    def reach(t: float, ctl) -> None:
        s = min(1.0, max(0.0, (t - RAMP[0]) / (RAMP[1] - RAMP[0])))
        for name, target in start.items():
            ctl.set_interaction_target(name, Transform(target.rotation,
                                                       target.translation + [s * REACH, 0, 0]))

    trajectory = run(prepared.world, controller, duration=DURATION, pushes=pushes,
                     schedule=reach)
    return prepared, table, trajectory


def test_com_leans_out_of_the_static_support_polygon(push_run) -> None:
    """The table slides (> 1 cm) under the hands' push, which settles at its friction (within
    15 %); the CoM ends > 1 cm beyond the front of the static support polygon (the feet's, no
    load) while the feet's CoP stays within 3 cm of where it started."""
    prepared, table, tr = push_run
    polygon = compute_support_polygon(Stance(list(prepared.contacts),
                                             mass=prepared.robot.mass))
    front = polygon.vertices[:, 0].max()
    end = tr.time >= DURATION - 0.3
    assert tr.com[end, 0].mean() > front + 0.01
    assert table.log[-1][1] - HANDS[0] > 0.01
    assert np.mean([f for t, _, f in table.log if t >= DURATION - 0.3]) == pytest.approx(
        FRICTION, rel=0.15)
    cop = tr.cop("measured")[:, :, 0].mean(axis=1)
    assert np.abs(cop[end] - cop[tr.time < 0.3].mean()).max() < 0.03


def test_contacts_stay_within_their_model(push_run) -> None:
    """min_k d_k > 0 at every step; every foot's simulated CoP stays inside the rectangle the
    controller constrains (the sole less 5 mm) and its friction ratio under mu; no foot slips
    (< 2 mm); no QP failure (from 0.2 s: the contacts settle first)."""
    prepared, _, tr = push_run
    assert min(prepared.controller.com_wrench_hook.log.min_distance) > 10.0
    settled = tr.time >= 0.2  # the contacts settle in the first steps (validate's `settle`)
    local = tr.cop_local("measured")[settled]
    for k, contact in enumerate(prepared.scene.contacts):
        (x0, x1), (y0, y1) = prepared.contacts[k].extent_x, prepared.contacts[k].extent_y
        assert np.all((local[:, k, 0] > x0) & (local[:, k, 0] < x1)), contact.name
        assert np.all((local[:, k, 1] > y0) & (local[:, k, 1] < y1)), contact.name
        f = tr.measured[settled, k, :3]
        normal = f @ tr.normals[k]
        tangent = np.linalg.norm(f - normal[:, None] * tr.normals[k], axis=1)
        assert np.all(tangent <= contact.friction * normal + 1e-6), contact.name
    slip = np.linalg.norm(tr.frame_positions[-1] - tr.frame_positions[0], axis=1)
    assert slip.max() < 0.002
    assert tr.qp_solved.all()
