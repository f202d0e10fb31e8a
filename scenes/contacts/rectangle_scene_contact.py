"""A flat rectangular contact of a scene: bounds in the contact frame and its model (3.42)."""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, replace
from typing import Any, ClassVar, Literal

import numpy as np

from feasibility.contacts import RectangleContact
from scenes.checks import fmt, fmt_list
from scenes.contacts.scene_contact import ContactKind, SceneContact

__all__ = ["DEFAULT_RECTANGLE_MODEL", "RectangleModel", "RectangleSceneContact",
           "extent_of_size", "size_problem"]

RectangleModel = Literal["thesis", "corners"]
Bounds = tuple[float, float]

DEFAULT_RECTANGLE_MODEL: RectangleModel = "thesis"
"""The rectangle model when a scene gives none (the only place this default is set): the
thesis's two-edge rotational friction (3.42)."""


def size_problem(size: Sequence[float]) -> tuple[str, str] | None:
    """Return ``(key, problem)`` when `size` [m] is not two positive lengths, e.g. ``size[1]``."""
    if len(size) != 2:
        return "size", f"must have exactly 2 entries, got {len(size)}"
    for index, value in enumerate(size):
        if not value > 0 or not math.isfinite(value):
            return f"size[{index}]", f"must be > 0, got {fmt(value)}"
    return None


def extent_of_size(size: Sequence[float]) -> tuple[Bounds, Bounds]:
    """The bounds ((-l/2, l/2), (-w/2, w/2)) [m] of a rectangle (length l, width w) centred."""
    half_x, half_y = 0.5 * float(size[0]), 0.5 * float(size[1])
    return (-half_x, half_x), (-half_y, half_y)


@dataclass(frozen=True, kw_only=True)
class RectangleSceneContact(SceneContact):
    """A rectangle [x_min, x_max] x [y_min, y_max] in the contact frame (x the long side).

    Attributes:
        extent_x: (x_min, x_max) [m], contact frame.
        extent_y: (y_min, y_max) [m], contact frame.
        model: "thesis" (11 rows with two-edge rotational friction, (3.42)) or "corners" (a
            pyramid at each corner, Caron et al. 2015); resolved from the default when loaded.
    """

    kind: ClassVar[ContactKind] = "rectangle"
    has_area: ClassVar[bool] = True
    geometry_keys: ClassVar[tuple[str, ...]] = ("size", "extent", "model")

    extent_x: Bounds
    extent_y: Bounds
    model: RectangleModel = DEFAULT_RECTANGLE_MODEL

    @classmethod
    def centred(cls, *, size: Sequence[float], **fields: Any) -> RectangleSceneContact:
        """A rectangle of `size` (length along x, width along y) [m] centred on the frame."""
        extent_x, extent_y = extent_of_size(size)
        return cls(extent_x=extent_x, extent_y=extent_y, **fields)

    @property
    def rectangle_extent(self) -> tuple[Bounds, Bounds]:
        """((x_min, x_max), (y_min, y_max)) [m] in the contact frame."""
        return self.extent_x, self.extent_y

    @property
    def size(self) -> tuple[float, float]:
        """(length along x, width along y) [m]."""
        return (self.extent_x[1] - self.extent_x[0], self.extent_y[1] - self.extent_y[0])

    @property
    def is_centred(self) -> bool:
        """True when the frame origin is the rectangle's centre (a file then gives its size)."""
        return self.extent_x[0] == -self.extent_x[1] and self.extent_y[0] == -self.extent_y[1]

    def with_extent(self, extent_x: Bounds, extent_y: Bounds) -> RectangleSceneContact:
        """A copy with other bounds [m], contact frame."""
        return replace(self, extent_x=extent_x, extent_y=extent_y)

    def outline_in_contact_frame(self) -> np.ndarray:
        """The four corners [m], contact frame, counter-clockwise from (x_min, y_min)."""
        (x0, x1), (y0, y1) = self.extent_x, self.extent_y
        return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=float)

    def _build_contact(self) -> RectangleContact:
        """The feasibility :class:`RectangleContact` (see :meth:`SceneContact.to_contact`)."""
        return RectangleContact(self.name, self.transform_contact_to_world,
                                extent_x=self.extent_x, extent_y=self.extent_y, model=self.model,
                                **self._common_contact_arguments())

    def model_name(self) -> str:
        """The rectangle model, "thesis" or "corners"."""
        return self.model

    def geometry_data(self) -> dict[str, Any]:
        """``size`` when centred, else ``extent``; and the model."""
        if self.is_centred:
            data: dict[str, Any] = {"size": list(self.size)}
        else:
            data = {"extent": {"x": list(self.extent_x), "y": list(self.extent_y)}}
        return {**data, "model": self.model}

    def geometry_problems(self, path: str) -> Iterator[tuple[str, str]]:
        """Bounds must be finite with min < max; the thesis model needs a 4-edge pyramid."""
        for axis, bounds in (("x", self.extent_x), ("y", self.extent_y)):
            if len(bounds) != 2 or not all(math.isfinite(v) for v in bounds):
                yield f"{path}.extent.{axis}", f"must be [min, max], got {fmt_list(bounds)}"
            elif not bounds[0] < bounds[1]:
                yield (f"{path}.extent.{axis}",
                       f"must be [min, max] with min < max, got {fmt_list(bounds)}")
        if self.model not in ("thesis", "corners"):
            yield f"{path}.model", f"must be thesis or corners, got {self.model!r}"
        elif self.model == "thesis" and self.pyramid.edges != 4:
            yield (f"{path}.pyramid.edges", "the thesis rectangle model (3.42) needs 4 edges, "
                   f"got {self.pyramid.edges} (use model: corners)")
