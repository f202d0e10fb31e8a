"""MCB-ACT's CoM path through a contact switch (6.102)-(6.105).

Before and after a switch the contact sets give P_before and P_after (:class:`ComPotential`).
x_before = argmin V_P,before (6.102), x_after = argmin V_P,after (6.103); interpolating the two
potentials fails when the end points lie outside P_before ∩ P_after, so the path runs
x_before -> x_via -> x_after, piecewise linear, with x_via = argmin (V_P,before + V_P,after)
over the intersection (the thesis leaves the via point open, AMB-16: this barrier minimiser is
the intersection's most robust point). The first leg lies in P_before, the second in P_after
(each slice is convex and holds both of its leg's ends), so the path stays in
P_before ∪ P_after; :meth:`TransitionPlan.union_margin` verifies it on samples. The switch is
made at the via point. (6.104)-(6.105): F_sw = k_sw (x_ipol(t) - x_c,xy).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import EmptySetError, InvalidInputError
from feasibility.stance.com_potential import ComPotential
from feasibility.stance.optimal_com import minimise_facet_barrier

__all__ = ["TransitionPlan", "plan_transition", "switch_force"]


@dataclass(frozen=True)
class TransitionPlan:
    """x_ipol(t): the CoM's horizontal path [m] through a contact switch, world x, y.

    Attributes:
        before: x_before = argmin V_P,before (2,).
        via: x_via in P_before ∩ P_after (2,).
        after: x_after = argmin V_P,after (2,).
        start: time [s] the path leaves x_before.
        switch_time: time [s] it reaches x_via, where the contact set switches.
        end: time [s] it reaches x_after.
        interaction: F_int,W (6,) the plan was made for (robot on environment, about the
            world origin).
    """

    before: np.ndarray
    via: np.ndarray
    after: np.ndarray
    start: float
    switch_time: float
    end: float
    interaction: np.ndarray

    def position(self, t: float) -> np.ndarray:
        """x_ipol(t) (2,) [m]: x_before until `start`, linear to x_via, linear to x_after."""
        if t <= self.start:
            return self.before.copy()
        if t < self.switch_time:
            s = (t - self.start) / (self.switch_time - self.start)
            return self.before + s * (self.via - self.before)
        if t < self.end:
            s = (t - self.switch_time) / (self.end - self.switch_time)
            return self.via + s * (self.after - self.via)
        return self.after.copy()

    def union_margin(self, before: ComPotential, after: ComPotential, *,
                     samples: int = 200) -> float:
        """Return min over t of max(min_k d_k,before, min_k d_k,after) at x_ipol(t).

        > 0 means F_res(x_ipol(t)) lies strictly inside P_before ∪ P_after at every sample
        (`samples` on each leg, ends included) [N, N·m mixed, as d_k].
        """
        margins = []
        for a, b in ((self.before, self.via), (self.via, self.after)):
            for s in np.linspace(0.0, 1.0, samples):
                x = a + s * (b - a)
                margins.append(max(
                    before.polytope.distances(before.resultant(x, self.interaction)).min(),
                    after.polytope.distances(after.resultant(x, self.interaction)).min()))
        return float(min(margins))


def plan_transition(before: ComPotential, after: ComPotential,
                    interaction: npt.ArrayLike | None = None, *, start: float = 0.0,
                    speed: float = 0.05, min_duration: float = 0.5) -> TransitionPlan:
    """Plan x_ipol from argmin V_P,before via the intersection to argmin V_P,after.

    Args:
        before: the potential of the contact set before the switch.
        after: the potential after it (the same weight m|g0|).
        interaction: F_int,W (6,) of the tasks that stay interactions (None: zero).
        start: time [s] the CoM leaves x_before.
        speed: the path's speed [m/s] on each leg (the thesis gives none, AMB-16).
        min_duration: shortest leg [s] (a leg of zero length still takes this).

    Raises:
        EmptySetError: P_before ∩ P_after has no interior across the CoM's x, y (no via point).
        InvalidInputError: the potentials' weights differ, or speed/min_duration are not > 0.
    """
    if abs(before.weight - after.weight) > 1e-9 * before.weight:
        raise InvalidInputError("the potentials before and after the switch need one weight")
    if not (speed > 0.0 and min_duration > 0.0):
        raise InvalidInputError(f"speed and min_duration must be > 0, got {speed}, {min_duration}")
    f_int = before.offset(interaction) - before.offset()
    x_before = before.minimiser(f_int).point
    x_after = after.minimiser(f_int).point
    both = before.polytope.intersect(after.polytope)
    try:
        x_via = minimise_facet_barrier(both.a, both.b, before.offset(f_int), before.gain).point
    except EmptySetError as exc:
        raise EmptySetError("P_before ∩ P_after has no interior over the CoM's x, y: no "
                            "via point for the switch") from exc
    first = max(min_duration, float(np.linalg.norm(x_via - x_before)) / speed)
    second = max(min_duration, float(np.linalg.norm(x_after - x_via)) / speed)
    return TransitionPlan(x_before, x_via, x_after, start, start + first, start + first + second,
                          f_int)


def switch_force(target: npt.ArrayLike, com_xy: npt.ArrayLike, *, k_sw: float) -> np.ndarray:
    """F_sw = -k_sw dV_sw/dx = k_sw (x_ipol - x_c,xy) (2,) [N] (6.104)-(6.105)."""
    return k_sw * (np.asarray(target, float) - np.asarray(com_xy, float))
