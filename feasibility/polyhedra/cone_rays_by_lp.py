r"""Extreme rays of a pointed cone with many rows and few rays: an LP-grown inner cone, certified.

For K = {u : W u >= 0} (W: m unit rows spanning R^d) the plain double description inserts every
row, and on degenerate inputs its intermediate cones grow far beyond the output: the H -> V of a
four-contact wrench cone (334 facets, 40 rays) passes through 705 rays. When rows far outnumber
rays, this module finds the rays directly and uses the double description only where it is
small, on the polar of what has been found:

1. cut K by s . u = 1 with s = the sum of the rows: s . u > 0 on K \ {0} (K is pointed), so the
   section S is a polytope whose vertices are the extreme rays of K;
2. keep R, extreme rays of K found so far, and the facets q . u >= 0 of cone(R) as the extreme
   rays of its polar {q : r . q >= 0 for r in R}, by the double description with the rays of R
   as its rows (:class:`~feasibility.polyhedra.dd_row_insertion.RowInsertion`, one ray at a time);
3. a facet q is a facet of K when its zero set Z(q) (rays of R of rank d - 1) lies on a row w
   of W: both hyperplanes contain d - 1 independent rays, so they are the same, and w . u >= 0
   holds on K. Otherwise ``min q . u`` over S (:func:`_minimise`, a vertex simplex: its optima
   are vertices of S) is < 0 and gives a ray of K outside cone(R), which joins R;
4. when every facet of cone(R) is a row of W, cone(R) is contained in K (R lies in K) and K in
   cone(R) (every facet of cone(R) holds on K): R is the complete set of extreme rays.

Each LP adds one ray: the cost is (rays - d) LPs plus d to start, and a double description
whose rows are the (few) output rays. The decisions are certified like the double description's:
every ray is the null vector of its zero set with an a posteriori error bound
(:func:`~feasibility.polyhedra.null_vectors.certify_rays`) and every incidence falls outside the
ambiguity band of :class:`~feasibility.tolerances.Tolerances`; anything else raises
:class:`LpRaysAbandoned`, and the caller runs the plain double description instead.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg

from feasibility.exceptions import NumericalError, SolverError
from feasibility.lp import LpStatus, solve_lp
from feasibility.polyhedra.dd_row_insertion import (
    MAX_ZERO,
    RowInsertion,
    ambiguity_band,
    zero_band,
)
from feasibility.polyhedra.null_vectors import certify_rays
from feasibility.polyhedra.subspaces import null_space
from feasibility.tolerances import Tolerances

__all__ = ["LpRaysAbandoned", "rays_by_lp"]

_STEP = 1e-9
"""Reduced costs and edge rates are compared per unit length of the edge direction: below
-_STEP they improve or bound; the section has unit-norm rows and |u| >= 1."""

_TIE = 1e-12
"""Ratio-test steps within this of the shortest are ties (then the largest rate leaves)."""

_DEGENERATE_RUN = 20
"""Degenerate pivots in a row before Bland's rule takes over (it cannot cycle)."""

_REFRESH = 16
"""Pivots between fresh inverses of the basis matrix (rank-one updates in between)."""

_CANDIDATE = 1e-11
"""Rows with |w . r| below this at an LP vertex r (unit) are its zero set ..."""

_GAP = 1e-9
"""... and none may fall between _CANDIDATE and this (else the LP method hands over)."""

_RESIDUAL = 1e-15
"""An LP vertex whose largest |w . r| on its zero set exceeds this is refined at once (its rows
go to the polar double description); the others are certified together at the end."""

_ROW_DRIFT = 1e-13
"""Largest distance between an LP vertex (a row of the polar double description) and its
certified ray: far below the polar's zero band (tol.zero), so its decisions stand."""


class LpRaysAbandoned(NumericalError):
    """The LP-grown enumeration cannot certify a step; the double description should run."""


