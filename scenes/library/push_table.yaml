# TORO scale (76.4 kg). The table pushes back on the hands with the measured 79.5 N and 60.8 N;
# the robot leans 16.8 cm forward, beyond the front edge of its feet, to push.
name: push-table
description: Pushing a heavy table with both hands, the CoM leaning beyond the toes.
source: thesis 6.5.3 (Fig. 6.16; Abi-Farraj et al. 2019)
mass: 76.4
com: [0.168, 0.0, 0.9]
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
loads:
  - name: table_on_right_hand
    point: [0.5, -0.2, 1.0]
    wrench: [-79.5, 0.0, 0.0, 0.0, 0.0, 0.0]
  - name: table_on_left_hand
    point: [0.5, 0.2, 1.0]
    wrench: [-60.8, 0.0, 0.0, 0.0, 0.0, 0.0]
