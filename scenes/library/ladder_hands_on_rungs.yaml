# A vertical ladder 20 cm in front of the robot. The feet rest on a rung 30 cm up: each foot
# touches it along a 4 cm strip across the sole, so the contact frame's long side (x) runs along
# the rung (yaw 90 degrees). The hands hook over a rung at 1.45 m; the rung pulls each hand
# forward and up (normal at 45 degrees), modelled as a point contact with friction.
name: ladder-hands-on-rungs
description: Climbing a vertical ladder, feet on one rung and both hands hooked over a higher one.
source: thesis 1.1 (ladders); Vaillant et al. 2016 (multi-contact vertical ladder climbing, HRP-2)
robot: g1
com: [0.05, 0.0, 0.95]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.2, 0.1, 0.3]
    rpy: [0.0, 0.0, 1.5707963267948966]
    size: [0.07, 0.04]
    friction: 0.6
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 10.0
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.2, -0.1, 0.3]
    rpy: [0.0, 0.0, 1.5707963267948966]
    size: [0.07, 0.04]
    friction: 0.6
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 10.0
  - name: left_hand
    link: left_wrist_yaw_link
    type: point
    position: [0.2, 0.2, 1.45]
    rpy: [0.0, 0.7853981633974483, 0.0]   # normal (0.707, 0, 0.707): forward and up
    friction: 0.8
    pyramid: {kind: inner, edges: 4}
  - name: right_hand
    link: right_wrist_yaw_link
    type: point
    position: [0.2, -0.2, 1.45]
    rpy: [0.0, 0.7853981633974483, 0.0]
    friction: 0.8
    pyramid: {kind: inner, edges: 4}