def _minimise(work: np.ndarray, s: np.ndarray, q: np.ndarray, basis: np.ndarray
              ) -> tuple[np.ndarray, np.ndarray, float]:
    """Minimise q . u over the section {u : work @ u >= 0, s . u = 1} from a vertex.

    A vertex is given by d - 1 rows on which it lies (`basis`) with M = [work[basis]; s]
    nonsingular, u = M^-1 e_d. Releasing basic row k moves along column k of M^-1, at the
    rate z_k = q . M^-1 e_k (the reduced cost); the ratio test picks the row that stops the
    move. Dantzig's rule on rates per unit length, then Bland's after a run of degenerate
    pivots. M^-1 and T = work M^-1 (whose columns are every row's rate along each edge, and
    whose last column is the slack) follow each pivot by a rank-one update and are recomputed
    every ``_REFRESH`` pivots.

    Returns:
        The optimal vertex u (in the coordinates of `work`), its basis and q . u.

    Raises:
        LpRaysAbandoned: if the simplex does not converge or meets a singular basis.
    """
    basis = basis.copy()
    degenerate = 0
    inverse = table = np.empty((0, 0))  # set at pivots == 0
    for pivots in range(50 * work.shape[0]):
        if pivots % _REFRESH == 0:
            try:
                inverse = np.linalg.inv(np.vstack([work[basis], s]))
            except np.linalg.LinAlgError as exc:
                raise LpRaysAbandoned("section simplex: singular basis") from exc
            table = work @ inverse
        lengths = np.sqrt(np.einsum("ij,ij->j", inverse[:, :-1], inverse[:, :-1]))
        rates = (q @ inverse[:, :-1]) / lengths
        bland = degenerate >= _DEGENERATE_RUN
        if bland:
            improving = np.flatnonzero(rates < -_STEP)
            k = int(improving[np.argmin(basis[improving])]) if improving.size else -1
        else:
            k = int(np.argmin(rates))
            k = k if rates[k] < -_STEP else -1
        if k < 0:
            u = inverse[:, -1]
            return u, basis, float(q @ u)
        along = table[:, k] / lengths[k]
        blocking = np.flatnonzero(along < -_STEP)
        if blocking.size == 0:
            raise LpRaysAbandoned("section simplex: unbounded section (the cone is not pointed)")
        steps = np.maximum(table[blocking, -1], 0.0) / -along[blocking]
        shortest = float(steps.min())
        ties = blocking[steps <= shortest + _TIE]
        leave = int(ties.min()) if bland else int(ties[np.argmin(along[ties])])
        degenerate = degenerate + 1 if shortest <= _TIE else 0
        # row k of M becomes w = work[leave]: M^-1 -= M^-1 e_k (w^T M^-1 - e_k^T) / (w^T M^-1 e_k)
        change = table[leave].copy()
        pivot = change[k]
        change[k] -= 1.0
        change /= pivot
        inverse -= np.multiply.outer(inverse[:, k], change)
        table -= np.multiply.outer(table[:, k], change)
        basis[k] = leave
    raise LpRaysAbandoned("section simplex did not converge")


