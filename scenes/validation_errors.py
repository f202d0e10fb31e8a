"""Adapter from pydantic's validation errors to our one-line ``(field_path, problem)`` messages.

Pydantic reports ``loc = ("contacts", 2, "friction")`` and "Input should be greater than or
equal to 0"; we report ``contacts[2].friction`` and "must be >= 0, got -0.1", and, for an unknown
key, the closest valid key or the list of valid keys.
"""

from __future__ import annotations

import difflib
import types
import typing
from collections.abc import Sequence
from typing import Any

from pydantic import BaseModel, ValidationError

__all__ = ["describe_value", "field_path", "first_problem"]


def field_path(loc: Sequence[str | int]) -> str:
    """Format a pydantic location as a field path.

    ``("contacts", 2, "friction")`` becomes ``"contacts[2].friction"``.
    """
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


def describe_value(value: Any) -> str:
    """A short description of a YAML value for messages: ``-0.1``, ``'abc'``, ``a list``."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return f"{value:g}" if isinstance(value, float) else str(value)
    if isinstance(value, str):
        return repr(value) if len(value) <= 40 else repr(value[:37] + "...")
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list | tuple):
        return f"a list of {len(value)}"
    return type(value).__name__


def first_problem(exc: ValidationError, model: type[BaseModel]) -> tuple[str, str]:
    """Return the ``(field_path, problem)`` of the first error pydantic reports.

    Args:
        exc: the validation error.
        model: the root model that was validated (to list valid keys for unknown ones).
    """
    error = exc.errors(include_url=False)[0]
    loc = tuple(error["loc"])
    return field_path(loc), _problem(error, loc, model)


def _problem(error: Any, loc: tuple[str | int, ...], model: type[BaseModel]) -> str:
    kind = error["type"]
    value = error.get("input")
    ctx = error.get("ctx") or {}
    got = describe_value(value)
    if kind == "extra_forbidden":
        return _unknown_key(str(loc[-1]), _model_at(model, loc[:-1]))
    if kind == "missing":
        if loc and isinstance(loc[-1], int):
            return f"is missing (the list has {loc[-1]} entries)"
        return "is required"
    if kind in ("greater_than_equal", "greater_than", "less_than_equal", "less_than"):
        symbol = {"greater_than_equal": ">=", "greater_than": ">",
                  "less_than_equal": "<=", "less_than": "<"}[kind]
        bound = next(iter(ctx.values()))
        return f"must be {symbol} {describe_value(bound)}, got {got}"
    if kind == "string_too_short":
        return "must not be empty"
    if kind in ("too_short", "too_long"):
        # Every list of ours with a minimum length above 1 is a fixed-size vector (Vec2..Vec6).
        bound = ctx.get("min_length") if kind == "too_short" else ctx.get("max_length")
        length = ctx.get("actual_length", len(value) if hasattr(value, "__len__") else "?")
        if kind == "too_short" and bound == 1:
            return f"must have at least 1 entry, got {length}"
        return f"must have exactly {_entries(bound)}, got {length}"
    if kind == "literal_error":
        return f"must be one of {ctx.get('expected')}, got {got}"
    if kind == "finite_number":
        return f"must be a finite number, got {got}"
    messages = {
        "float_type": "must be a number",
        "float_parsing": "must be a number",
        "int_type": "must be an integer",
        "int_from_float": "must be an integer",
        "int_parsing": "must be an integer",
        "string_type": "must be a string",
        "list_type": "must be a list",
        "tuple_type": "must be a list",
        "model_type": "must be a mapping",
        "model_attributes_type": "must be a mapping",
        "dict_type": "must be a mapping",
    }
    if kind in messages:
        return f"{messages[kind]}, got {got}"
    text = str(error.get("msg", kind))
    return text.removeprefix("Value error, ")


def _entries(count: object) -> str:
    return "1 entry" if count == 1 else f"{count} entries"


def _unknown_key(key: str, target: type[BaseModel] | None) -> str:
    if target is None:
        return "unknown key"
    valid = list(target.model_fields)
    close = difflib.get_close_matches(key, valid, n=1, cutoff=0.6)
    if close:
        return f"unknown key (did you mean {close[0]!r}?)"
    return f"unknown key (valid keys: {', '.join(valid)})"


def _model_at(model: type[BaseModel], loc: Sequence[str | int]) -> type[BaseModel] | None:
    """The model class whose instance sits at `loc` below `model` (None when not a model)."""
    current: Any = model
    for part in loc:
        if isinstance(part, int):
            current = _item_type(current)
        elif isinstance(current, type) and issubclass(current, BaseModel):
            info = current.model_fields.get(part)
            current = _unwrap(info.annotation) if info is not None else None
        else:
            return None
        if current is None:
            return None
    return current if isinstance(current, type) and issubclass(current, BaseModel) else None


def _unwrap(annotation: Any) -> Any:
    """Strip ``Annotated`` and ``X | None`` from an annotation."""
    while True:
        origin = typing.get_origin(annotation)
        if origin is typing.Annotated:
            annotation = typing.get_args(annotation)[0]
        elif origin in (typing.Union, types.UnionType):
            args = [a for a in typing.get_args(annotation) if a is not type(None)]
            annotation = args[0] if len(args) == 1 else annotation
            if len(args) != 1:
                return annotation
        else:
            return annotation


def _item_type(annotation: Any) -> Any:
    annotation = _unwrap(annotation)
    if typing.get_origin(annotation) in (list, tuple):
        args = typing.get_args(annotation)
        return _unwrap(args[0]) if args else None
    return None
