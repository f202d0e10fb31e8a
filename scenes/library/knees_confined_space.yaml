# TORO scale (76.4 kg). The knees are frictionless point contacts (3.44) perpendicular to the
# shin, pushing back and up, with f_min = 50 N; the feet have mu~ = 0.4 and f_min = 50 N. The CoM
# is 20.5 cm forward, 7.5 cm beyond the front edge of the feet (13 cm).
name: knees-confined-space
description: Feet plus both knees against a structure in a confined space, CoM beyond the toes.
source: thesis 7.3.2 (Fig. 7.6; Henze et al. 2017)
mass: 76.4
com: [0.205, 0.0, 0.75]
expect: feasible
contacts:
  - name: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    extent: {x: [-0.08, 0.13], y: [-0.045, 0.05]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 50.0
  - name: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    extent: {x: [-0.08, 0.13], y: [-0.05, 0.045]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 50.0
  - name: left_knee
    type: point
    position: [0.24, 0.1, 0.45]
    rpy: [0.0, -0.6435011087932844, 0.0]   # normal (-0.6, 0, 0.8): back and up, perpendicular to the shin
    friction: 0.0
    pyramid: {kind: inner, edges: 4}
    fmin: 50.0
  - name: right_knee
    type: point
    position: [0.24, -0.1, 0.45]
    rpy: [0.0, -0.6435011087932844, 0.0]
    friction: 0.0
    pyramid: {kind: inner, edges: 4}
    fmin: 50.0
