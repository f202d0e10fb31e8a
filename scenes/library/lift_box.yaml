# TORO scale (76.4 kg). The 12.2 kg box held in both hands is an interaction load on the robot
# (half at each hand, 10 cm either side of its centre), 30 cm in front of the ankles, which
# moves the combined CoP of the feet 4.1 cm forward.
name: lift-box
description: Lifting a 12.2 kg box with both hands, the box weight as a load on the robot.
source: thesis 6.1.3, experiment 2 (Fig. 6.4; Henze et al. 2016b)
mass: 76.4
com: [0.0, 0.0, 0.9]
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
loads:   # 12.2 kg x 9.81 m/s^2 = 119.682 N downward, half in each hand
  - name: box_left
    point: [0.3, 0.1, 1.0]
    wrench: [0.0, 0.0, -59.841, 0.0, 0.0, 0.0]
    link: left_hand
  - name: box_right
    point: [0.3, -0.1, 1.0]
    wrench: [0.0, 0.0, -59.841, 0.0, 0.0, 0.0]
    link: right_hand
