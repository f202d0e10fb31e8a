"""Null-space posture controller (6.31)-(6.33)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt
from scipy.linalg import lapack

from feasibility.exceptions import NumericalError

__all__ = ["NullSpaceTorque", "null_space_projector", "null_space_torque", "posture_torque"]


def posture_torque(q: npt.ArrayLike, q_dot: npt.ArrayLike, q_desired: npt.ArrayLike, *,
                   stiffness: float, damping: float) -> np.ndarray:
    """Return tau_pose = -K_pose (q - q_d) - D_pose q_dot (n,) [N·m] (6.33) (a new array)."""
    tau = np.subtract(q, q_desired, dtype=float)
    tau *= -stiffness
    tau -= damping * np.asarray(q_dot, float)
    return tau


class NullSpaceTorque:
    """N_null tau (6.31)-(6.32) for a fixed shape of J' (m, n), with preallocated buffers.

    N_null tau = tau - J'^T y, (J' M_qq^-1 J'^T + eps I) y = J' M_qq^-1 tau: with M_qq = U^T U
    (Cholesky) and W = U^-T [J'^T, tau] (one triangular solve), W^T W holds both
    J' M^-1 J'^T and J' M^-1 tau; a second Cholesky solves for y.

    Args:
        n_rows: m, the rows of J'; n_joints: n.
        regularisation: eps, keeps the inverse defined near singular J'.
    """

    def __init__(self, n_rows: int, n_joints: int, *, regularisation: float = 1e-8) -> None:
        self.regularisation = float(regularisation)
        self._m = n_rows
        self._rhs = np.empty((n_joints, n_rows + 1), order="F")
        self._gram = np.empty((n_rows + 1, n_rows + 1))
        self._diagonal = self._gram.reshape(-1)[::n_rows + 2]  # a view (also the unused corner)

    def __call__(self, joint_jacobian: np.ndarray, joint_inertia: np.ndarray,
                 torque: np.ndarray) -> np.ndarray:
        """Return N_null tau (n,) [N·m] (a new array); `joint_inertia` is not modified.

        Only the lower triangle of `joint_inertia` is read (M_qq is symmetric).

        Raises:
            NumericalError: M_qq is not positive definite.
        """
        m = self._m
        # M_qq is symmetric: its transpose is the Fortran-ordered array LAPACK takes uncopied
        factor, info = lapack.dpotrf(joint_inertia.T, lower=False, clean=False)
        if info != 0:
            raise NumericalError("the joint inertia M_qq is not positive definite "
                                 "(Cholesky failed)")
        rhs = self._rhs
        rhs[:, :m] = joint_jacobian.T
        rhs[:, m] = torque
        w, _ = lapack.dtrtrs(factor, rhs, lower=False, trans=1, overwrite_b=True)
        gram = np.matmul(w.T, w, out=self._gram)
        self._diagonal += self.regularisation  # + eps I
        lam_inv, rhs_y = gram[:m, :m], gram[:m, m]
        _, y, info = lapack.dposv(lam_inv, rhs_y, lower=False)
        if info != 0:  # J' M^-1 J'^T + eps I not positive definite in floating point: use LU
            y = np.linalg.solve(lam_inv, rhs_y)
        return torque - joint_jacobian.T @ y


def null_space_torque(joint_jacobian: npt.ArrayLike, joint_inertia: npt.ArrayLike,
                      torque: npt.ArrayLike, *, regularisation: float = 1e-8) -> np.ndarray:
    """Return N_null tau (n,) [N·m], N_null = I - J'^T (J'^{M+})^T (6.31)-(6.32).

    J'^{M+} = M_qq^-1 J'^T (J' M_qq^-1 J'^T)^-1 is the dynamically consistent pseudoinverse with
    the CoM-coordinate joint inertia M_qq (3.20); a small `regularisation` keeps the inverse
    defined near singular J'. (:class:`NullSpaceTorque` is the controller's preallocated form.)

    Raises:
        NumericalError: M_qq is not positive definite.
    """
    jp = np.asarray(joint_jacobian, float)
    return NullSpaceTorque(jp.shape[0], jp.shape[1], regularisation=regularisation)(
        jp, np.asarray(joint_inertia, float), np.asarray(torque, float))


def null_space_projector(joint_jacobian: npt.ArrayLike, joint_inertia: npt.ArrayLike, *,
                         regularisation: float = 1e-8) -> np.ndarray:
    """Return N_null (n, n) (6.31), column by column (for tests; the controller uses the above)."""
    n = np.asarray(joint_inertia).shape[0]
    return np.column_stack([null_space_torque(joint_jacobian, joint_inertia, e,
                                              regularisation=regularisation)
                            for e in np.eye(n)])
