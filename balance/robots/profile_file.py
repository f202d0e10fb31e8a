"""Robot profile files: a YAML :class:`RobotProfile` for any MJCF or URDF humanoid.

``stancelab validate SCENE --robot my_robot.profile.yaml`` (or ``ValidationSettings(robot=...)``)
loads one. The format (docs/robot-profiles.md)::

    name: h1
    model: h1                 # a built-in model name (stancelab scenes --robots) or a path to an
                              # .xml/.urdf file, relative to this file
    base_body: pelvis
    base_height: 1.0          # [m] base above flat ground in the standing posture (a guess is ok)
    hand_frames: [left_hand, right_hand]
    standing_posture: {left_knee: 0.3, right_knee: 0.3}   # joint -> [rad]; others stand at 0
    gains: {mass_ratio: 1.5, com_stiffness: [2000, 2000, 3000]}  # G1 defaults, scaled, overridden
    contact_frames:
      - {name: left_foot, body: left_ankle_link, translation: [0.04, 0, -0.07],
         kind: rectangle, extent_x: [-0.08, 0.13], extent_y: [-0.03, 0.03]}
      - {name: left_hand, body: left_elbow_link, translation: [0.3, 0, -0.02]}
      - {name: left_shin, body: left_knee_link, translation: [0.06, 0, -0.1],
         quat_wxyz: [0.7071, 0, -0.7071, 0], kind: rectangle, extent_x: [-0.07, 0.07],
         extent_y: [-0.012, 0.012], pad: true}    # a shin plate: no sole geometry, padded
      - {name: left_toe, body: left_ankle_link, translation: [0.17, 0, -0.07],
         quat_wxyz: [0.985, 0, -0.174, 0], compliant_axes: [0, 1, 3, 4, 5]}  # toe-off (9.1.2)

Frames follow the house convention: z is the surface normal pointing into the robot, x the long
side; ``quat_wxyz`` (w, x, y, z) and ``translation`` [m] give the frame in its body.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Annotated, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from balance.control.gains import McbGains
from balance.exceptions import RobotModelError
from balance.robots.profile import ContactFrame, RobotProfile
from feasibility.exceptions import InvalidInputError
from scenes.robot_registry import resolve_robot
from scenes.validation_errors import first_problem

__all__ = ["PROFILE_SUFFIXES", "ProfileFileError", "is_profile_file", "load_profile_file"]

PROFILE_SUFFIXES = (".yaml", ".yml")
"""A ``--robot`` value ending in one of these is a profile file, not a robot name."""

_Vec3 = Annotated[list[float], Field(min_length=3, max_length=3)]
_Vec2 = Annotated[list[float], Field(min_length=2, max_length=2)]
_Vec6 = Annotated[list[float], Field(min_length=6, max_length=6)]


class ProfileFileError(RobotModelError):
    """A robot profile file cannot be read or validated: ``"<file>: <field>: <problem>"``."""

    def __init__(self, file: str, field_path: str, problem: str) -> None:
        self.file, self.field_path = str(file), field_path
        self.problem = " ".join(str(problem).split())
        where = f"{self.file}: {field_path}: " if field_path else f"{self.file}: "
        super().__init__(where + self.problem)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _FrameModel(_Strict):
    name: str = Field(min_length=1)
    body: str = Field(min_length=1)
    translation: _Vec3 = [0.0, 0.0, 0.0]
    quat_wxyz: Annotated[list[float], Field(min_length=4, max_length=4)] = [1.0, 0.0, 0.0, 0.0]
    kind: Literal["rectangle", "point", "polygon"] = "point"
    extent_x: _Vec2 | None = None
    extent_y: _Vec2 | None = None
    pad: bool | None = None
    compliant_axes: Annotated[list[Annotated[int, Field(ge=0, le=5)]],
                              Field(max_length=5)] = []


class _GainsModel(_Strict):
    mass_ratio: float = Field(default=1.0, gt=0.0)
    com_stiffness: _Vec3 | None = None
    com_damping: _Vec3 | None = None
    base_rot_stiffness: _Vec3 | None = None
    base_rot_damping: _Vec3 | None = None
    int_stiffness: _Vec6 | None = None
    int_damping: _Vec6 | None = None
    q_com: _Vec6 | None = None
    q_int: _Vec6 | None = None
    q_sup: _Vec6 | None = None
    posture_stiffness: float | None = None
    posture_damping: float | None = None
    torque_limit_fraction: float | None = None


class _ProfileModel(_Strict):
    name: str = Field(min_length=1)
    model: str = Field(min_length=1)
    base_body: str = Field(min_length=1)
    base_height: float = Field(default=0.75, gt=0.0)
    hand_frames: Annotated[list[str], Field(min_length=2, max_length=2)] = ["left_hand",
                                                                            "right_hand"]
    standing_posture: dict[str, float] = {}
    collision_geoms: list[str] = []
    gains: _GainsModel = _GainsModel()
    contact_frames: Annotated[list[_FrameModel], Field(min_length=1)]


def is_profile_file(robot: str) -> bool:
    """True when a ``--robot`` value names a profile file (it ends in .yaml or .yml)."""
    return Path(robot).suffix.lower() in PROFILE_SUFFIXES


def load_profile_file(path: Path | str, *, base_dir: Path | None = None) -> RobotProfile:
    """Read and validate the YAML robot profile `path` (relative paths from `base_dir`).

    Returns:
        The :class:`RobotProfile`; its model file is resolved now (a relative ``model`` is taken
        from the profile file's directory), contact frames are in their bodies' frames.

    Raises:
        ProfileFileError: unreadable file, invalid YAML, a bad field (one line naming it), a
            model that cannot be found, a rectangle without extents, or an unknown hand frame.
    """
    file = str(path)
    path = Path(path)
    if not path.is_absolute() and base_dir is not None and not path.is_file():
        path = base_dir / path
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ProfileFileError(file, "", f"cannot read the robot profile ({exc.strerror})") from exc
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise ProfileFileError(file, where, f"invalid YAML: {problem}") from exc
    if not isinstance(data, dict):
        raise ProfileFileError(file, "", "a robot profile must be a mapping with keys name, "
                               "model, base_body and contact_frames")
    try:
        model = _ProfileModel.model_validate(data)
    except ValidationError as exc:
        raise ProfileFileError(file, *first_problem(exc, _ProfileModel)) from exc
    try:
        model_path = resolve_robot(model.model, base_dir=path.resolve().parent)
    except InvalidInputError as exc:
        raise ProfileFileError(file, "model", str(exc)) from exc
    frames = tuple(_contact_frame(file, index, frame)
                   for index, frame in enumerate(model.contact_frames))
    names = [frame.name for frame in frames]
    for index, hand in enumerate(model.hand_frames):
        if hand not in names:
            raise ProfileFileError(file, f"hand_frames[{index}]",
                                   f"{hand!r} is not one of the contact frames {names}")
    try:
        return RobotProfile(
            name=model.name, model_path=lambda: model_path, base_body=model.base_body,
            contact_frames=frames, standing_posture=model.standing_posture,
            base_height=model.base_height, gains=_gains(file, model.gains),
            hand_frames=(model.hand_frames[0], model.hand_frames[1]),
            collision_geoms=tuple(model.collision_geoms))
    except RobotModelError as exc:
        raise ProfileFileError(file, "contact_frames", str(exc)) from exc


def _contact_frame(file: str, index: int, frame: _FrameModel) -> ContactFrame:
    if frame.kind == "rectangle" and (frame.extent_x is None or frame.extent_y is None):
        raise ProfileFileError(file, f"contact_frames[{index}]",
                               "a rectangle needs extent_x and extent_y [m] (the sole's "
                               "extents in the frame)")
    for axis, extent in (("extent_x", frame.extent_x), ("extent_y", frame.extent_y)):
        if extent is not None and not extent[0] < extent[1]:
            raise ProfileFileError(file, f"contact_frames[{index}].{axis}",
                                   f"must be (min, max) with min < max, got {extent}")
    return ContactFrame(
        name=frame.name, body=frame.body, translation=tuple(frame.translation),
        quat_wxyz=tuple(frame.quat_wxyz), kind=frame.kind,
        extent_x=None if frame.extent_x is None else tuple(frame.extent_x),
        extent_y=None if frame.extent_y is None else tuple(frame.extent_y), pad=frame.pad,
        compliant_axes=tuple(sorted(set(frame.compliant_axes))))


def _gains(file: str, model: _GainsModel) -> McbGains:
    """G1's default gains scaled by `mass_ratio` (stiffness, damping), then the overrides."""
    gains = McbGains().scaled(mass_ratio=model.mass_ratio)
    overrides = {name: (tuple(value) if isinstance(value, list) else value)
                 for name, value in model.model_dump(exclude={"mass_ratio"}).items()
                 if value is not None}
    try:
        return dataclasses.replace(gains, **overrides)
    except InvalidInputError as exc:
        raise ProfileFileError(file, "gains", str(exc)) from exc
