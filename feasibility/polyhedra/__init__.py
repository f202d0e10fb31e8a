"""Polyhedra in H- and V-form and our own double description method (no cddlib)."""

from feasibility.polyhedra.cdd_format import CddData, format_cdd, parse_cdd
from feasibility.polyhedra.certificates import CertificateReport, affine_dimension, verify_pair
from feasibility.polyhedra.chebyshev_center import ChebyshevBall, chebyshev_center
from feasibility.polyhedra.double_description import h_to_v, v_to_h
from feasibility.polyhedra.h_polyhedron import HPolyhedron
from feasibility.polyhedra.intersection import h_contains_h, h_contains_v, intersect
from feasibility.polyhedra.minkowski_sum import (
    extreme_generators,
    minkowski_sum,
    minkowski_sum_with_facets,
)
from feasibility.polyhedra.projection import affine_slice, project
from feasibility.polyhedra.redundancy import canonical_h, implicit_equalities, prune_v
from feasibility.polyhedra.v_polyhedron import VPolyhedron

__all__ = [
    "CddData",
    "CertificateReport",
    "ChebyshevBall",
    "HPolyhedron",
    "VPolyhedron",
    "affine_dimension",
    "affine_slice",
    "canonical_h",
    "chebyshev_center",
    "extreme_generators",
    "format_cdd",
    "h_contains_h",
    "h_contains_v",
    "h_to_v",
    "implicit_equalities",
    "intersect",
    "minkowski_sum",
    "minkowski_sum_with_facets",
    "parse_cdd",
    "project",
    "prune_v",
    "v_to_h",
    "verify_pair",
]
