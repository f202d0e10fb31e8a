"""The scene format's `controller.kind` names exactly the controllers `validate` runs."""

from __future__ import annotations

import typing

from balance.controller_names import CONTROLLERS
from scenes.controller_block import CONTROLLER_KINDS, ControllerModel


def test_scene_kinds_are_the_validation_controllers() -> None:
    """scenes/ cannot import balance/: its copy of the names must agree (and its Literal)."""
    assert CONTROLLER_KINDS == CONTROLLERS
    (literal, _none) = typing.get_args(ControllerModel.model_fields["kind"].annotation)
    assert typing.get_args(literal) == CONTROLLERS
