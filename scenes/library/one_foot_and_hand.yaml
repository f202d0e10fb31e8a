# The palm (the G1's right_palm frame, on the inner side of the hand) rests flat on a table as a
# pentagon (a friction pyramid at each vertex).
name: one-foot-and-hand
description: Standing on the left foot with the right palm flat on a table.
source: thesis 1.2 and 3.4.3 (a hand as an extra support); palm as a polygon (Caron et al. 2015)
robot: g1
com: [0.08, 0.02, 0.68]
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
    fmin: 20.0
  - name: right_palm
    type: polygon
    position: [0.35, -0.2, 0.75]
    vertices: [[-0.04, -0.035], [0.03, -0.04], [0.05, 0.0], [0.03, 0.04], [-0.04, 0.035]]
    friction: 0.5
    pyramid: {kind: inner, edges: 4}
