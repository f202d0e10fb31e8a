"""The balancing controllers `validate` and `report --validate` run (a light module: no imports).

docs/controllers.md says when to pick which.
"""

CONTROLLERS = ("mcb", "mcb+", "mcb-pc", "mcb-act", "hmcb", "li-mpc", "li-mpc-reduced", "lipm-mpc")
"""mcb (6.1), mcb+ (6.3, tracking feedforward), mcb-pc (6.4, passivity control with energy tanks
on moving or compliant ground), mcb-act (6.5, the CoM driven by V_P on P(A, b)), hmcb (7.2, a task
hierarchy), li-mpc (8.2), li-mpc-reduced (8.2.2, P(A, b) after the first step), lipm-mpc (8.1)."""

HIERARCHY_NAMES = ("confined", "com-over-int", "int-over-com", "mcb-equivalent")
"""hmcb's presets (thesis Table 7.2; balance.control.hmcb_tasks.HIERARCHIES), the default first."""

__all__ = ["CONTROLLERS", "HIERARCHY_NAMES"]
