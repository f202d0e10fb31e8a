name: flat-double-support
description: Both feet flat on level ground, no minimum force; the polygon is the hull of the feet.
source: thesis Def. 3.5 and Fig. 3.10 (flat ground, f_min = 0)
robot: g1
com: [0.0, 0.0, 0.7]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    size: [0.2, 0.07]
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 0.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    size: [0.2, 0.07]
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 0.0
