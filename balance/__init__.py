"""Balance: robot models, posture generation, the MCB controller and the MuJoCo harness.

Thesis 6.1-6.2 on Pinocchio (dynamics) and MuJoCo (simulation). The door (loaded on first
use, so that ``import balance`` loads neither MuJoCo nor Pinocchio)::

    report = validate_scene(scene, settings=ValidationSettings(duration=2.0, pushes=(push,)))
    report.outcome, report.outcome.message, report.metrics.slip_max

- :func:`validate_scene` (typed options :class:`ValidationSettings`, result
  :class:`ValidationReport` with its :class:`Outcome`) runs a scene in MuJoCo under the MCB
  controller; :class:`Push` is a push to apply during the run.
- :class:`McbController` (options :class:`McbOptions`; each step's :class:`QpStatus`) is the
  controller itself (thesis 6.1, the cQP (6.9)-(6.14)).
- The subpackages: ``balance.robots`` (robot profiles), ``balance.dynamics`` (Pinocchio),
  ``balance.posture`` (posture generation), ``balance.control`` (compliances, the cQP and its
  solvers), ``balance.sim`` (world builder, harness, metrics, rendering).
"""

import os as _os

from feasibility.lazy_exports import lazy_exports
from feasibility.version import __version__

# Stancelab renders headless (validate --video, report images). MuJoCo picks its OpenGL backend
# once, when `mujoco` is first imported, so the default is set before any balance module imports
# it; a MUJOCO_GL the user set wins. Without libEGL, MuJoCo still imports and rendering reports
# RenderUnavailable.
_os.environ.setdefault("MUJOCO_GL", "egl")

_LAZY = {
    "McbController": "balance.control.mcb_controller",
    "McbOptions": "balance.control.mcb_controller",
    "Outcome": "balance.validate",
    "Push": "balance.sim.pushes",
    "QpStatus": "balance.control.qp_status",
    "ValidationReport": "balance.validate",
    "ValidationSettings": "balance.validate",
    "validate_scene": "balance.validate",
}
__getattr__, __dir__ = lazy_exports(__name__, _LAZY, globals())

__all__ = [  # noqa: F822 - the lazy names resolve through __getattr__
    "McbController",
    "McbOptions",
    "Outcome",
    "Push",
    "QpStatus",
    "ValidationReport",
    "ValidationSettings",
    "__version__",
    "validate_scene",
]
