"""The balancing controllers `validate` and `report --validate` run (a light module: no imports).

docs/controllers.md says when to pick which.
"""

CONTROLLERS = ("mcb", "li-mpc", "li-mpc-reduced", "lipm-mpc", "mcb-pc")
"""mcb (6.1), li-mpc (8.2), li-mpc-reduced (8.2.2, P(A, b) after the first step), lipm-mpc (8.1),
mcb-pc (6.4, passivity control with energy tanks on moving or compliant ground)."""

__all__ = ["CONTROLLERS"]
