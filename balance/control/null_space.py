"""Null-space posture controller (6.31)-(6.33)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from scipy.linalg import lapack

from feasibility.exceptions import NumericalError

__all__ = ["null_space_projector", "null_space_torque", "posture_torque"]


def posture_torque(q: npt.ArrayLike, q_dot: npt.ArrayLike, q_desired: npt.ArrayLike, *,
                   stiffness: float, damping: float) -> np.ndarray:
    """Return tau_pose = -K_pose (q - q_d) - D_pose q_dot (n,) [N·m] (6.33)."""
    return (-stiffness * (np.asarray(q, float) - np.asarray(q_desired, float))
            - damping * np.asarray(q_dot, float))


def null_space_torque(joint_jacobian: npt.ArrayLike, joint_inertia: npt.ArrayLike,
                      torque: npt.ArrayLike, *, regularisation: float = 1e-8) -> np.ndarray:
    """Return N_null tau (n,) [N·m], N_null = I - J'^T (J'^{M+})^T (6.31)-(6.32).

    J'^{M+} = M_qq^-1 J'^T (J' M_qq^-1 J'^T)^-1 is the dynamically consistent pseudoinverse with
    the CoM-coordinate joint inertia M_qq (3.20); a small `regularisation` keeps the inverse
    defined near singular J'.

    Raises:
        NumericalError: M_qq is not positive definite.
    """
    jp = np.asarray(joint_jacobian, float)
    tau = np.asarray(torque, float)
    factor, info = lapack.dpotrf(np.asarray(joint_inertia, float), lower=False, clean=False)
    if info != 0:
        raise NumericalError("the joint inertia M_qq is not positive definite (Cholesky failed)")
    rhs = np.empty((jp.shape[1], jp.shape[0] + 1))
    rhs[:, :-1] = jp.T
    rhs[:, -1] = tau
    solved, _ = lapack.dpotrs(factor, rhs, lower=False)
    lam_inv = jp @ solved[:, :-1]
    lam_inv.flat[::lam_inv.shape[0] + 1] += regularisation
    rhs_y = jp @ solved[:, -1]
    _, y, info = lapack.dposv(lam_inv, rhs_y, lower=False)
    if info != 0:  # J' M^-1 J'^T + eps I not positive definite in floating point: use LU
        y = np.linalg.solve(lam_inv, rhs_y)
    return tau - jp.T @ y


def null_space_projector(joint_jacobian: npt.ArrayLike, joint_inertia: npt.ArrayLike, *,
                         regularisation: float = 1e-8) -> np.ndarray:
    """Return N_null (n, n) (6.31), column by column (for tests; the controller uses the above)."""
    n = np.asarray(joint_inertia).shape[0]
    return np.column_stack([null_space_torque(joint_jacobian, joint_inertia, e,
                                              regularisation=regularisation)
                            for e in np.eye(n)])

