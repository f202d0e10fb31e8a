"""MCB-ACT's contact switch on the G1 in MuJoCo: E-ACT3 (V7), the right palm replaces the right
foot through the planner (6.102)-(6.106) and the support fade of 6.7.3.

The library's hand-replaces-foot scene: both feet on the floor, the right palm resting on a
table, and a `controller.switch` block. From t = 0.5 s the CoM follows x_before -> x_via ->
x_after at 5 cm/s; at the via point the palm's contact model is switched on and the right
foot's off, their weights and F^def faded over 0.4 s; the support compliances (6.107) hold both
end effectors. The G1's joint friction is set to zero, as in test_mcb_act.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.mcb_act import resultants_in_union
from balance.sim.harness import run
from balance.validate import ValidationSettings, prepare_validation
from scenes import load_library_scene
from scenes.exceptions import SceneError

START = 0.5  # s
DURATION = 4.0  # s
TORQUE_STEP_LIMIT = 5.0
"""Largest |tau_j(k+1) - tau_j(k)| [N·m] in one 1 ms step across the switch (docs/controllers.md:
the fade keeps it near 2.3 N·m; an instantaneous swap of the two supports' parameters at the
via point (fade 1 ms) jumped by 40 N·m in one step)."""


@pytest.fixture(scope="module")
def switch_run():
    """(prepared, controller, hook, trajectory) of the 4 s run, as validate prepares it."""
    scene = load_library_scene("hand_replaces_foot")
    assert scene.controller.switch.at == START
    prepared = prepare_validation(scene, ValidationSettings(controller="mcb-act"))
    controller = prepared.controller
    hook = controller.com_wrench_hook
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


def test_a_switch_needs_mcb_act() -> None:
    """Under plain MCB the scene's switch cannot be simulated as written: one line naming the
    file and the field."""
    scene = load_library_scene("hand_replaces_foot")
    with pytest.raises(SceneError, match=r"hand_replaces_foot\.yaml: controller\.switch: a "
                                         r"planned support switch needs --controller mcb-act"):
        prepare_validation(scene, ValidationSettings(controller="mcb"))
