"""A URDF humanoid as a MuJoCo spec: absolute mesh paths, a free joint, Pinocchio's joint order.

MuJoCo's URDF parser fixes the root link to the world, strips mesh directories and orders a link's
children as their ``<joint>`` elements appear in the file; Pinocchio (urdfdom) orders them by joint
name and takes the root as floating with ``JointModelFreeFlyer``. :func:`load_urdf_spec` makes the
two agree:

* ``package://PKG/...`` mesh URIs become absolute paths (PKG is the nearest ancestor folder of the
  URDF named PKG, or a folder PKG beside one); nothing is downloaded.
* Meshes in a format MuJoCo cannot read (anything but .stl, .obj, .msh) are converted once with
  trimesh into ``mesh_cache_dir()`` (``$STANCELAB_CACHE`` or ``~/.cache/stancelab``, then
  ``meshes/``), named by a hash of the source file's path and modification time.
* ``<joint>`` elements are sorted by name, so both models number the joints alike (checked against
  Pinocchio's order; a mismatch raises).
* Visual geoms are dropped unless asked for (drawing); fixed links are fused into their parents
  (MuJoCo's ``fusestatic``), so contact frames must be on links that a movable joint carries.
* Robot geoms collide with the world only (``contype`` 1, ``conaffinity`` 0): URDF collision
  meshes are coarse hulls that overlap at the joints (Talos's thighs and hips, 9 cm deep), and
  MuJoCo excludes only parent-child pairs.
* The root body gets a free joint, and stands (``qpos0``) with its lowest collision point at z = 0
  in the zero configuration; every other joint keeps the URDF's ``effort`` as MuJoCo's
  ``actuatorfrcrange``, which :mod:`balance.robots.torque_motors` turns into a motor.
"""

from __future__ import annotations

import hashlib
import os
import xml.etree.ElementTree as ET
from pathlib import Path

import mujoco
import numpy as np

from balance.exceptions import RobotModelError

__all__ = ["load_urdf_spec", "mesh_cache_dir", "pinocchio_joint_order", "urdf_for_mujoco"]

_MUJOCO_MESH_SUFFIXES = (".stl", ".obj", ".msh")
_PACKAGE = "package://"
_COLLISION_GROUP = 3
_ROOT_HEIGHT: dict[tuple[str, int], float] = {}  # (URDF path, mtime) -> qpos0 base height [m]


def mesh_cache_dir() -> Path:
    """Return the folder of converted meshes (``$STANCELAB_CACHE/meshes``, else ~/.cache)."""
    root = os.environ.get("STANCELAB_CACHE")
    base = Path(root) if root else Path.home() / ".cache" / "stancelab"
    return base / "meshes"


def _package_root(urdf: Path, package: str) -> Path:
    for ancestor in urdf.resolve().parents:
        if ancestor.name == package:
            return ancestor
        if (ancestor / package).is_dir():
            return ancestor / package
    raise RobotModelError(f"robot file {urdf.name!r}: mesh package {package!r} is not a folder "
                          "above or beside the URDF")


def _mesh_file(urdf: Path, uri: str) -> Path:
    if uri.startswith(_PACKAGE):
        package, _, rest = uri[len(_PACKAGE):].partition("/")
        path = _package_root(urdf, package) / rest
    elif uri.startswith("file://"):
        path = Path(uri[len("file://"):])
    else:
        path = Path(uri) if Path(uri).is_absolute() else urdf.parent / uri
    if not path.is_file():
        raise RobotModelError(f"robot file {urdf.name!r}: mesh {uri!r} not found (looked at "
                              f"{path})")
    return path


def _readable_mesh(path: Path) -> Path:
    """Return `path`, or its STL conversion in :func:`mesh_cache_dir` (written once)."""
    if path.suffix.lower() in _MUJOCO_MESH_SUFFIXES:
        return path
    stamp = f"{path.resolve()}:{path.stat().st_mtime_ns}".encode()
    target = mesh_cache_dir() / f"{path.stem}-{hashlib.sha256(stamp).hexdigest()[:16]}.stl"
    if not target.is_file():
        import trimesh

        try:
            mesh = trimesh.load(path, force="mesh")
        except (ValueError, KeyError, IndexError, TypeError, NotImplementedError,
                OSError) as exc:  # what trimesh's loaders raise on a bad or unknown file
            raise RobotModelError(f"mesh {path} cannot be converted to STL: {exc}") from exc
        target.parent.mkdir(parents=True, exist_ok=True)
        partial = target.with_suffix(f".{os.getpid()}.tmp")
        mesh.export(partial, file_type="stl")
        partial.replace(target)
    return target


