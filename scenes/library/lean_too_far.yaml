name: lean-too-far
description: Flat double support with the CoM 10 cm in front of the toes; nothing can hold it.
source: thesis Def. 3.5 (the CoM outside the support polygon)
robot: g1
com: [0.2, 0.0, 0.7]
expect: infeasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    size: [0.2, 0.07]
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
    fmin: 20.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    size: [0.2, 0.07]
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
    fmin: 20.0
