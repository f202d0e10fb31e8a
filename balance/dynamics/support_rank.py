"""Rank of a stance's support Jacobian and the force directions its controller is blind to.

Thesis 6.2, 7.3.1 (7.31)-(7.32), Fig. 7.5. Each support i constrains the velocity rows that its
contact model transmits wrenches along: with N_i (6, k_i) an orthonormal basis of the contact's
wrench subspace in its surface axes R_i (:class:`~balance.control.support_reduction.
SupportReduction`; a frictionless point contact: its normal only, a point with friction: its 3
forces, a rectangle: all 6), the rows are N_i^T blkdiag(R_i^T, R_i^T) J_i, J_i (6, nv) the
frame's world-axes Jacobian. Stacked they are J_sup; the same rows of the CoM-coordinate J'
(3.22) are J'_sup.

* F_sup = F_sup^ext at rest needs J_sup of full row rank (7.31). Two contacts whose row spaces
  intersect are a redundant pair (Fig. 7.5 a, b).
* A force f at a disturbance point d enters as J_d^T f. The part the rigid supports absorb is
  J_sup^T J_sup^{M+,T} J_d^T f with J_sup^{M+} = M^-1 J_sup^T (J_sup M^-1 J_sup^T)^+; what is
  left, (I - J_sup^T J_sup^{M+,T}) J_d^T f, is what moves the robot and deflects its
  compliances. The force directions whose remainder vanishes (the null space of that map) are
  routed into the contacts unseen (7.32): the controller's blind directions at d.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from balance.dynamics.constrained_rows import ConstrainedRows, select_constrained_rows

__all__ = ["BlindDirections", "SupportRank", "blind_directions", "constrained_rows",
           "support_rank"]

#: singular values below this fraction of the largest count as zero
RANK_TOLERANCE = 1e-8


@dataclass(frozen=True)
class SupportRank:
    """rank(J_sup) and rank(J'_sup) of the constrained rows.

    Attributes:
        rank: rank of J_sup (rows, nv).
        joint_rank: rank of J'_sup (rows, n).
        rows: the number of constrained rows.
        redundant: pairs of supports whose constrained row spaces intersect.
        selection: which rows stay constrained, earlier supports first, and the redundant
            directions left out (Fig. 7.5; :mod:`balance.dynamics.constrained_rows`).
    """

    rank: int
    joint_rank: int
    rows: int
    redundant: tuple[tuple[str, str], ...]
    selection: ConstrainedRows | None = None

    @property
    def full(self) -> bool:
        """Whether J_sup has full row rank (7.31)."""
        return self.rank == self.rows

    def note(self) -> str:
        """The one-line note of a rank-deficient stance: rank, redundant pairs, dropped rows.

        "the support Jacobian has rank r of m rows (7.31; redundant: a-b): ...; not
        constrained: <support>: force along (..) [world] is redundant with <b>".
        """
        pairs = ", ".join("-".join(p) for p in self.redundant) or "none"
        text = (f"the support Jacobian has rank {self.rank} of {self.rows} rows (7.31; "
                f"redundant: {pairs}): the commanded and the simulated contact wrenches can "
                "differ at rest")
        if self.selection is None or not self.selection.redundant:
            return text
        return text + "; not constrained: " + "; ".join(d.describe()
                                                        for d in self.selection.redundant)

    def to_dict(self) -> dict[str, object]:
        """The rank as JSON for ``validate --json``.

        {rank, joint_rank, rows, full, redundant: [[a, b], ...], constrained_rows: {support:
        k_i'}, dropped: [{support, direction, world, redundant_with}]}.
        """
        out: dict[str, object] = {"rank": self.rank, "joint_rank": self.joint_rank,
                                  "rows": self.rows, "full": self.full,
                                  "redundant": [list(pair) for pair in self.redundant]}
        if self.selection is not None:
            out["constrained_rows"] = {name: int(basis.shape[1]) for name, basis in
                                       zip(self.selection.names, self.selection.bases,
                                           strict=True)}
            out["dropped"] = [d.to_dict() for d in self.selection.redundant]
        return out


@dataclass(frozen=True)
class BlindDirections:
    """The force directions at one disturbance point the controller does not detect.

    Attributes:
        body: the body the point is on.
        directions: orthonormal rows (k, 3), world axes (k = 0: every force is seen).
    """

    body: str
    directions: np.ndarray

    def to_dict(self) -> dict[str, object]:
        """{body, directions: [[x, y, z], ...]} (unit vectors, world axes)."""
        return {"body": self.body, "directions": self.directions.round(6).tolist()}


def _rank(matrix: np.ndarray) -> int:
    if matrix.size == 0:
        return 0
    sigma = np.linalg.svd(matrix, compute_uv=False)
    return int(np.sum(sigma > RANK_TOLERANCE * max(sigma[0], 1e-300)))


def constrained_rows(bases: Sequence[np.ndarray], rotations: np.ndarray,
                     jacobians: np.ndarray) -> list[np.ndarray]:
    """Return each support's constrained rows N_i^T blkdiag(R_i^T, R_i^T) J_i (k_i, cols).

    `bases` (6, k_i) per support, `rotations` (psi, 3, 3) surface to world, `jacobians`
    (psi, 6, cols) world axes (the full J_i or the joint part J'_i).
    """
    rows = []
    for basis, rotation, jacobian in zip(bases, rotations, jacobians, strict=True):
        local = np.vstack([rotation.T @ jacobian[:3], rotation.T @ jacobian[3:]])
        rows.append(basis.T @ local)
    return rows


def support_rank(names: Sequence[str], bases: Sequence[np.ndarray], rotations: np.ndarray,
                 jacobians: np.ndarray, joint_jacobians: np.ndarray) -> SupportRank:
    """Return the :class:`SupportRank` of supports `names` (see :func:`constrained_rows`)."""
    rows = constrained_rows(bases, rotations, jacobians)
    joint_rows = constrained_rows(bases, rotations, joint_jacobians)
    ranks = [_rank(r) for r in rows]
    redundant = tuple((names[a], names[b]) for a in range(len(rows))
                      for b in range(a + 1, len(rows))
                      if _rank(np.vstack([rows[a], rows[b]])) < ranks[a] + ranks[b])
    stacked = np.vstack(rows)
    selection = select_constrained_rows(names, bases, rotations, rows,
                                        tolerance=RANK_TOLERANCE)
    return SupportRank(_rank(stacked), _rank(np.vstack(joint_rows)), stacked.shape[0], redundant,
                       selection)


def blind_directions(j_sup: np.ndarray, mass_matrix: np.ndarray,
                     disturbances: Mapping[str, np.ndarray]) -> list[BlindDirections]:
    """Return, per disturbance body, the forces routed into the supports unseen (7.32).

    Args:
        j_sup: the constrained support rows (r, nv) (:func:`constrained_rows`, stacked).
        mass_matrix: M (nv, nv), same coordinates.
        disturbances: body name -> J_d (3, nv), the world-axes linear Jacobian of its point.
    """
    m_inv_jt = np.linalg.solve(mass_matrix, j_sup.T)
    gram = j_sup @ m_inv_jt
    pinv_t = np.linalg.pinv(gram, rcond=RANK_TOLERANCE) @ m_inv_jt.T  # J_sup^{M+,T} (r, nv)
    seen = np.eye(j_sup.shape[1]) - j_sup.T @ pinv_t  # (I - J_sup^T J_sup^{M+,T})
    out = []
    for body, j_d in disturbances.items():
        remainder = seen @ j_d.T  # (nv, 3): what each force direction leaves to the motion
        _, sigma, vt = np.linalg.svd(remainder)
        scale = max(float(np.linalg.norm(j_d)), 1e-300)
        blind = vt[np.concatenate([sigma, np.zeros(3 - sigma.size)]) <= 1e-6 * scale]
        out.append(BlindDirections(body, blind))
    return out
