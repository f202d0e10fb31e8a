"""Warnings (not errors) for values that are valid but almost surely mistakes.

A CoM below every contact, a contact very far from the others, a contact patch larger than
a room: the scene rules accept them (they are physically meaningful), the app says so.
"""

from __future__ import annotations

import numpy as np

from scenes.scene import Scene

__all__ = ["FAR_CONTACT", "LARGE_PATCH", "plausibility_warnings"]

FAR_CONTACT = 20.0
"""Distance [m] from the contacts' median position beyond which a contact is suspicious."""
LARGE_PATCH = 5.0
"""Patch extent [m] (longest outline chord) beyond which a contact is suspicious."""


def plausibility_warnings(scene: Scene) -> list[str]:
    """One line per suspicious value of `scene` (world frame, metres)."""
    out: list[str] = []
    positions = np.array([c.position for c in scene.contacts], dtype=float)
    if scene.com is not None and scene.com[2] < positions[:, 2].min():
        out.append(f"the CoM (z = {scene.com[2]:g} m) is below every contact (lowest z = "
                   f"{positions[:, 2].min():g} m)")
    centre = np.median(positions, axis=0)
    for contact, position in zip(scene.contacts, positions, strict=True):
        distance = float(np.linalg.norm(position - centre))
        if distance > FAR_CONTACT:
            out.append(f"{contact.name} is {distance:.4g} m from the other contacts")
        outline = contact.outline_in_contact_frame()
        extent = float(np.ptp(outline, axis=0).max()) if outline.shape[0] > 1 else 0.0
        if extent > LARGE_PATCH:
            out.append(f"{contact.name} is {extent:.4g} m across")
    if scene.com is not None and len(scene.contacts) and float(
            np.linalg.norm(np.array(scene.com) - centre)) > FAR_CONTACT:
        out.append("the CoM is more than 20 m from the contacts")
    return out
