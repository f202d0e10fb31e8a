"""Transform gizmos on contacts: dragging or rotating one becomes a :class:`MoveContact` edit.

Each contact's gizmo is the parent node ``/contacts/<name>`` of its patch, frame and friction
pyramid (see :mod:`web.scene_view`), so those move with it in the browser without a server
round trip; the server only recomputes the polygon.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from scenes.contacts import SceneContact
from web.edits import MoveContact

__all__ = [
    "GIZMO_SCALE",
    "add_contact_gizmo",
    "contact_node",
    "contact_quat_wxyz",
    "gizmo_edit",
    "set_gizmo_pose",
]

GIZMO_SCALE = 0.25
"""Size of a contact gizmo [m]."""


def contact_node(name: str) -> str:
    """Scene-tree path of a contact's gizmo (its drawn parts are children of it)."""
    return "/contacts/" + name.replace("/", "_").replace(" ", "_")


def gizmo_edit(name: str, position: Any, wxyz: Any) -> MoveContact:
    """The edit a gizmo pose (position [m], quat (w, x, y, z), world frame) stands for."""
    pos = np.asarray(position, dtype=float).ravel()
    quat = np.asarray(wxyz, dtype=float).ravel()
    return MoveContact(name, (float(pos[0]), float(pos[1]), float(pos[2])),
                       (float(quat[0]), float(quat[1]), float(quat[2]), float(quat[3])))


def contact_quat_wxyz(contact: SceneContact) -> np.ndarray:
    """The contact frame's orientation as a unit quaternion (w, x, y, z), world frame."""
    r = contact.transform_contact_to_world.rotation
    # Shepperd's method on the world rotation (w, x, y, z).
    trace = np.trace(r)
    if trace > 0:
        s = 2.0 * np.sqrt(1.0 + trace)
        q = [0.25 * s, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
    else:
        i = int(np.argmax(np.diag(r)))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k])
        q = [0.0, 0.0, 0.0, 0.0]
        q[0] = (r[k, j] - r[j, k]) / s
        q[1 + i] = 0.25 * s
        q[1 + j] = (r[j, i] + r[i, j]) / s
        q[1 + k] = (r[k, i] + r[i, k]) / s
    quat = np.array(q, dtype=float)
    return quat / np.linalg.norm(quat)


def set_gizmo_pose(handle: Any, contact: SceneContact) -> None:
    """Move a gizmo handle onto the contact's pose (property assignment, no re-creation)."""
    handle.position = np.array(contact.position, dtype=float)
    handle.wxyz = contact_quat_wxyz(contact)


def add_contact_gizmo(scene_api: Any, contact: SceneContact,
                      on_move: Callable[[MoveContact, str], None]) -> Any:
    """Add the transform controls of one contact.

    Args:
        scene_api: a Viser scene API (``client.scene``).
        contact: the contact whose pose the gizmo starts at.
        on_move: called with the edit and the drag phase ("start", "update", "end") on every
            gizmo update; it runs on Viser's callback threads.

    Returns:
        The ``TransformControlsHandle``.
    """
    handle = scene_api.add_transform_controls(contact_node(contact.name), scale=GIZMO_SCALE,
                                              depth_test=False)
    set_gizmo_pose(handle, contact)
    name = contact.name

    @handle.on_update
    def _(event: Any) -> None:
        if event.client is None:  # our own property assignment, not a user drag
            return
        phase = str(getattr(event, "phase", "update"))
        on_move(gizmo_edit(name, event.target.position, event.target.wxyz), phase)

    return handle
