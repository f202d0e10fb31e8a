"""Affine images (projections) and slices of polyhedra.

- projection: {E x + f : x in P}, exact in V-form (map every generator), H-form by conversion;
- slice: {y : x0 + B y in P}, the preimage under an affine parametrisation of a subspace, e.g.
  the support polygon slice of P(A, b) at f_x = f_y = tau_z = 0, f_z = m g (thesis 3.53, with
  the "∪" read as "∩", A5).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import PolyhedronError
from feasibility.polyhedra.double_description import h_to_v
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.v_polyhedron import VPolyhedron
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["affine_slice", "project"]


def project(
    p: HPolyhedron | VPolyhedron,
    matrix: npt.ArrayLike,
    offset: npt.ArrayLike | None = None,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> VPolyhedron:
    """Return the affine image {E x + f : x in P} in V-form (minimal).

    Args:
        p: the polyhedron (an H-form is first converted by double description).
        matrix: E, shape (e, d).
        offset: f, shape (e,), default 0.
        tolerances: numerical thresholds.

    Returns:
        The image in the output coordinates y = E x + f; convert with ``v_to_h`` for facets.
    """
    v = h_to_v(p, tolerances=tolerances) if isinstance(p, HPolyhedron) else p
    e = np.asarray(matrix, dtype=float)
    if e.ndim != 2 or e.shape[1] != v.dim:
        raise PolyhedronError(f"Expected matrix to have shape (e, {v.dim}) but got {e.shape}")
    image = v.linear_map(e)
    if offset is not None:
        image = image.translate(offset)
    if image.is_empty:
        return image
    from feasibility.polyhedra.minkowski_sum import extreme_generators

    pruned, _ = extreme_generators(image, tolerances=tolerances)
    return pruned


def affine_slice(
    h: HPolyhedron,
    basis: npt.ArrayLike,
    origin: npt.ArrayLike,
) -> HPolyhedron:
    """Return {y : origin + basis @ y in P} as an H-polyhedron in y (rows not pruned).

    Args:
        h: P = {x : A x <= b, A_eq x = b_eq}, shape d.
        basis: B, shape (d, k): the directions spanning the slice.
        origin: x0, shape (d,): a point of the affine subspace.

    Returns:
        {y in R^k : (A B) y <= b - A x0, (A_eq B) y = b_eq - A_eq x0}.
    """
    b_mat = np.asarray(basis, dtype=float)
    x0 = np.asarray(origin, dtype=float).ravel()
    if b_mat.ndim != 2 or b_mat.shape[0] != h.dim:
        raise PolyhedronError(f"Expected basis to have shape ({h.dim}, k) but got {b_mat.shape}")
    if x0.shape != (h.dim,):
        raise PolyhedronError(f"Expected origin to have shape ({h.dim},) but got {x0.shape}")
    return HPolyhedron(h.A @ b_mat, h.b - h.A @ x0, h.A_eq @ b_mat, h.b_eq - h.A_eq @ x0,
                       dim=b_mat.shape[1])
