"""Static support polygons (thesis 3.52-3.56), three independent ways, and CoM margins.

``METHODS`` maps each method name to its ``compute(stance, *, tolerances) -> SupportPolygon``:

- ``slice``: slice the stance's wrench set P(A, b) at the gravity wrench (the thesis pipeline);
- ``ray_shooting``: Bretl-Lall incremental projection with warm-started LPs;
- ``lp``: a per-CoM LP feasibility oracle (slow, obviously correct: the reference).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import Literal

from feasibility.exceptions import InvalidInputError
from feasibility.stance.stance import Stance
from feasibility.support_polygon import lp_oracle, ray_shooting, slicing
from feasibility.support_polygon.lp_oracle import (
    OracleVerdict,
    lp_oracle_contains,
    lp_oracle_margin,
)
from feasibility.support_polygon.margins import ComMargin, com_margin
from feasibility.support_polygon.support_polygon import PolygonKind, SupportPolygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = [
    "ComMargin",
    "METHODS",
    "OracleVerdict",
    "PolygonKind",
    "SupportPolygon",
    "com_margin",
    "compute_support_polygon",
    "lp_oracle_contains",
    "lp_oracle_margin",
]

METHODS: Mapping[str, Callable[..., SupportPolygon]] = MappingProxyType({
    "slice": slicing.compute,
    "ray_shooting": ray_shooting.compute,
    "lp": lp_oracle.compute,
})


def compute_support_polygon(
    stance: Stance,
    *,
    method: Literal["slice", "ray_shooting", "lp"] = "ray_shooting",
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> SupportPolygon:
    """Static support polygon of a stance: CoM x-y positions [m], world frame (Def. 3.5).

    Args:
        stance: contacts, mass, gravity (along -z) and external loads.
        method: one of ``METHODS``; the default ray shooting is the fastest, ``slice`` also
            builds the full wrench set P(A, b), ``lp`` is the slow reference.
        tolerances: numerical thresholds.

    Returns:
        A :class:`SupportPolygon` with ccw vertices in world x-y [m].
    """
    if method not in METHODS:
        raise InvalidInputError(f"method must be one of {sorted(METHODS)}, got {method!r}")
    return METHODS[method](stance, tolerances=tolerances)
