"""Support compliances (thesis 6.7.1, (6.107)); validation case V9: pushed and slipping feet.

The G1 stands on two feet; the surface under its left foot has mu = 0.15 in the simulation
(the controller's model says 0.7: the uncertain contact model of 6.7.1), and the left ankle is
pushed outward (+y) with 30 N for 1 s, more than that friction holds (0.15 x 164 N = 25 N).
Without support compliances nothing but friction holds the foot: it slides, the controller keeps
commanding its share of the weight on it and its simulated normal load collapses while the
other foot takes the robot. With them (6.107, GRF convention, set point the contact pose) the
cQP pulls the foot back: it slips under 1 cm (over 5 cm without) and both feet keep their loads.

The load shift off the slipping foot (Fig. 6.18) needs a stance whose moment balance moves load
with the foot (feet at two heights, foot torques weighted up in Q_sup):
test_the_support_compliance_shifts_load_off_a_slipping_foot. At the default Q_sup (torques 3x
forces) the feet's CoPs carry that moment instead and the loads stay within 5 N (the slope test).
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from balance.sim.harness import run
from balance.sim.pushes import Push
from balance.validate import ValidationSettings, prepare_validation
from scenes import Scene
from scenes.g1_samples import G1_MASS, SCALE, feet

FMIN = 50.0 * SCALE
PUSH = Push("left_ankle_roll_link", start=0.3, duration=1.0, force=(0.0, 30.0, 0.0))


def _simulate(scene: Scene, *, support_compliance: bool, slippery: str, mu: float,
              duration: float, pushes=()):
    """Run `scene` with the support compliances on or off and `slippery`'s surface at `mu`.

    The controller's contact model keeps the scene's friction (the uncertain model of 6.7.1).
    """
    prepared = prepare_validation(scene, ValidationSettings())
    ctl = prepared.controller
    ctl = ctl.with_options(dataclasses.replace(ctl.options,
                                               support_compliance=support_compliance))
    model = prepared.world.model
    surface = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, f"surface:{slippery}")
    model.geom_friction[surface, 0] = mu
    return run(prepared.world, ctl, duration=duration, pushes=pushes), prepared, ctl


def _same_state_without(prepared, ctl) -> tuple[np.ndarray, np.ndarray]:
    """The feet's commanded wrenches (2, 6) at the run's last state: with F_sup^cpl, without.

    The second is a fresh controller without support compliances (F_sup^def only) at the very
    same state, so the difference is what F_sup^cpl itself does to the distribution.
    """
    nq, nv = ctl.robot.model.nq, ctl.robot.model.nv
    q, v = prepared.world.data.qpos[:nq].copy(), prepared.world.data.qvel[:nv].copy()
    without = ctl.with_options(dataclasses.replace(ctl.options, support_compliance=False))
    return ctl.step(q, v).wrenches[:2].copy(), without.step(q, v).wrenches[:2].copy()


def _run(support_compliance: bool):  # noqa: FBT001
    scene = Scene(name="g1-pushed-foot", contacts=feet(fmin=FMIN, friction=0.7), mass=G1_MASS,
                  com=(0.0, 0.0, 0.66), robot="g1")
    return _simulate(scene, support_compliance=support_compliance, slippery="left_foot",
                     mu=0.15, duration=1.5, pushes=[PUSH])[0]


@pytest.fixture(scope="module")
def runs():
    """{support compliance on: trajectory}, for off and on."""
    return {on: _run(on) for on in (False, True)}


def _slip(trajectory) -> np.ndarray:
    """Largest horizontal displacement [m] of each support frame from its start."""
    positions = trajectory.frame_positions[:, :, :2]
    return np.linalg.norm(positions - positions[0], axis=2).max(axis=0)


def test_the_support_compliance_holds_a_pushed_foot(runs) -> None:
    off, on = runs[False], runs[True]
    slip_off, slip_on = _slip(off), _slip(on)
    assert slip_off[0] > 0.05 and slip_on[0] < 0.01 and slip_on[0] < 0.1 * slip_off[0]
    pushed = slice(int(0.3 / 0.001), int(1.3 / 0.001))
    normal_off, normal_on = off.measured[pushed, :, 2], on.measured[pushed, :, 2]
    assert normal_off[:, 0].min() < 0.5 * FMIN  # without: the pushed foot loses its load
    assert normal_off[:, 1].max() > 1.2 * normal_on[:, 1].max()  # and the other one takes it
    assert normal_on.min() > FMIN  # with: both feet stay loaded


def test_support_compliance_is_off_by_default_and_a_scene_turns_it_on() -> None:
    """McbOptions' default is off; `controller: support_compliance: true` turns it on."""
    from scenes.controller_block import SceneController

    scene = Scene(name="g1-feet", contacts=feet(fmin=FMIN), mass=G1_MASS,
                  com=(0.0, 0.0, 0.66), robot="g1")
    prepared = prepare_validation(scene, ValidationSettings())
    assert prepared.controller.options.support_compliance is False
    on = dataclasses.replace(scene, controller=SceneController(support_compliance=True))
    assert prepare_validation(on, ValidationSettings()).controller.options.support_compliance


