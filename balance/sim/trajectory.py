"""`Trajectory`: what a simulation recorded, as arrays over steps (read-only after the run)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from balance.control.qp_status import QpStatus

__all__ = ["Trajectory"]


@dataclass(frozen=True, kw_only=True)
class Trajectory:
    """Per-step records of a harness run (T steps).

    Attributes:
        time: (T,) [s].
        com: (T, 3) CoM [m], world frame (simulator).
        com_target: (T, 3) CoM set point [m].
        support_names: psi_sup names.
        frame_positions: (T, psi_sup, 3) support-frame origins [m], world frame.
        frame_rotations: (T, psi_sup, 3, 3) support-frame-to-world rotations.
        commanded: (T, psi, 6) F_opt [N, N·m], world axes about each task frame.
        measured: (T, psi_sup, 6) simulated contact wrench on the robot, same axes and points.
        normals: (psi_sup, 3) contact normals (into the robot), world frame.
        torques: (T, n) [N·m] commanded.
        torque_limits: (n,) [N·m].
        qp_solved: (T,) bool.
        qp_status: (T,) :class:`~balance.control.qp_status.QpStatus` of each step.
        step_time: (T, 3) [s]: dynamics, QP, simulation.
        qpos: (T', nq) MuJoCo configurations every `qpos_every` steps (for video).
        qpos_every: stride of `qpos`.
        wall_time: total wall time of the run [s].
        delta_c: (T, 6) delta_c = Ad^T F - m g0 - F_c^cpl [N, N·m] (6.10), Assumption 6.1.
        storage: (T,) V = 1/2 nu^T M nu + V_c^K + V_int^K [J] (6.23).
        power: (T, 3) [W]: the compliances' dissipation v_c^T D_c v_c + v_int^T D_int v_int,
            the commanded supports' power v_sup^T F_sup, and the pushes' and loads' power
            nu^T tau_ext: the terms of (6.27), V' = -dissipation - support + external.
        joint_power: (T,) qdot^T tau [W], the power the motors put into the robot (the
            commanded torques at the state each step read); :meth:`joint_energy` integrates it.
        tank_levels: (T, 3) MCB-PC's group-motion tank levels (x, y, z) [J], or None.
    """

    time: np.ndarray
    com: np.ndarray
    com_target: np.ndarray
    support_names: tuple[str, ...]
    frame_positions: np.ndarray
    frame_rotations: np.ndarray
    commanded: np.ndarray
    measured: np.ndarray
    normals: np.ndarray
    torques: np.ndarray
    torque_limits: np.ndarray
    qp_solved: np.ndarray
    qp_status: tuple[QpStatus, ...]
    step_time: np.ndarray
    qpos: np.ndarray
    qpos_every: int
    wall_time: float
    delta_c: np.ndarray | None = None
    storage: np.ndarray | None = None
    power: np.ndarray | None = None
    joint_power: np.ndarray | None = None
    tank_levels: np.ndarray | None = None

    def joint_energy(self) -> np.ndarray:
        """Return E(t) = int_0^t qdot^T tau dt (T,) [J], thesis 6.4.5's metric.

        E > 0: the controller put energy into the robot. Zeros when not recorded.
        """
        if self.joint_power is None or self.time.size < 2:
            return np.zeros(self.time.shape)
        return np.cumsum(self.joint_power) * float(self.time[1] - self.time[0])

    @property
    def duration(self) -> float:
        """Simulated time [s]."""
        return float(self.time[-1]) if self.time.size else 0.0

    def cop_local(self, which: str = "measured") -> np.ndarray:
        """Return each support's CoP (T, psi_sup, 2) [m] in its own contact frame (x, y).

        The wrench is rotated into the frame (R^T f, R^T tau) and p = (-tau_y / f_z,
        tau_x / f_z) (house decision A1: tau = r x f); unloaded steps give large values.
        """
        n_sup = len(self.support_names)
        wrench = self.measured if which == "measured" else self.commanded[:, :n_sup]
        force = np.einsum("tkji,tkj->tki", self.frame_rotations, wrench[..., :3])
        torque = np.einsum("tkji,tkj->tki", self.frame_rotations, wrench[..., 3:])
        fz = np.maximum(force[..., 2], 1e-9)
        return np.stack([-torque[..., 1] / fz, torque[..., 0] / fz], axis=-1)

    def cop(self, which: str = "measured") -> np.ndarray:
        """Return the CoP of each support (T, psi_sup, 2) [m] in world x, y.

        For flat contacts: p = (-tau_y / f_z, tau_x / f_z) about the frame, plus the frame
        position (house decision A1: tau = r x f).
        """
        n_sup = len(self.support_names)
        wrench = self.measured if which == "measured" else self.commanded[:, :n_sup]
        fz = np.maximum(wrench[..., 2], 1e-9)
        offset = np.stack([-wrench[..., 4] / fz, wrench[..., 3] / fz], axis=-1)
        return self.frame_positions[..., :2] + offset
