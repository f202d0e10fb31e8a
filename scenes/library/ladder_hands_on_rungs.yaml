# A vertical ladder 20 cm in front of the robot, rungs 35 cm apart. The feet rest on a rung 30 cm
# up: each sole touches it along a 4 cm strip across the sole under the ankle (x in [-0.02, 0.02]
# in the foot frame, the G1 sole's width along the rung; a friction pyramid at each corner). The
# palms hook over a rung at 1.35 m; the rung pushes each palm up and forward (normal 15 degrees
# forward of vertical), modelled as a point contact with friction. The CoM is 6 cm behind the
# foot strips, so the hands carry part of the weight.
name: ladder-hands-on-rungs
description: Climbing a vertical ladder, feet on one rung and both hands hooked over a higher one.
source: thesis 1.1 (ladders); Vaillant et al. 2016 (multi-contact vertical ladder climbing, HRP-2)
robot: g1
com: [0.12, 0.0, 0.95]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.2, 0.1, 0.3]
    extent: {x: [-0.02, 0.02], y: [-0.025, 0.025]}
    friction: 0.6
    pyramid: {kind: inner, edges: 4}
    model: corners
    fmin: 10.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.2, -0.1, 0.3]
    extent: {x: [-0.02, 0.02], y: [-0.025, 0.025]}
    friction: 0.6
    pyramid: {kind: inner, edges: 4}
    model: corners
    fmin: 10.0
  - name: left_palm
    type: point
    position: [0.2, 0.2, 1.35]
    rpy: [0.0, 0.2617993877991494, 0.0]   # normal (0.259, 0, 0.966): up and forward
    friction: 0.8
    pyramid: {kind: inner, edges: 4}
  - name: right_palm
    type: point
    position: [0.2, -0.2, 1.35]
    rpy: [0.0, 0.2617993877991494, 0.0]
    friction: 0.8
    pyramid: {kind: inner, edges: 4}
