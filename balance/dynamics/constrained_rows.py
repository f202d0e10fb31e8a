"""Which support rows are constrained: a full-row-rank J_sup from a redundant stance (Fig. 7.5).

F_sup = F_sup^ext at rest needs J_sup of full row rank (7.31). When contacts are redundant
(Fig. 7.5 a: two contacts on the same shank; b: a foot and a knee with friction on one leg,
redundant for forces along the shank), some combinations of a support's rows are combinations of
earlier supports' rows: no motion of the robot can load them separately, so the split of the
wrench between them is not determined by the robot (statically indeterminate, decided only by
the environment's elasticity). The thesis's remedy (1) is to redefine the contacts so that
J_sup has full rank (Fig. 7.5 c).

:func:`select_constrained_rows` decides this in the supports' order (earlier supports keep
their rows, e.g. the feet before the knees): for support i with rows R_i = N_i^T B_i J_i (k_i,
cols), the part of R_i outside the row space of the rows kept so far, R_i (I - P), has the SVD
U S V^T; the directions u_j (columns of U) with s_j above the tolerance are kept, N_i' = N_i
U_kept (the constrained rows N_i'^T B_i J_i), and each other u_j is a redundant wrench
direction N_i u_j of support i, reported with the earlier supports whose rows it duplicates.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["ConstrainedRows", "RedundantDirection", "select_constrained_rows"]


@dataclass(frozen=True)
class RedundantDirection:
    """A wrench direction of one support that earlier supports' rows already constrain.

    Attributes:
        support: the support's name.
        direction: unit wrench direction (6,) (f; tau), the support's surface axes.
        world: the same direction in world axes (6,).
        redundant_with: the earlier supports whose rows reproduce it.
    """

    support: str
    direction: np.ndarray
    world: np.ndarray
    redundant_with: tuple[str, ...]

    def describe(self) -> str:
        """One phrase: "<support>: force along (x, y, z) [world] is redundant with <a>, <b>"."""
        force, torque = self.world[:3], self.world[3:]
        what = "force" if np.linalg.norm(force) >= np.linalg.norm(torque) else "torque"
        vector = force if what == "force" else torque
        axis = ", ".join(f"{v:+.2f}" for v in vector / np.linalg.norm(vector))
        return (f"{self.support}: {what} along ({axis}) [world] is redundant with "
                f"{', '.join(self.redundant_with)}")

    def to_dict(self) -> dict[str, object]:
        """{support, direction (6, surface axes), world (6), redundant_with} for JSON."""
        return {"support": self.support, "direction": self.direction.round(6).tolist(),
                "world": self.world.round(6).tolist(),
                "redundant_with": list(self.redundant_with)}


@dataclass(frozen=True)
class ConstrainedRows:
    """The constrained rows of each support and the redundant directions left out.

    Attributes:
        names: the supports, in the order they were decided.
        bases: per support N_i' (6, k_i'), orthonormal columns (surface axes): the wrench
            directions that stay constrained rows (k_i' = 0: the support adds no row).
        redundant: the directions left out, in support order.
    """

    names: tuple[str, ...]
    bases: tuple[np.ndarray, ...]
    redundant: tuple[RedundantDirection, ...]

    @property
    def rows(self) -> int:
        """The number of constrained rows, sum k_i' (= rank J_sup)."""
        return int(sum(basis.shape[1] for basis in self.bases))


def _row_space(rows: np.ndarray, tolerance: float) -> np.ndarray:
    """Orthonormal basis (r, cols) of the row space of `rows` (absolute singular tolerance)."""
    if rows.shape[0] == 0:
        return np.zeros((0, rows.shape[1]))
    _, sigma, vt = np.linalg.svd(rows, full_matrices=False)
    return vt[sigma > tolerance]


def select_constrained_rows(names: Sequence[str], bases: Sequence[np.ndarray],
                            rotations: np.ndarray, rows: Sequence[np.ndarray], *,
                            tolerance: float = 1e-8) -> ConstrainedRows:
    """Decide the constrained rows of supports `names`, earlier supports first (see module).

    Args:
        names: support names, in priority order.
        bases: N_i (6, k_i), each support's transmitted directions (surface axes).
        rotations: (psi, 3, 3) surface to world.
        rows: R_i = N_i^T B_i J_i (k_i, cols), :func:`~balance.dynamics.support_rank.
            constrained_rows`.
        tolerance: singular values below `tolerance` times the largest singular value of the
            stacked rows count as zero.

    Returns:
        The :class:`ConstrainedRows` (its bases give a J_sup of full row rank).
    """
    stacked = np.vstack(list(rows))
    scale = float(np.linalg.norm(stacked, 2)) if stacked.size else 1.0
    cut = tolerance * max(scale, 1e-300)
    kept: list[np.ndarray] = []
    owners: list[int] = []  # the support of each kept row
    out_bases, redundant = [], []
    for index, (name, basis, rotation, r_i) in enumerate(zip(names, bases, rotations, rows,
                                                             strict=True)):
        previous = np.vstack(kept) if kept else np.zeros((0, stacked.shape[1]))
        space = _row_space(previous, cut)
        outside = r_i - (r_i @ space.T) @ space
        u, sigma, _ = np.linalg.svd(outside, full_matrices=True)
        sigma = np.concatenate([sigma, np.zeros(u.shape[1] - sigma.size)])
        keep = sigma > cut
        out_bases.append(basis @ u[:, keep])
        for c in u[:, ~keep].T:
            direction = basis @ c
            world = np.concatenate([rotation @ direction[:3], rotation @ direction[3:]])
            # which earlier rows reproduce c^T R_i: least squares on the kept rows
            weights = np.linalg.lstsq(previous.T, r_i.T @ c, rcond=None)[0]
            share = {}
            for w, owner in zip(weights, owners, strict=True):
                share[owner] = share.get(owner, 0.0) + float(w * w)
            total = sum(share.values()) or 1.0
            with_ = tuple(names[k] for k in sorted(share) if share[k] > 1e-6 * total)
            redundant.append(RedundantDirection(name, direction, world, with_))
        if keep.any():
            kept.append(u[:, keep].T @ r_i)  # (N_i U_kept)^T B_i J_i
            owners.extend([index] * int(keep.sum()))
    return ConstrainedRows(tuple(names), tuple(out_bases), tuple(redundant))
