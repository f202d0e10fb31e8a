# G1 scale of the TORO experiment E4: both shins lie on a bench as 6-D rectangular contacts
# (3.4.2) on the G1's flat shin plates (balance/robots/g1.py: TORO's 3 x 18 cm scaled by
# (33.3 / 76.4)^(1/3) to 2.3 x 13.6 cm), the feet in the air behind them. mu~ = 0.4 as on TORO's
# feet, f_min = 20 N per shin (TORO's 50 N scaled by the mass, 33.3 / 76.4). The shins are
# 0.2 m apart (the G1's knees at its hip width) and the CoM stands over the middle of the plates.
name: knees-only
description: Kneeling on both shins only (6-D shin plates), the feet in the air.
source: thesis 7.3.2 E4 (Fig. 7.9; Henze et al. 2017)
robot: g1
com: [0.0, 0.0, 0.42]
expect: feasible
contacts:
  - name: left_shin
    type: rectangle
    position: [0.0, 0.1, 0.0]
    extent: {x: [-0.068, 0.068], y: [-0.0113, 0.0113]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 20.0
  - name: right_shin
    type: rectangle
    position: [0.0, -0.1, 0.0]
    extent: {x: [-0.068, 0.068], y: [-0.0113, 0.0113]}
    friction: 0.5657
    pyramid: {kind: inner, edges: 4}
    model: thesis
    fmin: 20.0
