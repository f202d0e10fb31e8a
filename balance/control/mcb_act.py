"""MCB-ACT (thesis 6.5): the CoM's horizontal task driven by the facet barrier V_P of P(A, b).

An :class:`ActComWrench` is the MCB's ``com_wrench_hook``; it replaces the CoM compliance's
wrench in w = m g0 + F_c by the mixing (6.101)

    F_c = diag(1,1,0,0,0,0) F_Pc + diag(0,0,1,1,1,1) F_K - D_c v_c,
    F_Pc = -k_P grad V_P(x_c, y_c; F_int,W)                         (6.100, sign of AMB-15)

with F_int,W the interaction wrenches the controller commands this step (F_int^cpl plus the
tasks' feedforward, robot on environment), moved to the world origin: a push on the hands or a
box in them moves the CoM. V_P supplies no damping of its own; D_c v_c damps all six axes.

A contact switch (:class:`ActSwitch`) runs the planner (6.102)-(6.105): from its start time the
CoM follows x_ipol(t) by F_sw = k_sw (x_ipol - x_c) in place of F_Pc (6.106, sign of AMB-16); at
the via point (F_res in P_before ∩ P_after) the supports are faded over ``fade`` seconds by the
fixed-size cQP's parameters (6.7.3: F^def to f_min on the surface normal, Q from the support to
the interaction weight and back, log-linear, then the leaving contact's rows relaxed and its
F^def faded to zero); at the path's end the controller returns to (6.101) with V_P,after.
k_P, k_sw and the path's speed are not in the thesis (AMB-16): docs/conventions.md.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from balance.control.mcb_controller import McbController
from feasibility.contacts import Contact
from feasibility.exceptions import EmptySetError, NumericalError
from feasibility.stance import Stance, build_stance_wrench_set
from feasibility.stance.com_potential import ComPotential, ResultantPolytope, wrenches_at_origin
from feasibility.stance.com_transition import TransitionPlan, plan_transition, switch_force
from scenes.exceptions import SceneError
from scenes.scene import Scene

__all__ = ["ActComWrench", "ActLog", "ActSwitch", "act_for_validation", "attach_act",
           "contact_potential", "resultants_in_union", "switching_controller"]

#: steps between refreshes of argmin V_P (warm-started Newton) while F_int,W changes
_REFRESH_STEPS = 10


@dataclass(frozen=True)
class ActSwitch:
    """A planned switch of the support set (6.5.2), by support name.

    Attributes:
        start: time [s] the CoM leaves x_before for the via point.
        activate: supports that enter (inactive until the via point).
        deactivate: supports that leave (relaxed after the fade).
        after: V_P of the contact set after the switch.
        speed: the path's speed [m/s]; fade: the support fade's duration [s].
    """

    start: float
    activate: tuple[str, ...]
    deactivate: tuple[str, ...]
    after: ComPotential
    speed: float = 0.05
    fade: float = 0.4


class ActLog:
    """One row per controller step: what MCB-ACT commanded (arrays grown by doubling).

    Attributes (arrays over the steps so far, views):
        time: [s]; min_distance: min_k d_k at the measured CoM for the current contact set;
        minimiser: (T, 2) argmin V_P [m] (the x_ipol target during a switch); resultant:
        (T, 6) F_res,W (6.98) at the measured CoM about the world origin; mode: 0 gradient
        (6.101), 1 switch path (6.106).
        plan: the switch's plan, once made; before: V_P of the contact set it left.
    """

    _COLUMNS = 11  # time, d_min, minimiser (2), resultant (6), mode

    def __init__(self) -> None:
        self._rows = np.zeros((1024, self._COLUMNS))
        self._n = 0
        self.plan: TransitionPlan | None = None
        self.before: ComPotential | None = None

    def __len__(self) -> int:
        return self._n

    def record(self, t: float, min_distance: float, target: np.ndarray, resultant: np.ndarray,
               mode: int) -> None:
        """Append one step's row."""
        if self._n == self._rows.shape[0]:
            self._rows = np.vstack([self._rows, np.zeros_like(self._rows)])
        row = self._rows[self._n]
        row[0], row[1], row[2:4], row[4:10], row[10] = t, min_distance, target, resultant, mode
        self._n += 1

    @property
    def time(self) -> np.ndarray:
        """(T,) [s]."""
        return self._rows[:self._n, 0]

    @property
    def min_distance(self) -> np.ndarray:
        """(T,) min_k d_k."""
        return self._rows[:self._n, 1]

    @property
    def minimiser(self) -> np.ndarray:
        """(T, 2) [m]."""
        return self._rows[:self._n, 2:4]

    @property
    def resultant(self) -> np.ndarray:
        """(T, 6) [N, N·m]."""
        return self._rows[:self._n, 4:10]

    @property
    def mode(self) -> np.ndarray:
        """(T,) 0 or 1."""
        return self._rows[:self._n, 10].astype(int)


