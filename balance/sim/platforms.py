"""Moving and compliant ground: a platform under a contact's surface (MCB-PC's worlds, thesis 6.4).

Each platform is a body at the contact's surface, oriented with the contact, on a slide joint
along the contact normal, its weight compensated (``gravcomp``: the spring or the servo carries
only what the robot puts on it), colliding with the robot only (excluded from the world body's
surfaces and floor). The contact's surface geom (``surface:NAME``) is its only geom, so the
contact log credits its forces as before.

* :class:`~scenes.ground_block.MovingGround`: a 200 kg platform on a stiff position servo
  (:class:`PlatformServo`: 2e7 N/m, critically damped, with the prescribed velocity as
  feedforward; under a 170 N foot it lags its path by ~10 um), applied as a generalised force
  on its joint each step (the harness calls the world's ``drives``).
* :class:`~scenes.ground_block.CompliantGround`: a 1 kg platform on the joint's own spring and
  damper (MuJoCo joint ``stiffness``, ``damping``; rest at the contact plane), plus a pitch
  hinge about the contact's y axis with the rotational spring and damper of a uniform spring
  bed under the sole (k L^2 / 12, d L^2 / 12, L its length along x): a passive floor that lets
  the foot sink and rock, like the thesis's gym mats.

The platform joints come after the robot's in qpos/qvel (the harness hands the controller the
robot's part only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from feasibility.spatial import matrix_to_quat_wxyz
from scenes.ground_block import CompliantGround, MovingGround, SceneGround

__all__ = ["PlatformServo", "add_platform", "platform_drives"]

MOVING_MASS = 200.0
"""Mass [kg] of a servo-driven platform (heavy: the robot's forces barely disturb it)."""
COMPLIANT_MASS = 1.0
"""Mass [kg] of a passive platform (foam is light)."""
SERVO_STIFFNESS = 2.0e7
"""[N/m] of the moving platform's position servo (omega dt = 0.32 at 1 kHz with 200 kg)."""


@dataclass(frozen=True)
class PlatformServo:
    """Drives a moving platform's slide joint along its prescribed motion (a PD position servo).

    Attributes:
        motion: the prescribed displacement along the contact normal.
        qpos_address, dof_address: the slide joint's entries in qpos and qvel.
        stiffness: [N/m]; damping: [N·s/m].
    """

    motion: MovingGround
    qpos_address: int
    dof_address: int
    stiffness: float = SERVO_STIFFNESS
    damping: float = 2.0 * math.sqrt(SERVO_STIFFNESS * MOVING_MASS)

    def __call__(self, t: float, data: mujoco.MjData) -> None:
        """Set the servo's force for time `t` [s] (before the step)."""
        d, velocity = self.motion.displacement(t)
        error = d - data.qpos[self.qpos_address]
        data.qfrc_applied[self.dof_address] = (self.stiffness * error + self.damping
                                               * (velocity - data.qvel[self.dof_address]))


def add_platform(spec: mujoco.MjSpec, contact, entry: SceneGround, half_thickness: float
                 ) -> mujoco.MjsBody:
    """Add the platform body of `contact` (its surface geom goes into it, at its origin).

    The body's origin is the surface box's centre (`half_thickness` [m] below the contact
    plane), its z axis the contact normal, the slide joint along it.
    """
    transform = contact.transform_contact_to_world
    body = spec.worldbody.add_body()
    body.name = f"platform:{contact.name}"
    body.pos = transform.apply(np.array([[0.0, 0.0, -half_thickness]]))[0]
    body.quat = matrix_to_quat_wxyz(transform.rotation)
    body.gravcomp = 1.0
    moving = isinstance(entry, MovingGround)
    body.mass = MOVING_MASS if moving else COMPLIANT_MASS
    body.inertia = [body.mass * 0.01] * 3
    body.explicitinertial = True
    joint = body.add_joint()
    joint.name = f"platform:{contact.name}"
    joint.type = mujoco.mjtJoint.mjJNT_SLIDE
    joint.axis = [0.0, 0.0, 1.0]
    if not moving:
        joint.stiffness = [entry.stiffness, 0.0, 0.0]  # linear (MuJoCo 4: polynomial terms)
        joint.damping = [entry.damping, 0.0, 0.0]
        _add_pitch_spring(body, contact, entry, half_thickness)
    exclude = spec.add_exclude()
    exclude.bodyname1 = "world"
    exclude.bodyname2 = body.name
    return body


def _add_pitch_spring(body: mujoco.MjsBody, contact, entry: CompliantGround,
                      half_thickness: float) -> None:
    """Add a pitch hinge about the contact's y axis through its outline's centre (its plane).

    The rotational stiffness and damping of a uniform spring bed under a sole of length L
    (along x): k L^2 / 12 and d L^2 / 12.
    """
    outline = contact.outline_in_contact_frame()
    low, high = outline.min(axis=0), outline.max(axis=0)
    factor = float(high[0] - low[0]) ** 2 / 12.0
    hinge = body.add_joint()
    hinge.name = f"platform_pitch:{contact.name}"
    hinge.type = mujoco.mjtJoint.mjJNT_HINGE
    hinge.axis = [0.0, 1.0, 0.0]
    hinge.pos = [*(0.5 * (low + high)), half_thickness]
    hinge.stiffness = [entry.stiffness * factor, 0.0, 0.0]
    hinge.damping = [entry.damping * factor, 0.0, 0.0]


def platform_drives(model: mujoco.MjModel, ground: tuple[SceneGround, ...]
                    ) -> tuple[PlatformServo, ...]:
    """Return the servos of the moving platforms of compiled `model`."""
    drives = []
    for entry in ground:
        if isinstance(entry, MovingGround):
            joint = model.joint(f"platform:{entry.contact}")
            drives.append(PlatformServo(entry, int(joint.qposadr[0]), int(joint.dofadr[0])))
    return tuple(drives)
