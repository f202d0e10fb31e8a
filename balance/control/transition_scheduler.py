"""The contact-transition procedure of thesis 6.7.3 (Fig. 6.19) per end-effector, as pure code.

Interaction -> support ("make"), from its start time t_0:

1. ``press``: F^def_i from 0 to F^min_i = R_S (0, 0, f_min)^T (a push on the surface);
2. at t_0 + press the contact model switches on (b_i from relaxed to its value);
3. ``weight``: Q_i from the interaction to the support weights;
4. ``load``: F^def_i from F^min_i to the support value F^def_sup,i.

Support -> interaction ("break") runs the same blocks in reverse: ``load`` (F^def_sup,i ->
F^min_i), ``weight`` (Q_sup -> Q_int), the model switches off, ``press`` (F^min_i -> 0).

Every ramp uses the quintic blend h(s) = 10 s^3 - 15 s^4 + 6 s^5 (zero slope at both ends, so
the torques' rate of change is continuous too). The weights are blended log-linearly,
Q = Q_a^(1-h) Q_b^h element by element: the weights of the two roles differ by orders of
magnitude, and a linear blend would keep the interaction role until the last few percent of the
ramp and then drop (docs/conventions.md records this choice; the thesis gives no profile,
AMB-22). :class:`TransitionScheduler` says, for one end-effector and any time, what the
fixed-size cQP's block should be; it holds no controller and no clock.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

__all__ = ["ContactState", "TransitionEvent", "TransitionScheduler", "blend"]


def blend(s: float) -> float:
    """The quintic ramp h(s) for s clipped to [0, 1] (h(0) = 0, h(1) = 1, h' = h'' = 0 there)."""
    s = min(1.0, max(0.0, s))
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)


@dataclass(frozen=True)
class TransitionEvent:
    """One make or break of the end-effector from `t` [s], with its ramp durations [s]."""

    t: float
    action: str
    press: float
    weight: float
    load: float

    @property
    def switch_time(self) -> float:
        """When b_i switches [s]."""
        return self.t + (self.press if self.action == "make" else self.load + self.weight)

    @property
    def end(self) -> float:
        """When the transition is complete [s].

        Summed in the stages' order, as :meth:`TransitionScheduler.state` compares.
        """
        if self.action == "make":
            return self.t + self.press + self.weight + self.load
        return self.t + self.load + self.weight + self.press


@dataclass(frozen=True)
class ContactState:
    """The cQP block of one end-effector at one time.

    Attributes:
        active: whether the contact model (A_i F_i <= b_i) holds.
        weight: the (6,) diagonal of Q_i.
        default: F^def_i (6,) [N, N·m], world axes about the frame.
        stage: "support", "interaction", or the running ramp ("make:press", "break:weight"...).
    """

    active: bool
    weight: np.ndarray
    default: np.ndarray
    stage: str

    @classmethod
    def on(cls, weight: np.ndarray, default: np.ndarray, stage: str) -> ContactState:
        """A state with the contact model on."""
        return cls(active=True, weight=weight, default=default, stage=stage)

    @classmethod
    def off(cls, weight: np.ndarray, default: np.ndarray, stage: str) -> ContactState:
        """A state with the contact model off (rows relaxed)."""
        return cls(active=False, weight=weight, default=default, stage=stage)


class TransitionScheduler:
    """Fig. 6.19 for one end-effector: its state at any time from its make/break events.

    Args:
        initially_active: whether it is a support at t = 0.
        events: its events in time order, alternating, not overlapping (the scene checks this).
        fmin: f_min_i [N] of the contact.
        surface_rotation: R_S (3, 3), contact axes to world (z the normal into the robot).
        support_weight: Q_sup,i diagonal (6,); interaction_weight: Q_int,i diagonal (6,).
        support_default: F^def_sup,i (6,) [N, N·m], world axes about the frame.
    """

    def __init__(self, *, initially_active: bool, events: Sequence[TransitionEvent],
                 fmin: float, surface_rotation: npt.ArrayLike, support_weight: npt.ArrayLike,
                 interaction_weight: npt.ArrayLike, support_default: npt.ArrayLike) -> None:
        self.initially_active = initially_active
        self.events = tuple(sorted(events, key=lambda e: e.t))
        rotation = np.asarray(surface_rotation, dtype=float).reshape(3, 3)
        self.press_wrench = np.concatenate([rotation @ np.array([0.0, 0.0, float(fmin)]),
                                            np.zeros(3)])
        self.q_sup = np.asarray(support_weight, dtype=float).reshape(6)
        self.q_int = np.asarray(interaction_weight, dtype=float).reshape(6)
        if np.any(self.q_sup <= 0) or np.any(self.q_int <= 0):
            raise ValueError("weights must be positive")
        self.f_sup = np.asarray(support_default, dtype=float).reshape(6)

    def _weights(self, h: float) -> np.ndarray:
        """Q at blend h between interaction (0) and support (1), log-linear."""
        return self.q_int ** (1.0 - h) * self.q_sup ** h

    def _steady(self, *, active: bool) -> ContactState:
        if active:
            return ContactState.on(self.q_sup.copy(), self.f_sup.copy(), "support")
        return ContactState.off(self.q_int.copy(), np.zeros(6), "interaction")

    def state(self, t: float) -> ContactState:
        """The block at time `t` [s] (see the module docstring)."""
        active = self.initially_active
        for event in self.events:
            if t < event.t:
                break
            if t >= event.end:
                active = event.action == "make"
                continue
            return self._during(event, t)
        return self._steady(active=active)

    def _during(self, event: TransitionEvent, t: float) -> ContactState:
        f_min, f_sup = self.press_wrench, self.f_sup
        if event.action == "make":  # stage boundaries in absolute time (no round-off at them)
            t1, t2 = event.t + event.press, event.t + event.press + event.weight
            if t < t1:
                return ContactState.off(self.q_int.copy(),
                                    blend((t - event.t) / event.press) * f_min, "make:press")
            if t < t2:
                return ContactState.on(self._weights(blend((t - t1) / event.weight)),
                                    f_min.copy(), "make:weight")
            h = blend((t - t2) / event.load) if event.load > 0 else 1.0
            return ContactState.on(self.q_sup.copy(), f_min + h * (f_sup - f_min),
                                "make:load")
        t1, t2 = event.t + event.load, event.t + event.load + event.weight
        if t < t1:
            return ContactState.on(self.q_sup.copy(),
                                f_sup + blend((t - event.t) / event.load) * (f_min - f_sup),
                                "break:load")
        if t < t2:
            return ContactState.on(self._weights(1.0 - blend((t - t1) / event.weight)),
                                f_min.copy(), "break:weight")
        h = blend((t - t2) / event.press) if event.press > 0 else 1.0
        return ContactState.off(self.q_int.copy(), (1.0 - h) * f_min, "break:press")
