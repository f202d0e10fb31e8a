# The back foot has lifted its heel: only its toe edge touches, modelled as the thesis does as a
# frictionless point contact (3.44) at the middle of the edge; the front foot is flat.
name: toe-off
description: Walking toe-off, the back foot's toe a frictionless point contact, the front foot flat.
source: thesis 3.4.3 (Fig. 3.8b) and 9.1.2 (Fig. 9.6b; Henze et al. 2019)
robot: g1
com: [0.1, 0.04, 0.68]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.15, 0.1, 0.0]
    size: [0.2, 0.07]
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 0.0
  - name: right_toe
    type: point
    position: [-0.05, -0.1, 0.0]
    friction: 0.0
    pyramid: {kind: inner, edges: 4}
    fmin: 0.0
