"""A point contact of a scene: a friction pyramid at one point, or a normal force (3.43-3.44)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from feasibility.contacts import PointContact
from scenes.contacts.scene_contact import ContactKind, SceneContact

__all__ = ["PointSceneContact"]


@dataclass(frozen=True, kw_only=True)
class PointSceneContact(SceneContact):
    """A contact at the frame origin; friction 0 means a normal force only (3.44)."""

    kind: ClassVar[ContactKind] = "point"
    has_area: ClassVar[bool] = False
    geometry_keys: ClassVar[tuple[str, ...]] = ()

    def outline_in_contact_frame(self) -> np.ndarray:
        """The point itself, shape (1, 2) [m], contact frame."""
        return np.zeros((1, 2))

    def _build_contact(self) -> PointContact:
        """The feasibility :class:`PointContact` (see :meth:`SceneContact.to_contact`)."""
        return PointContact(self.name, self.transform_contact_to_world,
                            **self._common_contact_arguments())

    def geometry_data(self) -> dict[str, Any]:
        """A point has no geometry keys."""
        return {}

    def geometry_problems(self, path: str) -> Iterator[tuple[str, str]]:
        """A point has no geometry to check."""
        return iter(())
