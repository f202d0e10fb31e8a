"""The power split of MCB-PC (thesis 6.74)-(6.77): group motion and relative motion of the supports.

The commanded support wrenches F_sup (6 psi_sup,) split into the resultant part and the internal
stress (6.74)/(6.75),

    F_sup = (Ad_sup^T)^{W+} Ad_sup^T F_sup + (I - (Ad_sup^T)^{W+} Ad_sup^T) F_sup,
    (Ad_sup^T)^{W+} = W^-1 Ad_sup (Ad_sup^T W^-1 Ad_sup)^-1,   W = Q_sup (the cQP's weight),

and the power of the active element P_act = -v_sup^T F_sup (6.73) into P_GM + P_RM (6.76):

    P_GM = -v_bar^T F_res,   v_bar = (Ad_sup)^{Q+} v_sup   (the Q-weighted mean support twist),
    P_RM = -v_sup^T (I - (Ad_sup^T)^{Q+} Ad_sup^T) F_sup.

(6.77) splits P_GM further into gravity and compliance parts: P^g_GM = -v_bar^T m g0 and
P^cpl_GM = -v_bar^T (F_res - m g0) (with sigma_g = 1 and delta_c = 0, F_res = m g0 + F_c^cpl
+ Ad_int^T F_int^cpl).

Unit delay (AMB-13, docs/conventions.md): MCB-PC evaluates this at step k with the support
wrenches commanded at step k-1 and the twists of the state that step read, i.e. the power the
supports exchanged over the last cycle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from scipy.linalg import lapack

__all__ = ["PowerSplit", "power_split", "weighted_mean_twist_map"]


@dataclass(frozen=True)
class PowerSplit:
    """One evaluation of (6.74)-(6.77). World axes; twists and wrenches at the CoM unless noted.

    Attributes:
        resultant: F_res = Ad_sup^T F_sup (6,) [N, N·m] at the CoM.
        internal: the internal stress (I - (Ad_sup^T)^{Q+} Ad_sup^T) F_sup (6 psi_sup,), each
            support's block about its frame.
        mean_twist: v_bar = (Ad_sup)^{Q+} v_sup (6,) [m/s, rad/s], a twist of the CoM frame.
        p_gm: P_GM = -v_bar^T F_res [W] (> 0: the supports inject power).
        p_gm_gravity: P^g_GM = -v_bar^T m g0 [W].
        p_gm_compliance: P^cpl_GM = P_GM - P^g_GM [W].
        p_rm: P_RM = -v_sup^T internal [W].
    """

    resultant: np.ndarray
    internal: np.ndarray
    mean_twist: np.ndarray
    p_gm: float
    p_gm_gravity: float
    p_gm_compliance: float
    p_rm: float

    @property
    def p_act(self) -> float:
        """P_act = -v_sup^T F_sup = P_GM + P_RM [W] (6.76)."""
        return self.p_gm + self.p_rm


def weighted_mean_twist_map(adjoint_sup: npt.ArrayLike, q_sup: npt.ArrayLike) -> np.ndarray:
    """Return (Ad_sup)^{Q+} = (Ad_sup^T Q^-1 Ad_sup)^-1 Ad_sup^T Q^-1 (6, 6 psi_sup) (6.76).

    Args:
        adjoint_sup: Ad_sup (6 psi_sup, 6): v_i = Ad_i v_c (world axes; Ad_i = Ad(I, x_c - x_i)).
        q_sup: the diagonal (6 psi_sup,) of Q_sup (> 0).

    Its transpose is (Ad_sup^T)^{Q+}, the resultant part's map of (6.74). Ad_sup^T Q^-1 Ad_sup is
    scaled by its largest diagonal before the solve (forces and torques differ by ~1e3).
    """
    ad = np.asarray(adjoint_sup, dtype=float)
    w_inv = 1.0 / np.asarray(q_sup, dtype=float)
    weighted = ad.T * w_inv  # Ad^T Q^-1 (6, 6 psi)
    normal = weighted @ ad
    scale = float(np.max(np.diag(normal)))
    return np.linalg.solve(normal / scale, weighted / scale)


def power_split(support_wrenches: npt.ArrayLike, support_twists: npt.ArrayLike,
                adjoint_sup: npt.ArrayLike, q_sup: npt.ArrayLike, gravity_wrench: npt.ArrayLike
                ) -> PowerSplit:
    """Return the split (6.74)-(6.77) of the commanded support wrenches and their power.

    Args:
        support_wrenches: F_sup (6 psi_sup,) [N, N·m], world axes about each support frame,
            the wrench on the robot (the last step's cQP solution: the unit delay).
        support_twists: v_sup (6 psi_sup,) [m/s, rad/s], each support frame's twist in world
            axes (linear velocity of its origin, angular velocity).
        adjoint_sup: Ad_sup (6 psi_sup, 6) at the same state.
        q_sup: the diagonal (6 psi_sup,) of Q_sup (W = Q_sup, as the thesis recommends).
        gravity_wrench: m g0 (6,) [N] (sigma_g = 1, the simplified strategy).
    """
    f_sup = np.asarray(support_wrenches, dtype=float).reshape(-1)
    v_sup = np.asarray(support_twists, dtype=float).reshape(-1)
    ad = np.asarray(adjoint_sup, dtype=float)
    weighted = ad.T / np.asarray(q_sup, dtype=float)  # Ad^T Q^-1 (6, 6 psi)
    normal = weighted @ ad  # SPD: (Ad^Q+)^T F_res = weighted^T normal^-1 F_res
    resultant = ad.T @ f_sup
    rhs = np.empty((6, 2))
    rhs[:, 0] = weighted @ v_sup
    rhs[:, 1] = resultant
    _, solution, info = lapack.dposv(normal, rhs)  # Cholesky (numpy's solve: 6x the time)
    if info != 0:
        raise np.linalg.LinAlgError(f"Ad_sup^T Q^-1 Ad_sup is not positive definite ({info})")
    mean_twist, resultant_part = solution[:, 0], solution[:, 1]
    internal = f_sup - weighted.T @ resultant_part
    p_gm = -float(mean_twist @ resultant)
    p_gravity = -float(mean_twist @ np.asarray(gravity_wrench, dtype=float))
    return PowerSplit(resultant=resultant, internal=internal, mean_twist=mean_twist,
                      p_gm=p_gm, p_gm_gravity=p_gravity, p_gm_compliance=p_gm - p_gravity,
                      p_rm=-float(v_sup @ internal))
