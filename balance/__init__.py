"""Balance: robot models, posture generation, the MCB controller and the MuJoCo harness.

Thesis 6.1-6.2 on Pinocchio (dynamics) and MuJoCo (simulation); the entry point is
:func:`balance.validate.validate_scene`. Nothing is imported here, so that ``import balance``
loads neither MuJoCo nor Pinocchio.
"""

import os as _os

# Stancelab renders headless (validate --video, report images). MuJoCo picks its OpenGL backend
# once, when `mujoco` is first imported, so the default is set before any balance module imports
# it; a MUJOCO_GL the user set wins. Without libEGL, MuJoCo still imports and rendering reports
# RenderUnavailable.
_os.environ.setdefault("MUJOCO_GL", "egl")
