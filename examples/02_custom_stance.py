"""Build a stance in code (two feet and a hand on a wall), then its polygon and the CoM check.

Run: .venv/bin/python examples/02_custom_stance.py
"""

from __future__ import annotations

import numpy as np

from feasibility import (
    PointContact,
    PyramidSpec,
    RectangleContact,
    Stance,
    Transform,
    build_stance_wrench_set,
    check_com_wrench,
    compute_support_polygon,
)


def main() -> None:
    """Print the polygon area [m^2] and the (3.51) verdict at two CoM positions."""
    pyramid = PyramidSpec(kind="inner", edges=4)  # the named friction pyramid (3.37)
    feet = [RectangleContact(name, Transform.from_rpy(translation=(0.0, y, 0.0), rpy=(0, 0, 0)),
                             extent_x=(-0.08, 0.13), extent_y=(-0.045, 0.05), friction=0.6,
                             pyramid=pyramid)
            for name, y in (("left_foot", 0.1), ("right_foot", -0.1))]
    # a hand on a wall to the right: contact normal +y (into the robot), frictionless (3.44)
    hand = PointContact("right_hand", Transform.from_rpy(translation=(0.2, -0.4, 1.0),
                                                         rpy=(-np.pi / 2, 0.0, 0.0)),
                        friction=0.0, pyramid=pyramid, fmin=20.0)
    stance = Stance([*feet, hand], mass=60.0)
    polygon = compute_support_polygon(stance)
    print(f"support polygon: {polygon.vertices.shape[0]} vertices, area {polygon.area:.4f} m^2")
    wrench_set = build_stance_wrench_set(stance)
    for com in ((0.02, -0.05, 0.9), (0.5, 0.0, 0.9)):
        check = check_com_wrench(wrench_set, stance.required_contact_wrench(np.array(com)))
        print(f"CoM {com}: {check.verdict.value} (margin {check.margin:+.1f} N)")


if __name__ == "__main__":
    main()
