# Each foot stands on a plane inclined by 14 degrees about the world x axis (the G1 ankle rolls at
# most 15 degrees), sloping down away from the ridge between the feet. tan(14 deg) = 0.249 > mu =
# 0.2 > mu~ = 0.2 / sqrt(2) = 0.141, so neither foot alone can carry a vertical load: the feet push
# against the ridge and the horizontal parts of the two contact forces cancel (internal stress).
name: ridge-fig-3-3
description: Feet on two planes inclined by 14 degrees (a ridge); balance needs internal stress.
source: thesis 3.3, Fig. 3.3 (ridge example of internal stress)
robot: g1
com: [0.0, 0.0, 0.64]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.1, 0.0]
    rpy: [-0.24434609527920614, 0.0, 0.0]   # normal (0, 0.242, 0.970)
    size: [0.2, 0.07]
    friction: 0.2
    pyramid: {kind: inner, edges: 4}
    model: thesis
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.1, 0.0]
    rpy: [0.24434609527920614, 0.0, 0.0]    # normal (0, -0.242, 0.970)
    size: [0.2, 0.07]
    friction: 0.2
    pyramid: {kind: inner, edges: 4}
    model: thesis
