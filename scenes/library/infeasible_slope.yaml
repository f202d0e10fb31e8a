# Both soles on a 35 degree ramp: tan(35 deg) = 0.70 > mu = 0.5 >= mu~, so the contact forces
# cannot point straight up and no CoM balances (the support polygon is empty).
name: infeasible-slope
description: Both feet on a 35 degree ramp with mu = 0.5; the feet slip whatever the CoM.
source: thesis (3.33) and (3.37) (Coulomb friction and its inner pyramid)
robot: g1
com: [0.0, 0.0, 0.7]
expect: infeasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    rpy: [0.0, -0.6108652381980153, 0.0]
    size: [0.2, 0.07]
    friction: 0.5
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 10.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    rpy: [0.0, -0.6108652381980153, 0.0]
    size: [0.2, 0.07]
    friction: 0.5
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 10.0