def _vertex_basis(work: np.ndarray, s: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Move a feasible point u of the section to a vertex; return that vertex's basis.

    While the rows tight at u and s have rank < d, step along a null direction of them until
    another row becomes tight (the section is bounded, so one does).
    """
    d = work.shape[1]
    for _ in range(d + 1):
        scale = float(np.linalg.norm(u))
        tight = np.flatnonzero(np.abs(work @ u) <= _CANDIDATE * scale)
        free = null_space(np.vstack([work[tight], s]), 1e-9)
        if free.shape[1] == 0:
            # d - 1 independent tight rows: QR with pivoting on their transposes
            _, r, perm = scipy.linalg.qr(work[tight].T, mode="economic", pivoting=True)
            if tight.size < d - 1 or abs(r[d - 2, d - 2]) <= 1e-9 * abs(r[0, 0]):
                raise LpRaysAbandoned("section vertex: tight rows of rank < d - 1")
            return tight[perm[: d - 1]]
        direction = free[:, 0]
        along = work @ direction
        slack = np.maximum(work @ u, 0.0)
        blocking = np.flatnonzero(along < -_STEP)
        if blocking.size == 0:
            direction, along = -direction, -along
            blocking = np.flatnonzero(along < -_STEP)
        steps = slack[blocking] / -along[blocking]
        u = u + float(steps.min()) * direction
    raise LpRaysAbandoned("section vertex: no vertex reached")


class _FoundRays:
    """Rays of K found so far, certified, with their zero sets over the rows of W (packed)."""

    def __init__(self, work: np.ndarray, tol: Tolerances) -> None:
        self.work, self.tol = work, tol
        self.outer = np.einsum("ij,ik->ijk", work, work).reshape(work.shape[0], -1)
        self.rays: list[np.ndarray] = []
        self.bases: list[np.ndarray] = []
        self.zero_sets: list[np.ndarray] = []  # boolean over the rows of W
        self._keys: set[bytes] = set()
        self.row_bits = np.zeros((work.shape[0], 1), dtype=np.uint64)  # bit k: ray k on row j

    def add(self, u: np.ndarray, basis: np.ndarray) -> np.ndarray:
        """Record the vertex u as an extreme ray with its zero set; return it at unit norm.

        The zero set is read off the LP vertex (about 1e-14 accurate) with a wide gap:
        |w . r| <= _CANDIDATE is an incidence and nothing may fall in (_CANDIDATE, _GAP).
        :meth:`certify` confirms every such decision a posteriori at the end.

        Raises:
            LpRaysAbandoned: if a value falls in the gap or the ray was found before.
        """
        ray = u / np.linalg.norm(u)
        values = self.work @ ray
        magnitude = np.abs(values)
        zero_set = magnitude <= _CANDIDATE
        if magnitude[zero_set].max(initial=0.0) > _RESIDUAL:  # refine it now (ill-conditioned)
            (ray,), _ = certify_rays(ray[None], zero_set[None], self.work, self.outer)
            values = self.work @ ray
            magnitude = np.abs(values)
        if np.any((magnitude > _CANDIDATE) & (magnitude < _GAP)) or np.any(values < -_CANDIDATE):
            raise LpRaysAbandoned("section vertex: an incidence is ambiguous")
        key = np.packbits(zero_set).tobytes()
        if key in self._keys:
            raise LpRaysAbandoned("section simplex returned a ray found before")
        self._keys.add(key)
        k = len(self.rays)
        if k >= 64 * self.row_bits.shape[1]:
            self.row_bits = np.hstack([self.row_bits, np.zeros_like(self.row_bits)])
        self.row_bits[zero_set, k >> 6] |= np.uint64(1 << (k & 63))
        self.rays.append(ray)
        self.bases.append(basis)
        self.zero_sets.append(zero_set)
        return ray

    def certify(self) -> tuple[np.ndarray, np.ndarray]:
        """Certify every ray from its zero set; return the rays and zero sets (r, d), (r, m).

        Each ray becomes the null vector of its zero set with an a posteriori error bound e
        (:func:`certify_rays`); every incidence must lie within its zero band and every other
        row beyond its ambiguity band (as in the double description), and the LP vertex
        that the polar double description used must lie within _ROW_DRIFT of the certified ray.

        Raises:
            LpRaysAbandoned: if any of this fails.
        """
        tol = self.tol
        raw = np.array(self.rays)
        zero_sets = np.array(self.zero_sets)
        rays, errors = certify_rays(raw, zero_sets, self.work, self.outer)
        values = rays @ self.work.T
        zero = zero_band(errors, tol)[:, None]
        # an incidence within its zero band, every other row beyond its ambiguity band
        clear = np.where(zero_sets, np.abs(values) <= zero,
                         values >= ambiguity_band(errors, tol)[:, None])
        if np.any(zero > MAX_ZERO) or not clear.all():
            raise LpRaysAbandoned("an incidence of a found ray is ambiguous under certification")
        if np.linalg.norm(rays - raw, axis=1).max() > _ROW_DRIFT:
            raise LpRaysAbandoned("a found ray moved under certification")
        return rays, zero_sets

    def facets_confirmed(self, words: np.ndarray) -> np.ndarray:
        """Which facets of cone(R), given by their zero sets over R (packed), lie on a row of W."""
        if words.shape[0] == 0:
            return np.zeros(0, dtype=bool)
        n = words.shape[1]
        if self.row_bits.shape[1] < n:  # rays >= 64 k not found yet: no bits there
            self.row_bits = np.hstack([self.row_bits, np.zeros(
                (self.row_bits.shape[0], n - self.row_bits.shape[1]), dtype=np.uint64)])
        z = words[:, None, :]
        inside = ((self.row_bits[None, :, :n] & z) == z).all(axis=2)
        return inside.any(axis=1)


def _first_vertex(work: np.ndarray, s: np.ndarray) -> np.ndarray:
    """A basis of some vertex of the section: the deepest point by one HiGHS LP, then a walk.

    The LP maximises the smallest slack t (w . u >= t for every row, s . u = 1, t <= 1); its
    optimum is interior when K is full-dimensional, so HiGHS's feasibility tolerance cannot
    make rows look tight, and :func:`_vertex_basis` walks from there to a vertex by exact steps.
    """
    m, d = work.shape
    cost = np.zeros(d + 1)
    cost[-1] = -1.0
    try:
        res = solve_lp(cost, A_ub=np.hstack([-work, np.ones((m, 1))]), b_ub=np.zeros(m),
                       A_eq=np.append(s, 0.0)[None], b_eq=np.ones(1),
                       bounds=[(None, None)] * d + [(None, 1.0)])
    except SolverError as exc:
        raise LpRaysAbandoned(f"section LP failed: {exc}") from exc
    if res.status is not LpStatus.OPTIMAL or res.x is None or res.x[-1] <= _GAP:
        raise LpRaysAbandoned("the section has no interior point (K is {0} or not full-"
                              "dimensional)")
    return _vertex_basis(work, s, res.x[:-1])


def rays_by_lp(work: np.ndarray, tol: Tolerances, *, max_rays: int) -> tuple[np.ndarray,
                                                                            np.ndarray]:
    """Extreme rays of K = {u : work @ u >= 0} by the LP-grown inner cone (module docstring).

    Args:
        work: unit rows, shape (m, d), of full column rank (K pointed), d >= 2.
        tol: zero and ambiguity bands of the incidence decisions.
        max_rays: give up (raise) once more rays than this are found: the double description
            is then the better method.

    Returns:
        The extreme rays (unit norm, shape (r, d)) and their zero sets over the rows of `work`
        (boolean, shape (r, m)), in the coordinates of `work`.

    Raises:
        LpRaysAbandoned: when a step cannot be certified or `max_rays` is exceeded.
    """
    d = work.shape[1]
    s = work.sum(axis=0)
    s /= np.linalg.norm(s)
    found = _FoundRays(work, tol)
    basis = _first_vertex(work, s)
    found.add(np.linalg.solve(np.vstack([work[basis], s]), np.eye(1, d, d - 1)[0]), basis)
    # d independent rays: push along directions orthogonal to the rays found so far
    rng = np.random.default_rng(0)
    while len(found.rays) < d:
        span = np.array(found.rays)
        other = null_space(span, 1e-9)
        direction = other @ rng.normal(size=other.shape[1])
        direction /= np.linalg.norm(direction)
        for q in (-direction, direction):  # min q . u: the rays found so far give 0
            u, basis_q, value = _minimise(work, s, q, found.bases[-1])
            if value < -1e-7:
                found.add(u, basis_q)
                break
        else:
            raise LpRaysAbandoned("no ray off the span of those found: K is not full-dimensional")
    try:
        polar = RowInsertion(np.array(found.rays), tol, capacity=max(64, 2 * d))
    except NumericalError as exc:
        raise LpRaysAbandoned(f"starting rays: {exc}") from exc
    confirmed = found.facets_confirmed(polar.words)
    while not confirmed.all():
        k = int(np.flatnonzero(~confirmed)[0])
        q = polar.rays[k]
        on_q = np.unpackbits(polar.words[k].view(np.uint8), bitorder="little").nonzero()[0]
        u, basis, value = _minimise(work, s, q, found.bases[int(on_q[0])])
        if value >= -tol.ambiguous * max(1.0, float(np.linalg.norm(u))):
            raise LpRaysAbandoned("a facet of the inner cone holds on K but is no row of K")
        ray = found.add(u, basis)
        if len(found.rays) > max_rays:
            raise LpRaysAbandoned(f"more than {max_rays} rays: the double description is better")
        try:
            keep = polar.insert(ray)
        except NumericalError as exc:
            raise LpRaysAbandoned(f"polar double description: {exc}") from exc
        if keep is None:
            raise LpRaysAbandoned("a new ray cut no facet of the inner cone")
        n_new = polar.rays.shape[0] - int(keep.sum())
        confirmed = np.concatenate([confirmed[keep],
                                    found.facets_confirmed(polar.words[-n_new:])
                                    if n_new else np.zeros(0, dtype=bool)])
    return found.certify()
