"""Scene + posture -> MuJoCo world: the robot with torque motors, a surface under every contact.

* Every contact gets a static box whose top face is the contact plane (oriented with the contact,
  extending 10 cm beyond it), friction from the scene (priority 2, so the scene's friction wins
  over the robot geoms'), optionally soft (``SoftGround``: solref timeconst/dampratio).
* Point contacts get a 1 cm sphere on the robot touching the plane at the frame origin, and
  surface contacts on frames without sole geometry (a palm, a shin plate: ``needs_pad``) a 2 cm
  thick pad with the contact's outline, its face on the frame's plane; their surfaces collide
  only with those (contype/conaffinity bit 2).
* Every surface carries exactly the scene's friction: a frictionless contact (the point model
  (3.44), mu = 0) touches a frictionless surface (condim 1), a contact with mu gets mu (condim 3).
  No hidden extra friction: the controller commands point-contact forces along the surface
  normal (its rows are fixed in the surface's axes), which a frictionless surface supplies.
* Friction cones are elliptic with impratio 10: MuJoCo's default soft pyramidal friction lets a
  palm under a steady tangential load creep at ~9 mm/s.
* A floor plane catches falls, 5 cm below the lowest surface and below every robot collision
  geom at the posture (their bounding boxes), so that it touches nothing at the start (feet in the
  air behind kneeling shins).
* ``ground``: moving or compliant platforms under named contacts (:mod:`balance.sim.platforms`);
  their joints follow the robot's in qpos, the servos are the world's ``drives``.
* ``scene.table``: a heavy table on a slide joint the hands push (:mod:`balance.sim.table`).
* Loads: :class:`AttachedMass` bodies fixed to robot frames (a box in the hands has mass); a
  scene's loads are wrenches (:mod:`balance.sim.scene_loads`), applied by the harness.
* ``mass_scale``: every robot body's mass and inertia scaled (a scene's mass that differs from
  the model's, honoured in simulation).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from balance.exceptions import SimulationError
from balance.robots.profile import RobotProfile
from balance.robots.torque_motors import load_spec_with_torque_motors
from balance.sim.platforms import add_platform, platform_drives
from balance.sim.table import TablePlacement, add_table, place_table
from feasibility.spatial import matrix_to_quat_wxyz
from scenes.ground_block import SceneGround
from scenes.scene import Scene

__all__ = ["AttachedMass", "SoftGround", "World", "build_world"]

_SURFACE_MARGIN = 0.10
_SURFACE_HALF_THICKNESS = 0.02
_HAND_SPHERE = 0.01


@dataclass(frozen=True)
class SoftGround:
    """Soft contact for a surface: MuJoCo solref (timeconst [s], dampratio) and solimp."""

    timeconst: float = 0.03
    dampratio: float = 1.0
    solimp: tuple[float, float, float] = (0.5, 0.95, 0.02)


@dataclass(frozen=True)
class AttachedMass:
    """A body of `mass` [kg] fixed to robot contact frame `frame` at its origin (a carried box)."""

    frame: str
    mass: float
    half_size: tuple[float, float, float] = (0.05, 0.05, 0.05)


@dataclass
class World:
    """A compiled world.

    Attributes:
        model, data: MuJoCo model and data (qpos at the posture).
        surface_geoms: contact name -> geom id of its surface.
        timestep: [s].
        contact_bodies: contact name -> id of the robot body its frame is on (a simulated
            contact force is credited to the contact whose body it touches, so that a foot
            standing partly on a neighbour's surface is still counted as that foot).
        drives: drive(t, data) before each step (moving platforms' servos).
        table: the scene's table as built (its pads), or None.
    """

    model: mujoco.MjModel
    data: mujoco.MjData
    surface_geoms: dict[str, int] = field(default_factory=dict)
    timestep: float = 0.001
    contact_bodies: dict[str, int] = field(default_factory=dict)
    drives: tuple[Callable[[float, mujoco.MjData], None], ...] = ()
    table: TablePlacement | None = None

    def support_ids(self, names: Sequence[str]) -> tuple[np.ndarray, np.ndarray]:
        """Return the surface geom ids and robot body ids (-1: unknown) of contacts `names`."""
        return (np.array([self.surface_geoms[name] for name in names], dtype=int),
                np.array([self.contact_bodies.get(name, -1) for name in names], dtype=int))


def _surface_half_size(scene_contact) -> tuple[float, float]:
    outline = scene_contact.outline_in_contact_frame()
    half = np.max(np.abs(outline), axis=0) + _SURFACE_MARGIN
    return float(half[0]), float(half[1])


def _add_surface(spec: mujoco.MjSpec, contact, soft: SoftGround | None, *, padded: bool,
                 ground: SceneGround | None = None) -> None:
    transform = contact.transform_contact_to_world
    hx, hy = _surface_half_size(contact)
    if ground is None:
        geom = spec.worldbody.add_geom()
        geom.pos = transform.apply(np.array([[0.0, 0.0, -_SURFACE_HALF_THICKNESS]]))[0]
        geom.quat = matrix_to_quat_wxyz(transform.rotation)
    else:  # on its platform, at the body's origin
        geom = add_platform(spec, contact, ground, _SURFACE_HALF_THICKNESS).add_geom()
    geom.name = f"surface:{contact.name}"
    geom.type = mujoco.mjtGeom.mjGEOM_BOX
    geom.size = [hx, hy, _SURFACE_HALF_THICKNESS]
    friction = contact.friction
    geom.friction = [friction, 0.005, 0.0001]
    geom.priority = 2
    geom.condim = 3 if friction > 0 else 1
    geom.rgba = [0.55, 0.6, 0.65, 1.0]
    geom.contype = 2 if padded else 1  # explicit: some models' defaults disable collisions
    geom.conaffinity = geom.contype
    geom.group = 0
    if soft is not None:
        geom.solref = [soft.timeconst, soft.dampratio]
        geom.solimp = [*soft.solimp, 0.5, 2.0]


def _add_robot_pad(spec: mujoco.MjSpec, profile: RobotProfile, contact, frame_name: str
                   ) -> None:
    """A sphere (point contact) or a box with the contact's outline, touching the frame's plane."""
    frame = profile.frame(frame_name)
    pad = spec.body(frame.body).add_geom()
    pad.name = f"contact_pad:{contact.name}"
    to_body = frame.transform_frame_to_body
    if not contact.has_area:
        pad.type = mujoco.mjtGeom.mjGEOM_SPHERE
        pad.size = [_HAND_SPHERE, 0, 0]
        centre = np.zeros(2)
    else:
        outline = contact.outline_in_contact_frame()
        low, high = outline.min(axis=0), outline.max(axis=0)
        centre = 0.5 * (low + high)
        pad.type = mujoco.mjtGeom.mjGEOM_BOX
        pad.size = [*(0.5 * (high - low)), _HAND_SPHERE]
        pad.quat = matrix_to_quat_wxyz(to_body.rotation)
    pad.pos = to_body.apply(np.array([[centre[0], centre[1], _HAND_SPHERE]]))[0]
    pad.contype = 2
    pad.conaffinity = 2
    pad.density = 0.0


def _add_floor(spec: mujoco.MjSpec, height: float) -> None:
    floor = spec.worldbody.add_geom()
    floor.name = "floor"
    floor.type = mujoco.mjtGeom.mjGEOM_PLANE
    floor.size = [0, 0, 0.05]
    floor.pos = [0, 0, height]
    floor.rgba = [0.3, 0.35, 0.4, 1.0]
    floor.contype = 1
    floor.conaffinity = 1
    floor.group = 0


def _lower_floor_below_robot(model: mujoco.MjModel, data: mujoco.MjData, base_body: str
                             ) -> None:
    """Move the floor 5 cm below the robot's lowest collision geom (its bounding box) if higher."""
    robot = model.body_rootid[model.geom_bodyid] == model.body(base_body).id
    colliding = np.flatnonzero(robot & ((model.geom_contype != 0) | (model.geom_conaffinity != 0)))
    if colliding.size == 0:
        return
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
    centre, half = model.geom_aabb[colliding, :3], model.geom_aabb[colliding, 3:]
    corners = centre[:, None, :] + signs[None] * half[:, None, :]  # (g, 8, 3), geom frames
    rotations = data.geom_xmat[colliding].reshape(-1, 3, 3)
    heights = np.einsum("gj,gkj->gk", rotations[:, 2, :], corners) + data.geom_xpos[colliding, 2:3]
    lowest = float(heights.min())
    floor = model.geom("floor").id
    if model.geom_pos[floor, 2] > lowest - 0.05:
        model.geom_pos[floor, 2] = lowest - 0.05
        mujoco.mj_forward(model, data)


def _add_load(spec: mujoco.MjSpec, profile: RobotProfile, k: int, load: AttachedMass) -> None:
    frame = profile.frame(load.frame)
    body = spec.body(frame.body).add_body()
    body.name = f"load:{k}:{load.frame}"
    body.pos = list(frame.translation)
    body.mass = load.mass
    hx, hy, hz = load.half_size
    body.inertia = [load.mass * (hy**2 + hz**2) / 3, load.mass * (hx**2 + hz**2) / 3,
                    load.mass * (hx**2 + hy**2) / 3]
    body.explicitinertial = True
    box = body.add_geom()
    box.type = mujoco.mjtGeom.mjGEOM_BOX
    box.size = list(load.half_size)
    box.contype = 0
    box.conaffinity = 0
    box.density = 0.0
    box.rgba = [0.8, 0.5, 0.2, 1.0]


def build_world(scene: Scene, profile: RobotProfile, qpos: np.ndarray, *,
                frame_of: Mapping[str, str], soft: Mapping[str, SoftGround] | None = None,
                attached: Sequence[AttachedMass] = (), timestep: float = 0.001,
                mass_scale: float = 1.0, ground: Sequence[SceneGround] = (),
                load_robot: Callable[[Path], tuple[mujoco.MjSpec, dict[str, float]]]
                = load_spec_with_torque_motors) -> World:
    """Build the world of `scene` with the robot at `qpos`.

    Args:
        scene: contacts (surfaces are built under each) with friction.
        profile: the robot (model file, contact frames, geoms to enable).
        qpos: initial MuJoCo configuration (nq,), base quaternion (w, x, y, z).
        frame_of: contact name -> robot contact frame.
        soft: contact name -> soft surface parameters.
        attached: bodies fixed to robot frames (carried loads).
        timestep: simulator step [s].
        mass_scale: factor on every robot body's mass and inertia (a scene's own mass).
        ground: moving or compliant platforms under named contacts.
        load_robot: reads the robot file with its actuators (default: torque motors; the
            position-actuated variant:
            :func:`~balance.robots.position_servos.position_servo_loader`).

    Raises:
        SimulationError: the spec does not compile or names a missing geom.
    """
    soft = soft or {}
    spec, _ = load_robot(profile.model_path())
    spec.option.timestep = timestep
    # MuJoCo's soft friction creeps under a sustained tangential load (a palm on a table slid
    # 9 mm/s); elliptic cones with impratio 10 make friction nearly rigid.
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    spec.option.impratio = 10.0
    for name in profile.collision_geoms:
        robot_geom = spec.geom(name)
        if robot_geom is None:
            raise SimulationError(f"robot {profile.name!r} has no geom {name!r}")
        robot_geom.contype = 1
        robot_geom.conaffinity = 1
    lowest = np.inf
    platform = {g.contact: g for g in ground}
    for contact in scene.contacts:
        frame = profile.frame(frame_of[contact.name])
        padded = not contact.has_area or frame.needs_pad
        _add_surface(spec, contact, soft.get(contact.name), padded=padded,
                     ground=platform.get(contact.name))
        lowest = min(lowest, float(np.min(contact.outline_world()[:, 2])))
        if padded:
            _add_robot_pad(spec, profile, contact, frame_of[contact.name])
    _add_floor(spec, lowest - 0.05)
    for k, load in enumerate(attached):
        _add_load(spec, profile, k, load)
    if scene.table is not None:
        add_table(spec, scene, profile)
    try:
        model = spec.compile()
    except ValueError as exc:  # MuJoCo's compiler message
        raise SimulationError(f"the MuJoCo world of scene {scene.name!r} does not compile: "
                              f"{exc}") from exc
    if mass_scale != 1.0:
        robot = (model.body_rootid == model.body(profile.base_body).id) & np.array(
            [k > 0 and not model.body(k).name.startswith("load:") for k in range(model.nbody)])
        model.body_mass[robot] *= mass_scale
        model.body_inertia[robot] *= mass_scale
    data = mujoco.MjData(model)
    if mass_scale != 1.0:
        mujoco.mj_setConst(model, data)
    data.qpos[:len(qpos)] = qpos  # platform joints (after the robot's) start at rest
    data.qvel[:] = 0.0
    mujoco.mj_forward(model, data)
    table = None if scene.table is None else place_table(model, data, scene)
    _lower_floor_below_robot(model, data, profile.base_body)
    surfaces = {c.name: model.geom(f"surface:{c.name}").id for c in scene.contacts}
    bodies = {c.name: model.body(profile.frame(frame_of[c.name]).body).id for c in scene.contacts}
    return World(model, data, surfaces, timestep, bodies, platform_drives(model, tuple(ground)),
                 table)
