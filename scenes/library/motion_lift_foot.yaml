# G1 scale of phases I-III of the thesis's experiment 7.3.2 E3 (Henze et al. 2017), and back:
# both feet plus the back of the right hand flat on a wall to the right (a 6 x 4 cm rectangle,
# normal world +y, mu = 1: a rubber-faced wall; a frictionless point hand slid up the wall as
# the CoM moved), f_min = 9 N for the hand (TORO's 20 N scaled by the mass) and 22 N per foot.
# The CoM moves 4.5 cm towards the left foot, the right foot is unloaded and lifted 5 cm
# (6.7.3 transition, 0.25 s per ramp), put back and loaded again; the hand counters the roll
# torque (thesis: 25-50 N on TORO). In MuJoCo the hand's simulated force dips to 0 N for a few
# steps around 1.6 s while the CoM shifts (commanded: 9 N) and it slides 7 mm up the wall (the
# slip tolerance is 1 cm); with f_min = 15 N it slid 8 mm.
name: motion-lift-foot
description: Hand on a wall, the CoM shifted left, the right foot lifted 5 cm and put back.
source: thesis 7.3.2 E3 phases I-III (Fig. 7.8; Henze et al. 2017) and 6.7.3 (Fig. 6.19)
robot: g1
com: [0.03, 0.0, 0.66]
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
    type: rectangle
    position: [0.0, -0.30, 0.7]
    rpy: [-1.5707963267948966, 0.0, 0.0]   # contact z (normal into the robot) = world +y
    size: [0.06, 0.04]
    friction: 1.0
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 9.0
motion:
  duration: 6.0
  com:
    waypoints:
      - {t: 0.3, offset: [0.0, 0.0, 0.0]}
      - {t: 1.8, offset: [0.0, 0.045, 0.0]}
      - {t: 4.2, offset: [0.0, 0.045, 0.0]}
      - {t: 5.7, offset: [0.0, 0.0, 0.0]}
  interactions:
    - name: right_foot
      waypoints: [{t: 3.0, offset: [0.0, 0.0, 0.05]}]
  contacts:
    - {t: 2.0, contact: right_foot, action: break}
    - {t: 3.4, contact: right_foot, action: make}
