"""The MCB's cQP solvers: the reduced, screened Clarabel/OSQP solver and the reference cQP.

:func:`screened_solver` builds :class:`TorqueScreenedSolver` with the controller's fast
settings, a robust full-row fallback and the active-set reuse; :func:`reference_rows` gives the
reference formulation's contact rows (world axes; an inactive support's relaxed, 6.111).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from balance.control.active_set_reuse import ActiveSetReuse
from balance.control.clarabel_solver import ClarabelDenseQp, ClarabelOptions
from balance.control.mcb_options import McbOptions
from balance.control.reduced_wrench_qp import RELAXED_SLACK, ReducedWrenchQp
from balance.control.torque_screening import TorqueScreenedSolver, default_cost_scale

__all__ = ["reference_rows", "screened_solver"]


def screened_solver(reduced: ReducedWrenchQp, options: McbOptions) -> TorqueScreenedSolver:
    """Return the reduced cQP's solver: fast settings, robust full-row fallback, reuse."""
    tolerance = options.gains.qp_tolerance
    if options.qp_solver == "osqp":
        from balance.control.osqp_solver import OsqpDenseQp

        return TorqueScreenedSolver(reduced, OsqpDenseQp, slots=options.torque_slots,
                                    hold_ratio=options.torque_hold_ratio)
    fast = dataclasses.replace(options.clarabel_options, tolerance=tolerance)
    robust = ClarabelOptions(tolerance=tolerance)

    def screened(p, q, a, b, **pattern):
        return ClarabelDenseQp(p, q, a, b, options=fast, **pattern)

    def full(p, q, a, b, **pattern):
        return ClarabelDenseQp(p, q, a, b, options=robust, **pattern)

    # the equality QPs of the active-set reuse: refined, so that W's rows hold to ~1e-11
    exact = dataclasses.replace(fast, iterative_refinement=True)

    def equality(p, q, a, b, **pattern):
        return ClarabelDenseQp(p, q, a, b, options=exact, **pattern)

    scale = default_cost_scale(reduced)
    reuse = ActiveSetReuse(reduced, equality, cost_scale=scale) \
        if options.active_set_reuse else None
    return TorqueScreenedSolver(reduced, screened, full_factory=full,
                                slots=options.torque_slots,
                                hold_ratio=options.torque_hold_ratio, cost_scale=scale,
                                reuse=reuse)


def reference_rows(names: Sequence[str], stacked_rows: Sequence[tuple[np.ndarray, np.ndarray]],
                   surface_rotations: np.ndarray, relaxed: np.ndarray
                   ) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """Return (name, A (r, 6) on the world-axes wrench, b (r,)) of each support (6.13).

    `stacked_rows` are the supports' contact-axes rows (equalities as +- pairs), rotated by
    R_S^T; a `relaxed` support's b is moved out by RELAXED_SLACK |a_i| (6.111).
    """
    rows = []
    for k, (name, (a_local, b)) in enumerate(zip(names, stacked_rows, strict=True)):
        r_t = surface_rotations[k].T
        a = np.hstack([a_local[:, :3] @ r_t, a_local[:, 3:] @ r_t])
        if relaxed[k]:
            b = b + RELAXED_SLACK * np.linalg.norm(a, axis=1)
        rows.append((name, a, b))
    return rows
