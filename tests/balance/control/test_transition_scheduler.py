"""The contact-transition procedure (thesis 6.7.3, Fig. 6.19) as a pure state machine."""

from __future__ import annotations

import numpy as np
import pytest

from balance.control.transition_scheduler import (
    TransitionEvent,
    TransitionScheduler,
    blend,
)

Q_SUP = np.array([1e-3, 1e-3, 1e-3, 1e-2, 1e-2, 1e-2])
Q_INT = np.full(6, 10.0)
F_SUP = np.array([1.0, 2.0, 150.0, 0.5, -0.5, 0.0])
# a wall whose normal (into the robot) is world +y: contact z = world y
WALL = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def _scheduler(*, active: bool, events) -> TransitionScheduler:
    return TransitionScheduler(initially_active=active, events=events, fmin=20.0,
                               surface_rotation=WALL, support_weight=Q_SUP,
                               interaction_weight=Q_INT, support_default=F_SUP)


def test_make_runs_press_switch_weight_load_in_order() -> None:
    """Make at 1 s with press 0.2, weight 0.4, load 0.4: F^def 0 -> (0, 0, fmin) in contact
    axes (world +y here) while the model is off, b switches at 1.2 s, Q goes to Q_sup, then
    F^def goes to the support value."""
    s = _scheduler(active=False, events=[TransitionEvent(1.0, "make", 0.2, 0.4, 0.4)])
    press = np.array([0.0, 20.0, 0.0, 0.0, 0.0, 0.0])
    before = s.state(0.5)
    assert (before.active, before.stage) == (False, "interaction")
    np.testing.assert_array_equal(before.weight, Q_INT)
    np.testing.assert_array_equal(before.default, np.zeros(6))
    mid_press = s.state(1.1)
    assert (mid_press.active, mid_press.stage) == (False, "make:press")
    np.testing.assert_allclose(mid_press.default, 0.5 * press, atol=1e-12)  # h(1/2) = 1/2
    switched = s.state(1.2)
    assert (switched.active, switched.stage) == (True, "make:weight")
    np.testing.assert_allclose(switched.default, press)
    np.testing.assert_allclose(switched.weight, Q_INT)  # the weight ramp starts here
    mid_weight = s.state(1.4)
    np.testing.assert_allclose(mid_weight.weight, np.sqrt(Q_INT * Q_SUP))  # log-linear
    mid_load = s.state(1.8)
    assert mid_load.stage == "make:load"
    np.testing.assert_allclose(mid_load.weight, Q_SUP)
    np.testing.assert_allclose(mid_load.default, 0.5 * (press + F_SUP))
    after = s.state(2.0)
    assert (after.active, after.stage) == (True, "support")
    np.testing.assert_allclose(after.default, F_SUP)


def test_break_is_the_reverse() -> None:
    """Break at 0 with load 0.1, weight 0.1, press 0.1: unload to fmin, weights back to Q_int,
    the model off at 0.2 s, then F^def fmin -> 0."""
    s = _scheduler(active=True, events=[TransitionEvent(0.0, "break", 0.1, 0.1, 0.1)])
    press = np.array([0.0, 20.0, 0.0, 0.0, 0.0, 0.0])
    assert s.state(-1.0).stage == "support"
    np.testing.assert_allclose(s.state(0.05).default, 0.5 * (F_SUP + press))
    assert s.state(0.15).active and s.state(0.15).stage == "break:weight"
    np.testing.assert_allclose(s.state(0.15).weight, np.sqrt(Q_INT * Q_SUP))
    off = s.state(0.2)
    assert (off.active, off.stage) == (False, "break:press")
    np.testing.assert_allclose(off.default, press)
    end = s.state(0.31)
    assert (end.active, end.stage) == (False, "interaction")
    np.testing.assert_array_equal(end.default, np.zeros(6))


def test_every_quantity_is_continuous_through_a_break_and_a_make() -> None:
    """Sampled every 1 ms through break then make, F^def and log Q change by at most the
    quintic ramp's largest slope (15/8 per ramp duration) times the step: no jumps; the
    model's switch is the only discontinuity (b, not F^def or Q)."""
    events = [TransitionEvent(0.5, "break", 0.25, 0.25, 0.25),
              TransitionEvent(2.0, "make", 0.25, 0.25, 0.25)]
    s = _scheduler(active=True, events=events)
    times = np.arange(0.0, 3.5, 1e-3)
    states = [s.state(float(t)) for t in times]
    defaults = np.array([st.default for st in states])
    logs = np.log(np.array([st.weight for st in states]))
    slope = 15.0 / 8.0 / 0.25 * 1e-3
    jump_f = np.abs(np.diff(defaults, axis=0)).max(axis=0)
    span_f = np.maximum(np.abs(F_SUP - np.array([0, 20.0, 0, 0, 0, 0])), 20.0)
    assert np.all(jump_f <= slope * span_f * 1.001)
    assert np.abs(np.diff(logs, axis=0)).max() <= slope * np.log(1e4) * 1.001
    switches = np.flatnonzero(np.diff([st.active for st in states]))
    np.testing.assert_allclose(times[switches + 1], [1.0, 2.25], atol=1e-9)


def test_the_blend_and_bad_weights() -> None:
    """h(0) = 0, h(1/2) = 1/2, h(1) = 1, clipped outside; weights must be positive."""
    assert (blend(-1.0), blend(0.5), blend(2.0)) == (0.0, 0.5, 1.0)
    with pytest.raises(ValueError, match="positive"):
        TransitionScheduler(initially_active=True, events=[], fmin=1.0,
                            surface_rotation=np.eye(3), support_weight=np.zeros(6),
                            interaction_weight=Q_INT, support_default=np.zeros(6))
