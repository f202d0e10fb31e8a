"""A convex polygonal contact of a scene: a friction pyramid at each vertex (thesis 3.4)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from feasibility.contacts import PolygonContact
from scenes.checks import polygon_problem
from scenes.contacts.scene_contact import ContactKind, SceneContact

__all__ = ["PolygonSceneContact"]


@dataclass(frozen=True, kw_only=True)
class PolygonSceneContact(SceneContact):
    """A strictly convex polygon in the contact frame.

    Attributes:
        vertices: ((x, y), ...) [m], contact frame, counter-clockwise seen from the normal.
    """

    kind: ClassVar[ContactKind] = "polygon"
    has_area: ClassVar[bool] = True
    geometry_keys: ClassVar[tuple[str, ...]] = ("vertices",)

    vertices: tuple[tuple[float, float], ...]

    def outline_in_contact_frame(self) -> np.ndarray:
        """The vertices [m], contact frame, shape (k, 2), counter-clockwise."""
        return np.array(self.vertices, dtype=float)

    def _build_contact(self) -> PolygonContact:
        """The feasibility :class:`PolygonContact` (see :meth:`SceneContact.to_contact`)."""
        return PolygonContact(self.name, self.transform_contact_to_world, vertices=self.vertices,
                              **self._common_contact_arguments())

    def geometry_data(self) -> dict[str, Any]:
        """The vertices as a list of [x, y] pairs."""
        return {"vertices": [list(v) for v in self.vertices]}

    def geometry_problems(self, path: str) -> Iterator[tuple[str, str]]:
        """The vertices must form a strictly convex counter-clockwise polygon."""
        problem = polygon_problem(self.vertices)
        if problem is not None:
            yield f"{path}.vertices", problem
