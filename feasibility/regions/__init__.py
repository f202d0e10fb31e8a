"""Stability regions beyond the static support polygon (docs/regions.md).

- ``gravito_inertial``: the contact wrench a CoM acceleration requires;
- ``robust_region``: the CoM region for one acceleration, and for every acceleration of a box;
- ``height_region``: the same over a range of CoM heights (a 3-D polytope and its sections);
- ``zmp_area``: the ZMP support area for a CoM position;
- ``torque_region``: the support region with extra linear rows on the contact wrenches (the
  static joint torques of :mod:`balance.regions`).
"""

from feasibility.regions.gravito_inertial import (
    AcceleratedStance,
    gravito_inertial_affine,
    gravito_inertial_affine_3d,
)
from feasibility.regions.height_region import HeightRegion, height_region
from feasibility.regions.robust_region import (
    AccelerationBox,
    acceleration_region,
    robust_region,
)
from feasibility.regions.torque_region import (
    ConstrainedRegion,
    WrenchRows,
    constrained_margin,
    constrained_region,
)
from feasibility.regions.zmp_area import zmp_support_area

__all__ = [
    "AcceleratedStance",
    "AccelerationBox",
    "ConstrainedRegion",
    "HeightRegion",
    "WrenchRows",
    "acceleration_region",
    "constrained_margin",
    "constrained_region",
    "gravito_inertial_affine",
    "gravito_inertial_affine_3d",
    "height_region",
    "robust_region",
    "zmp_support_area",
]
