"""MCB-ACT (thesis 6.5) on the G1 in MuJoCo: E-ACT1, a box handed over (V5), scaled by mass.

TORO took 262 N in the hands (35 % of its 749.5 N weight) with its CoM 10 cm back; the G1 test
ramps 2 x 30 N (18 % of its 327 N weight; its wrists hold 5 N·m) over 3 s onto the hands, held
by their compliances (no feedforward: the thesis's hands deflect), 25 cm ahead of the ankles.
Static moment balance with the resultant's CoP kept: the CoM moves back by F (x_hand - x_CoP)
/ (m g) = 60 x 0.215 / 327 = 3.9 cm. The G1 model's joints carry 0.3 N·m of static friction
(frictionloss), which holds the slow lean ~1 cm short (a static mismatch between the commanded
and the realised hand forces); these runs set it to zero, as TORO's joint torque control
compensates friction (thesis Ch. 5). With the model's friction as shipped and the controllers'
friction compensation (``friction_compensation``) the final state meets the same numbers, the
ramp does not (the arms stick and slip: the CoP's excursion is 2.4 cm, not 1 cm); uncompensated,
the CoM moved 0.85 cm forward instead of 3.9 cm back (the arms' friction carries the load, so
V_P never sees it).
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes.g1_samples import lift_box_scene

HAND_FORCE = 30.0  # N per hand, downward
RAMP = (0.3, 3.3)  # s
DURATION = 4.5  # s
HANDS = (0.25, 0.15, 0.75)  # m: x ahead of the ankles, |y|, height


class RampedForce:
    """A world-frame force on a body's CoM ramped linearly from 0 at `start` to `force` at
    `end`, then held (the harness's push protocol: ``active(t)`` then ``force``)."""

    def __init__(self, body: str, force, start: float, end: float) -> None:
        self.body, self.start, self.end = body, start, end
        self._force = np.asarray(force, float)
        self._t = 0.0

    def active(self, t: float) -> bool:
        self._t = t
        return t >= self.start

    @property
    def force(self) -> np.ndarray:
        return self._force * min(1.0, (self._t - self.start) / (self.end - self.start))


def _box_run(controller: str, *, friction: bool = False):
    base = lift_box_scene()
    loads = tuple(dataclasses.replace(load, wrench=(0.0,) * 6,
                                      point=(HANDS[0], np.sign(load.point[1]) * HANDS[1],
                                             HANDS[2])) for load in base.loads)
    scene = dataclasses.replace(base, loads=loads, com=(0.035, 0.0, 0.66))
    prepared = prepare_validation(scene, ValidationSettings(
        controller=controller, friction_compensation="velocity" if friction else None))
    if not friction:
        prepared.world.model.dof_frictionloss[:] = 0.0
    pushes = [RampedForce(load.body, [0.0, 0.0, -HAND_FORCE], *RAMP) for load in prepared.loads]
    trajectory = run(prepared.world, prepared.controller, duration=DURATION, pushes=pushes)
    return prepared, trajectory


@pytest.fixture(scope="module")
def box_runs():
    """(prepared, trajectory) under MCB-ACT and under MCB, the same scene and loads."""
    return _box_run("mcb-act"), _box_run("mcb")


def _window(trajectory, start: float, end: float) -> np.ndarray:
    return (trajectory.time >= start) & (trajectory.time < end)


def _feet_cop_x(trajectory) -> np.ndarray:
    """The combined CoP x [m] of both feet (measured), per step."""
    return trajectory.cop("measured")[:, :, 0].mean(axis=1)  # symmetric feet, equal loads


def test_act_moves_the_com_back_by_the_moment_balance(box_runs) -> None:
    """With MCB-ACT the CoM moves back 3.9 cm (F l / (m g), within 25 %) while the feet's CoP
    stays within 12 mm of where it started at every step (moving the CoM back first takes the
    CoP forward: about 1 cm while the load ramps, a third of MCB's 3.2 cm) and within 3 mm at
    the end, and of the sole's centre."""
    (prepared, tr), _ = box_runs
    weight = prepared.robot.mass * 9.81
    start, end = _window(tr, 0.2, 0.3), _window(tr, 4.0, DURATION)
    cop = _feet_cop_x(tr)
    lever = HANDS[0] - cop[start].mean()
    expected = -2 * HAND_FORCE * lever / weight
    shift = tr.com[end, 0].mean() - tr.com[start, 0].mean()
    assert expected == pytest.approx(-0.039, abs=0.002)
    assert shift == pytest.approx(expected, rel=0.25)
    assert np.abs(cop[tr.time >= 0.2] - cop[start].mean()).max() < 0.012
    assert abs(cop[end].mean() - cop[start].mean()) < 0.003
    sole = prepared.contacts[0]  # the left foot, at x = 0 (the right one is its mirror)
    centre = 0.5 * sum(sole.extent_x) + prepared.scene.contacts[0].position[0]
    assert abs(cop[end].mean() - centre) < 0.003  # "the CoP stays centred in the feet"


def test_mcb_holds_the_com_and_the_cop_moves_to_the_toes(box_runs) -> None:
    """With MCB (CoM fixed) the CoM stays within 2 mm and the CoP moves >= 2.5 cm forward:
    F (x_hand - x_CoP) / (m g + F) = 3.2 cm."""
    _, (prepared, tr) = box_runs
    start, end = _window(tr, 0.2, 0.3), _window(tr, 4.0, DURATION)
    assert np.abs(tr.com[tr.time >= 0.2, 0] - tr.com[start, 0].mean()).max() < 0.002
    cop = _feet_cop_x(tr)
    weight = prepared.robot.mass * 9.81
    expected = 2 * HAND_FORCE * (HANDS[0] - cop[start].mean()) / (weight + 2 * HAND_FORCE)
    assert cop[end].mean() - cop[start].mean() == pytest.approx(expected, rel=0.15)
    assert expected > 0.025


def test_act_keeps_min_distance_positive_and_tracks_the_minimiser(box_runs) -> None:
    """min_k d_k > 0 at every step and grows with the load (the hands' upward force raises
    every face's distance); at the end the CoM is within 1 cm of argmin V_P; no QP failure."""
    (prepared, tr), _ = box_runs
    log = prepared.controller.com_wrench_hook.log
    distances = np.array(log.min_distance)
    assert distances.min() > 15.0
    assert distances[-1] > distances[0] + 2.0
    assert np.linalg.norm(tr.com[-1, :2] - log.minimiser[-1]) < 0.01
    assert tr.qp_solved.all()


@pytest.fixture(scope="module")
def compensated_run():
    """(prepared, trajectory) under MCB-ACT with the G1's joint friction as shipped (0.3 N·m)
    and the controller's friction compensation."""
    return _box_run("mcb-act", friction=True)


def test_friction_compensation_restores_the_lean(compensated_run) -> None:
    """With the joint friction as shipped and compensated, the CoM still moves back 3.9 cm
    (within 25 %) and the feet's CoP ends within 3 mm of where it started (uncompensated: the
    CoM moved 0.85 cm forward, the CoP 3.8 cm to the toes); during the ramp the CoP's excursion
    stays under 3 cm (about 1 cm without friction: stick-slip in the arms)."""
    prepared, tr = compensated_run
    assert prepared.world.model.dof_frictionloss.max() == pytest.approx(0.3)  # as shipped
    assert prepared.controller.options.friction_compensation is not None
    weight = prepared.robot.mass * 9.81
    start, end = _window(tr, 0.2, 0.3), _window(tr, 4.0, DURATION)
    cop = _feet_cop_x(tr)
    expected = -2 * HAND_FORCE * (HANDS[0] - cop[start].mean()) / weight
    assert tr.com[end, 0].mean() - tr.com[start, 0].mean() == pytest.approx(expected, rel=0.25)
    assert abs(cop[end].mean() - cop[start].mean()) < 0.003
    assert np.abs(cop[tr.time >= 0.2] - cop[start].mean()).max() < 0.03
    assert tr.qp_solved.all()
