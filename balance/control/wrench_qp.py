"""The wrench-distribution cQP (6.9)-(6.14) as a typed object: cost, contact rows, torque rows.

Decision variable F = (F_sup; F_int) (6 psi,), every wrench (f [N]; tau [N·m]) in world axes about
its task frame's origin. With G = Ad^T (6, 6 psi) and w = m g0 + F_c^cpl (the CoM wrench (6.6)):

    min 1/2 d_c^T Q_c d_c + 1/2 d_sup^T Q_sup d_sup + 1/2 d_int^T Q_int d_int      (6.9)
    d_c = G F - w (6.10),  d_sup = F_sup - F_sup^def (6.11),  d_int = F_int + F_int^cpl (6.12)
    A_i F_i <= b_i, i = 1..psi_sup (6.13),   -tau_max <= -J'^T F <= tau_max (6.14)

so P = G^T Q_c G + S_sup^T Q_sup S_sup + S_int^T Q_int S_int and
q = -G^T Q_c w - S_sup^T Q_sup F^def + S_int^T Q_int F_int^cpl. (6.14) is written with J' as the
thesis's B_tau (thesis-ch4-6a section 7 item 3); the null-space torque is not counted in it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

__all__ = ["WrenchQp", "build_wrench_qp"]


@dataclass(frozen=True)
class WrenchQp:
    """min 1/2 F^T P F + q^T F  s.t.  A F <= b (one nonnegative cone of all rows).

    Attributes:
        p: (6 psi, 6 psi) symmetric positive definite.
        q: (6 psi,).
        a: (m, 6 psi): the contact rows of every support, then 2 n torque rows.
        b: (m,).
        cone_sizes: sizes of the nonnegative cones, in row order (one per support, then torque).
        row_labels: one label per row of `a` ("left_foot[3]", "tau_max+[knee]", ...).
        n_support: psi_sup.
        n_interaction: psi_int.
    """

    p: np.ndarray
    q: np.ndarray
    a: np.ndarray
    b: np.ndarray
    cone_sizes: tuple[int, ...]
    row_labels: tuple[str, ...]
    n_support: int
    n_interaction: int

    def residuals(self, wrenches: npt.ArrayLike, *, adjoint: npt.ArrayLike,
                  com_wrench: npt.ArrayLike) -> np.ndarray:
        """Return delta_c = Ad^T F - w (6,) [N, N·m] (6.10) for a solution F."""
        return np.asarray(adjoint, float).T @ np.asarray(wrenches, float) - np.asarray(com_wrench)


def build_wrench_qp(
    *,
    adjoint: npt.ArrayLike,
    joint_jacobian: npt.ArrayLike,
    contact_rows: Sequence[tuple[str, np.ndarray, np.ndarray]],
    com_wrench: npt.ArrayLike,
    interaction_wrench: npt.ArrayLike,
    support_default: npt.ArrayLike,
    q_com: npt.ArrayLike,
    q_sup: npt.ArrayLike,
    q_int: npt.ArrayLike,
    torque_limits: npt.ArrayLike,
    joint_names: Sequence[str] | None = None,
) -> WrenchQp:
    """Build (6.9)-(6.14).

    Args:
        adjoint: Ad (6 psi, 6), supports first (3.23).
        joint_jacobian: J' (6 psi, n) in CoM coordinates (3.22).
        contact_rows: per support (name, A_i (r_i, 6) in world axes about the frame origin, b_i).
        com_wrench: w = m g0 + F_c^cpl (6,) [N, N·m] at the CoM, world axes.
        interaction_wrench: F_int^cpl (6 psi_int,), the compliance wrenches of (6.4).
        support_default: F_sup^def (6 psi_sup,).
        q_com: diagonal of Q_c (6,).
        q_sup: diagonal of Q_sup (6 psi_sup,).
        q_int: diagonal of Q_int (6 psi_int,).
        torque_limits: tau_max (n,) [N·m].
        joint_names: for the row labels.
    """
    g = np.asarray(adjoint, float).T
    jp = np.asarray(joint_jacobian, float)
    n_sup = len(contact_rows)
    nvar = g.shape[1]
    n_int = nvar // 6 - n_sup
    qc = np.asarray(q_com, float)
    qs = np.asarray(q_sup, float)
    qi = np.asarray(q_int, float)
    w = np.asarray(com_wrench, float)
    p = g.T @ (qc[:, None] * g)
    diag = np.concatenate([qs, qi])
    p[np.diag_indices(nvar)] += diag
    q = -g.T @ (qc * w)
    q[:6 * n_sup] -= qs * np.asarray(support_default, float)
    q[6 * n_sup:] += qi * np.asarray(interaction_wrench, float)
    blocks, rhs, labels, cones = [], [], [], []
    for k, (name, a_i, b_i) in enumerate(contact_rows):
        block = np.zeros((a_i.shape[0], nvar))
        block[:, 6 * k:6 * k + 6] = a_i
        blocks.append(block)
        rhs.append(b_i)
        labels.extend(f"{name}[{r}]" for r in range(a_i.shape[0]))
        cones.append(a_i.shape[0])
    tau = np.asarray(torque_limits, float)
    names = list(joint_names) if joint_names is not None else [str(j) for j in range(jp.shape[1])]
    blocks.extend([-jp.T, jp.T])  # tau = -J'^T F <= tau_max and -tau <= tau_max
    rhs.extend([tau, tau])
    labels.extend([f"tau_max+[{n}]" for n in names] + [f"tau_max-[{n}]" for n in names])
    cones.append(2 * jp.shape[1])
    return WrenchQp(p, q, np.vstack(blocks), np.concatenate(rhs), tuple(cones), tuple(labels),
                    n_sup, n_int)
