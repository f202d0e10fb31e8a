"""A scene's optional ``controller:`` block: the stance's inputs to the MCB (thesis Table 6.2).

Weights Q_c, Q_int and Q_sup (per contact) of the cQP (6.9), the default support wrenches
F_sup^def (6.11), the compliances' stiffness and damping (6.1), (6.3), the null-space posture
gains (6.33) and explicit interaction tasks. Keys missing here come from the robot profile.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Annotated, Literal

from pydantic import Field, StrictBool, StrictFloat, StrictStr

from scenes.schema_types import Name, Vec3, Vec6, _Model

_Gain = Annotated[StrictFloat, Field(ge=0.0)]
Gain3 = Annotated[list[_Gain], Field(min_length=3, max_length=3)]
Gain6 = Annotated[list[_Gain], Field(min_length=6, max_length=6)]
Weight6 = Annotated[list[Annotated[StrictFloat, Field(gt=0.0)]], Field(min_length=6, max_length=6)]

__all__ = ["ControllerModel", "InteractionTaskModel", "SceneController", "SceneInteraction",
           "controller_data", "controller_from_model", "controller_problems"]

#: the gain keys, named as McbGains's fields and a robot profile's ``gains``
GAIN_KEYS = ("q_com", "q_int", "com_stiffness", "com_damping", "base_rot_stiffness",
             "base_rot_damping", "int_stiffness", "int_damping", "sup_stiffness", "sup_damping",
             "posture_stiffness", "posture_damping")

class InteractionTaskModel(_Model):
    """An explicit interaction task (6.3): a robot frame held by a compliance at a set point."""

    name: Name = Field(description="Task name, unique among the tasks and loads.")
    frame: Name = Field(description="Robot contact frame (its profile's name, e.g. left_hand).")
    position: Vec3 = Field(description="Set point x_d [m], world frame.")
    rpy: Vec3 | None = Field(default=None, description="Set point orientation [rad] (roll, "
                             "pitch, yaw); default: the frame's orientation in the posture.")
    stiffness: Gain6 | None = Field(default=None, description="Diagonal stiffness (3 translation "
                                   "[N/m], 3 rotation [N·m/rad]); default: int_stiffness.")
    damping: Gain6 | None = Field(default=None, description="Diagonal damping [N·s/m, N·m·s/rad]; "
                                 "default: int_damping.")
    feedforward: Vec6 | None = Field(default=None, description="Wrench [N, N·m] the robot "
                                     "exerts on the environment, world axes, about the frame.")


class ControllerModel(_Model):
    """The ``controller:`` block (every key optional; the robot profile gives the rest)."""

    q_com: Weight6 | None = Field(default=None, description="Diagonal of Q_c (6.9).")
    q_int: Weight6 | None = Field(default=None, description="Diagonal of Q_int per task.")
    q_sup: Weight6 | dict[StrictStr, Weight6] | None = Field(
        default=None, description="Diagonal of Q_sup: one 6-list for every contact, or a mapping "
        "contact name (or 'default') -> 6-list (forces then torques, world axes).")
    support_default: Literal["zero", "auto"] | dict[StrictStr, Vec6] = Field(
        default="zero", description="F_sup^def (6.11): zero; auto (the minimum-norm distribution "
        "of the weight in the posture); or contact name -> wrench [N, N·m] in contact axes "
        "(contacts not named: zero).")
    com_stiffness: Gain3 | None = Field(default=None, description="CoM stiffness [N/m] (6.1).")
    com_damping: Gain3 | None = Field(default=None, description="CoM damping [N·s/m].")
    base_rot_stiffness: Gain3 | None = Field(default=None, description="Base orientation "
                                            "stiffness [N·m/rad].")
    base_rot_damping: Gain3 | None = Field(default=None, description="Base orientation damping "
                                          "[N·m·s/rad].")
    int_stiffness: Gain6 | None = Field(default=None, description="Interaction stiffness (6.3).")
    int_damping: Gain6 | None = Field(default=None, description="Interaction damping.")
    support_compliance: StrictBool = Field(
        default=False, description="Hold every support by a compliance at its contact pose "
        "(thesis 6.107: the cQP moves load off a support that slips); default off.")
    sup_stiffness: Gain6 | None = Field(default=None, description="Support compliance stiffness "
                                       "[N/m, N·m/rad] (6.107), with support_compliance.")
    sup_damping: Gain6 | None = Field(default=None, description="Support compliance damping "
                                     "[N·s/m, N·m·s/rad].")
    posture_stiffness: StrictFloat | None = Field(default=None, ge=0.0, description="K_pose "
                                                  "[N·m/rad] (6.33).")
    posture_damping: StrictFloat | None = Field(default=None, ge=0.0, description="D_pose "
                                                "[N·m·s/rad] (6.33).")
    interactions: list[InteractionTaskModel] = Field(default_factory=list,
                                                     description="Explicit interaction tasks.")


@dataclass(frozen=True)
class SceneInteraction:
    """An explicit interaction task of the scene (see :class:`InteractionTaskModel`)."""

    name: str
    frame: str
    position: tuple[float, float, float]
    rpy: tuple[float, float, float] | None = None
    stiffness: tuple[float, ...] | None = None
    damping: tuple[float, ...] | None = None
    feedforward: tuple[float, ...] | None = None


@dataclass(frozen=True)
class SceneController:
    """The scene's controller inputs.

    Attributes:
        gains: gain key (:data:`GAIN_KEYS`) -> value, only those the scene sets.
        q_sup: contact name or "default" -> Q_sup diagonal (6,).
        support_default: "zero", "auto", or contact name -> F^def (6,) in contact axes.
        interactions: explicit interaction tasks.
        support_compliance: the support compliances (6.107) are on.
    """

    gains: tuple[tuple[str, object], ...] = ()
    q_sup: tuple[tuple[str, tuple[float, ...]], ...] = ()
    support_default: str | tuple[tuple[str, tuple[float, ...]], ...] = "zero"
    interactions: tuple[SceneInteraction, ...] = field(default=())
    support_compliance: bool = False

    @property
    def gain_overrides(self) -> Mapping[str, object]:
        """The gains the scene sets, as a dict."""
        return dict(self.gains)


def _vector(values: Iterable[float]) -> tuple[float, ...]:
    return tuple(float(v) for v in values)


def _vec3(values: Iterable[float]) -> tuple[float, float, float]:
    x, y, z = (float(v) for v in values)
    return x, y, z


def controller_from_model(model: ControllerModel) -> SceneController:
    """Return the :class:`SceneController` of a validated ``controller:`` block."""
    gains = tuple((key, _vector(v) if isinstance(v, list) else float(v))
                  for key in GAIN_KEYS if (v := getattr(model, key)) is not None)
    q_sup: tuple[tuple[str, tuple[float, ...]], ...] = ()
    if isinstance(model.q_sup, list):
        q_sup = (("default", _vector(model.q_sup)),)
    elif model.q_sup is not None:
        q_sup = tuple((name, _vector(v)) for name, v in model.q_sup.items())
    default = model.support_default if isinstance(model.support_default, str) else tuple(
        (name, _vector(v)) for name, v in model.support_default.items())
    tasks = tuple(SceneInteraction(t.name, t.frame, _vec3(t.position),
                                   None if t.rpy is None else _vec3(t.rpy),
                                   None if t.stiffness is None else _vector(t.stiffness),
                                   None if t.damping is None else _vector(t.damping),
                                   None if t.feedforward is None else _vector(t.feedforward))
                  for t in model.interactions)
    return SceneController(gains, q_sup, default, tasks, model.support_compliance)


def controller_data(controller: SceneController) -> dict[str, object]:
    """Return the block as plain data (YAML), the inverse of :func:`controller_from_model`."""
    data: dict[str, object] = {k: list(v) if isinstance(v, tuple) else v
                               for k, v in controller.gains}
    if controller.q_sup:
        data["q_sup"] = {name: list(v) for name, v in controller.q_sup}
    if controller.support_default != "zero":
        data["support_default"] = (controller.support_default
                                   if isinstance(controller.support_default, str) else
                                   {name: list(v) for name, v in controller.support_default})
    if controller.support_compliance:
        data["support_compliance"] = True
    if controller.interactions:
        data["interactions"] = [
            {k: list(v) if isinstance(v, tuple) else v
             for k, v in vars(task).items() if v is not None}
            for task in controller.interactions]
    return data


def controller_problems(controller: SceneController, contacts: set[str]
                        ) -> Iterator[tuple[str, str]]:
    """Yield (field path, problem) for contact names the block uses that the scene lacks."""
    for name, _ in controller.q_sup:
        if name != "default" and name not in contacts:
            yield f"controller.q_sup.{name}", f"is not a contact of the scene ({_names(contacts)})"
    if not isinstance(controller.support_default, str):
        for name, _ in controller.support_default:
            if name not in contacts:
                yield (f"controller.support_default.{name}",
                       f"is not a contact of the scene ({_names(contacts)})")
    seen: set[str] = set()
    for k, task in enumerate(controller.interactions):
        if task.name in seen:
            yield f"controller.interactions[{k}].name", f"repeats {task.name!r}"
        seen.add(task.name)


def _names(contacts: set[str]) -> str:
    return ", ".join(sorted(contacts))
