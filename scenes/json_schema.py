"""The JSON Schema of scene files (editor completion and validation), from the pydantic models."""

from __future__ import annotations

from typing import Any

from scenes.schema import SceneModel

__all__ = ["SCHEMA_ID", "scene_json_schema"]

SCHEMA_ID = "https://stancelab.invalid/schemas/scene.schema.json"
"""The schema's ``$id`` (a stable identifier, not a URL that is served)."""


def scene_json_schema() -> dict[str, Any]:
    """Return the JSON Schema (draft 2020-12) of a scene document.

    Every object has ``additionalProperties: false``; units are in the field descriptions.
    Cross-field rules (unit quaternions, fmin <= fmax, convex ccw polygons, unique names) are
    not expressible in the schema and are checked on load.
    """
    schema = SceneModel.model_json_schema(mode="validation")
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        **schema,
    }
