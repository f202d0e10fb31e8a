"""Benchmark inputs: the same stances for our code and for the peers (no test imports)."""

from __future__ import annotations

import numpy as np

from feasibility.contacts import PointContact, PyramidSpec, RectangleContact
from feasibility.spatial import Transform
from feasibility.stance.stance import Stance

INNER4 = PyramidSpec(kind="inner", edges=4)  # thesis (3.37): mu~ = mu / sqrt 2
TORO_FOOT = {"extent_x": (-0.08, 0.13), "extent_y": (-0.045, 0.05)}


def _rect(name, xyz, rpy, **kwargs):
    shape = kwargs.pop("shape", TORO_FOOT)
    return RectangleContact(name, Transform.from_rpy(translation=xyz, rpy=rpy),
                            pyramid=INNER4, **shape, **kwargs)


def cwc_contacts():
    """Four rectangles (thesis model, fmin = 0: cones of 16 rays each) at distinct poses."""
    return [
        _rect("left_foot", (0.0, 0.11, 0.0), (0.0, 0.0, 0.1), friction=0.7),
        _rect("right_foot", (0.08, -0.12, 0.02), (0.05, -0.1, -0.2), friction=0.7),
        _rect("knee", (0.3, -0.1, 0.05), (0.0, -0.4, 0.1), friction=0.6,
              shape={"extent_x": (-0.05, 0.05), "extent_y": (-0.04, 0.04)}),
        _rect("hand", (0.6, 0.3, 1.0), (0.0, -np.pi / 2, 0.0), friction=0.5,
              shape={"extent_x": (-0.06, 0.06), "extent_y": (-0.04, 0.04)}),
    ]


def cwc_stance(n_contacts: int) -> Stance:
    """The first `n_contacts` of :func:`cwc_contacts` (1 to 4), 60 kg."""
    return Stance(cwc_contacts()[:n_contacts], mass=60.0)


def polygon_scenes() -> dict[str, Stance]:
    """Support-polygon scenes with 2 to 4 contacts (feet, knee, hands; tilted and yawed)."""
    flat = [_rect(n, (x, y, 0.0), (0.0, 0.0, 0.0), friction=0.8)
            for n, x, y in (("left_foot", 0.05, 0.1), ("right_foot", -0.05, -0.1))]
    slope = [_rect("left_foot", (0.05, 0.12, 0.03), (0.0, np.radians(-15), 0.1), friction=0.7),
             _rect("right_foot", (-0.1, -0.12, 0.0), (0.0, 0.0, -0.3), friction=0.7),
             PointContact("right_hand", Transform.from_rpy(translation=(0.55, -0.25, 1.1),
                                                           rpy=(0.0, -np.pi / 2, 0.0)),
                          friction=0.6, pyramid=INNER4)]
    mu = 0.4 * np.sqrt(2.0)
    knee = [_rect("foot", (0.0, 0.1, 0.0), (0.0, 0.0, 0.0), friction=mu),
            _rect("knee", (0.25, -0.12, 0.0), (0.0, 0.0, 0.2), friction=mu, fmin=50.0,
                  shape={"extent_x": (-0.05, 0.05), "extent_y": (-0.04, 0.04)}),
            PointContact("left_hand", Transform.from_rpy(translation=(0.6, 0.35, 0.75),
                                                         rpy=(0.2, -0.3, 0.0)),
                         friction=0.5, pyramid=INNER4)]
    hands = [_rect(n, (x, y, 0.0), (0.0, 0.0, yaw), friction=0.6)
             for n, x, y, yaw in (("left_foot", 0.0, 0.11, 0.2), ("right_foot", 0.08, -0.11,
                                                                   -0.2))]
    hands += [PointContact(n, Transform.from_rpy(translation=(0.7, y, 1.2),
                                                 rpy=(0.0, -np.pi / 2 + np.radians(10), 0.0)),
                           friction=0.4, pyramid=INNER4, fmin=5.0)
              for n, y in (("left_hand", 0.3), ("right_hand", -0.3))]
    return {
        "2 flat feet": Stance(flat, mass=60.0),
        "3 slope+wall hand": Stance(slope, mass=60.0),
        "3 foot+knee+hand": Stance(knee, mass=76.4),
        "4 feet+2 hands": Stance(hands, mass=60.0),
        "4 rectangles": Stance(cwc_contacts(), mass=60.0),
    }
