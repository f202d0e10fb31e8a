# G1 scale: the right foot on the floor, the left foot on the first 15 cm step, the left hand
# holding a handrail on the left, 0.8 m high (a point contact with friction on the back of the
# hand, normal +z: pressing on the rail). The CoM is 0.72 m high, within the G1's reach with one
# foot on the step (standing, its CoM is 0.67 m above its soles).
name: stairs-with-handrail
description: Climbing stairs, one foot on the first step, the left hand holding a handrail.
source: thesis 9.1.2 (Fig. 9.4, stair climbing with a hand rail; Werner et al. 2016)
robot: g1
com: [0.12, 0.02, 0.72]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.25, 0.1, 0.15]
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
    fmin: 20.0
  - name: left_hand
    link: left_wrist_yaw_link
    type: point
    position: [0.2, 0.3, 0.8]
    friction: 0.8
    pyramid: {kind: inner, edges: 4}