def contact_potential(contacts: Sequence[Contact], weight: float) -> ComPotential:
    """V_P of a contact set (P(A, b) by our pipeline, minimal form) for weight m|g0| [N]."""
    stance = Stance(list(contacts), mass=1.0)  # P(A, b) does not depend on the mass
    wrench_set = build_stance_wrench_set(stance)
    return ComPotential(ResultantPolytope.from_wrench_set(wrench_set), weight)


def _log_blend(a: np.ndarray, b: np.ndarray, s: float) -> np.ndarray:
    """Weights from `a` to `b` (s in [0, 1]), log-linear (they span decades)."""
    return np.exp((1.0 - s) * np.log(a) + s * np.log(b))


class ActComWrench:
    """MCB-ACT's ``com_wrench_hook`` (6.101), with an optional planned switch (6.106).

    Args:
        controller: the MCB it serves (read: the supports' and interactions' frames and
            commanded interaction wrenches; written: the CoM set point's x, y, reported as
            argmin V_P, and the supports' states during a switch).
        potential: V_P of the active contact set.
        k_p: a constant gradient gain [N^2·m]; default: scheduled, k_P = K_c,x / lambda_min of
            V_P's Hessian at argmin V_P, refreshed with the minimiser (the potential's softest
            direction as stiff as the MCB's CoM compliance however F_int,W moves the
            minimiser; V_P's curvature there falls as 1/d^3 when a load raises the d_k).
        k_sw: the switch path's stiffness [N/m] (default: the CoM stiffness's x).
        timestep: the control period [s] (the hook counts its calls for the time).
        switch: a planned contact switch, or None.
        max_force: |F_Pc|, |F_sw| are clipped to this [N] (default 5 % of m|g0|): a horizontal
            force F at the CoM height h needs the CoP h F / (m g) behind the CoM, so an
            unclipped gradient (a CoM started cm away from argmin V_P) asks for a CoP outside
            the feet and the cQP takes it from the hands (the thesis starts at the minimiser
            and gives no bound; docs/conventions.md).
    """

    def __init__(self, controller: McbController, potential: ComPotential, *,
                 k_p: float | None = None, k_sw: float | None = None, timestep: float,
                 switch: ActSwitch | None = None, max_force: float | None = None) -> None:
        self.controller = controller
        self.potential = potential
        stiffness = float(controller.gains.com_stiffness[0])
        self._n_sup = len(controller.supports)
        f_int = self.interaction_wrench()
        self._minimiser = potential.minimiser(f_int).point
        self._stiffness = stiffness
        self._scheduled = k_p is None
        self.k_p = self._matched(f_int, self._minimiser) if k_p is None else float(k_p)
        self.k_sw = stiffness if k_sw is None else float(k_sw)
        self.timestep = float(timestep)
        self.max_force = 0.05 * potential.weight if max_force is None else float(max_force)
        self.switch = switch
        self.time = 0.0
        self.log = ActLog()
        self._calls = 0
        self._names = [s.name for s in controller.supports]
        self._faded = False

    def summary(self) -> str:
        """One line for the validation report: min_k d_k over the run, the last argmin V_P."""
        if not len(self.log):
            return "mcb-act: no step was run"
        distances = self.log.min_distance
        k = int(np.argmin(distances))
        best = self.log.minimiser[-1]
        return (f"mcb-act: min d_k {distances[k]:.1f} at t = {self.log.time[k]:.3f} s "
                f"({'inside' if distances[k] > 0 else 'outside'} P(A, b)), "
                f"{distances[-1]:.1f} at the end; argmin V_P at the end ({best[0]:.4f}, "
                f"{best[1]:.4f}) m")

    def _matched(self, f_int: np.ndarray, point: np.ndarray) -> float:
        """K_c,x / lambda_min(Hess V_P at `point`) [N^2·m]."""
        return self.potential.matched_gain(self._stiffness, f_int, at=point)

    @property
    def minimiser(self) -> np.ndarray:
        """The last argmin V_P (2,) [m] (world x, y) for the current F_int,W (a copy)."""
        return self._minimiser.copy()

    def interaction_wrench(self) -> np.ndarray:
        """Return F_int,W (6,): the commanded interaction wrenches moved to the world origin.

        Robot on environment; zero before the controller's first step and without tasks.
        """
        wrenches = self.controller.interaction_wrenches
        if not wrenches.size:
            return np.zeros(6)
        positions = self.controller.kinematics.positions[self._n_sup:]
        return wrenches_at_origin(positions, wrenches)

    def __call__(self, com_position: np.ndarray, com_twist: np.ndarray,
                 stiffness_wrench: np.ndarray, damping_wrench: np.ndarray) -> np.ndarray:
        """Return F_c (6,) [N, N·m] at the CoM, world axes: (6.101), or (6.106) on a path."""
        t = self.time
        xy = com_position[:2]
        f_int = self.interaction_wrench()
        plan = self._plan(t, f_int)
        if self._calls % _REFRESH_STEPS == 0 and plan is None:
            try:
                self._minimiser = self.potential.minimiser(f_int, start=self._minimiser).point
            except (EmptySetError, NumericalError):
                pass  # F_int,W leaves no strictly feasible CoM (or none bounded): keep the last
            else:
                if self._scheduled:
                    self.k_p = self._matched(f_int, self._minimiser)
        state = self.potential.evaluate(xy, f_int)
        if plan is not None:
            target = plan.position(t)
            horizontal = switch_force(target, xy, k_sw=self.k_sw)
        elif np.isfinite(state.value):
            target = self._minimiser
            horizontal = -self.k_p * state.gradient
        else:  # outside the slice: V_P is infinite; a spring back to its minimiser
            target = self._minimiser
            horizontal = switch_force(target, xy, k_sw=self.k_sw)
        size = float(np.linalg.norm(horizontal))
        if size > self.max_force:
            horizontal *= self.max_force / size
        self.controller.com_target[:2] = target
        out = stiffness_wrench + damping_wrench
        out[:2] = horizontal + damping_wrench[:2]
        self.log.record(t, state.min_distance, target, self.potential.resultant(xy, f_int),
                        0 if plan is None else 1)
        self._calls += 1
        self.time = self._calls * self.timestep
        return out

    def _plan(self, t: float, f_int: np.ndarray) -> TransitionPlan | None:
        """The switch's plan while it runs (made at its start), else None; switches supports."""
        switch = self.switch
        if switch is None or t < switch.start:
            return None
        plan = self.log.plan
        if plan is None:
            plan = plan_transition(self.potential, switch.after, f_int, start=t,
                                   speed=switch.speed)
            self.log.plan = plan
            self.log.before = self.potential
        if t >= plan.switch_time:
            self._fade(min(1.0, (t - plan.switch_time) / switch.fade), switch)
        if t >= max(plan.end, plan.switch_time + switch.fade):
            self.potential = switch.after
            self.switch = None
            self._minimiser = plan.after.copy()
            return None
        return plan

    def _fade(self, s: float, switch: ActSwitch) -> None:
        """Support parameters at fraction `s` of the fade (6.7.3), both directions at once."""
        if self._faded:
            return
        ctl, gains = self.controller, self.controller.gains
        q_sup, q_int = np.asarray(gains.q_sup, float), np.asarray(gains.q_int, float)
        normals = ctl.surface_rotations[:, :, 2]
        first = min(1.0, 2.0 * s)  # first half: weights; second half: release
        for name in switch.activate:
            k = self._names.index(name)
            press = np.concatenate([_fmin(ctl, k) * normals[k], np.zeros(3)])
            ctl.set_support_state(name, active=True, weight=_log_blend(q_int, q_sup, first),
                                  default=press)
        for name in switch.deactivate:
            k = self._names.index(name)
            press = np.concatenate([_fmin(ctl, k) * normals[k], np.zeros(3)])
            release = max(0.0, 2.0 * s - 1.0)
            ctl.set_support_state(name, active=s < 0.5, weight=_log_blend(q_sup, q_int, first),
                                  default=(1.0 - release) * press)
        self._faded = s >= 1.0


