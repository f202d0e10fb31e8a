"""The base of the scene-contact family: what every support contact of a scene file has.

A scene contact is plain data (tuples, strings, floats; it compares by value and hashes) in SI
units and the world frame. Its kind (rectangle, point, polygon) is its class, one small module
each; every default (the friction pyramid, the rectangle model) is resolved when it is built,
and :meth:`SceneContact.to_contact` is the one conversion to the feasibility contact model.
Consumers ask the contact (:attr:`has_area`, :meth:`outline_in_contact_frame`,
:meth:`model_name`), never its ``kind`` tag, which exists for files and tables.
"""

import math
from abc import ABC, abstractmethod
from collections.abc import Iterator
from dataclasses import dataclass, field, fields
from functools import cached_property
from typing import Any, ClassVar, Literal

import numpy as np

from feasibility.contacts import Contact
from feasibility.contacts.friction_pyramid import PyramidSpec
from feasibility.spatial import Transform, quat_wxyz_to_matrix, rpy_to_matrix
from scenes.checks import UNIT_QUATERNION_TOLERANCE, fmt, fmt_list, vector_problems

__all__ = ["AXIS_SNAP", "DEFAULT_PYRAMID", "ContactKind", "SceneContact", "snap_rotation"]

ContactKind = Literal["rectangle", "point", "polygon"]
Vec3 = tuple[float, float, float]

DEFAULT_PYRAMID = PyramidSpec(kind="inner", edges=4)
"""The friction pyramid of a contact whose scene entry has no ``pyramid`` (the only place this
default is set): inscribed in the Coulomb cone, 4 edges, i.e. mu~ = mu / sqrt(2) as in (3.37)."""

AXIS_SNAP = 1e-7
"""Rotation-matrix entries this close to 0, 1 or -1 are snapped to it when a scene is read."""


def snap_rotation(rotation: np.ndarray) -> np.ndarray:
    """Snap near-axis-aligned entries of a rotation matrix, then re-orthonormalise (polar SVD)."""
    r = np.asarray(rotation, dtype=float).copy()
    for target in (0.0, 1.0, -1.0):
        r[np.abs(r - target) <= AXIS_SNAP] = target
    u, _, vt = np.linalg.svd(r)
    return u @ vt


