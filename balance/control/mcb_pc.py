"""`McbPcController`: MCB-PC, passivity control of the supports by moving set points (thesis 6.4).

Wraps the regulation :class:`McbController` (one cQP core, one set of compliances: MCB-PC only
moves its set points) with module 1 of Fig. 6.9 in the simplified group-motion form the thesis's
experiments used (sigma_g = 1, (6.91)) and the per-DoF energy tanks (6.92)-(6.93):

1. after step k-1's cQP: the power split (6.74)-(6.77) of the commanded support wrenches
   F_sup(k-1) at the supports' twists of the state that step read (the unit delay, AMB-13);
2. step k: the tanks (:class:`GroupMotionTanks`) turn the split's v_bar and F_res into the CoM
   set point velocity Omega_c v_c,d (translations: Omega_c = I for parameters in W, Table 4.4);
   the polygon guard (:class:`PolygonGuard`, ours) cuts its horizontal part at the static
   support polygon shrunk by a margin; the set point is integrated (explicit Euler) and handed
   to the MCB with its velocity, so that the compliance damps v - Omega v_d (6.1);
3. the interaction set points move with the CoM's as one rigid body (6.78): with a translating
   CoM set point, Omega_int v_int,d = Ad_int Omega_c v_c,d is the same translation (AMB-14);
4. the MCB's step.

The relative compliance (6.67) stays off, as in the thesis's experiments. The rotational set
points do not move (AMB-12: only the translational tanks are given). Each step's tank levels,
set point offset, injected power and guard action are in :attr:`McbPcController.log`.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import numpy.typing as npt

from balance.control.energy_tanks import GroupMotionTanks
from balance.control.mcb_controller import McbController, McbStep
from balance.control.pc_power import PowerSplit, power_split
from balance.control.polygon_guard import PolygonGuard
from feasibility.spatial import Transform

__all__ = ["McbPcController", "PcLog"]


@dataclass
class PcLog:
    """Per-step records of MCB-PC (lists of arrays; :meth:`arrays` stacks them).

    Keys: ``levels`` T (3,) [J]; ``offset`` d = x_c,d - x_c,d(0) (3,) [m]; ``velocity``
    Omega_c v_c,d (3,) [m/s]; ``injected`` p = -v_bar F_res per DoF (3,) [W]; ``p_gm`` [W];
    ``clipped`` whether the polygon guard cut the set point velocity; ``com_margin`` the CoM's
    distance inside the static support polygon [m] (< 0: outside).
    """

    rows: dict[str, list] = field(default_factory=lambda: {
        "levels": [], "offset": [], "velocity": [], "injected": [], "p_gm": [], "clipped": [],
        "com_margin": []})

    def arrays(self) -> dict[str, np.ndarray]:
        """Return each key's records stacked over steps (T, ...)."""
        return {key: np.array(values) for key, values in self.rows.items()}