SLOPE = math.radians(12.0)


def _slope_run(support_compliance: bool):  # noqa: FBT001
    """Left foot on a plane rolled 12 deg about x, mu 0.15 in the simulation (0.7 modelled)."""
    left, right = feet(fmin=FMIN, friction=0.7)
    scene = Scene(name="g1-slope-foot", robot="g1", mass=G1_MASS, com=(0.0, 0.0, 0.66),
                  contacts=(dataclasses.replace(left, rpy=(SLOPE, 0.0, 0.0)), right))
    return _simulate(scene, support_compliance=support_compliance, slippery="left_foot",
                     mu=0.15, duration=1.0)[0]


@pytest.fixture(scope="module")
def slope_runs():
    """{support compliance on: trajectory} for the foot on the slippery slope."""
    return {on: _slope_run(on) for on in (False, True)}


def test_the_support_compliance_holds_a_foot_slipping_down_a_slope(slope_runs) -> None:
    """Fig. 6.18's case: the commanded wrench overloads an uncertain contact and the foot slips.

    The cQP's model says mu = 0.7; the simulated slope (12 deg, mu = 0.15 < tan 12 deg = 0.21)
    cannot carry the foot's share of the weight. Without support compliances the foot slides
    4.5 cm; with them it stops within 8 mm, held by an internal force between the feet.

    The load shift of Fig. 6.18 does not follow on the G1 (measured, docs/controllers.md): the
    compliance's wrench is along the slope, its vertical part K e sin 12 deg is a few newtons,
    and with the feet side by side any normal-load shift Delta N needs 0.2 m x Delta N of foot
    roll torque. The commanded normal loads move by under 5 N from their first step (measured
    +1.1 N on the slipping foot, +3.0 N on the other: the slipping foot's does not drop);
    asserted so that a change of that mechanism shows.
    """
    off, on = slope_runs[False], slope_runs[True]
    slip_off, slip_on = _slip(off)[0], _slip(on)[0]
    assert slip_off > 0.03 and slip_on < 0.01 and slip_on < 0.25 * slip_off
    normal = np.einsum("tkj,kj->tk", on.commanded[:, :2, :3], on.normals)
    late = normal[500:].mean(axis=0)
    assert np.all(np.abs(late - normal[0]) < 5.0)
    assert np.einsum("tkj,kj->tk", on.measured[500:, :, :3], on.normals).min() > FMIN


#: Q_sup with foot torques weighted 1000x above foot forces (Exp. 3: torques above forces)
TORQUE_WEIGHTED = (1e-3, 1e-3, 1e-3, 1.0, 1.0, 1.0)
STEP_PUSH = Push("right_ankle_roll_link", start=0.3, duration=1.0, force=(0.0, -30.0, 0.0))


