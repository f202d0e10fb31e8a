# Uneven ground: the left sole is pitched 0.2 rad (toes down), the right sole rolled 0.15 rad.
# The left foot's frame is at the ankle, 6 cm behind the middle of the sole (an `extent`).
name: tilted-feet
description: Both feet on uneven ground, one pitched and one rolled.
source: thesis 3.4 (contact frames at any orientation, Fig. 3.5); Caron et al. 2015 (uneven terrain)
robot: g1
com: [0.03, 0.0, 0.7]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.02]
    rpy: [0.0, 0.2, 0.0]
    extent: {x: [-0.04, 0.16], y: [-0.035, 0.035]}
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 20.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    orientation: [0.9971888, 0.0749297, 0.0, 0.0]   # roll 0.15 rad as a quaternion (w, x, y, z)
    size: [0.2, 0.07]
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 20.0