def _fmin(controller: McbController, k: int) -> float:
    """Return support k's f_min [N]: its rows' largest bound f_z >= f_min (contact axes)."""
    support = controller.supports[k]
    rows = support.a_local
    normal_rows = (np.abs(rows[:, [0, 1, 3, 4, 5]]).max(axis=1) == 0.0) & (rows[:, 2] < 0.0)
    if not normal_rows.any():
        return 0.0
    return float(max(0.0, (-support.b[normal_rows] / -rows[normal_rows, 2]).max()))


def attach_act(controller: McbController, contacts: Sequence[Contact], *, gravity: float,
               timestep: float, switch_start: float | None = None,
               after: Sequence[str] | None = None, k_p: float | None = None,
               k_sw: float | None = None) -> ActComWrench:
    """Make `controller` an MCB-ACT: its hook becomes an :class:`ActComWrench`.

    Args:
        controller: the MCB (its supports in `contacts`' order).
        contacts: the feasibility contacts of its supports (as the controller constrains them).
        gravity: |g0| [m/s^2].
        timestep: the control period [s].
        switch_start: with `after`, the time [s] a planned switch starts.
        after: the support names active after the switch (those not active now enter, the
            active ones not named leave).
        k_p: the gradient gain (default: see :class:`ActComWrench`).
        k_sw: the switch path's stiffness (default: see :class:`ActComWrench`).

    Returns:
        The hook (its ``log`` records the run).
    """
    weight = controller.robot.mass * gravity
    names = [s.name for s in controller.supports]
    active = controller.support_active
    potential = contact_potential([c for c, on in zip(contacts, active, strict=True) if on],
                                  weight)
    switch = None
    if after is not None and switch_start is not None:
        chosen = set(after)
        switch = ActSwitch(
            switch_start,
            tuple(n for n, on in zip(names, active, strict=True) if n in chosen and not on),
            tuple(n for n, on in zip(names, active, strict=True) if on and n not in chosen),
            contact_potential([c for c, n in zip(contacts, names, strict=True) if n in chosen],
                              weight))
    hook = ActComWrench(controller, potential, k_p=k_p, k_sw=k_sw, timestep=timestep,
                        switch=switch)
    controller.com_wrench_hook = hook
    return hook


