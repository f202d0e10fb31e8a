"""Stancelab's geometry and contact mechanics (numpy, HiGHS, Clarabel; no robot, no sim, no I/O).

- ``feasibility.polyhedra``: H/V polyhedra and our own double description method;
- ``feasibility.contacts``: contact models (thesis 3.4) and the contact map (3.25);
- ``feasibility.stance``: a stance's wrench set P(A, b) (Fig. 3.11), the CoM wrench check
  (3.51), the wrench distribution and force robustness;
- ``feasibility.support_polygon``: static support polygons (3.52-3.56) and margins.
"""

from feasibility.exceptions import (
    EmptySetError,
    InvalidInputError,
    NumericalError,
    PolyhedronError,
    SolverError,
    StancelabError,
)
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances
from feasibility.verdict import Verdict

__all__ = [
    "DEFAULT_TOLERANCES",
    "EmptySetError",
    "InvalidInputError",
    "NumericalError",
    "PolyhedronError",
    "SolverError",
    "StancelabError",
    "Tolerances",
    "Verdict",
]
