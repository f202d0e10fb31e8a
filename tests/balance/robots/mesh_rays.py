"""Ray casts on a robot body's mesh: where a frame sits on the robot's surface."""

from __future__ import annotations

import mujoco
import numpy as np

__all__ = ["last_exit", "mesh_triangles_in_body"]


def mesh_triangles_in_body(model: mujoco.MjModel, body: str, mesh: str) -> np.ndarray:
    """Return the triangles (n, 3, 3) [m] of the geom of `body` that uses `mesh`, body frame."""
    body_id = model.body(body).id
    mesh_id = model.mesh(mesh).id
    for g in range(model.ngeom):
        if model.geom_bodyid[g] == body_id and model.geom_dataid[g] == mesh_id:
            start, count = model.mesh_vertadr[mesh_id], model.mesh_vertnum[mesh_id]
            vertices = model.mesh_vert[start:start + count].astype(float)
            rotation = np.zeros(9)
            mujoco.mju_quat2Mat(rotation, model.geom_quat[g])
            vertices = vertices @ rotation.reshape(3, 3).T + model.geom_pos[g]
            first, faces = model.mesh_faceadr[mesh_id], model.mesh_facenum[mesh_id]
            return vertices[model.mesh_face[first:first + faces]]
    raise AssertionError(f"{body} has no geom with mesh {mesh}")


def last_exit(triangles: np.ndarray, origin: np.ndarray, direction: np.ndarray
               ) -> tuple[float, np.ndarray]:
    """Moller-Trumbore: distance along the ray to the farthest triangle (where the ray leaves
    the mesh for good) and that triangle's unit normal."""
    v0 = triangles[:, 0]
    e1, e2 = triangles[:, 1] - v0, triangles[:, 2] - v0
    p = np.cross(direction, e2)
    det = np.einsum("ij,ij->i", e1, p)
    ok = np.abs(det) > 1e-14
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = origin - v0
    u = np.einsum("ij,ij->i", s, p) * inv
    q = np.cross(s, e1)
    v = q @ direction * inv
    t = np.einsum("ij,ij->i", q, e2) * inv
    hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
    assert hit.any(), "the ray leaves the mesh nowhere"
    k = np.flatnonzero(hit)[np.argmax(t[hit])]
    normal = np.cross(e1[k], e2[k])
    return float(t[k]), normal / np.linalg.norm(normal)
