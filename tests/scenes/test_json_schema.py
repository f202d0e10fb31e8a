"""The scene JSON Schema: its structure, and that it accepts every library scene.

The `jsonschema` package is not in the environment, so the library scenes are checked with a
small validator for the keywords the schema uses ($ref, anyOf, type, properties, required,
additionalProperties, items, minItems/maxItems, enum/const, minimum/exclusiveMinimum).
"""

from __future__ import annotations

import json
from typing import Any

import pytest
import yaml

from scenes import list_library, scene_json_schema

_TYPES = {
    "object": dict, "array": list, "string": str, "boolean": bool, "null": type(None),
}


def _errors(schema: dict[str, Any], value: Any, root: dict[str, Any], path: str) -> list[str]:
    if "$ref" in schema:
        name = schema["$ref"].removeprefix("#/$defs/")
        return _errors(root["$defs"][name], value, root, path)
    if "anyOf" in schema:
        options = [_errors(s, value, root, path) for s in schema["anyOf"]]
        return [] if any(not o for o in options) else [f"{path}: matches no anyOf branch"]
    out: list[str] = []
    kind = schema.get("type")
    if kind == "number":
        if isinstance(value, bool) or not isinstance(value, int | float):
            return [f"{path}: not a number"]
    elif kind == "integer":
        if isinstance(value, bool) or not isinstance(value, int):
            return [f"{path}: not an integer"]
    elif kind is not None and not isinstance(value, _TYPES[kind]):
        return [f"{path}: not {kind}"]
    if "enum" in schema and value not in schema["enum"]:
        out.append(f"{path}: not in enum")
    if "const" in schema and value != schema["const"]:
        out.append(f"{path}: not the const")
    if "minimum" in schema and value < schema["minimum"]:
        out.append(f"{path}: below minimum")
    if "exclusiveMinimum" in schema and value <= schema["exclusiveMinimum"]:
        out.append(f"{path}: not above exclusiveMinimum")
    if isinstance(value, dict):
        props = schema.get("properties", {})
        out += [f"{path}.{k}: required" for k in schema.get("required", []) if k not in value]
        if schema.get("additionalProperties") is False:
            out += [f"{path}.{k}: not allowed" for k in value if k not in props]
        for key, sub in value.items():
            if key in props:
                out += _errors(props[key], sub, root, f"{path}.{key}")
    if isinstance(value, list):
        if len(value) < schema.get("minItems", 0) or len(value) > schema.get("maxItems", 10**9):
            out.append(f"{path}: wrong length {len(value)}")
        if "items" in schema:
            for i, item in enumerate(value):
                out += _errors(schema["items"], item, root, f"{path}[{i}]")
    return out


def validate(value: Any) -> list[str]:
    """Return the schema violations of a scene document (empty when valid)."""
    schema = scene_json_schema()
    return _errors(schema, value, schema, "$")


@pytest.mark.parametrize("entry", list_library(), ids=lambda e: e.name)
def test_every_library_scene_validates(entry):
    """Each built-in scene file satisfies the JSON Schema."""
    assert validate(yaml.safe_load(entry.file.read_text())) == []


def test_the_validator_rejects_what_the_schema_forbids():
    """The mini validator is not vacuous: unknown keys, bad enums, short vectors are caught."""
    good = {"name": "s", "mass": 1.0, "contacts": [
        {"name": "p", "type": "point", "position": [0, 0, 0], "friction": 0.5}]}
    assert validate(good) == []
    assert validate({**good, "colour": "red"}) == ["$.colour: not allowed"]
    bad_type = {**good, "contacts": [{**good["contacts"][0], "type": "circle"}]}
    assert validate(bad_type) == ["$.contacts[0].type: not in enum"]
    short = {**good, "com": [0, 0]}
    assert validate(short) == ["$.com: matches no anyOf branch"]
    assert validate({"name": "s"}) == ["$.contacts: required"]


MOTION_MODELS = {"MotionModel", "ComMotionModel", "SinusoidModel", "WaypointModel", "TrackModel",
                 "InteractionTrackModel", "ContactEventModel", "DurationsModel",
                 "LoadEventModel", "PushModel"}


def test_schema_structure():
    """Draft 2020-12, closed objects everywhere, units in descriptions, JSON-serialisable."""
    schema = scene_json_schema()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert schema["required"] == ["name", "contacts"]
    objects = [schema, *schema["$defs"].values()]
    assert all(o.get("additionalProperties") is False for o in objects)
    assert set(schema["$defs"]) == {"ContactModel", "ExtentModel", "LoadModel", "PyramidModel",
                                    "ControllerModel", "InteractionTaskModel",
                                    "ContactSwitchModel", "GroundModel", "TableModel",
                                    *MOTION_MODELS}
    contact = schema["$defs"]["ContactModel"]["properties"]
    assert contact["type"]["enum"] == ["rectangle", "point", "polygon"]
    assert "[N]" in contact["fmin"]["description"]
    assert "[m]" in contact["position"]["description"]
    assert json.loads(json.dumps(schema)) == schema
