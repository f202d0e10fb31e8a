# G1 scale of the MCB+ experiment (thesis 6.3.3, Henze et al. 2016b): both feet in support, the
# arms free, the CoM set point a sinusoid along world y at 1/3 Hz whose amplitude ramps 0 -> 6 cm
# over 5 s, holds 10 s and ramps back to 0 over 5 s (20 s). The G1 soles (x in [-0.05, 0.12],
# y in [-0.025, 0.025] about the ankle) stand 0.2 m apart, so the CoM stays 4 cm inside the outer
# sole edges (y = +-0.125); f_min = 22 N per foot (TORO's 50 N scaled by the mass, 33.3 / 76.4).
name: motion-com-sinusoid
description: CoM sinusoid along y at 1/3 Hz, amplitude 0 -> 6 cm -> 0 over 5/10/5 s, both feet.
source: thesis 6.3.3 (MCB+ tracking experiment; Henze et al. 2016b)
robot: g1
com: [0.03, 0.0, 0.66]
expect: feasible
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
motion:
  duration: 20.0
  com:
    sinusoid: {axis: [0.0, 1.0, 0.0], amplitude: 0.06, frequency: 0.3333333333333333,
               ramp_up: 5.0, hold: 10.0, ramp_down: 5.0}
