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

from scenes.controller_block import controller_problems
from scenes.exceptions import SceneError
from scenes.ground_block import ground_problems
from scenes.table_block import table_problems

if TYPE_CHECKING:
    from scenes.scene import Scene

__all__ = [
    "UNIT_QUATERNION_TOLERANCE",
    "check_scene",
    "fmt",
    "fmt_list",
    "polygon_problem",
    "scene_problems",
    "vector_problems",
]

UNIT_QUATERNION_TOLERANCE = 1e-3
"""Largest accepted | |q| - 1 | of a scene quaternion (dimensionless). Hand-typed values such as
(0.7071, 0, 0, 0.7071) pass; the quaternion is then normalised exactly."""


def fmt(value: float) -> str:
    """A number as messages show it (``%g``)."""
    return f"{value:g}"


def fmt_list(values: Sequence[float]) -> str:
    """A list of numbers as messages show it, e.g. ``[0, 0.5]``."""
    return "[" + ", ".join(fmt(v) for v in values) + "]"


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
        yield "mass", f"must be > 0, got {fmt(scene.mass)}"
    if scene.com is not None:
        yield from vector_problems("com", scene.com, 3)
    gravity = scene.gravity
    if len(gravity) != 3 or abs(gravity[0]) > 0 or abs(gravity[1]) > 0 or not gravity[2] < 0:
        yield "gravity", f"must point along -z (world z is up), got {fmt_list(gravity)}"
    if not scene.contacts:
        yield "contacts", "needs at least one contact"
    for index, contact in enumerate(scene.contacts):
        yield from contact.problems(f"contacts[{index}]")
    yield from _duplicate_names([c.name for c in scene.contacts], "contacts", "contact")
    for index, load in enumerate(scene.loads):
        yield from vector_problems(f"loads[{index}].point", load.point, 3)
        yield from vector_problems(f"loads[{index}].wrench", load.wrench, 6)
    yield from _duplicate_names([ld.name for ld in scene.loads], "loads", "load")
    if scene.controller is not None:
        yield from controller_problems(scene.controller, {c.name for c in scene.contacts})
    yield from ground_problems(scene.ground, {c.name for c in scene.contacts})
    if scene.motion is not None:
        from scenes.motion_phases import phase_problems  # imports this module

        yield from phase_problems(scene)
    yield from table_problems(scene.table, [(ld.name, ld.link) for ld in scene.loads])


def vector_problems(path: str, values: Sequence[float], length: int) -> Iterator[tuple[str, str]]:
    """Yield a problem when `values` is not `length` finite numbers."""
    if len(values) != length:
        yield path, f"must have exactly {length} entries, got {len(values)}"
    elif not all(math.isfinite(v) for v in values):
        yield path, f"must be finite, got {fmt_list(values)}"


def _duplicate_names(names: list[str], key: str, what: str) -> Iterator[tuple[str, str]]:
    first: dict[str, int] = {}
    for index, name in enumerate(names):
        if name in first:
            yield (f"{key}[{index}].name",
                   f"duplicate {what} name {name!r} (also {key}[{first[name]}])")
        else:
            first[name] = index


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
