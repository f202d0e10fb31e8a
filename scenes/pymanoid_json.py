"""Reader for pymanoid's stance JSON, so scenes from that ecosystem work unchanged.

pymanoid (S. Caron) saves a stance as ``{"com": {"pos": [x, y, z], "mass": m}, "left_foot":
{"pos": [...], "rpy": [...], "shape": [X, Y], "friction": mu}, ...}`` where ``shape`` holds the
rectangle's half-length X and half-width Y [m] and rpy follows R = Rz(yaw) Ry(pitch) Rx(roll).
pymanoid's contact wrench cone puts an inner 4-sided pyramid (mu / sqrt 2) at each corner of the
rectangle (Caron et al. 2015), so each contact becomes a rectangle with ``model: corners``,
``pyramid: {kind: inner, edges: 4}`` and ``fmin: 0``. Extra keys such as ``robot_link`` are
ignored.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, ValidationError

from scenes.exceptions import SceneError
from scenes.validation_errors import first_problem

__all__ = ["is_pymanoid_stance", "pymanoid_to_scene_data"]

_Vec2 = Annotated[list[StrictFloat], Field(min_length=2, max_length=2)]
_Vec3 = Annotated[list[StrictFloat], Field(min_length=3, max_length=3)]


class _PymanoidCom(BaseModel):
    model_config = ConfigDict(extra="ignore", allow_inf_nan=False)
    pos: _Vec3
    mass: StrictFloat | None = Field(default=None, gt=0.0)


class _PymanoidContact(BaseModel):
    model_config = ConfigDict(extra="ignore", allow_inf_nan=False)
    pos: _Vec3
    rpy: _Vec3 = Field(default_factory=lambda: [0.0, 0.0, 0.0])
    shape: _Vec2
    friction: StrictFloat = Field(ge=0.0)


def is_pymanoid_stance(data: Any) -> bool:
    """Whether parsed JSON looks like a pymanoid stance rather than a Stancelab scene."""
    if not isinstance(data, dict) or "contacts" in data:
        return False
    com = data.get("com")
    has_com = isinstance(com, dict) and "pos" in com
    has_contact = any(isinstance(v, dict) and "shape" in v for v in data.values())
    return has_com or has_contact


def pymanoid_to_scene_data(data: dict[str, Any], *, file: str, name: str) -> dict[str, Any]:
    """Translate a pymanoid stance into a Stancelab scene document (to validate as usual).

    Args:
        data: the parsed JSON object.
        file: the file name, for errors.
        name: the scene name (pymanoid stances have none; the file stem is used).

    Returns:
        A dict in the :class:`~scenes.schema.SceneModel` layout: ``com`` [m] and contact
        positions in the world frame, sizes [m] as full lengths (twice pymanoid's half-sizes).

    Raises:
        SceneError: with pymanoid's own field paths (``left_foot.shape``), e.g. a missing
            ``com.mass``.
    """
    scene: dict[str, Any] = {"name": name, "source": "pymanoid stance JSON", "contacts": []}
    if "com" in data:
        com = _validate(_PymanoidCom, data["com"], file, "com")
        scene["com"] = com.pos
        if com.mass is None:
            raise SceneError(file, "com.mass", "is required (a pymanoid stance without mass)")
        scene["mass"] = com.mass
    else:
        raise SceneError(file, "com", "is required (pymanoid stances give com.pos and com.mass)")
    for key, value in data.items():
        if key == "com":
            continue
        contact = _validate(_PymanoidContact, value, file, key)
        half_x, half_y = contact.shape
        scene["contacts"].append({
            "name": key,
            "type": "rectangle",
            "position": contact.pos,
            "rpy": contact.rpy,
            "size": [2.0 * half_x, 2.0 * half_y],
            "friction": contact.friction,
            "pyramid": {"kind": "inner", "edges": 4},
            "model": "corners",
            "fmin": 0.0,
        })
    return scene


def _validate(model: type[BaseModel], value: Any, file: str, key: str) -> Any:
    try:
        return model.model_validate(value)
    except ValidationError as exc:
        path, problem = first_problem(exc, model)
        raise SceneError(file, f"{key}.{path}" if path else key, problem) from exc
