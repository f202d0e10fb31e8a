"""`SupportCompliance`: the support end-effectors' Cartesian compliances F_sup^cpl (6.107).

delta_sup = F_sup - (F_sup^def + F_sup^cpl) (6.107): each support frame is held by a compliance
(4.10) with its set point at the contact pose (taken when the contact is made, AMB-20 of the
thesis notes). F_sup^cpl is in the GRF convention (AMB-19): the negative of the (4.10) wrench
on the frame, as the interaction tasks' F_int ~ -F_int^cpl (6.12), so that tau = -J'^T F pulls
a slipping foot back. It regularises the distribution in null(Ad_sup^T) (Remark 6.1): the QP
moves load off a support that drifts (thesis Fig. 6.18).
"""

from __future__ import annotations

import numpy as np

from balance.control.compliance import CartesianCompliance, StackedCompliances
from balance.control.gains import McbGains
from balance.dynamics.com_jacobian_workspace import ComJacobianWorkspace
from feasibility.spatial import Transform

__all__ = ["SupportCompliance"]


class SupportCompliance:
    """The compliances of psi_sup supports (gains ``sup_stiffness``, ``sup_damping``).

    Args:
        n_support: psi_sup.
        gains: the controller's gains.

    Attributes:
        pending: supports whose set point is taken from their pose at the next
            :meth:`reference` (all at first).
        position_targets: (psi_sup, 3) [m]; rotation_targets: (psi_sup, 3, 3), world.
        energy: the supports' stored energy V^K [J] at the last :meth:`reference`.
    """

    def __init__(self, n_support: int, gains: McbGains) -> None:
        k, d = np.asarray(gains.sup_stiffness, float), np.asarray(gains.sup_damping, float)
        one = CartesianCompliance(np.diag(k[:3]), np.diag(k[3:]), np.diag(d))
        self._compliances = StackedCompliances([one] * n_support)
        self.position_targets = np.zeros((n_support, 3))
        self.rotation_targets = np.tile(np.eye(3), (n_support, 1, 1))
        self.pending = list(range(n_support))
        self._twists = np.zeros((n_support, 6))
        self._reference = np.zeros(6 * n_support)
        self.energy = 0.0

    def set_target(self, k: int, transform: Transform) -> None:
        """Set support k's set point (world frame); it is no longer taken from its pose."""
        self.position_targets[k] = transform.translation
        self.rotation_targets[k] = transform.rotation
        if k in self.pending:
            self.pending.remove(k)

    def reference(self, kin: ComJacobianWorkspace, v: np.ndarray,
                  default: np.ndarray | None) -> np.ndarray:
        """Return F_sup^def + F_sup^cpl (6 psi_sup,) [N, N·m], world axes about each frame.

        `kin` holds the supports' frames first (the controller's workspace), `v` Pinocchio's
        velocity (nv,). The returned array is reused by the next call.
        """
        n = self.position_targets.shape[0]
        positions, rotations = kin.positions[:n], kin.rotations[:n]
        for k in self.pending:  # the contact is made now: hold it here
            self.position_targets[k] = positions[k]
            self.rotation_targets[k] = rotations[k]
        self.pending = []
        np.matmul(kin.frame_jacobians[:n], v, out=self._twists)
        wrench, self.energy = self._compliances.evaluate(
            positions, rotations, self._twists, self.position_targets, self.rotation_targets)
        out = self._reference
        np.negative(wrench.reshape(-1), out=out)  # GRF convention (AMB-19)
        if default is not None:
            out += default
        return out
