"""The one exception tree of Stancelab, rooted in the lowest layer.

Every error Stancelab raises on purpose subclasses :class:`StancelabError`; the command line turns
exactly these into a one-line message and exit status 2.
"""

from __future__ import annotations

__all__ = [
    "EmptySetError",
    "InvalidInputError",
    "NumericalError",
    "PolyhedronError",
    "SolverError",
    "StancelabError",
]


class StancelabError(Exception):
    """Root of every error Stancelab raises on purpose."""


class PolyhedronError(StancelabError):
    """A polyhedron or its input is malformed (shapes, NaNs, inconsistent dimensions)."""


class NumericalError(StancelabError):
    """A computation could not be carried out reliably in floating point.

    Raised instead of returning a result that may silently miss vertices or facets, e.g. when a
    sign test in the double description method falls inside the ambiguity band of
    :class:`~feasibility.tolerances.Tolerances`.
    """


class EmptySetError(StancelabError):
    """An operation needs a non-empty set (e.g. a Chebyshev centre of an empty polyhedron)."""


class InvalidInputError(StancelabError, ValueError):
    """An argument has a wrong value or shape; the message names it, what was expected and got."""


class SolverError(StancelabError):
    """An external solver (HiGHS, Clarabel) failed in a way that is not a verdict on the problem."""
