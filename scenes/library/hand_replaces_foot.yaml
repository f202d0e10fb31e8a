# The G1 stands on both feet with its right palm resting on a table (the palm of
# one-foot-and-hand). Under `validate --controller mcb-act` the palm replaces the right foot:
# from t = 0.5 s the CoM moves from the feet's most robust point through a via point in both
# contact sets' polyhedra to the most robust point of left foot + palm, and the supports are
# switched at the via point (thesis 6.5.2, 6.7.3).
name: hand-replaces-foot
description: Both feet and the right palm on a table; the palm takes over from the right foot.
source: thesis 6.5.3, contact switching with a hand support (Fig. 6.17; Abi-Farraj et al. 2019)
robot: g1
com: [0.035, 0.0, 0.66]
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
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    size: [0.2, 0.07]
    friction: 0.7
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 0.0
  - name: right_palm
    type: polygon
    position: [0.35, -0.2, 0.75]
    vertices: [[-0.04, -0.035], [0.03, -0.04], [0.05, 0.0], [0.03, 0.04], [-0.04, 0.035]]
    friction: 0.5
    pyramid: {kind: inner, edges: 4}
controller:
  kind: mcb-act                   # the planned switch is MCB-ACT's (thesis 6.5.2)
  switch:
    at: 0.5                      # s: the CoM leaves for the via point
    inactive: [right_palm]       # not a support until the switch
    after: [left_foot, right_palm]
    speed: 0.05                  # m/s
