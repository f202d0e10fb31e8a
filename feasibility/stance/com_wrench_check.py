"""The online check of a CoM wrench against P(A, b) (thesis eq. 3.51), with a margin.

(3.51) reads A Ad(I, x_c)^{-T} F_c <= b (the text's Ad(I, x_c)^T is a typo, thesis-ch3.md A4):
the desired wrench F_c = (f, tau_c) about the CoM is moved to the world origin,
tau_O = tau_c + x_c x f, and tested against the facets. The margin is the distance from the
wrench to the nearest facet in the scaled wrench metric |(f, tau / L)| [N] (L the lever of the
wrench set's coordinates), so it reads in newtons; it is negative outside.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError
from feasibility.stance.wrench_set import StanceWrenchSet
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances
from feasibility.verdict import Verdict, verdict_from_margin

__all__ = ["ComWrenchCheck", "check_com_wrench", "wrench_at_com_to_origin"]


@dataclass(frozen=True)
class ComWrenchCheck:
    """Result of (3.51).

    Attributes:
        verdict: FEASIBLE, INFEASIBLE or UNCERTAIN (|margin| within the tolerance band).
        margin: signed distance [N] from the wrench to the boundary of P in the metric
            |(f, tau / lever)|, positive inside: how large a wrench error can be before a facet
            is crossed. For a lower-dimensional P it is measured within its affine hull, and a
            wrench off the hull gets minus its distance to it.
        margin_torque: the same distance in torque units [N·m] (margin * lever).
        lever: the length L [m] that converts torques to forces in the metric.
        binding_rows: indices of the rows of ``wrench_set.h.A`` within the tolerance band of the
            smallest slack (the rows that decide the verdict), smallest slack first.
        slacks: b - A w per row, scaled to the metric [N], shape (m,).
    """

    verdict: Verdict
    margin: float
    margin_torque: float
    lever: float
    binding_rows: tuple[int, ...]
    slacks: np.ndarray


def wrench_at_com_to_origin(wrench_at_com: npt.ArrayLike, com: npt.ArrayLike) -> np.ndarray:
    """Move (f, tau_c) about the CoM to the world origin: tau_O = tau_c + x_c x f (3.51, A4).

    Returns:
        (f [N], tau [N·m]) about the world origin, world axes, shape (6,).
    """
    w = np.asarray(wrench_at_com, dtype=float).ravel()
    c = np.asarray(com, dtype=float).ravel()
    if w.shape != (6,) or c.shape != (3,):
        raise InvalidInputError(
            f"Expected wrench (6,) and com (3,) but got {w.shape} and {c.shape}"
        )
    return np.concatenate([w[:3], w[3:] + np.cross(c, w[:3])])


def check_com_wrench(
    wrench_set: StanceWrenchSet,
    wrench_at_origin: npt.ArrayLike,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> ComWrenchCheck:
    """Test a total contact wrench against P(A, b) with one mat-vec (3.51).

    Args:
        wrench_set: P(A, b) from :func:`build_stance_wrench_set`.
        wrench_at_origin: the wrench the contacts must apply, (f [N], tau [N·m]) about the world
            origin, world axes, shape (6,); e.g. ``stance.required_contact_wrench(com)`` or
            :func:`wrench_at_com_to_origin` of a desired CoM wrench.
        tolerances: ``margin_band`` (relative to max(1, |f|)) sets the UNCERTAIN band.

    Returns:
        A :class:`ComWrenchCheck`.
    """
    w = np.asarray(wrench_at_origin, dtype=float).ravel()
    if w.shape != (6,):
        raise InvalidInputError(f"Expected wrench_at_origin to have shape (6,) but got {w.shape}")
    h = wrench_set.h
    lever = wrench_set.coordinates.lever
    # Row norms in the metric |(f, tau / L)|: a row a acts as (a_f, L a_tau) on (f, tau / L).
    metric = np.concatenate([np.ones(3), np.full(3, lever)])
    if h.n_inequalities == 0 and h.n_equalities == 0:
        return ComWrenchCheck(Verdict.FEASIBLE, np.inf, np.inf, lever, (), np.zeros(0))
    norms = np.linalg.norm(h.A * metric, axis=1)
    empty_rows = norms == 0
    norms[empty_rows] = 1.0
    slacks = (h.b - h.A @ w) / norms
    slacks[empty_rows] = np.where(h.b[empty_rows] >= 0, np.inf, -np.inf)
    margin = float(slacks.min()) if slacks.size else np.inf
    band = tolerances.margin_band * max(1.0, float(np.linalg.norm(w[:3])))
    if h.n_equalities:
        eq_norms = np.linalg.norm(h.A_eq * metric, axis=1)
        off_hull = float(np.max(np.abs(h.A_eq @ w - h.b_eq) / np.where(eq_norms > 0, eq_norms, 1)))
        if off_hull > band:
            margin = -off_hull
    order = np.argsort(slacks)
    binding = tuple(int(i) for i in order if slacks[i] <= margin + band) if slacks.size else ()
    return ComWrenchCheck(
        verdict=verdict_from_margin(margin, band),
        margin=margin,
        margin_torque=margin * lever,
        lever=lever,
        binding_rows=binding,
        slacks=slacks,
    )
