"""The balancing controllers `validate` and `report --validate` run (a light module: no imports).

docs/controllers.md says when to pick which.
"""

CONTROLLERS = ("mcb", "hmcb", "li-mpc", "li-mpc-reduced", "lipm-mpc")
"""mcb (6.1), hmcb (7.2, a task hierarchy), li-mpc (8.2), li-mpc-reduced (8.2.2, P(A, b) after
the first step), lipm-mpc (8.1)."""

HIERARCHY_NAMES = ("confined", "com-over-int", "int-over-com", "mcb-equivalent")
"""hmcb's presets (thesis Table 7.2; balance.control.hmcb_tasks.HIERARCHIES), the default first."""

__all__ = ["CONTROLLERS", "HIERARCHY_NAMES"]
