"""The double description method on a polyhedral cone (Motzkin et al. 1953; Fukuda & Prodon 1996).

Given K = {y in R^n : M y >= 0, E y = 0}, compute its lineality space and the extreme rays of its
pointed part (orthogonal to the lineality space). This is the one numerical kernel behind both
H -> V and V -> H (by polarity); see :mod:`feasibility.polyhedra.double_description`.

Each row insertion (sign tests, tolerances, certification, adjacency) is
:class:`~feasibility.polyhedra.dd_row_insertion.RowInsertion`. When rows far outnumber rays,
:mod:`feasibility.polyhedra.cone_rays_by_lp` finds the rays by LP and runs the double
description on their polar only (``method="lp"`` / ``"auto"`` of :func:`cone_generators`). A
simplicial cone (dim rows, or dim + 1 with one redundant) takes one certified inverse instead
(:mod:`feasibility.polyhedra.simplex_fast_path`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from feasibility.exceptions import InvalidInputError, NumericalError
from feasibility.polyhedra.cone_rays_by_lp import LpRaysAbandoned, rays_by_lp
from feasibility.polyhedra.dd_row_insertion import RowInsertion
from feasibility.polyhedra.simplex_fast_path import simplicial_rays
from feasibility.polyhedra.subspaces import (
    matrix_rank,
    null_space,
    orthonormal_range,
    pivoted_qr,
)
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = [
    "ConeGenerators",
    "RowInsertion",
    "cone_generators",
    "matrix_rank",
    "null_space",
    "orthonormal_range",
]

_SMALL_PRODUCT = 1 << 17  # multiply-adds per matrix product kept below OpenBLAS's threading
_ORDER_FROM = 8  # rows left after the basis from which _insertion_order sorts them (below, the
# sorting costs more than the intermediate cones it saves)
_LP_ROWS_PER_DIM = 20  # "auto": rows per dimension from which the LP-grown method is tried
# "auto", from this dimension of the pointed part: below it (3-D polytopes and less) a polytope
# with m facets has about 2 m vertices or more, and the LP method's one LP per vertex loses
_LP_MIN_DIM = 5
_METHODS = ("dd", "lp", "auto")


@dataclass(frozen=True)
class ConeGenerators:
    """Generators of a cone K = cone(rays) + span(lines).

    Attributes:
        rays: extreme rays of the pointed part, unit norm, orthogonal to ``lines``, shape (r, n).
        lines: orthonormal basis of the lineality space, shape (l, n).
        incidence: ``incidence[i, j]`` is True when ray i lies on the hyperplane of input row j of
            M, shape (r, m).
    """

    rays: np.ndarray
    lines: np.ndarray
    incidence: np.ndarray


def _unit_rows(matrix: np.ndarray, rel_tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Scale rows to unit norm; return the rows and a mask of the rows that were not ~zero."""
    norms = np.linalg.norm(matrix, axis=1)
    scale = max(1.0, float(norms.max())) if norms.size else 1.0
    keep = norms > rel_tol * scale
    if keep.all():
        return matrix / norms[:, None], keep
    out = np.zeros_like(matrix)
    out[keep] = matrix[keep] / norms[keep, None]
    return out, keep


