"""Support compliances (thesis 6.7.1, (6.107)); validation case V9: a pushed, slipping foot.

The G1 stands on two feet; the surface under its left foot has mu = 0.15 in the simulation
(the controller's model says 0.7: the uncertain contact model of 6.7.1), and the left ankle is
pushed outward (+y) with 30 N for 1 s, more than that friction holds (0.15 x 164 N = 25 N).
Without support compliances nothing but friction holds the foot: it slides, the controller keeps
commanding its share of the weight on it and its simulated normal load collapses while the
other foot takes the robot. With them (6.107, GRF convention, set point the contact pose) the
cQP pulls the foot back: it slips under 1 cm (over 5 cm without) and both feet keep their loads.

Not reproduced: the thesis's load shift off the slipping foot (Fig. 6.18). With the G1's feet
side by side the cQP can move normal load between them only with a roll moment that their CoP
rows do not allow (the unconstrained optimum of the same cQP moves it, beyond those rows).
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


def _run(support_compliance: bool):  # noqa: FBT001
    scene = Scene(name="g1-pushed-foot", contacts=feet(fmin=FMIN, friction=0.7), mass=G1_MASS,
                  com=(0.0, 0.0, 0.66), robot="g1")
    prepared = prepare_validation(scene, ValidationSettings())
    ctl = prepared.controller
    ctl = ctl.with_options(dataclasses.replace(ctl.options,
                                               support_compliance=support_compliance))
    model = prepared.world.model
    surface = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "surface:left_foot")
    model.geom_friction[surface, 0] = 0.15
    return run(prepared.world, ctl, duration=1.5, pushes=[PUSH])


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
    prepared = prepare_validation(scene, ValidationSettings())
    ctl = prepared.controller
    ctl = ctl.with_options(dataclasses.replace(ctl.options,
                                               support_compliance=support_compliance))
    model = prepared.world.model
    surface = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "surface:left_foot")
    model.geom_friction[surface, 0] = 0.15
    return run(prepared.world, ctl, duration=1.0)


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
