"""The generalised-momentum disturbance observer of thesis 8.1.2 (De Luca et al. 2006), discrete.

chi = M nu; (8.5) chi_dot = C^T nu - g + (0; tau) + J_sup^T F_sup + tau_dist, so (8.6)-(8.7)

    tau_obsv = K [M nu - int_0^t (C^T nu - g + (0; tau) + J_sup^T F_sup + tau_obsv) dt - chi(0)]

gives the first-order filter tau_obsv_dot = K (tau_dist - tau_obsv). Discrete (Euler, period T):
r_k = K (M nu_k - chi_hat_k), chi_hat_{k+1} = chi_hat_k + T (beta_k + r_k), beta the bracket
without tau_obsv. Valid in any coordinates with M_dot = C + C^T (Pinocchio's Coriolis matrix).
With the disturbances at the interaction end effectors only (8.8), (8.9) reads
F_obsv_int = (J_int^{Q+})^T tau_obsv, J^{Q+} = Q^-1 J^T (J Q^-1 J^T)^-1 (the printed Q / Q^-1 mix
is a typo); (8.16) maps it to the LIPM's disturbance torques.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError

__all__ = ["MomentumObserver", "disturbance_torques", "interaction_wrenches"]


class MomentumObserver:
    """tau_obsv of (8.6)-(8.7), one Euler step per :meth:`update`.

    Args:
        gain: diagonal of K_obsv (nv,) or a scalar [1/s]; K T < 1 keeps the discrete filter
            monotone (its pole is 1 - K T).
        period: T [s].
    """

    def __init__(self, gain: npt.ArrayLike, period: float) -> None:
        self.gain = np.asarray(gain, float)
        if np.any(self.gain <= 0.0):
            raise InvalidInputError("the observer gain K_obsv must be > 0")
        if not period > 0.0:
            raise InvalidInputError(f"the observer period must be > 0, got {period}")
        if np.any(self.gain * period >= 2.0):
            raise InvalidInputError("K_obsv T must be < 2 (the discrete observer diverges)")
        self.period = float(period)
        self._chi_hat: np.ndarray | None = None
        self.estimate: np.ndarray | None = None

    def update(self, momentum: np.ndarray, known_rate: np.ndarray) -> np.ndarray:
        """Return tau_obsv (nv,) at this step and advance the integral.

        Args:
            momentum: M nu (nv,).
            known_rate: beta = C^T nu - g + (0; tau) + J_sup^T F_sup (nv,), the momentum rate
                the model explains.
        """
        if self._chi_hat is None:
            self._chi_hat = np.array(momentum, float)  # chi_hat(0) = chi(0): tau_obsv(0) = 0
        residual = self.gain * (momentum - self._chi_hat)
        self._chi_hat = self._chi_hat + self.period * (known_rate + residual)
        self.estimate = residual
        return residual


def interaction_wrenches(tau_obsv: np.ndarray, jacobian: np.ndarray,
                         weight: npt.ArrayLike | None = None) -> np.ndarray:
    """Return F_obsv_int = (J^{Q+})^T tau_obsv (6 psi_int,) (8.9), J the stacked J_int.

    `weight` Q (nv,) diagonal (default I: the least-squares split). The wrenches are those the
    environment applies to the robot, in J's axes (world, LOCAL_WORLD_ALIGNED) about each frame.
    """
    j = np.asarray(jacobian, float)
    q_inv = 1.0 / (np.ones(j.shape[1]) if weight is None else np.asarray(weight, float))
    jq = j * q_inv
    return np.linalg.solve(jq @ j.T, jq @ tau_obsv)


def disturbance_torques(wrenches: np.ndarray, positions: np.ndarray, origin: np.ndarray
                        ) -> np.ndarray:
    """Return e = (tau_x, tau_y) (2,) [N m]: the moment of the wrenches about `origin` (8.16).

    (8.16)'s selector picks the torques (the printed diag(1, 1, 0, 0, 0, 0) would pick forces):
    tau = sum_i tau_i + (x_i - o) x f_i, world axes; `wrenches` (psi, 6) (f; tau) about the
    frame origins `positions` (psi, 3).
    """
    w = np.asarray(wrenches, float).reshape(-1, 6)
    lever = np.asarray(positions, float).reshape(-1, 3) - np.asarray(origin, float)
    torque = w[:, 3:].sum(axis=0) + np.cross(lever, w[:, :3]).sum(axis=0)
    return torque[:2].copy()
