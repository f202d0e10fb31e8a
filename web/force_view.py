"""Live per-contact forces: the minimum-norm wrench distribution (thesis 3.6), drawn as arrows.

While the user edits, the app solves the WDP with the ``"min_norm"`` objective
(:func:`feasibility.stance.solve_wrench_distribution`, an L1 proxy of the least-squares
distribution) at the scene's CoM, and shows each contact's force f_i [N] (world axes) as an
arrow from the contact point (:data:`FORCE_ARROW_SCALE` [m/N]) and as a line of numbers
(the normal component along the contact's z axis and the tangential magnitude).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from feasibility.exceptions import StancelabError
from feasibility.stance import solve_wrench_distribution
from feasibility.stance.stance import Stance
from scenes.scene import Scene

__all__ = ["FORCE_ARROW_SCALE", "FORCE_COLOR", "ContactForces", "ForceView",
           "contact_forces", "forces_markdown"]

FORCE_ARROW_SCALE = 0.002
"""Drawn length of a contact force arrow per newton [m/N]."""
FORCE_COLOR = (0, 150, 140)
"""RGB of the contact force arrows."""


@dataclass(frozen=True)
class ContactForces:
    """The minimum-norm distribution of one scene at its CoM.

    Attributes:
        names: contact names.
        points: contact positions [m], world frame, shape (n, 3).
        forces: f_i [N], world axes, shape (n, 3).
        normal: f_i . z_i [N] (z_i the contact normal), shape (n,).
        tangential: |f_i - (f_i . z_i) z_i| [N], shape (n,).
    """

    names: tuple[str, ...]
    points: np.ndarray
    forces: np.ndarray
    normal: np.ndarray
    tangential: np.ndarray


def contact_forces(scene: Scene, stance: Stance) -> ContactForces | str:
    """Solve the min-norm WDP at the CoM; the forces, or the one-line reason there are none."""
    if scene.com is None:
        return "no CoM"
    try:
        result = solve_wrench_distribution(stance, np.array(scene.com, dtype=float),
                                           objective="min_norm")
    except StancelabError as exc:
        return f"not computed: {exc}"
    if not result.feasible or result.wrenches is None:
        return "no distribution holds this CoM (infeasible)"
    forces = np.asarray(result.wrenches)[:, :3]
    normals = np.array([c.transform_contact_to_world.rotation[:, 2] for c in scene.contacts])
    normal = np.einsum("ij,ij->i", forces, normals)
    tangential = np.linalg.norm(forces - normal[:, None] * normals, axis=1)
    points = np.array([c.position for c in scene.contacts], dtype=float)
    return ContactForces(tuple(result.names), points, forces, normal, tangential)


def forces_markdown(forces: ContactForces | str) -> str:
    """The panel's lines: ``name: normal N, tangential N`` per contact."""
    if isinstance(forces, str):
        return f"**Contact forces (min-norm):** {forces}"
    lines = ["**Contact forces (min-norm):**"]
    lines += [f"{n}: normal {fn:.1f} N, tangential {ft:.1f} N"
              for n, fn, ft in zip(forces.names, forces.normal, forces.tangential, strict=True)]
    return "  \n".join(lines)


class ForceView:
    """The force arrows of one tab.

    Args:
        scene_api: the tab's Viser scene API.
    """

    def __init__(self, scene_api: Any) -> None:
        self.arrows = scene_api.add_arrows("/forces", np.zeros((1, 2, 3), np.float32),
                                           FORCE_COLOR, shaft_radius=0.008, head_radius=0.02,
                                           head_length=0.04, visible=False)

    def show(self, forces: ContactForces | str) -> None:
        """Draw the arrows (hidden when there is no distribution)."""
        if isinstance(forces, str) or not forces.names:
            self.arrows.visible = False
            return
        tips = forces.points + FORCE_ARROW_SCALE * forces.forces
        self.arrows.points = np.stack([forces.points, tips], axis=1).astype(np.float32)
        self.arrows.visible = True
