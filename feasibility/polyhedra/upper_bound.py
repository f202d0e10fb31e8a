"""McMullen's upper bound theorem: the most vertices a polytope with m facets can have.

A d-polytope with m facets has at most (Ziegler, Lectures on Polytopes, Thm. 8.23, dual form)

    f_0 <= C(m - ceil(d/2), floor(d/2)) + C(m - floor(d/2) - 1, ceil(d/2) - 1)

vertices, attained by the duals of cyclic polytopes; dually, the convex hull of m points has at
most as many facets. A polyhedron's generators (vertices and rays) are the extreme rays of its
homogenisation, a pointed cone cut by m + 1 halfspaces in dimension d + 1, whose sections are
d-polytopes with m + 1 facets: so :func:`max_generators` bounds every output of the double
description, and callers refuse work whose bound is absurd (a 200-cube: 2^200 vertices) before
starting it.
"""

from __future__ import annotations

import math

__all__ = ["max_generators", "max_vertices"]


def _comb(n: int, k: int) -> float:
    """C(n, k) as a float (inf beyond the float range), in O(1) for any n."""
    if k < 0 or k > n:
        return 0.0
    log = math.lgamma(n + 1) - math.lgamma(k + 1) - math.lgamma(n - k + 1)
    return math.exp(log) if log < 709.0 else math.inf


def max_vertices(facets: int, dim: int) -> float:
    """Upper bound on the vertices of a `dim`-polytope with `facets` facets.

    A float (exact to about 1e-12 relative; inf when beyond 1.8e308), computed in constant time.
    """
    if dim <= 0:
        return 1.0
    if dim == 1:
        return 2.0
    if facets <= dim:  # not a polytope: at most the simplex's count
        return float(dim + 1)
    half_down, half_up = dim // 2, (dim + 1) // 2
    return _comb(facets - half_up, half_down) + _comb(facets - half_down - 1, half_up - 1)


def max_generators(rows: int, dim: int) -> float:
    """Upper bound on the vertices plus extreme rays of a polyhedron of R^dim with `rows` rows.

    Equally on the facets of the hull of `rows` generators (points, rays, lines counted twice).
    """
    return max_vertices(rows + 1, dim)
