# G1 scale of TORO's table push (thesis 6.5.3, E-ACT2): the hands' set points move 19 cm
# forward (TORO: 25 cm, scaled by height 1.32 / 1.74 m) against a 40 kg table with 50 N of
# Coulomb friction on the floor, a sliding MuJoCo body in `validate` (`table:`). The hands'
# compliance is 160 N/m (19 cm ~ 30 N per hand). Under `--controller mcb-act` the CoM leans
# beyond the toes while the table slides; under mcb (CoM fixed) the robot rocks back off it.
name: table-push-g1
description: The G1 pushes a heavy sliding table with both hands (E-ACT2, validate with mcb-act).
source: thesis 6.5.3 (Fig. 6.16; Abi-Farraj et al. 2019), scaled to the G1
robot: g1
expect: feasible
com: [0.035, 0.0, 0.66]
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 21.82
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    extent: {x: [-0.05, 0.12], y: [-0.025, 0.025]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 21.82
loads:   # the hands touch the table's face; the table's reaction is simulated, not written
  - {name: left_hand_on_table, link: left_hand, point: [0.25, 0.15, 0.75], wrench: [0, 0, 0, 0, 0, 0]}
  - {name: right_hand_on_table, link: right_hand, point: [0.25, -0.15, 0.75], wrench: [0, 0, 0, 0, 0, 0]}
controller:
  kind: mcb-act
  int_stiffness: [160.0, 160.0, 160.0, 20.0, 20.0, 20.0]
table:
  loads: [left_hand_on_table, right_hand_on_table]
  mass: 40.0
  friction: 50.0
  reach: 0.19
  ramp: [0.3, 3.3]
