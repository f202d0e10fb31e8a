"""MCB-ACT on the G1: E-ACT2 (V6), pushing a heavy sliding table, scaled to the G1.

TORO's hand set points went 25 cm forward (G1: 19 cm, by height 1.32 / 1.74 m); its hands pushed
with 79.5 + 60.8 N (G1, by mass: 61 N), and its CoM leaned 16.8 cm forward, out of the static
support polygon. Here the hands' compliance is 160 N/m (19 cm ~ 30 N per hand) and the table is
the scene's ``table:``, a MuJoCo body (balance.sim.table): 40 kg on a slide joint whose friction
loss is its 50 N Coulomb friction on the floor, its face touching a pad on each hand. The hands
push it until it slides, then follow it. The G1's joint friction is set to zero, as in
test_mcb_act.py. With MCB (CoM fixed) the same push tips the CoP to the heels and the hands
lose the table before it slides.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.sim.harness import run
from balance.sim.table import table_displacement, table_force, table_schedule
from balance.validate import ValidationSettings, prepare_validation
from feasibility.stance import Stance
from feasibility.support_polygon import compute_support_polygon
from scenes.controller_block import SceneController
from scenes.g1_samples import lift_box_scene
from scenes.table_block import SceneTable

HANDS = (0.25, 0.15, 0.75)  # m: x of the table's face, |y|, height
REACH = 0.19  # m: the hands' set points move this far forward
RAMP = (0.3, 3.3)  # s
DURATION = 4.5  # s
FRICTION = 50.0  # N, the table's Coulomb friction


def _push_run(controller: str):
    """(prepared, table log (t, slide [m], force [N]) every 10 ms, trajectory) of the push."""
    base = lift_box_scene()
    loads = tuple(dataclasses.replace(load, wrench=(0.0,) * 6,
                                      point=(HANDS[0], np.sign(load.point[1]) * HANDS[1],
                                             HANDS[2])) for load in base.loads)
    gains = (("int_stiffness", (160.0, 160.0, 160.0, 20.0, 20.0, 20.0)),)
    table = SceneTable(tuple(load.name for load in loads), mass=40.0, friction=FRICTION,
                       reach=REACH, ramp=RAMP)
    scene = dataclasses.replace(base, loads=loads, com=(0.035, 0.0, 0.66), table=table,
                                controller=SceneController(gains=gains))
    prepared = prepare_validation(scene, ValidationSettings(controller=controller))
    model, data = prepared.world.model, prepared.world.data
    model.dof_frictionloss[:model.joint("table").dofadr[0]] = 0.0  # the robot's, not the table's
    push = table_schedule(table, prepared.controller)
    log: list[tuple[float, float, float]] = []

    def schedule(t: float, ctl) -> None:
        push(t, ctl)
        if round(t * 1000) % 10 == 0:
            log.append((t, table_displacement(model, data), table_force(model, data)))

    trajectory = run(prepared.world, prepared.controller, duration=DURATION,
                     schedule=schedule)
    return prepared, np.array(log), trajectory


@pytest.fixture(scope="module")
def push_run():
    """(prepared, table log, trajectory) of the push under MCB-ACT."""
    return _push_run("mcb-act")


@pytest.fixture(scope="module")
def mcb_push_run():
    """(prepared, table log, trajectory) of the same push under MCB (CoM fixed)."""
    return _push_run("mcb")


def _static_front(prepared) -> float:
    polygon = compute_support_polygon(Stance(list(prepared.contacts), mass=prepared.robot.mass))
    return float(polygon.vertices[:, 0].max())


def test_com_leans_out_of_the_static_support_polygon(push_run) -> None:
    """The table body slides (> 3 cm) under the hands' push, which settles near its friction
    (within 15 %); the CoM ends > 1.5 cm beyond the front of the static support polygon (the
    feet's, no load) while the feet's CoP ends within 2 cm of where it started."""
    prepared, log, tr = push_run
    end = tr.time >= DURATION - 0.3
    assert tr.com[end, 0].mean() > _static_front(prepared) + 0.015
    assert log[-1, 1] > 0.03
    assert np.abs(log[log[:, 0] < RAMP[0], 1]).max() < 1e-5  # at rest until the hands push
    assert log[log[:, 0] >= DURATION - 0.3, 2].mean() == pytest.approx(FRICTION, rel=0.15)
    cop = tr.cop("measured")[:, :, 0].mean(axis=1)
    assert np.abs(cop[end] - cop[tr.time < 0.3].mean()).max() < 0.02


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


def test_mcb_tips_to_the_heels_and_loses_the_table(mcb_push_run) -> None:
    """With MCB (CoM fixed within 3 mm while the hands push) the push's moment takes the feet's
    CoP back to the heels (within 5 mm of the sole's back edge) by 2.2 s while the hands push
    with less than the table's friction (it has slid < 2 mm); the robot rocks back, the hands
    lose the table (no force from 2.9 to 3.9 s), the CoM drops > 2 cm (it stumbles) and the
    table ends < 5 mm from where it stood."""
    prepared, log, tr = mcb_push_run
    pushing = (tr.time >= 0.2) & (tr.time < 2.1)
    assert np.abs(tr.com[pushing, 0] - tr.com[tr.time < 0.3, 0].mean()).max() < 0.003
    cop = tr.cop("measured")[:, :, 0].mean(axis=1)
    heel = prepared.contacts[0].extent_x[0] + prepared.scene.contacts[0].position[0]
    assert cop[tr.time < 2.2].min() < heel + 0.005
    before = log[:, 0] < 2.2
    assert log[before, 2].max() < FRICTION
    assert log[before, 1].max() < 0.002
    lost = (log[:, 0] >= 2.9) & (log[:, 0] < 3.9)
    assert np.abs(log[lost, 2]).max() < 1.0
    assert tr.com[tr.time >= 2.8, 2].min() < tr.com[tr.time < 0.3, 2].mean() - 0.02
    assert log[-1, 1] < 0.005
