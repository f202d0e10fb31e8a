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


def test_the_scene_names_the_controller_unless_the_settings_do() -> None:
    """ValidationSettings(controller=None) runs the scene's controller.kind, else mcb."""
    from balance.validation_settings import ValidationSettings, for_scene
    from scenes import load_library_scene

    switch = load_library_scene("hand_replaces_foot")  # kind: mcb-act
    flat = load_library_scene("flat_double_support")  # no controller block
    assert for_scene(ValidationSettings(), switch).controller == "mcb-act"
    assert for_scene(ValidationSettings(), flat).controller == "mcb"
    assert for_scene(ValidationSettings(controller="mcb+"), switch).controller == "mcb+"
