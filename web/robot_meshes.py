"""The robot's visual geometry for the viewer: MJCF/URDF geoms as trimesh meshes, posed by MuJoCo.

balance/ offers no mesh-in-posture helper, so this module loads the model with MuJoCo and
turns each visual geom (mesh, box, sphere, capsule, cylinder, ellipsoid) into a trimesh mesh in
its geom frame. :meth:`RobotMeshes.geom_poses` runs MuJoCo forward kinematics for a qpos and
returns each geom's pose in the world frame, so the viewer only moves existing handles. The
robot stands in the model's default pose (``qpos0``) until a posture is solved.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError, StancelabError

if TYPE_CHECKING:
    import trimesh

__all__ = ["GeomMesh", "RobotMeshCache", "RobotMeshes", "load_robot_meshes"]

_COLLISION_GROUP = 3  # Menagerie convention: group 3 holds collision-only geoms


@dataclass(frozen=True)
class GeomMesh:
    """One visual geom.

    Attributes:
        name: scene-tree-safe name.
        vertices: (k, 3) [m] in the geom frame.
        faces: (f, 3) vertex indices.
        color: RGB 0-255.
        geom_id: MuJoCo geom index.
    """

    name: str
    vertices: np.ndarray
    faces: np.ndarray
    color: tuple[int, int, int]
    geom_id: int


def _primitive(mujoco: object, geom_type: int, size: np.ndarray) -> trimesh.Trimesh | None:
    import trimesh  # 0.7 s: only when a robot is shown, not at the app's start

    types = mujoco.mjtGeom  # type: ignore[attr-defined]
    if geom_type == types.mjGEOM_BOX:
        return trimesh.creation.box(extents=2.0 * size[:3])
    if geom_type == types.mjGEOM_SPHERE:
        return trimesh.creation.icosphere(subdivisions=2, radius=size[0])
    if geom_type == types.mjGEOM_CAPSULE:
        return trimesh.creation.capsule(height=2.0 * size[1], radius=size[0], count=[12, 12])
    if geom_type == types.mjGEOM_CYLINDER:
        return trimesh.creation.cylinder(radius=size[0], height=2.0 * size[1], sections=16)
    if geom_type == types.mjGEOM_ELLIPSOID:
        sphere = trimesh.creation.icosphere(subdivisions=2, radius=1.0)
        sphere.apply_scale(size[:3])
        return sphere
    return None


class RobotMeshes:
    """A robot model's visual geoms and its MuJoCo forward kinematics.

    Args:
        model_path: MJCF file, or URDF (read as the simulator reads it, with a free root joint
            and its visual geoms, :func:`balance.robots.urdf_model.load_urdf_spec`).

    Raises:
        InvalidInputError: MuJoCo cannot load the file.
    """

    def __init__(self, model_path: Path) -> None:
        import mujoco

        self._mujoco = mujoco
        try:
            if model_path.suffix.lower() == ".urdf":
                from balance.robots.urdf_model import load_urdf_spec

                self.model = load_urdf_spec(model_path, visual=True).compile()
            else:
                self.model = mujoco.MjModel.from_xml_path(str(model_path))
        except (ValueError, mujoco.FatalError, OSError, StancelabError) as exc:  # MuJoCo's XML
            # and compile errors are ValueError; a URDF our loader refuses is a StancelabError
            raise InvalidInputError(f"robot file {model_path.name!r} cannot be loaded by "
                                    f"MuJoCo: {exc}") from exc
        self.data = mujoco.MjData(self.model)
        self.geoms = tuple(self._visual_geoms())

    def _visual_geoms(self) -> list[GeomMesh]:
        m, mujoco = self.model, self._mujoco
        out = []
        for gid in range(m.ngeom):
            if m.geom_group[gid] == _COLLISION_GROUP or m.geom_rgba[gid, 3] == 0:
                continue
            if m.geom_type[gid] == mujoco.mjtGeom.mjGEOM_MESH:
                mid = m.geom_dataid[gid]
                v0, nv = m.mesh_vertadr[mid], m.mesh_vertnum[mid]
                f0, nf = m.mesh_faceadr[mid], m.mesh_facenum[mid]
                vertices = np.array(m.mesh_vert[v0:v0 + nv], dtype=float)
                faces = np.array(m.mesh_face[f0:f0 + nf], dtype=np.int64)
            else:
                mesh = _primitive(mujoco, int(m.geom_type[gid]), m.geom_size[gid])
                if mesh is None:
                    continue
                vertices, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
            rgba = m.geom_rgba[gid]
            if m.geom_matid[gid] >= 0:
                rgba = m.mat_rgba[m.geom_matid[gid]]
            color = tuple(int(round(255 * float(c))) for c in rgba[:3])
            out.append(GeomMesh(f"g{gid}", vertices, faces, color, gid))  # type: ignore[arg-type]
        return out

    @property
    def qpos0(self) -> np.ndarray:
        """The model's default configuration (MuJoCo qpos order), shape (nq,)."""
        return np.array(self.model.qpos0, dtype=float)

    def geom_poses(self, qpos: npt.ArrayLike | None = None) -> list[tuple[np.ndarray, np.ndarray]]:
        """Forward kinematics: each visual geom's (position [m], quat (w, x, y, z)), world frame.

        Args:
            qpos: MuJoCo configuration, shape (nq,); the default pose when None.
        """
        q = self.qpos0 if qpos is None else np.asarray(qpos, dtype=float).ravel()
        if q.shape != (self.model.nq,):
            raise InvalidInputError(f"Expected qpos to have shape ({self.model.nq},) but got "
                                    f"{q.shape}")
        self.data.qpos[:] = q
        self._mujoco.mj_kinematics(self.model, self.data)
        poses = []
        quat = np.zeros(4)
        for geom in self.geoms:
            self._mujoco.mju_mat2Quat(quat, self.data.geom_xmat[geom.geom_id])
            poses.append((self.data.geom_xpos[geom.geom_id].copy(), quat.copy()))
        return poses


def load_robot_meshes(robot: str, *, base_dir: Path | None = None) -> RobotMeshes:
    """Load a built-in robot (name) or an MJCF or URDF path for drawing.

    Raises:
        InvalidInputError: unknown robot, missing file (or extra), or a MuJoCo error.
    """
    from scenes.robot_registry import resolve_robot

    return RobotMeshes(resolve_robot(robot, base_dir=base_dir))


class RobotMeshCache:
    """Robot meshes by robot name, loaded once per app and shared by its sessions.

    Forward kinematics uses one MjData per model, so :meth:`poses` serialises the calls.
    """

    def __init__(self) -> None:
        self._meshes: dict[str, RobotMeshes] = {}
        self._lock = threading.Lock()

    def get(self, robot: str) -> RobotMeshes:
        """Return (loading on first use) the meshes of `robot`.

        Raises:
            InvalidInputError: see :func:`load_robot_meshes`.
        """
        with self._lock:
            if robot not in self._meshes:
                self._meshes[robot] = load_robot_meshes(robot)
            return self._meshes[robot]

    def poses(self, meshes: RobotMeshes, qpos: npt.ArrayLike | None
              ) -> list[tuple[np.ndarray, np.ndarray]]:
        """Thread-safe :meth:`RobotMeshes.geom_poses`."""
        with self._lock:
            return meshes.geom_poses(qpos)