def urdf_for_mujoco(urdf: Path, *, visual: bool = False) -> str:
    """Return the URDF text MuJoCo parses: absolute (converted) meshes, joints sorted by name.

    Visual geoms are kept only when `visual`.

    Raises:
        RobotModelError: unreadable XML, no ``<robot>`` root, or a missing mesh.
    """
    try:
        root = ET.parse(urdf).getroot()
    except (ET.ParseError, OSError) as exc:
        raise RobotModelError(f"cannot read robot model {urdf}: {exc}") from exc
    if root.tag != "robot":
        raise RobotModelError(f"robot file {urdf.name!r} is not a URDF (root <{root.tag}>)")
    for mesh in root.iter("mesh"):
        mesh.set("filename", str(_readable_mesh(_mesh_file(urdf, mesh.get("filename", "")))))
    for extension in root.findall("mujoco"):
        root.remove(extension)
    joints = root.findall("joint")
    for joint in joints:
        root.remove(joint)
    root.extend(sorted(joints, key=lambda joint: joint.get("name", "")))
    extension = ET.Element("mujoco")
    ET.SubElement(extension, "compiler", strippath="false",
                  discardvisual="false" if visual else "true",
                  fusestatic="true", balanceinertia="false")
    root.insert(0, extension)
    return ET.tostring(root, encoding="unicode")


def pinocchio_joint_order(urdf: Path) -> tuple[str, ...]:
    """Return the names of the URDF's movable joints in Pinocchio's order."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    return tuple(model.names[2:])


def _lowest_collision_point(spec: mujoco.MjSpec) -> float:
    """Return the lowest z [m] of the collision geoms at the zero configuration, root at 0.

    Mesh vertices and box corners count exactly, other primitives by their bounding sphere.
    """
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    lowest = np.inf
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    for g in np.flatnonzero(model.geom_group == _COLLISION_GROUP):
        rotation = data.geom_xmat[g].reshape(3, 3)
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
            mesh = model.geom_dataid[g]
            start, count = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
            points = model.mesh_vert[start:start + count]
        elif model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX:
            points = corners * model.geom_size[g]
        else:
            lowest = min(lowest, data.geom_xpos[g][2] - model.geom_rbound[g])
            continue
        lowest = min(lowest, float(np.min(data.geom_xpos[g][2] + points @ rotation[2])))
    return 0.0 if not np.isfinite(lowest) else float(lowest)


def load_urdf_spec(urdf: Path, *, visual: bool = False) -> mujoco.MjSpec:
    """Return the MuJoCo spec of a URDF humanoid with a free joint on its root link.

    Collision geoms go to group 3 (the Menagerie's collision-only group); with `visual`, the
    URDF's visual geoms (group 1, colliding with nothing) are kept for drawing.

    Raises:
        RobotModelError: the URDF does not parse, has several root links, or MuJoCo's joint
            order differs from Pinocchio's.
    """
    try:
        spec = mujoco.MjSpec.from_string(urdf_for_mujoco(urdf, visual=visual))
    except ValueError as exc:  # MuJoCo's parser message
        raise RobotModelError(f"cannot read robot model {urdf}: {exc}") from exc
    roots = [body for body in spec.worldbody.bodies]
    if len(roots) != 1:
        raise RobotModelError(f"robot file {urdf.name!r} has {len(roots)} root links, not one")
    for geom in spec.geoms:
        if geom.contype or geom.conaffinity:  # a collision geom (visual ones have 0 and 0)
            geom.contype = 1
            geom.conaffinity = 0
            geom.group = _COLLISION_GROUP
    free = roots[0].add_freejoint()
    free.name = "root_joint"
    stamp = (str(urdf.resolve()), urdf.stat().st_mtime_ns)
    if stamp not in _ROOT_HEIGHT:
        _ROOT_HEIGHT[stamp] = -_lowest_collision_point(spec.copy())
    roots[0].pos = [0.0, 0.0, _ROOT_HEIGHT[stamp]]
    order = tuple(joint.name for joint in spec.joints if joint.type != mujoco.mjtJoint.mjJNT_FREE)
    expected = pinocchio_joint_order(urdf)
    if order != expected:
        raise RobotModelError(f"robot file {urdf.name!r}: MuJoCo orders the joints {order}, "
                              f"Pinocchio {expected}")
    return spec
