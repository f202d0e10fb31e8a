"""The balancing controllers `validate` and `report --validate` run (a light module: no imports).

docs/controllers.md says when to pick which.
"""

CONTROLLERS = ("mcb", "li-mpc", "li-mpc-reduced", "lipm-mpc", "mcb-act")
"""mcb (6.1), li-mpc (8.2), li-mpc-reduced (8.2.2, P(A, b) after the first step), lipm-mpc (8.1),
mcb-act (6.5, the CoM driven by V_P on P(A, b))."""

__all__ = ["CONTROLLERS"]
