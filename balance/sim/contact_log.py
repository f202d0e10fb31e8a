"""Measured support wrenches from MuJoCo's contacts: one step, or a whole run logged at once.

A MuJoCo contact between a scene surface and the robot is credited to the support whose robot
body it touches (`World.contact_bodies`); only when that body carries no support, or several, to
the support the surface belongs to. (Surfaces extend past their contacts, so a wide foot can
stand partly on its neighbour's surface.) Forces are (normal, tangent 1, tangent 2) in each
contact's frame, as ``mj_contactForce`` gives them; with elliptic cones (the worlds Stancelab
builds) they are the contacts' constraint forces in ``efc_force`` themselves.

:class:`ContactLog` copies the few contact arrays of each step and computes every step's
wrenches in one vectorised pass after the run, instead of about 45 numpy calls per step
(timings: bench/README.md).
"""

from __future__ import annotations

import mujoco
import numpy as np

__all__ = ["ContactLog", "contact_forces_local", "support_wrenches"]


def _efc_forces(efc_force: np.ndarray, address: np.ndarray, dim: np.ndarray) -> np.ndarray:
    """Return the contact-frame forces (k, 3) [N] of elliptic-cone contacts from efc_force."""
    forces = np.zeros((address.shape[0], 3))
    active = address >= 0  # excluded contacts carry no force
    forces[active, 0] = efc_force[address[active]]
    frictional = active & (dim >= 3)
    tangential = address[frictional]
    forces[frictional, 1] = efc_force[tangential + 1]
    forces[frictional, 2] = efc_force[tangential + 2]
    return forces


def contact_forces_local(model: mujoco.MjModel, data: mujoco.MjData,
                         rows: np.ndarray) -> np.ndarray:
    """Return the forces (k, 3) [N] of MuJoCo contacts `rows` in their contact frames.

    (normal, tangent 1, tangent 2), as ``mj_contactForce`` gives them. With elliptic cones these
    are read from ``efc_force`` in one array expression; pyramidal cones go through
    ``mj_contactForce``.
    """
    if model.opt.cone != mujoco.mjtCone.mjCONE_ELLIPTIC:
        forces = np.zeros((rows.shape[0], 3))
        local = np.zeros(6)
        for k, c in enumerate(rows.tolist()):
            mujoco.mj_contactForce(model, data, c, local)
            forces[k] = local[:3]
        return forces
    return _efc_forces(data.efc_force, data.contact.efc_address[rows], data.contact.dim[rows])


def support_wrenches(model: mujoco.MjModel, support_ids: tuple[np.ndarray, np.ndarray],
                     contacts: dict[str, np.ndarray], points: np.ndarray) -> np.ndarray:
    """Return the wrenches (T, psi_sup, 6) [N, N·m] the surfaces apply to each support.

    Args:
        model: the compiled model (geom bodies).
        support_ids: ``world.support_ids(names)``: surface geom ids and robot body ids.
        contacts: contact rows of T steps: ``step`` (N,) int, ``geom1``, ``geom2`` (N,),
            ``frame`` (N, 9) (rows: the contact axes), ``pos`` (N, 3) [m] and ``force``
            (N, 3) [N] in the contact frame.
        points: (T, psi_sup, 3) [m] the support frames' origins at each step.

    World axes, about each step's `points`.
    """
    geoms, bodies = support_ids
    out = np.zeros((points.shape[0], geoms.shape[0], 6))
    geom1, geom2 = contacts["geom1"], contacts["geom2"]
    first = geom1[:, None] == geoms[None, :]  # the surface is geom1: force on geom2 is +f
    second = geom2[:, None] == geoms[None, :]
    hit = first.any(axis=1) | second.any(axis=1)
    if not hit.any():
        return out
    rows = np.flatnonzero(hit)
    first, second = first[rows], second[rows]
    on_geom1 = first.any(axis=1)
    sign = np.where(on_geom1, 1.0, -1.0)
    robot_body = model.geom_bodyid[np.where(on_geom1, geom2[rows], geom1[rows])]
    by_body = robot_body[:, None] == bodies[None, :]
    unique = by_body.sum(axis=1) == 1
    owner = np.where(unique[:, None], by_body, first | second).astype(float)  # (k, psi_sup)
    frames = contacts["frame"][rows].reshape(-1, 3, 3)
    f = sign[:, None] * np.einsum("kij,ki->kj", frames, contacts["force"][rows])
    step = contacts["step"][rows]
    r = contacts["pos"][rows] - np.einsum("ki,kij->kj", owner, points[step])
    torque = np.empty_like(f)
    torque[:, 0] = r[:, 1] * f[:, 2] - r[:, 2] * f[:, 1]
    torque[:, 1] = r[:, 2] * f[:, 0] - r[:, 0] * f[:, 2]
    torque[:, 2] = r[:, 0] * f[:, 1] - r[:, 1] * f[:, 0]
    wrench = np.concatenate([f, torque], axis=1)  # (k, 6)
    np.add.at(out, step, owner[:, :, None] * wrench[:, None, :])
    return out


class ContactLog:
    """The contact arrays of every step of a run, for :func:`support_wrenches` at the end.

    Args:
        model: the compiled model (its cone type decides what is kept).
    """

    _FIELDS = ("geom1", "geom2", "frame", "pos")

    def __init__(self, model: mujoco.MjModel) -> None:
        self.model = model
        self._elliptic = model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
        self._steps: list[int] = []
        self._records: list[tuple[np.ndarray, ...]] = []

    def record(self, step: int, data: mujoco.MjData) -> None:
        """Copy step `step`'s contacts (after ``mj_step``: the forces of that step)."""
        if data.ncon == 0:
            return
        con = data.contact
        if self._elliptic:  # efc_force with the addresses; the forces are read at the end
            forces = (con.efc_address.copy(), con.dim.copy(), data.efc_force.copy())
        else:
            forces = (contact_forces_local(self.model, data, np.arange(data.ncon)),)
        self._steps.append(step)
        self._records.append((con.geom1.copy(), con.geom2.copy(), con.frame.copy(),
                              con.pos.copy(), *forces))

    def contacts(self) -> dict[str, np.ndarray]:
        """Return the logged contact rows (the `contacts` of :func:`support_wrenches`)."""
        if not self._records:
            return {"step": np.zeros(0, dtype=int), "geom1": np.zeros(0, dtype=int),
                    "geom2": np.zeros(0, dtype=int), "frame": np.zeros((0, 9)),
                    "pos": np.zeros((0, 3)), "force": np.zeros((0, 3))}
        columns = list(zip(*self._records, strict=True))
        counts = np.array([g.shape[0] for g in columns[0]])
        rows = {name: np.concatenate(columns[k]) for k, name in enumerate(self._FIELDS)}
        rows["step"] = np.repeat(np.array(self._steps), counts)
        if self._elliptic:
            efc = columns[6]
            offsets = np.concatenate([[0], np.cumsum([e.shape[0] for e in efc])[:-1]])
            address = np.concatenate(columns[4])
            address = np.where(address >= 0, address + np.repeat(offsets, counts), -1)
            rows["force"] = _efc_forces(np.concatenate(efc), address, np.concatenate(columns[5]))
        else:
            rows["force"] = np.concatenate(columns[4])
        return rows

    def wrenches(self, support_ids: tuple[np.ndarray, np.ndarray],
                 points: np.ndarray) -> np.ndarray:
        """Return every step's support wrenches (T, psi_sup, 6), `points` (T, psi_sup, 3)."""
        return support_wrenches(self.model, support_ids, self.contacts(), points)
