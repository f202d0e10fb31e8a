"""Canonical cddlib layout: order and round-off do not change the printed rows."""

from __future__ import annotations

import numpy as np

from cli.canonical_form import canonical_layout
from feasibility.polyhedra import HPolyhedron, VPolyhedron


def test_row_order_and_round_off_do_not_matter():
    """Permuted, slightly perturbed copies of the same rows give identical arrays."""
    rng = np.random.default_rng(0)
    a = rng.normal(size=(6, 3))
    b = rng.normal(size=6)
    perm = rng.permutation(6)
    one = canonical_layout(HPolyhedron(a, b))
    two = canonical_layout(HPolyhedron(a[perm] * (1 + 1e-15), b[perm] * (1 + 1e-15)))
    assert np.array_equal(one.A, two.A) and np.array_equal(one.b, two.b)


def test_lineality_basis_becomes_reduced_row_echelon_form():
    """Two bases of the same plane of lines give the same rows, with pivots equal to 1."""
    vertex = np.zeros((1, 3))
    first = VPolyhedron(vertex, None, np.array([[1.0, 1.0, 0.0], [0.0, 1.0, 1.0]]))
    second = VPolyhedron(vertex, None, np.array([[2.0, 4.0, 2.0], [1.0, 0.0, -1.0]]))
    assert np.array_equal(canonical_layout(first).lines, canonical_layout(second).lines)
    assert canonical_layout(first).lines.tolist() == [[1.0, 0.0, -1.0], [0.0, 1.0, 1.0]]
