"""One step of the double description method: insert a row, update the extreme rays.

The cone {u : w . u >= 0 for every inserted row w} is kept as its extreme rays, each with its
zero set (the inserted rows it lies on) and a forward error bound. Numerics (thesis-ch3.md
section 11; the thesis gives no tolerances, A12):

- every row and every ray is kept at unit Euclidean norm, so the sign test ``s = w . r``
  compares dimensionless numbers;
- every ray carries a forward error bound e; with z = max(tol.zero, 4 e), ``|s| <= z`` is an
  incidence (r lies on the hyperplane of w), ``|s| >= max(tol.ambiguous, 10 z)`` a strict sign,
  and anything in between raises :class:`NumericalError` instead of guessing, so a
  near-degenerate input never silently loses a ray;
- a new ray r = a r- - b r+ gets the a priori bound ((|a| + |b|) e + 2 (e + eps)) / |r| from its
  parents; as soon as a sign test cannot be decided with it at the standard zero band, every
  ray derived since the last time is certified a posteriori from its zero set
  (:mod:`feasibility.polyhedra.null_vectors`), which also gives the output rays to working
  precision;
- incidence sets of new rays are inherited combinatorially (Z(new) = Z(r+) & Z(r-) + {row}),
  which is exact, rather than recomputed from rounded values; they are packed bitsets;
- adjacency (Fukuda & Prodon 1996, Props. 7-8, :mod:`feasibility.polyhedra.dd_adjacency`): r+
  and r- must share at least dim - 2 zero rows and no third ray's zero set may contain the common
  set (exact on the exact zero sets); very large candidate sets use the algebraic test (rank
  dim - 2) instead, falling back to the combinatorial one where the rank is numerically unclear.
"""

from __future__ import annotations

import numpy as np

from feasibility.exceptions import NumericalError
from feasibility.polyhedra.dd_adjacency import (
    adjacent_pairs,
    mark_row,
    unpack_zero_sets,
    word_count,
)
from feasibility.polyhedra.null_vectors import basis_rays, certify_rays
from feasibility.polyhedra.null_vectors_extended import certify_rays_extended
from feasibility.tolerances import Tolerances

__all__ = ["MAX_ZERO", "RowInsertion", "ambiguity_band", "zero_band"]

MAX_ZERO = 1e-8
"""A ray whose zero band exceeds this cannot certify any incidence."""

_EPS = float(np.finfo(float).eps)
_SVD_START_BOUND = 1e-13  # starting rays with a looser SVD bound take the Gram certification