def resultants_in_union(resultants: npt.ArrayLike, before: ComPotential,
                        after: ComPotential) -> np.ndarray:
    """Return max(min_k d_k,before, min_k d_k,after) per row of `resultants` (T, 6).

    > 0: the wrench (about the world origin) lies inside P_before ∪ P_after.
    """
    w = np.asarray(resultants, float).reshape(-1, 6)
    return np.maximum((before.polytope.b - w @ before.polytope.a.T).min(axis=1),
                      (after.polytope.b - w @ after.polytope.a.T).min(axis=1))


def switching_controller(controller: McbController, contacts: Sequence[Contact], *,
                         inactive: Sequence[str], after: Sequence[str], start: float,
                         gravity: float, timestep: float, speed: float = 0.05
                         ) -> tuple[McbController, ActComWrench]:
    """An MCB-ACT that switches its support set at the planned via point (6.5.2, 6.7.3).

    The controller is rebuilt with the support compliances (6.107) on, which hold every end
    effector at its pose while its weight and F^def fade (the thesis's superimposed compliance);
    the supports named in `inactive` start relaxed (interaction weight, F^def = 0).

    Args:
        controller: the MCB of the scene (its supports in `contacts`' order).
        contacts: the feasibility contacts of its supports.
        inactive: supports inactive at the start.
        after: the support set after the switch.
        start: time [s] the CoM leaves x_before.
        gravity: |g0| [m/s^2].
        timestep: the control period [s].
        speed: the path's speed [m/s].

    Returns:
        (the new controller, its hook).
    """
    ctl = controller.with_options(dataclasses.replace(controller.options,
                                                      support_compliance=True))
    q_int = np.asarray(ctl.gains.q_int, float)
    for name in inactive:
        ctl.set_support_state(name, active=False, weight=q_int, default=np.zeros(6))
    hook = attach_act(ctl, contacts, gravity=gravity, timestep=timestep, switch_start=start,
                      after=after)
    if hook.switch is not None:
        hook.switch = dataclasses.replace(hook.switch, speed=speed)
    return ctl, hook


def act_for_validation(controller_name: str, controller: McbController,
                       contacts: Sequence[Contact], scene: Scene, notes: list[str], *,
                       gravity: float, timestep: float) -> McbController:
    """With ``validate --controller mcb-act``, return `controller` made an MCB-ACT.

    `contacts` are the scene's contacts as the controller constrains them (its supports'
    order); the scene's ``controller.switch``, if any, becomes a planned switch
    (:func:`switching_controller`). Notes go to `notes`. Another controller: `controller`
    unchanged.

    Raises:
        SceneError: the scene plans a switch and the controller is not mcb-act (one line).
    """
    switch = None if scene.controller is None else scene.controller.switch
    if controller_name != "mcb-act":
        if switch is not None:
            raise SceneError(scene.file, "controller.switch", "a planned support switch needs "
                             f"--controller mcb-act, not {controller_name!r}")
        return controller
    if switch is None:
        hook = attach_act(controller, contacts, gravity=gravity, timestep=timestep)
    else:
        controller, hook = switching_controller(
            controller, contacts, inactive=switch.inactive, after=switch.after,
            start=switch.at, gravity=gravity, timestep=timestep, speed=switch.speed)
        notes.append(f"mcb-act switch at t = {switch.at:g} s to {', '.join(switch.after)} "
                     "(support compliances on, 6.107)")
    best = hook.minimiser
    notes.append(f"controller mcb-act (thesis 6.5): the CoM's x, y follow -k_P grad V_P over "
                 f"P(A, b) ({hook.potential.polytope.n_facets} facets), k_P = {hook.k_p:.4g} "
                 f"N^2·m; argmin V_P without interaction wrenches ({best[0]:.4f}, "
                 f"{best[1]:.4f}) m")
    return controller
