# A COMANOID-like stance (thesis 9.3, strategy A) at G1 scale: the right palm presses on a
# vertical strut in front of the robot and to its right, so that the CoM can sit forward and to
# the right, 4 cm beyond the front edge of the G1 soles (x = 0.12 m) and outside the feet's hull,
# yet inside the stance's multi-contact support polygon (front edge ~0.35 m). The G1 soles
# (x in [-0.05, 0.12], y in [-0.025, 0.025] about the ankle) with f_min = 22 N and mu~ = 0.4
# (mu 0.5657); the palm is a frictionless point contact (3.44) whose normal points back at the
# robot (world -x), with f_min = 9 N (TORO's 50 N and 20 N scaled by the mass, 33.3 / 76.4).
# Validated by default under HMCB with the confined-space hierarchy (Support; CoM + Int; Posture).
name: hand-on-strut
description: Feet plus the right palm on a strut ahead, the CoM forward and right, beyond the toes.
source: thesis 9.3 (COMANOID, strategy A)
robot: g1
com: [0.16, -0.06, 0.62]
expect: feasible
controller:
  kind: hmcb
  levels: [[support], [com, interaction], [posture]]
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
  - name: right_palm
    type: point
    position: [0.36, -0.22, 0.95]
    rpy: [0.0, -1.5707963267948966, 0.0]   # contact z (normal into the robot) = world -x
    friction: 0.0
    pyramid: {kind: inner, edges: 4}
    fmin: 9.0
