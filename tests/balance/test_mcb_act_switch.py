"""MCB-ACT's contact switch on the G1 in MuJoCo: E-ACT3 (V7), the right palm replaces the right
foot through the planner (6.102)-(6.106) and the support fade of 6.7.3.

Both feet stand on the floor and the right palm rests on a table (the library's
one-foot-and-hand palm). From t = 0.5 s the CoM follows x_before -> x_via -> x_after at 5 cm/s;
at the via point the palm's contact model is switched on and the right foot's off, their
weights and F^def faded over 0.4 s; the support compliances (6.107) hold both end effectors. The
G1's joint friction is set to zero, as in test_mcb_act.py.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from balance.control.mcb_act import resultants_in_union, switching_controller
from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes import load_library_scene

START = 0.5  # s
DURATION = 4.0  # s
TORQUE_STEP_LIMIT = 5.0
"""Largest |tau_j(k+1) - tau_j(k)| [N·m] in one 1 ms step across the switch (docs/controllers.md:
the fade keeps it near 2.3 N·m; an instantaneous swap of the two supports' parameters at the
via point (fade 1 ms) jumped by 40 N·m in one step)."""


@pytest.fixture(scope="module")
def switch_run():
    """(prepared, controller, hook, trajectory) of the 4 s run."""
    hand = load_library_scene("one_foot_and_hand")
    feet = load_library_scene("flat_double_support")
    scene = dataclasses.replace(hand, name="hand-replaces-foot", com=(0.035, 0.0, 0.66),
                                contacts=(hand.contacts[0], feet.contacts[1], hand.contacts[1]))
    prepared = prepare_validation(scene, ValidationSettings())
    controller, hook = switching_controller(
        prepared.controller, prepared.contacts, inactive=["right_palm"],
        after=["left_foot", "right_palm"], start=START, gravity=9.81, timestep=0.001)
    prepared.world.model.dof_frictionloss[:] = 0.0
    trajectory = run(prepared.world, controller, duration=DURATION)
    return prepared, controller, hook, trajectory


def test_resultant_stays_in_the_union_at_every_step(switch_run) -> None:
    """F_res,W(x_c) (6.98) at the measured CoM lies strictly inside P_before ∪ P_after at every
    step (margin > 4, d_k's units), and the planned path itself does too."""
    _, _, hook, _ = switch_run
    plan, before, after = hook.log.plan, hook.log.before, hook.potential
    assert plan is not None and before is not None and after is not before
    margins = resultants_in_union(np.array(hook.log.resultant), before, after)
    assert margins.min() > 4.0
    assert plan.union_margin(before, after) > 5.0
    assert plan.start == pytest.approx(START, abs=1e-3)


def test_com_converges_to_the_new_minimiser(switch_run) -> None:
    """The CoM ends within 5 mm of x_after = argmin V_P,after (and 7 cm from x_before); the
    right foot carries < 3 N and the palm > 100 N (measured) at the end; no QP failure."""
    _, controller, hook, tr = switch_run
    plan = hook.log.plan
    end = tr.time >= DURATION - 0.2
    assert np.linalg.norm(tr.com[end, :2].mean(axis=0) - plan.after) < 0.005
    assert np.linalg.norm(plan.after - plan.before) > 0.07
    names = list(tr.support_names)
    measured = np.einsum("tkj,kj->tk", tr.measured[:, :, :3], tr.normals)
    assert measured[end, names.index("right_foot")].max() < 3.0
    assert measured[end, names.index("right_palm")].mean() > 100.0
    assert controller.support_active.tolist() == [True, False, True]
    assert tr.qp_solved.all()


def test_no_torque_jump(switch_run) -> None:
    """Every joint torque changes by less than TORQUE_STEP_LIMIT in any 1 ms step."""
    _, _, _, tr = switch_run
    assert np.abs(np.diff(tr.torques, axis=0)).max() < TORQUE_STEP_LIMIT
