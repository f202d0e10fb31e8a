"""The CoM's margin in a static support polygon: a signed distance [m] and a verdict.

The verdict has an UNCERTAIN band of ``tolerances.margin_band`` [m], the accuracy to which the
polygon methods compute the boundary, so a CoM closer to the boundary than the polygon is known
is neither feasible nor infeasible.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError
from feasibility.support_polygon.support_polygon import SupportPolygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances
from feasibility.verdict import Verdict, verdict_from_margin

__all__ = ["ComMargin", "com_margin"]


@dataclass(frozen=True)
class ComMargin:
    """Where the CoM's ground projection lies relative to a support polygon (thesis Def. 3.5).

    Attributes:
        distance: signed distance [m] from the CoM's (x, y) to the polygon boundary in the world
            x-y plane, positive inside; +inf for the whole plane, -inf for an empty polygon.
        verdict: FEASIBLE (distance > band), INFEASIBLE (< -band) or UNCERTAIN.
        method: the polygon's method name.
    """

    distance: float
    verdict: Verdict
    method: str


def com_margin(
    polygon: SupportPolygon,
    com: npt.ArrayLike,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> ComMargin:
    """Return the CoM's signed distance [m] to the support polygon and its verdict.

    Static balance only needs the CoM's horizontal position (thesis (3.52)-(3.56)), so a (3,)
    CoM is projected on the world x-y plane. For an UNBOUNDED polygon the half-planes, not the
    clipping box, bound the inside.

    Args:
        polygon: a support polygon from any method (world x-y [m]).
        com: CoM position [m], world frame, shape (3,) or (2,).
        tolerances: ``margin_band`` [m] is the half-width of the UNCERTAIN band.

    Returns:
        A :class:`ComMargin`.

    Raises:
        InvalidInputError: if `com` is not finite or has the wrong shape.
    """
    c = np.array(com, dtype=float).ravel()
    if c.shape not in ((2,), (3,)):
        raise InvalidInputError(f"Expected com to have shape (3,) but got {c.shape}")
    if not np.all(np.isfinite(c)):
        raise InvalidInputError(f"com must be finite, got {c.tolist()}")
    distance = float(polygon.signed_distance(c[:2]))
    return ComMargin(distance=distance,
                     verdict=verdict_from_margin(distance, tolerances.margin_band),
                     method=polygon.method)