def zero_band(errors: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Zero band z = max(tol.zero, 4 e) of rays with forward errors e: |s| <= z is incident."""
    return np.maximum(tol.zero, 4.0 * errors)


def ambiguity_band(errors: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Ambiguity band max(tol.ambiguous, 10 z), z = max(tol.zero, 4 e), of rays with errors e."""
    return np.maximum(max(tol.ambiguous, 10.0 * tol.zero), 40.0 * errors)


def _near(values: np.ndarray, errors: np.ndarray, tol: Tolerances) -> np.ndarray:
    """Indices of the rays inside their ambiguity band (see :func:`_incident`)."""
    return (np.abs(values) < ambiguity_band(errors, tol)).nonzero()[0]


def _incident(values: np.ndarray, near: np.ndarray, errors: np.ndarray, tol: Tolerances,
              row: int) -> None:
    """Certify that the `near` rays lie on the row and set their values to exactly 0.

    A ray with a forward error bound e has zero band z = max(tol.zero, 4 e) and ambiguity
    band a = max(tol.ambiguous, 10 z): |s| <= z is an incidence, |s| >= a a strict sign,
    anything in between raises. A ray so ill-determined that z exceeds ``MAX_ZERO`` cannot
    resolve any |s| < a and raises too. The `near` rays are those with |s| < a.
    """
    magnitude = np.abs(values[near])
    zero = zero_band(errors[near], tol)
    ambiguous = (magnitude > zero) | (zero > MAX_ZERO)
    if ambiguous.any():
        k = int(np.flatnonzero(ambiguous)[np.argmin(magnitude[ambiguous])])
        band = max(tol.ambiguous, 10.0 * zero[k])
        raise NumericalError(
            f"double description: input row {row} passes within {magnitude[k]:.1e} (relative) "
            f"of a vertex or ray known only to {zero[k]:.0e}, inside the ambiguity band "
            f"({zero[k]:.0e}, {band:.0e}); the input is nearly degenerate: round or perturb "
            "it, or change Tolerances"
        )
    values[near] = 0.0


def _undecided(values: np.ndarray, near: np.ndarray, errors: np.ndarray, tol: Tolerances,
               certified: int) -> bool:
    """Whether a derived `near` ray (index >= certified) needs an a posteriori bound.

    Its a priori bound decides an incidence only when it is within the standard zero band
    (4 e <= tol.zero and |s| <= tol.zero); a wider band would accept incidences that the
    exact ray does not have.
    """
    derived = near[near >= certified]
    return bool(np.any((np.abs(values[derived]) > tol.zero)
                       | (4.0 * errors[derived] > tol.zero)))


def _refine_undecided(values: np.ndarray, near: np.ndarray, row: np.ndarray,
                      state: RowInsertion, i: int) -> None:
    """Re-certify in extended precision the `near` rays whose sign test is undecided.

    Rays, errors and values are updated in place where the extended bound is tighter; a ray
    that is still undecided then raises in :func:`_incident`.
    """
    tol = state.tol
    magnitude = np.abs(values[near])
    zero = zero_band(state.errors[near], tol)
    undecided = near[(magnitude > zero) | (zero > MAX_ZERO)]
    if undecided.size == 0:
        return
    rays, errors = certify_rays_extended(
        state.rays.take(undecided, axis=0),
        unpack_zero_sets(state.words.take(undecided, axis=0), i), state.rows[:i])
    better = errors < state.errors[undecided]
    idx = undecided[better]
    state.rays[idx], state.errors[idx] = rays[better], errors[better]
    values[idx] = state.rays[idx] @ row


class RowInsertion:
    """The double description of {u : w . u >= 0 for each row w inserted so far}, row by row.

    Starts from `dim` linearly independent rows (a simplicial cone); :meth:`insert` adds a row
    and updates the extreme rays in place. Rays are unit vectors; zero sets are packed bitsets
    over the rows in insertion order. Used in one pass over known rows
    (:func:`~feasibility.polyhedra.cone_dd.cone_generators`) and, with rows that arrive one by
    one, by :mod:`feasibility.polyhedra.cone_rays_by_lp`.

    Attributes:
        rays: current extreme rays, shape (r, dim); the rays from index ``certified`` on carry
            a priori error bounds only (see the module docstring).
        errors: forward error bounds of the rays, shape (r,).
        words: packed zero sets, shape (r, w).
        n_rows: rows inserted so far.
    """

    def __init__(self, basis: np.ndarray, tol: Tolerances, *, capacity: int = 64,
                 labels: np.ndarray | None = None) -> None:
        dim = basis.shape[1]
        capacity = max(capacity, dim)
        self.dim, self.tol = dim, tol
        self._work = np.empty((capacity, dim))
        self._outer = np.empty((capacity, dim * dim))
        self._labels = np.arange(capacity) if labels is None else np.asarray(labels)
        self._work[:dim] = basis
        self._outer[:dim] = np.einsum("ij,ik->ijk", basis, basis).reshape(dim, dim * dim)
        self.n_rows = dim
        start_zero = ~np.eye(dim, dtype=bool)
        # the simplicial start: rays and bounds from one SVD (null_vectors.basis_rays), the Gram
        # certification of each ray where the basis is numerically singular
        found = basis_rays(basis)
        if found is None or float(found[1].max()) > _SVD_START_BOUND:
            rays = np.linalg.inv(basis).T  # row j satisfies basis @ ray_j = e_j
            rays /= np.linalg.norm(rays, axis=1, keepdims=True)
            found = certify_rays(rays, start_zero, basis, self._outer[:dim])
        self.rays, self.errors = found
        self.words = np.zeros((dim, word_count(capacity)), dtype=np.uint64)
        if dim <= 64:  # ray i lies on every starting row but row i
            self.words[:, 0] = np.uint64((1 << dim) - 1) ^ (
                np.uint64(1) << np.arange(dim, dtype=np.uint64))
        else:
            for j in range(dim):
                mark_row(self.words, np.flatnonzero(start_zero[:, j]), j)
        # Rays [0, certified) carry a posteriori bounds (certify_rays); the rays after them were
        # derived since and carry a priori bounds until a sign test needs better (see insert).
        self.certified = dim

    @property
    def rows(self) -> np.ndarray:
        """The inserted rows (unit norm), in insertion order, shape (n_rows, dim)."""
        return self._work[: self.n_rows]

    def _grow(self) -> None:
        capacity = 2 * self._work.shape[0]
        self._work = np.concatenate([self._work, np.empty_like(self._work)])
        self._outer = np.concatenate([self._outer, np.empty_like(self._outer)])
        if self._labels.shape[0] < capacity:
            self._labels = np.concatenate([self._labels, np.arange(self._labels.shape[0],
                                                                   capacity)])
        extra = word_count(capacity) - self.words.shape[1]
        if extra > 0:
            self.words = np.hstack([self.words, np.zeros((self.words.shape[0], extra),
                                                         dtype=np.uint64)])

    def insert(self, row: np.ndarray) -> np.ndarray | None:
        """Cut the cone with {u : row . u >= 0} (`row` at unit norm).

        Returns:
            None if no ray was cut off; else the mask of the previous rays that were kept. The
            kept rays stay in order and the new rays (on the row) follow them.

        Raises:
            NumericalError: if a sign test is ambiguous; the cone is then unchanged (the row
                is not inserted).
        """
        tol, dim = self.tol, self.dim
        i = self.n_rows
        if i == self._work.shape[0]:
            self._grow()
        self._work[i] = row
        self._outer[i] = np.multiply.outer(row, row).ravel()
        self.n_rows = i + 1
        rays, errors, words, certified = self.rays, self.errors, self.words, self.certified
        work, outer = self._work, self._outer
        values = rays @ row
        near = _near(values, errors, tol)
        if near.size and near[-1] >= certified and _undecided(values, near, errors, tol,
                                                              certified):
            # a derived ray's sign cannot be decided with its a priori bound: certify them all
            # except those certainly cut off by this row (they are dropped below)
            band = ambiguity_band(errors[certified:], tol)
            todo = certified + (values[certified:] > -band).nonzero()[0]
            rays[todo], errors[todo] = certify_rays(
                rays.take(todo, axis=0), unpack_zero_sets(words.take(todo, axis=0), i),
                work[:i], outer[:i])
            values[todo] = rays.take(todo, axis=0) @ row
            certified = rays.shape[0]
            near = _near(values, errors, tol)
        if near.size:
            _refine_undecided(values, near, row, self, i)
            near = _near(values, errors, tol)
        if near.size:
            try:
                _incident(values, near, errors, tol, int(self._labels[i]))
            except NumericalError:
                self.n_rows = i  # the row is not inserted: the cone is unchanged
                raise
            mark_row(words, near, i)
        neg = (values < 0.0).nonzero()[0]
        if neg.size == 0:
            self.certified = certified
            return None
        ip, jn, common = adjacent_pairs(words, values, neg, dim, work[: i + 1], outer[: i + 1])
        keep = values >= 0.0
        a, b = values[ip], values[jn]  # a > 0 > b
        new_rays = a[:, None] * rays.take(jn, axis=0) - b[:, None] * rays.take(ip, axis=0)
        norms = np.sqrt(np.einsum("ij,ij->i", new_rays, new_rays))
        new_rays /= norms[:, None]
        mark_row(common, slice(None), i)
        # A priori forward error of r = a r- - b r+ (unit parents with errors e, a and b
        # computed to e + eps): (|a| e + |b| e + 2 (e + eps)) / |r|.
        new_errors = (a - b + 2.0) * (np.maximum(errors[ip], errors[jn]) + 4.0 * _EPS) / norms
        self.certified = int(np.count_nonzero(keep[:certified]))
        self.rays = np.concatenate([rays.compress(keep, axis=0), new_rays])
        self.errors = np.concatenate([errors.compress(keep), new_errors])
        self.words = np.concatenate([words.compress(keep, axis=0), common])
        return keep

    def zero_sets(self) -> np.ndarray:
        """Boolean zero sets of the rays over the inserted rows, shape (r, n_rows)."""
        return unpack_zero_sets(self.words, self.n_rows)

    def certify(self) -> None:
        """Certify every derived ray a posteriori: the rays to working precision."""
        if self.certified < self.rays.shape[0]:
            c, n = self.certified, self.n_rows
            self.rays[c:], self.errors[c:] = certify_rays(
                self.rays[c:], unpack_zero_sets(self.words[c:], n), self._work[:n],
                self._outer[:n])
            self.certified = self.rays.shape[0]
