# G1 scale of the TORO experiment. The shins lean 45 degrees forward (the G1 ankle bends up to 50)
# and the knees rest on a structure in front: frictionless point contacts (3.44) on the front of
# the shins (the G1's knee frames), perpendicular to them (normal back and up), with f_min = 20 N
# (TORO's 50 N scaled by the mass, 33.3 / 76.4). The knee positions are those of the G1 with its
# ankles pitched 45 degrees; the feet are 0.237 m apart, the G1's hip width, so that each leg
# stays in a vertical plane. The feet have mu~ = 0.4 and f_min = 20 N. The CoM is 17 cm forward,
# 5 cm beyond the front edge of the G1 soles (12 cm); TORO's was 7.5 cm beyond its toes.
name: knees-confined-space
description: Feet plus both knees against a structure in a confined space, CoM beyond the toes.
source: thesis 7.3.2 (Fig. 7.6; Henze et al. 2017)
robot: g1
com: [0.17, 0.0, 0.6]
expect: feasible
controller:   # validated as the thesis ran it: HMCB, confined-space hierarchy (7.3.2)
  kind: hmcb
  levels: [[support], [com, interaction], [posture]]
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1185, 0.0]
    extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 20.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1185, 0.0]
    extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 20.0
  - name: left_knee
    type: point
    position: [0.2199, 0.1186, 0.1862]
    rpy: [0.0, -0.7853981633974483, 0.0]   # normal (-0.707, 0, 0.707): back and up, perpendicular to the shin
    friction: 0.0
    pyramid: {kind: inner, edges: 4}
    fmin: 20.0
  - name: right_knee
    type: point
    position: [0.2199, -0.1186, 0.1862]
    rpy: [0.0, -0.7853981633974483, 0.0]
    friction: 0.0
    pyramid: {kind: inner, edges: 4}
    fmin: 20.0
