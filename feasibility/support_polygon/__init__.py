"""Static support polygons (thesis 3.52-3.56), three independent ways, and CoM margins.

``METHODS`` maps each :class:`PolygonMethod` to its ``compute(stance, *, tolerances) ->
SupportPolygon``:

- ``slice``: slice the stance's wrench set P(A, b) at the gravity wrench (the thesis pipeline);
- ``ray_shooting``: Bretl-Lall incremental projection with warm-started LPs;
- ``lp``: a per-CoM LP feasibility oracle (slow, obviously correct: the reference).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from types import MappingProxyType

from feasibility.stance.stance import Stance
from feasibility.support_polygon import lp_oracle, ray_shooting, slicing
from feasibility.support_polygon.lp_oracle import (
    OracleVerdict,
    lp_oracle_contains,
    lp_oracle_margin,
)
from feasibility.support_polygon.margins import ComMargin, com_margin
from feasibility.support_polygon.polygon_method import PolygonMethod
from feasibility.support_polygon.support_polygon import PolygonKind, SupportPolygon
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = [
    "ComMargin",
    "METHODS",
    "OracleVerdict",
    "PolygonKind",
    "PolygonMethod",
    "SupportPolygon",
    "com_margin",
    "compute_support_polygon",
    "lp_oracle_contains",
    "lp_oracle_margin",
]

METHODS: Mapping[PolygonMethod, Callable[..., SupportPolygon]] = MappingProxyType({
    PolygonMethod.SLICE: slicing.compute,
    PolygonMethod.RAY_SHOOTING: ray_shooting.compute,
    PolygonMethod.LP: lp_oracle.compute,
})


def compute_support_polygon(
    stance: Stance,
    *,
    method: PolygonMethod | str = PolygonMethod.RAY_SHOOTING,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> SupportPolygon:
    """Static support polygon of a stance: CoM x-y positions [m], world frame (Def. 3.5).

    Args:
        stance: contacts, mass, gravity (along -z) and external loads.
        method: a :class:`PolygonMethod` (or its name); the default ray shooting is the
            fastest, ``slice`` also builds the full wrench set P(A, b), ``lp`` is the slow
            reference.
        tolerances: numerical thresholds.

    Returns:
        A :class:`SupportPolygon` with ccw vertices in world x-y [m].
    """
    return METHODS[PolygonMethod.parse(method)](stance, tolerances=tolerances)