def _insertion_order(work: np.ndarray, start: np.ndarray) -> np.ndarray:
    """Order the remaining rows so that likely non-redundant rows come first.

    Redundant rows cost little once every non-redundant row is in (they cut no ray), so the
    intermediate cones stay close to the final one. A row is likely non-redundant when it is
    extreme in the cone spanned by the rows: cut that cone by e . x = 1 (e the mean row) and
    take the rows that maximise fixed pseudo-random directions on that section. Rows with
    e . w <= 0 go first. The order never changes the result, only the time.
    """
    left = np.ones(work.shape[0], dtype=bool)  # np.setdiff1d by a mask (isin costs ~40 us)
    left[start] = False
    rest = np.flatnonzero(left)
    if rest.size <= _ORDER_FROM:
        return rest
    e = work.mean(axis=0)
    height = work[rest] @ e
    low = height <= 1e-3 * max(float(np.abs(height).max()), 1e-300)
    if np.all(low):
        return rest
    section_t = (work[rest[~low]] / height[~low, None]).T
    directions = np.random.default_rng(0).normal(size=(work.shape[1], min(4 * rest.size, 4096))).T
    winners = np.empty(directions.shape[0], dtype=np.intp)
    block = max(1, _SMALL_PRODUCT // section_t.size)  # products that BLAS runs on one thread
    for lo in range(0, directions.shape[0], block):
        scores = directions[lo : lo + block] @ section_t
        winners[lo : lo + block] = np.argmax(scores, axis=1)
    _, first = np.unique(winners, return_index=True)
    likely = rest[~low][winners[np.sort(first)]]
    ordered = np.concatenate([rest[low], likely])
    left[:] = True
    left[ordered] = False
    return np.concatenate([ordered, rest[left[rest]]])


def _initial_basis(rows: np.ndarray, dim: int, rel_tol: float) -> np.ndarray:
    """Pick `dim` well-conditioned, linearly independent rows by QR with column pivoting."""
    diag, perm = pivoted_qr(rows.T)
    diag = np.abs(diag)
    if diag.size < dim or diag[dim - 1] <= rel_tol * max(1.0, float(diag[0])):
        raise NumericalError(
            "double description: could not find an independent starting basis "
            f"(needed {dim} rows); the input is numerically rank deficient"
        )
    return np.asarray(perm[:dim])


def _double_description(work: np.ndarray, dim: int, labels: np.ndarray, tol: Tolerances
                        ) -> tuple[np.ndarray, np.ndarray]:
    """Insert the rows of `work` one at a time; the first `dim` rows are the starting basis.

    Returns:
        The extreme rays of {u : work @ u >= 0} (unit norm, shape (r, dim)) and their zero
        sets over the rows of `work`, shape (r, m). `labels` name the rows in error messages.
    """
    state = RowInsertion(work[:dim], tol, capacity=work.shape[0], labels=labels)
    for i in range(dim, work.shape[0]):
        state.insert(work[i])
        if state.rays.shape[0] == 0:
            break
    state.certify()
    zero_sets = np.zeros((state.rays.shape[0], work.shape[0]), dtype=bool)
    zero_sets[:, : state.n_rows] = state.zero_sets()
    return state.rays, zero_sets


def cone_generators(
    rows: np.ndarray,
    equalities: np.ndarray | None = None,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
    method: str = "dd",
) -> ConeGenerators:
    """Lineality and extreme rays of K = {y : rows @ y >= 0, equalities @ y = 0}.

    Args:
        rows: inequality rows M, shape (m, n); callers scale columns beforehand.
        equalities: equality rows E, shape (k, n), or None.
        tolerances: zero / ambiguity / rank thresholds (see the module docstring).
        method: ``"dd"``, the double description; ``"lp"``, the LP-grown inner cone certified
            by the double description of its polar (:mod:`~feasibility.polyhedra.cone_rays_by_lp`,
            for many rows and few rays), falling back to ``"dd"`` where it cannot certify a
            step; ``"auto"``, ``"lp"`` when the pointed part has at least
            ``_LP_ROWS_PER_DIM`` rows per dimension and dimension >= ``_LP_MIN_DIM``, else
            ``"dd"``. All give the same rays.

    Returns:
        The extreme rays of the pointed part of K (unit norm, orthogonal to the lineality) and an
        orthonormal lineality basis, both in the coordinates of `rows`, with the incidence of
        every ray on every input row.

    Raises:
        NumericalError: when a sign test is ambiguous or the input is numerically singular.
    """
    if method not in _METHODS:
        raise InvalidInputError(f"cone_generators: method must be one of {_METHODS}, got "
                                f"{method!r}")
    tol = tolerances
    m_rows, n = rows.shape
    eq = np.zeros((0, n)) if equalities is None else np.asarray(equalities, dtype=float)
    unit, nonzero = _unit_rows(rows, tol.rank)
    eq_unit, _ = _unit_rows(eq, tol.rank)

    basis_eq = null_space(eq_unit, tol.rank)  # y = basis_eq z
    reduced = unit[nonzero] @ basis_eq
    reduced_unit, live = _unit_rows(reduced, tol.rank)
    row_ids = np.flatnonzero(nonzero)[live]
    reduced_unit = reduced_unit[live]

    lineality_z = null_space(reduced_unit, tol.rank)  # in z coordinates
    complement_z = null_space(lineality_z.T, tol.rank) if lineality_z.shape[1] else np.eye(
        basis_eq.shape[1]
    )
    lines = (basis_eq @ lineality_z).T
    dim = complement_z.shape[1]
    if dim == 0:  # K is a linear subspace (possibly {0})
        return ConeGenerators(
            np.zeros((0, n)), _orthonormal(lines, tol), np.zeros((0, m_rows), dtype=bool)
        )

    work, _ = _unit_rows(reduced_unit @ complement_z, tol.rank)  # rows in u coordinates
    rays = None
    if method == "lp" or (method == "auto" and dim >= _LP_MIN_DIM
                          and work.shape[0] >= _LP_ROWS_PER_DIM * dim):
        try:
            # "auto" gives up once the output is no longer small against the input
            limit = work.shape[0] * 64 if method == "lp" else max(2 * dim, work.shape[0] // 3)
            rays, zero_sets = rays_by_lp(work, tol, max_rays=limit)
            order = np.arange(work.shape[0])
        except LpRaysAbandoned:
            rays = None
    if rays is None and (simplex := simplicial_rays(work, tol)) is not None:
        rays, zero_sets = simplex  # a simplicial cone: its rays in one step
        order = np.arange(work.shape[0])
    if rays is None:
        start = _initial_basis(work, dim, tol.rank)
        order = np.concatenate([start, _insertion_order(work, start)])
        rays, zero_sets = _double_description(work[order], dim, row_ids[order], tol)

    rays_y = rays @ complement_z.T @ basis_eq.T
    if rays_y.size:
        rays_y /= np.linalg.norm(rays_y, axis=1, keepdims=True)
    incidence = np.zeros((rays_y.shape[0], m_rows), dtype=bool)
    incidence[:, ~nonzero] = True  # zero rows hold with equality everywhere
    if rays_y.shape[0]:
        incidence[:, np.flatnonzero(nonzero)[~live]] = True
        incidence[:, row_ids[order]] = zero_sets
    return ConeGenerators(rays_y, _orthonormal(lines, tol), incidence)


def _orthonormal(lines: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Return an orthonormal basis (rows) of the span of `lines`."""
    if lines.shape[0] == 0:
        return lines.reshape(0, lines.shape[1])
    return orthonormal_range(lines, tol.rank).T
