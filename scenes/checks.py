"""Cross-field rules of a scene: what one field alone cannot say.

Each rule yields ``(field_path, problem)`` pairs such as ``("contacts[2].fmax", "must be >= fmin
(50 N), got 20")``; :func:`check_scene` raises the first as a :class:`SceneError`. The per-field
types and ranges are checked before, by the pydantic models of :mod:`scenes.schema`.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from typing import TYPE_CHECKING

import numpy as np

from scenes.exceptions import SceneError

if TYPE_CHECKING:
    from scenes.scene import Scene, SceneContact

__all__ = [
    "UNIT_QUATERNION_TOLERANCE",
    "check_scene",
    "polygon_problem",
    "scene_problems",
]

UNIT_QUATERNION_TOLERANCE = 1e-3
"""Largest accepted | |q| - 1 | of a scene quaternion (dimensionless). Hand-typed values such as
(0.7071, 0, 0, 0.7071) pass; the quaternion is then normalised exactly."""

_GEOMETRY_FIELDS = {
    "rectangle": ("size", "extent"),
    "point": (),
    "polygon": ("vertices",),
}


def _fmt(value: float) -> str:
    return f"{value:g}"


def _list(values: Sequence[float]) -> str:
    return "[" + ", ".join(_fmt(v) for v in values) + "]"


def check_scene(scene: Scene) -> None:
    """Raise the first broken cross-field rule of `scene`.

    Raises:
        SceneError: naming ``scene.file``, the field path and the problem.
    """
    first = next(scene_problems(scene), None)
    if first is not None:
        raise SceneError(scene.file, *first)


def scene_problems(scene: Scene) -> Iterator[tuple[str, str]]:
    """Yield every ``(field_path, problem)`` of `scene`, in document order."""
    if not scene.name:
        yield "name", "must not be empty"
    if not scene.mass > 0 or not math.isfinite(scene.mass):
        yield "mass", f"must be > 0, got {_fmt(scene.mass)}"
    if scene.com is not None:
        yield from _vector_problems("com", scene.com, 3)
    gravity = scene.gravity
    if len(gravity) != 3 or abs(gravity[0]) > 0 or abs(gravity[1]) > 0 or not gravity[2] < 0:
        yield "gravity", f"must point along -z (world z is up), got {_list(gravity)}"
    if not scene.contacts:
        yield "contacts", "needs at least one contact"
    for index, contact in enumerate(scene.contacts):
        yield from contact_problems(contact, f"contacts[{index}]")
    yield from _duplicate_names([c.name for c in scene.contacts], "contacts", "contact")
    for index, load in enumerate(scene.loads):
        yield from _vector_problems(f"loads[{index}].point", load.point, 3)
        yield from _vector_problems(f"loads[{index}].wrench", load.wrench, 6)
    yield from _duplicate_names([ld.name for ld in scene.loads], "loads", "load")


def _vector_problems(path: str, values: Sequence[float], length: int) -> Iterator[tuple[str, str]]:
    if len(values) != length:
        yield path, f"must have exactly {length} entries, got {len(values)}"
    elif not all(math.isfinite(v) for v in values):
        yield path, f"must be finite, got {_list(values)}"


def _duplicate_names(names: list[str], key: str, what: str) -> Iterator[tuple[str, str]]:
    first: dict[str, int] = {}
    for index, name in enumerate(names):
        if name in first:
            yield (f"{key}[{index}].name",
                   f"duplicate {what} name {name!r} (also {key}[{first[name]}])")
        else:
            first[name] = index


def contact_problems(contact: SceneContact, path: str) -> Iterator[tuple[str, str]]:
    """Yield the problems of one contact; `path` is its prefix, e.g. ``"contacts[2]"``."""
    if not contact.name:
        yield f"{path}.name", "must not be empty"
    yield from _vector_problems(f"{path}.position", contact.position, 3)
    yield from _orientation_problems(contact, path)
    yield from _geometry_problems(contact, path)
    if contact.model is not None and contact.type != "rectangle":
        yield f"{path}.model", f"only a rectangle takes a model, this contact is a {contact.type}"
    if contact.type == "rectangle" and (contact.model or _default_model()) == "thesis":
        if contact.pyramid.edges != 4:
            yield (f"{path}.pyramid.edges", "the thesis rectangle model (3.42) needs 4 edges, "
                   f"got {contact.pyramid.edges} (use model: corners)")
    if not contact.friction >= 0 or not math.isfinite(contact.friction):
        yield f"{path}.friction", f"must be >= 0, got {_fmt(contact.friction)}"
    if not contact.fmin >= 0 or not math.isfinite(contact.fmin):
        yield f"{path}.fmin", f"must be >= 0, got {_fmt(contact.fmin)}"
    if contact.fmax is not None:
        if not contact.fmax > 0 or not math.isfinite(contact.fmax):
            yield f"{path}.fmax", f"must be > 0, got {_fmt(contact.fmax)}"
        elif contact.fmax < contact.fmin:
            yield (f"{path}.fmax",
                   f"must be >= fmin ({_fmt(contact.fmin)} N), got {_fmt(contact.fmax)}")


def _default_model() -> str:
    from scenes.scene import DEFAULT_RECTANGLE_MODEL  # scene.py imports this module lazily

    return DEFAULT_RECTANGLE_MODEL


def _orientation_problems(contact: SceneContact, path: str) -> Iterator[tuple[str, str]]:
    if contact.quat_wxyz is not None and contact.rpy is not None:
        yield f"{path}.rpy", "give either orientation (a quaternion) or rpy, not both"
        return
    if contact.quat_wxyz is not None:
        quat = contact.quat_wxyz
        if len(quat) != 4 or not all(math.isfinite(v) for v in quat):
            yield f"{path}.orientation", f"must be 4 finite numbers (w, x, y, z), got {_list(quat)}"
            return
        norm = math.sqrt(sum(v * v for v in quat))
        if abs(norm - 1.0) > UNIT_QUATERNION_TOLERANCE:
            yield (f"{path}.orientation",
                   f"must be a unit quaternion (w, x, y, z), got norm {norm:.6g}")
    if contact.rpy is not None:
        yield from _vector_problems(f"{path}.rpy", contact.rpy, 3)


def _geometry_problems(contact: SceneContact, path: str) -> Iterator[tuple[str, str]]:
    given = {
        "size": contact.size is not None,
        "extent": contact.extent_x is not None or contact.extent_y is not None,
        "vertices": contact.vertices is not None,
    }
    allowed = _GEOMETRY_FIELDS[contact.type]
    for key, present in given.items():
        if present and key not in allowed:
            yield f"{path}.{key}", f"a {contact.type} contact takes no {key}"
            return
    if contact.type == "rectangle":
        if given["size"] and given["extent"]:
            yield f"{path}.extent", "give either size or extent, not both"
        elif not (given["size"] or given["extent"]):
            yield path, "a rectangle needs size: [length, width] or extent: {x: [..], y: [..]}"
        elif contact.size is not None:
            yield from _size_problems(contact.size, f"{path}.size")
        else:
            for axis, bounds in (("x", contact.extent_x), ("y", contact.extent_y)):
                yield from _bounds_problems(bounds, f"{path}.extent.{axis}")
    elif contact.type == "polygon":
        if contact.vertices is None:
            yield path, "a polygon needs vertices: [[x, y], ...] in the contact frame"
            return
        problem = polygon_problem(contact.vertices)
        if problem is not None:
            yield f"{path}.vertices", problem


def _size_problems(size: Sequence[float], path: str) -> Iterator[tuple[str, str]]:
    if len(size) != 2:
        yield path, f"must have exactly 2 entries, got {len(size)}"
        return
    for index, value in enumerate(size):
        if not value > 0 or not math.isfinite(value):
            yield f"{path}[{index}]", f"must be > 0, got {_fmt(value)}"
            return


def _bounds_problems(bounds: Sequence[float] | None, path: str) -> Iterator[tuple[str, str]]:
    if bounds is None:
        yield path, "is missing"
    elif len(bounds) != 2 or not all(math.isfinite(v) for v in bounds):
        yield path, f"must be [min, max], got {_list(bounds)}"
    elif not bounds[0] < bounds[1]:
        yield path, f"must be [min, max] with min < max, got {_list(bounds)}"


def polygon_problem(vertices: Sequence[Sequence[float]]) -> str | None:
    """Return why `vertices` is not a strictly convex counter-clockwise polygon, or None.

    Args:
        vertices: (x, y) [m] in the contact frame, shape (k, 2).

    Returns:
        None when every turn is a strict left turn and the boundary winds once; otherwise the
        problem, naming the 0-based vertex where the boundary turns the wrong way.
    """
    pts = np.asarray(vertices, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2:
        return f"must be a list of [x, y] pairs, got shape {pts.shape}"
    if pts.shape[0] < 3:
        return f"a polygon needs at least 3 vertices, got {pts.shape[0]}"
    if not np.all(np.isfinite(pts)):
        return "vertices must be finite"
    edges = np.roll(pts, -1, axis=0) - pts
    lengths = np.linalg.norm(edges, axis=1)
    if np.any(lengths <= 1e-12 * max(float(lengths.max()), 1e-300)):
        return f"vertex {int(np.argmin(lengths)) + 1} repeats the one before it"
    incoming = np.roll(edges, 1, axis=0)
    turns = incoming[:, 0] * edges[:, 1] - incoming[:, 1] * edges[:, 0]  # turn at each vertex
    scale = 1e-12 * float(lengths.max()) ** 2
    if np.all(turns < -scale):
        return "vertices must be counter-clockwise seen from the contact normal, got clockwise"
    bad = np.flatnonzero(turns <= scale)
    if bad.size:
        kind = "is collinear with its neighbours" if abs(turns[bad[0]]) <= scale else "turns right"
        return f"polygon is not convex: vertex {int(bad[0])} {kind}"
    angles = np.arctan2(turns, np.einsum("ij,ij->i", incoming, edges))
    winding = round(float(angles.sum()) / (2 * math.pi))
    if winding != 1:
        return f"polygon is not simple: its boundary winds {winding} times"
    return None
