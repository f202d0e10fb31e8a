# Each foot stands on a plane inclined by 30 degrees about the world x axis, sloping down away
# from the ridge between the feet. tan(30 deg) = 0.577 > mu~ = 0.5 / sqrt(2) = 0.354, so neither
# foot alone can carry a vertical load: the feet push against the ridge and the horizontal parts
# of the two contact forces cancel (internal stress).
name: ridge-fig-3-3
description: Feet on two planes inclined by 30 degrees (a ridge); balance needs internal stress.
source: thesis 3.3, Fig. 3.3 (ridge example of internal stress)
robot: g1
com: [0.0, 0.0, 0.7]
expect: feasible
contacts:
  - name: left_foot
    link: left_foot
    type: rectangle
    position: [0.0, 0.12, 0.0]
    rpy: [-0.5235987755982988, 0.0, 0.0]   # normal (0, 0.5, 0.866)
    size: [0.2, 0.07]
    friction: 0.5
    pyramid: {kind: inner, edges: 4}
    model: thesis
  - name: right_foot
    link: right_foot
    type: rectangle
    position: [0.0, -0.12, 0.0]
    rpy: [0.5235987755982988, 0.0, 0.0]    # normal (0, -0.5, 0.866)
    size: [0.2, 0.07]
    friction: 0.5
    pyramid: {kind: inner, edges: 4}
    model: thesis
