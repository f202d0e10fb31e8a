# TORO scale (76.4 kg): feet 21 x 9.5 cm with the ankle 8 cm from the heel, f_min = 50 N per foot,
# mu~ = mu / sqrt(2) = 0.4; the right hand is a frictionless point contact (3.44) on a wall to
# the right, 1.42 m above the floor, with f_min = 20 N, as in the experiment.
name: hand-on-wall
description: Feet plus the right hand on a wall, CoM shifted 17 cm sideways beyond the feet.
source: thesis 6.1.3, experiment 1 (Fig. 6.3; Henze et al. 2016b)
mass: 76.4
com: [0.0, -0.17, 0.9]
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
  - name: right_hand
    type: point
    position: [0.1, -0.45, 1.42]
    rpy: [-1.5707963267948966, 0.0, 0.0]   # contact z (normal into the robot) = world +y
    friction: 0.0
    pyramid: {kind: inner, edges: 4}
    fmin: 20.0
