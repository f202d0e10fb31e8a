# G1 scale of the TORO experiment (33.3 kg instead of 76.4 kg): the G1 soles (x in [-0.05, 0.12],
# y in [-0.025, 0.025] about the ankle) with f_min = 22 N per foot, mu~ = mu / sqrt(2) = 0.4; the
# back of the right hand is a frictionless point contact (3.44) on a wall to the right, 1.0 m
# above the floor (TORO: 1.42 m), with f_min = 9 N (the experiment's 50 N and 20 N scaled by the
# mass). The right foot's outer edge is at y = -0.125 m, the CoM at -0.14 m.
name: hand-on-wall
description: Feet plus the right hand on a wall, the CoM shifted 14 cm sideways, beyond the right foot.
source: thesis 6.1.3, experiment 1 (Fig. 6.3; Henze et al. 2016b)
robot: g1
com: [0.0, -0.14, 0.66]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 22.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 22.0
  - name: right_hand
    type: point
    position: [0.1, -0.4, 1.0]
    rpy: [-1.5707963267948966, 0.0, 0.0]   # contact z (normal into the robot) = world +y
    friction: 0.0
    pyramid: {kind: inner, edges: 4}
    fmin: 9.0