def _step_run(support_compliance: bool):  # noqa: FBT001
    """Left foot on an 8 cm step, the right one pushed outward on a floor of mu 0.10."""
    from scenes.controller_block import SceneController

    left, right = feet(fmin=FMIN, friction=0.7)
    scene = Scene(name="g1-step-pushed-foot", robot="g1", mass=G1_MASS, com=(0.0, 0.0, 0.66),
                  contacts=(dataclasses.replace(left, position=(0.0, 0.1, 0.08)), right),
                  controller=SceneController(q_sup=(("default", TORQUE_WEIGHTED),)))
    return _simulate(scene, support_compliance=support_compliance, slippery="right_foot",
                     mu=0.10, duration=1.3, pushes=[STEP_PUSH])


@pytest.fixture(scope="module")
def step_runs():
    """{support compliance on: trajectory} for the pushed lower foot of a step stance, and
    under "same state" :func:`_same_state_without` at the end of the run with them."""
    runs = {on: _step_run(on) for on in (False, True)}
    return {False: runs[False][0], True: runs[True][0],
            "same state": _same_state_without(*runs[True][1:])}


def test_the_support_compliance_shifts_load_off_a_slipping_foot(step_runs) -> None:
    """V9 as in Fig. 6.18: the slipping foot is unloaded, the other takes the load.

    The G1 stands with its left foot on an 8 cm step, its right foot on a floor of mu = 0.10
    (0.7 modelled) pushed outward with 30 N for 1 s (friction holds 16 N). Q_sup weights the
    foot torques 1000x above the forces (Exp. 3), so moments are carried by forces.
    Without support compliances the foot slides 44 cm and is lost (0 N; the step foot
    carries 274 N). With them the foot stops 1.5 cm out and the cQP holds it with an internal force
    pair of 16.5 N (the compliance's share); measured over the push's last 0.3 s the slipping
    foot's normal load falls from 162.9 N to 147.9 N and the step foot's rises from 164.2 N to
    179.2 N. Mechanism (roll moments about the CoM, N·m): the pair acts 8 cm apart in height
    (-1.2) and the slipped foot's lever arm grew from 0.100 to 0.115 m; the loads balance it
    (+1.0) with 0.35 N·m of foot roll torque. With the default Q_sup (torques 3x) the feet's
    CoPs carry it instead and the loads move under 1 N (docs/controllers.md).
    """
    off, on = step_runs[False], step_runs[True]
    slip_off, slip_on = _slip(off)[1], _slip(on)[1]
    assert slip_off > 0.2 and slip_on < 0.02 and slip_on < 0.1 * slip_off
    normal = np.einsum("tkj,kj->tk", on.measured[:, :, :3], on.normals)
    before, late = normal[100:300].mean(axis=0), normal[1000:1300].mean(axis=0)
    assert late[1] < before[1] - 10.0  # the slipping foot's load drops
    assert late[0] > before[0] + 10.0  # and the step foot's rises
    assert normal[300:].min() > FMIN  # both feet keep their contacts
    lost = np.einsum("tkj,kj->tk", off.measured[1000:1300, :, :3], off.normals)[:, 1]
    assert lost.max() < 0.5 * FMIN  # without: the foot is lost


def test_the_load_shift_is_the_support_compliances_own(step_runs) -> None:
    """At the same (slipped) state, the cQP without F_sup^cpl gives back part of the shift.

    Commanded normal loads at the end of the push (N): with F_sup^cpl 179.6 (step foot) and
    148.1 (slipping foot); a controller without it, at the very same state, 173.1 and 154.6.
    The rest of the shift (from 164.2 / 163.5 before the push) is the slipped foot's longer
    lever arm. The same probe on flat ground, or at the default Q_sup, moves under 1 N.
    """
    with_cpl, without = step_runs["same state"]
    assert with_cpl[0, 2] > without[0, 2] + 5.0 and with_cpl[1, 2] < without[1, 2] - 5.0
    assert with_cpl[0, 1] > 10.0 > abs(without[0, 1])  # the compliance's internal pair
