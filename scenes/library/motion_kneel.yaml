# G1 scale of the thesis's experiment 7.3.2 E3 (Fig. 7.8, Henze et al. 2017), replacing the right
# foot by the right knee: I both feet; II the back of the right hand is placed flat on a wall to
# the right (6 x 4 cm, normal +y, mu = 1, f_min = 9 N: TORO's 20 N scaled by the mass) and the
# CoM moves 4.5 cm to the left; III the right foot is unloaded and lifted 5 cm back and up; IV
# the right knee (the G1's knee frame on the front of the shin) is brought down onto a block
# (z = 0.26 m, normal +z; the shin horizontal, thigh near vertical: hip -0.3, knee 1.9 rad)
# and loaded, with Q_sup preferring the knee (10x cheaper) and the hand held at f_min (10x
# dearer), as on TORO; V the hand is released: left foot and right knee. f_min 22 N per foot,
# 20 N for the knee (TORO's 50 N scaled). Transitions: 6.7.3 (Fig. 6.19), 0.25 s per ramp.
name: motion-kneel
description: Hand on a wall, right foot lifted, right knee placed on a block, hand released.
source: thesis 7.3.2 E3 (Fig. 7.8; Henze et al. 2017) and 6.7.3 (Fig. 6.19)
robot: g1
com: [0.03, 0.0, 0.66]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1185, 0.0]
    extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 22.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1185, 0.0]
    extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 22.0
  - name: right_hand
    type: rectangle
    position: [0.0, -0.30, 0.7]
    rpy: [-1.5707963267948966, 0.0, 0.0]   # contact z (normal into the robot) = world +y
    size: [0.06, 0.04]
    friction: 1.0
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 9.0
  - name: right_knee
    type: point
    position: [0.05, -0.119, 0.26]
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    fmin: 20.0
controller:
  q_sup:
    right_hand: [0.01, 0.01, 0.01, 0.03, 0.03, 0.03]
    right_knee: [0.0001, 0.0001, 0.0001, 0.0003, 0.0003, 0.0003]
motion:
  duration: 9.0
  com:
    waypoints:
      - {t: 1.0, offset: [0.0, 0.0, 0.0]}
      - {t: 2.5, offset: [0.0, 0.045, 0.0]}
  interactions:
    - name: right_foot
      waypoints: [{t: 3.8, offset: [-0.05, 0.0, 0.05]}]
  contacts:
    - {t: 1.0, contact: right_hand, action: make}
    - {t: 2.6, contact: right_foot, action: break}
    - {t: 5.0, contact: right_knee, action: make}
    - {t: 7.5, contact: right_hand, action: break}
