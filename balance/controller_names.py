"""The balancing controllers `validate` and `report --validate` run (a light module: no imports).

docs/controllers.md says when to pick which.
"""

CONTROLLERS = ("mcb", "mcb+", "li-mpc", "li-mpc-reduced", "lipm-mpc")
"""mcb (6.1), mcb+ (6.3, tracking feedforward), li-mpc (8.2), li-mpc-reduced (8.2.2, P(A, b)
after the first step), lipm-mpc (8.1)."""

__all__ = ["CONTROLLERS"]
