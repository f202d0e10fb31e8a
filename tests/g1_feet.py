"""A G1 double-support stance as scene text, for the motion tests to append a motion to.

The G1 soles (x in [-0.05, 0.12], y in [-0.025, 0.025] m about the ankle) 0.2 m apart,
mu~ = 0.4 (friction 0.5657), f_min = 22 N (TORO's 50 N scaled by the mass, 33.3 / 76.4).
"""

from __future__ import annotations

__all__ = ["g1_feet"]


def g1_feet(com: str = "[0.0, 0.1, 0.66]", name: str = "lift") -> str:
    """The scene's text up to its contacts (append `loads:` or `motion:` blocks)."""
    return f"""\
name: {name}
robot: g1
com: {com}
contacts:
  - {{name: left_foot, link: left_foot, type: rectangle, position: [0, 0.1, 0],
     extent: {{x: [-0.05, 0.12], y: [-0.025, 0.025]}}, friction: 0.5657, fmin: 22.0}}
  - {{name: right_foot, link: right_foot, type: rectangle, position: [0, -0.1, 0],
     extent: {{x: [-0.05, 0.12], y: [-0.025, 0.025]}}, friction: 0.5657, fmin: 22.0}}
"""