class McbPcController:
    """MCB-PC around an :class:`McbController` (duck-typed for the harness like the MCB).

    Args:
        mcb: the regulation MCB (its set points at build time are x_c,d(0)).
        support_weights: the diagonal (6 psi_sup,) of its Q_sup (W = Q_sup in (6.74)).
        timestep: the control period [s].
        tanks: the group-motion tanks (capacity 0: the rule (6.91) without tanks).
        polygon: the static support polygon's vertices (k, 2) [m], world x-y, counter-clockwise
            (the CoM margin is logged against it), or None.
        guard: the set point protection, or None (the thesis: none).
    """

    def __init__(self, mcb: McbController, *, support_weights: npt.ArrayLike, timestep: float,
                 tanks: GroupMotionTanks, polygon: npt.ArrayLike | None = None,
                 guard: PolygonGuard | None = None) -> None:
        self.mcb = mcb
        self.tanks = tanks
        self.guard = guard
        self.timestep = float(timestep)
        self.log = PcLog()
        self._q_sup = np.asarray(support_weights, dtype=float).reshape(-1)
        self._edge = None if polygon is None else PolygonGuard(polygon, 0.0)
        self._initial = mcb.com_target.copy()
        self._target = mcb.com_target.copy()
        self._interactions = {t.name: t.transform_target_to_world for t in mcb.interactions}
        self._split: PowerSplit | None = None
        self.edge_time: float | None = None
        """When the CoM first reached the support polygon's edge [s] (steps x timestep)."""
        self._steps = 0

    # the harness's and validation's view: the MCB's robot, tasks, state and records
    @property
    def robot(self):
        """The MCB's robot model."""
        return self.mcb.robot

    @property
    def supports(self):
        """The MCB's support tasks."""
        return self.mcb.supports

    @property
    def interactions(self):
        """The MCB's interaction tasks."""
        return self.mcb.interactions

    @property
    def frames(self) -> list[str]:
        """The MCB's task frames (supports first)."""
        return self.mcb.frames

    @property
    def kinematics(self):
        """The MCB's kinematics at the last step's state."""
        return self.mcb.kinematics

    @property
    def com_target(self) -> np.ndarray:
        """x_c,d (3,) [m], the moving CoM set point."""
        return self.mcb.com_target

    @property
    def surface_rotations(self) -> np.ndarray:
        """R_S (psi_sup, 3, 3) of the MCB's supports."""
        return self.mcb.surface_rotations

    @property
    def joint_targets(self) -> np.ndarray:
        """The MCB's posture q_d (n,) [rad]."""
        return self.mcb.joint_targets

    def set_com_target(self, com_target: npt.ArrayLike) -> None:
        """Move the nominal set point x_c,d(0) [m]; the tanks' offset from it is kept."""
        shift = np.asarray(com_target, float) - self._initial
        self._initial = self._initial + shift
        self._target = self._target + shift
        self.mcb.set_com_target(self._target)

    def storage_terms(self) -> tuple[float, float, float]:
        """The MCB's passivity terms (6.23), (6.27) at the last step's state."""
        return self.mcb.storage_terms()

    def set_interaction_target(self, name: str, transform_target_to_world) -> None:
        """Move the MCB's interaction task `name` (a scene table's push)."""
        self.mcb.set_interaction_target(name, transform_target_to_world)

    def step(self, qpos: npt.ArrayLike, qvel: npt.ArrayLike) -> McbStep:
        """Move the set points by the last step's power split, then run the MCB's step.

        The returned step's ``time_dynamics`` and ``time_total`` include MCB-PC's own work.
        """
        start = time.perf_counter()
        dt = self.timestep
        if self._split is not None:
            tank = self.tanks.step(self._split.mean_twist[:3], self._split.resultant[:3],
                                   self._target - self._initial, dt)
            velocity, clipped = tank.velocity, False
            if self.guard is not None:
                velocity, clipped = self.guard.cut(self._target, velocity, dt)
            self._target = self._target + velocity * dt
            self.mcb.set_com_reference(self._target, velocity)
            twist = np.concatenate([velocity, np.zeros(3)])
            for name, pose in self._interactions.items():
                pose = Transform(pose.rotation, pose.translation + velocity * dt)
                self._interactions[name] = pose
                self.mcb.set_interaction_reference(name, pose, twist)
            self._record(tank.levels, velocity, tank.injected, self._split.p_gm, clipped=clipped)
        else:
            self._record(self.tanks.levels.copy(), np.zeros(3), np.zeros(3), 0.0, clipped=False)
        before = time.perf_counter() - start
        out = self.mcb.step(qpos, qvel)
        after = time.perf_counter()
        kin, n_sup = self.mcb.kinematics, len(self.mcb.supports)
        twists = kin.frame_jacobians[:n_sup] @ self.mcb.robot.v
        self._split = power_split(out.wrenches[:n_sup], twists, kin.adjoint()[:6 * n_sup],
                                  self._q_sup, self.mcb.gravity_wrench)
        if self._edge is not None:
            margin = self._edge.distance(kin.com)  # > 0 inside the (unshrunk) polygon
            self.log.rows["com_margin"][-1] = margin
            if margin <= 0.0 and self.edge_time is None:
                self.edge_time = self._steps * dt
        self._steps += 1
        extra = before + time.perf_counter() - after
        out.time_dynamics += extra
        out.time_total += extra
        return out

    def _record(self, levels, velocity, injected, p_gm, *, clipped: bool) -> None:
        rows = self.log.rows
        rows["levels"].append(levels)
        rows["offset"].append(self._target - self._initial)
        rows["velocity"].append(velocity)
        rows["injected"].append(injected)
        rows["p_gm"].append(p_gm)
        rows["clipped"].append(clipped)
        rows["com_margin"].append(np.nan)
