"""Numerical tolerances: the only home of numeric defaults in :mod:`feasibility`."""

from __future__ import annotations

from dataclasses import dataclass

from feasibility.exceptions import InvalidInputError

__all__ = ["DEFAULT_TOLERANCES", "Tolerances"]


@dataclass(frozen=True)
class Tolerances:
    """Tolerances for polyhedral computations, all relative to unit-norm rows and generators.

    Inputs are scaled before any sign test: each column by its largest magnitude, then each row
    (inequality or generator) to unit Euclidean norm, so these numbers are dimensionless.
    """

    zero: float = 1e-12
    """A scaled inner product with ``|s| <= zero`` counts as exactly zero (incidence)."""

    ambiguous: float = 5e-11
    """A scaled inner product with ``zero < |s| < ambiguous`` is ambiguous: the double description
    raises :class:`~feasibility.exceptions.NumericalError` rather than guess."""

    rank: float = 1e-9
    """Relative singular-value threshold for ranks, null spaces and lineality."""

    lp_feasibility: float = 1e-9
    """Primal feasibility tolerance for LPs (HiGHS), in scaled units."""

    incidence: float = 1e-9
    """Relative slack below which ``verify_pair`` counts a generator as lying on a facet."""

    verify: float = 1e-7
    """Largest violation, relative to the row/generator scale, that ``verify`` accepts."""

    length_scale: float = 0.1
    """Characteristic length [m] used to bring torques [N·m] to the scale of forces [N]: a wrench
    (f, tau) is compared as (f, tau / length_scale)."""

    margin_band: float = 1e-6
    """Half-width of the UNCERTAIN band of a verdict: a margin [m] or [N] with ``|margin| <=
    margin_band`` is neither feasible nor infeasible."""

    def __post_init__(self) -> None:
        for name in ("zero", "ambiguous", "rank", "incidence", "lp_feasibility", "verify",
                     "length_scale"):
            value = getattr(self, name)
            if not value > 0:
                raise InvalidInputError(f"Tolerances.{name} must be > 0, got {value}")
        if not self.zero < self.ambiguous:
            raise InvalidInputError(
                "Tolerances.zero must be < Tolerances.ambiguous, "
                f"got {self.zero} >= {self.ambiguous}"
            )


DEFAULT_TOLERANCES = Tolerances()