@dataclass(frozen=True, kw_only=True)
class SceneContact(ABC):
    """One support contact of a scene; a subclass per kind adds the geometry.

    Attributes:
        name: unique name within the scene.
        position: contact-frame origin [m], world frame.
        quat_wxyz: orientation as a unit quaternion (w, x, y, z), or None when `rpy` is given.
        rpy: orientation as roll, pitch, yaw [rad] (R = Rz(y) Ry(p) Rx(r)), or None.
        friction: Coulomb coefficient mu (dimensionless, >= 0).
        pyramid: the friction pyramid.
        pyramid_is_default: True when the file gave no pyramid and :data:`DEFAULT_PYRAMID` is used.
        fmin: minimum normal force [N].
        fmax: maximum normal force [N], or None.
        link: robot body or site the contact belongs to, or None.
    """

    kind: ClassVar[ContactKind]
    """The ``type`` a scene file gives this kind (for files and tables, not for branching)."""
    has_area: ClassVar[bool]
    """True for a surface patch (rectangle, polygon), False for a point."""
    geometry_keys: ClassVar[tuple[str, ...]]
    """The scene-file keys that give this kind's geometry (e.g. size, extent)."""

    name: str
    position: Vec3
    quat_wxyz: tuple[float, float, float, float] | None = None
    rpy: Vec3 | None = None
    friction: float
    pyramid: PyramidSpec = DEFAULT_PYRAMID
    pyramid_is_default: bool = field(default=False, compare=False)
    fmin: float = 0.0
    fmax: float | None = None
    link: str | None = None

    @cached_property
    def transform_contact_to_world(self) -> Transform:
        """Pose of the contact frame: p_world = R p_contact + position (computed once).

        The quaternion is normalised, and rotation entries within ``AXIS_SNAP`` of 0 or ±1 are
        snapped (then re-orthonormalised): a typed right angle such as ``1.5707963`` means pi/2,
        and the 3e-8 it is off would otherwise make the polyhedra nearly degenerate.
        """
        if self.rpy is not None:
            rotation = rpy_to_matrix(self.rpy)
        else:
            quat = np.array(self.quat_wxyz if self.quat_wxyz is not None else (1, 0, 0, 0.0))
            rotation = quat_wxyz_to_matrix(quat / np.linalg.norm(quat))
        return Transform(snap_rotation(rotation), self.position)

    @abstractmethod
    def outline_in_contact_frame(self) -> np.ndarray:
        """Counter-clockwise outline [m] in the contact frame, shape (k, 2); (1, 2) for a point."""

    def outline_world(self) -> np.ndarray:
        """The outline's points [m] in the world frame, shape (k, 3) (contact-frame z = 0)."""
        local = self.outline_in_contact_frame()
        points = np.column_stack([local, np.zeros(local.shape[0])])
        return self.transform_contact_to_world.apply(points).reshape(-1, 3)

    def to_contact(self) -> Contact:
        """The feasibility contact (the one conversion of the scene model), built once.

        The contact is immutable and cached on this value, so scenes that share a contact (an
        edit changes one contact and keeps the others) share its polyhedra.

        Returns:
            A contact whose wrench sets are in the contact frame (face/span) or about the world
            origin in world axes (``wrench_cone()``), per the contacts API.

        Raises:
            InvalidInputError: when the contact model rejects the values.
        """
        return self._contact

    @cached_property
    def _contact(self) -> Contact:
        return self._build_contact()

    @abstractmethod
    def _build_contact(self) -> Contact:
        """Build this kind's feasibility contact."""

    def model_name(self) -> str | None:
        """The contact model's name where a kind has several (a rectangle's), else None."""
        return None

    @abstractmethod
    def geometry_data(self) -> dict[str, Any]:
        """This kind's geometry as scene-file keys (plain lists), for saving."""

    def common_fields(self) -> dict[str, Any]:
        """The fields every kind shares, by name (to rebuild the contact as another kind)."""
        return {f.name: getattr(self, f.name) for f in fields(SceneContact) if f.init}

    def problems(self, path: str) -> Iterator[tuple[str, str]]:
        """Yield every ``(field_path, problem)`` of this contact; `path` is e.g. ``contacts[2]``.

        This is the one place a scene contact's values are checked (friction included).
        """
        if not self.name:
            yield f"{path}.name", "must not be empty"
        yield from vector_problems(f"{path}.position", self.position, 3)
        yield from self._orientation_problems(path)
        yield from self.geometry_problems(path)
        if not self.friction >= 0 or not math.isfinite(self.friction):
            yield f"{path}.friction", f"must be >= 0, got {fmt(self.friction)}"
        if not self.fmin >= 0 or not math.isfinite(self.fmin):
            yield f"{path}.fmin", f"must be >= 0, got {fmt(self.fmin)}"
        if self.fmax is not None:
            if not self.fmax > 0 or not math.isfinite(self.fmax):
                yield f"{path}.fmax", f"must be > 0, got {fmt(self.fmax)}"
            elif self.fmax < self.fmin:
                yield (f"{path}.fmax",
                       f"must be >= fmin ({fmt(self.fmin)} N), got {fmt(self.fmax)}")

    @abstractmethod
    def geometry_problems(self, path: str) -> Iterator[tuple[str, str]]:
        """Yield the problems of this kind's geometry (and of its model)."""

    def _orientation_problems(self, path: str) -> Iterator[tuple[str, str]]:
        if self.quat_wxyz is not None and self.rpy is not None:
            yield f"{path}.rpy", "give either orientation (a quaternion) or rpy, not both"
            return
        if self.quat_wxyz is not None:
            quat = self.quat_wxyz
            if len(quat) != 4 or not all(math.isfinite(v) for v in quat):
                yield (f"{path}.orientation",
                       f"must be 4 finite numbers (w, x, y, z), got {fmt_list(quat)}")
                return
            norm = math.sqrt(sum(v * v for v in quat))
            if abs(norm - 1.0) > UNIT_QUATERNION_TOLERANCE:
                yield (f"{path}.orientation",
                       f"must be a unit quaternion (w, x, y, z), got norm {norm:.6g}")
        if self.rpy is not None:
            yield from vector_problems(f"{path}.rpy", self.rpy, 3)

    def _common_contact_arguments(self) -> dict[str, Any]:
        return {"friction": self.friction, "pyramid": self.pyramid, "fmin": self.fmin,
                "fmax": self.fmax}
