"""The analytic LIPM MPC of thesis 8.1.3 with the disturbance input (8.10)-(8.16), sign corrected.

LIPM (8.3)/(8.4), corrected (the printed omega0^2 (p - x) has the wrong sign; B_hat = -omega0^2 T
agrees with the corrected form):

    x_c_ddot_xy = omega0^2 (x_c_xy - p_xy) + (tau_y, -tau_x) / (m z_c),   omega0 = sqrt(g / z_c)

State zeta = (x, y, x_dot, y_dot) in the frame W on the floor under the CoM set point, input the
combined CoP u = p (2,), disturbance e = (tau_x, tau_y) about W's origin. Euler (8.10):
A = [[I, T I], [omega0^2 T I, I]], B = [0; -omega0^2 T I], E = T/(m z_c) [[0, 0], [0, 0], [0, 1],
[-1, 0]]. Over N steps (8.11), e constant, the cost (8.12)

    1/2 zeta_s^T Q_zeta zeta_s + 1/2 u^T Q_u u + 1/2 d_e^T Q_e d_e,
    d_e,i = T (-omega0^2 p_i + (tau_y, -tau_x) / (m z_c))                                (8.13)

(the velocity rows of B u_i + E e: zero where the CoP balances the disturbance moment; the
printed 4N-vector against a 2N weight is resolved this way), with zeta[l+N] = zeta_end (8.14),
is an equality-constrained QP; its KKT system, solved once offline, gives the constant gains
u_opt[l] = K_zeta zeta[l] + K_end zeta_end + K_e e[l] (8.15).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from feasibility.exceptions import InvalidInputError

__all__ = ["LipmGains", "LipmModel", "lipm_mpc_gains"]


@dataclass(frozen=True)
class LipmModel:
    """The discrete LIPM (8.10).

    Attributes:
        mass: m [kg]; height: z_c [m]; period: T [s]; gravity: |g| [m/s^2].
    """

    mass: float
    height: float
    period: float
    gravity: float = 9.81

    def __post_init__(self) -> None:
        if not (self.mass > 0 and self.height > 0 and self.period > 0):
            raise InvalidInputError("LIPM mass, height and period must be > 0")

    @property
    def omega0(self) -> float:
        """omega0 = sqrt(g / z_c) [1/s]."""
        return float(np.sqrt(self.gravity / self.height))

    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return (A (4, 4), B (4, 2), E (4, 2)) of (8.10)."""
        t, w2, i2 = self.period, self.omega0**2, np.eye(2)
        a = np.block([[i2, t * i2], [w2 * t * i2, i2]])
        b = np.vstack([np.zeros((2, 2)), -w2 * t * i2])
        k = t / (self.mass * self.height)
        e = np.array([[0.0, 0.0], [0.0, 0.0], [0.0, k], [-k, 0.0]])
        return a, b, e


@dataclass(frozen=True)
class LipmGains:
    """u_opt = K_zeta zeta + K_end zeta_end + K_e e (8.15).

    Attributes:
        k_zeta: (2, 4); k_end: (2, 4); k_e: (2, 2) [m / (N m)].
        model: the LIPM they were computed for; horizon: N.
    """

    k_zeta: np.ndarray
    k_end: np.ndarray
    k_e: np.ndarray
    model: LipmModel
    horizon: int

    def cop(self, zeta: np.ndarray, zeta_end: np.ndarray, disturbance: np.ndarray, *,
            use_disturbance: bool = True) -> np.ndarray:
        """Return the desired CoP p (2,) [m] in W; without the disturbance term when asked."""
        p = self.k_zeta @ zeta + self.k_end @ zeta_end
        if use_disturbance:
            p = p + self.k_e @ disturbance
        return p


def _prediction(a: np.ndarray, b: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Return (A_s (4 N, 4), B_s (4 N, 2 N)) of (8.11) (block lower-triangular Toeplitz)."""
    powers = [np.eye(4)]
    for _ in range(n):
        powers.append(a @ powers[-1])
    a_s = np.vstack(powers[1:])
    b_s = np.zeros((4 * n, b.shape[1] * n))
    for i in range(n):
        for j in range(i + 1):
            b_s[4 * i:4 * i + 4, b.shape[1] * j:b.shape[1] * (j + 1)] = powers[i - j] @ b
    return a_s, b_s


def lipm_mpc_gains(model: LipmModel, *, horizon: int, q_zeta: np.ndarray, q_u: float,
                   q_e: float) -> LipmGains:
    """Solve (8.12)-(8.14) by its KKT system for the gains of (8.15).

    Args:
        model: the discrete LIPM.
        horizon: N >= 2 (the terminal constraint needs two steps to reach any zeta_end).
        q_zeta: diagonal of one step's Q_zeta (4,) [1/m^2, s^2/m^2].
        q_u: weight of the CoP [1/m^2].
        q_e: weight of d_e (8.13).

    Raises:
        InvalidInputError: N < 2 or a weight not positive.
    """
    n = int(horizon)
    if n < 2:
        raise InvalidInputError(f"the LIPM MPC horizon must be >= 2, got {horizon}")
    q_zeta = np.asarray(q_zeta, float)
    if np.any(q_zeta < 0) or q_u <= 0 or q_e < 0:
        raise InvalidInputError("LIPM MPC weights must be >= 0 (q_u > 0)")
    a, b, e = model.matrices()
    a_s, b_s = _prediction(a, b, n)
    _, e_s = _prediction(a, e, n)
    e_sum = e_s @ np.kron(np.ones((n, 1)), np.eye(2))  # e constant over the horizon
    qz = np.tile(q_zeta, n)
    d = np.kron(np.eye(n), b[2:])  # the velocity rows of B u_i
    d_e = np.tile(e[2:], (n, 1))  # ... and of E e
    h = b_s.T @ (qz[:, None] * b_s) + q_u * np.eye(2 * n) + q_e * d.T @ d
    # f = F_zeta zeta + F_e e (the gradient's parts)
    f_zeta = b_s.T @ (qz[:, None] * a_s)
    f_e = b_s.T @ (qz[:, None] * e_sum) + q_e * d.T @ d_e
    c = b_s[-4:]
    kkt = np.block([[h, c.T], [c, np.zeros((4, 4))]])
    # right-hand side (-f; zeta_end - A^N zeta - E_N e), linear in (zeta, zeta_end, e)
    rhs = np.zeros((2 * n + 4, 10))
    rhs[:2 * n, :4] = -f_zeta
    rhs[:2 * n, 8:] = -f_e
    rhs[2 * n:, :4] = -a_s[-4:]
    rhs[2 * n:, 4:8] = np.eye(4)
    rhs[2 * n:, 8:] = -e_sum[-4:]
    gains = np.linalg.solve(kkt, rhs)[:2]
    return LipmGains(gains[:, :4], gains[:, 4:8], gains[:, 8:], model, n)
