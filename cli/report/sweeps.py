"""Parameter sweeps: a scene file with a top-level ``sweep:`` key becomes several scene variants.

The key is read from the raw YAML and removed before the scene is validated, so the scene format
itself is unchanged (docs/report.md documents the key)::

    sweep:
      friction: {from: 0.3, to: 0.9, steps: 4}        # every contact's Coulomb mu
      com: {from: [0.0, 0.0, 0.7], to: [0.15, 0.0, 0.7], steps: 4}   # CoM along a line [m]
      mass: {values: [30.0, 40.0]}                     # [kg]

Each parameter takes ``values: [...]`` or ``from``/``to``/``steps`` (evenly spaced, both ends
included); several parameters give every combination (at most :data:`MAX_VARIANTS`). A variant
has no ``expect`` (the author's expectation is for the unswept scene).
"""

from __future__ import annotations

import copy
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from scenes import load_scene, scene_from_data
from scenes.exceptions import SceneError
from scenes.load import read_scene_document
from scenes.scene import Scene

__all__ = ["MAX_VARIANTS", "SWEEP_PARAMETERS", "SceneVariant", "expand_sweep", "load_variants"]

MAX_VARIANTS = 1000
"""Largest number of variants one sweep may expand into."""


def _set_friction(data: dict[str, Any], value: Any) -> None:
    for contact in data.get("contacts") or ():
        if isinstance(contact, dict):
            contact["friction"] = value


def _set_key(key: str) -> Callable[[dict[str, Any], Any], None]:
    def setter(data: dict[str, Any], value: Any) -> None:
        data[key] = value

    return setter


# parameter -> (number of components, how a value is written into the scene document)
SWEEP_PARAMETERS: dict[str, tuple[int, Callable[[dict[str, Any], Any], None]]] = {
    "com": (3, _set_key("com")),
    "friction": (1, _set_friction),
    "mass": (1, _set_key("mass")),
}
"""Sweepable parameters: ``com`` [m] (3 numbers), ``friction`` (every contact), ``mass`` [kg]."""


@dataclass(frozen=True)
class SceneVariant:
    """One scene of a file: the file's scene, or one point of its sweep.

    Attributes:
        scene: the validated scene (not yet evaluated).
        parameters: swept parameter -> its value here (a float, or a list for ``com``); empty
            for an unswept scene.
        index: the variant's number in its file's sweep (0 for an unswept scene).
    """

    scene: Scene
    parameters: dict[str, Any] = field(default_factory=dict)
    index: int = 0


def _number(value: Any, where: str, file: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not np.isfinite(value):
        raise SceneError(file, where, f"must be a finite number, got {value!r}")
    return float(value)


def _point(value: Any, size: int, where: str, file: str) -> Any:
    if size == 1:
        return _number(value, where, file)
    if not isinstance(value, list | tuple) or len(value) != size:
        raise SceneError(file, where, f"must be a list of {size} numbers, got {value!r}")
    return [_number(v, f"{where}[{i}]", file) for i, v in enumerate(value)]


def _values(name: str, spec: Any, file: str) -> list[Any]:
    where = f"sweep.{name}"
    size = SWEEP_PARAMETERS[name][0]
    if not isinstance(spec, dict):
        raise SceneError(file, where, "must be a mapping with 'values' or 'from', 'to', 'steps'")
    keys = set(spec)
    if keys == {"values"}:
        values = spec["values"]
        if not isinstance(values, list) or not values:
            raise SceneError(file, f"{where}.values", "must be a non-empty list")
        if len(values) > MAX_VARIANTS:
            raise SceneError(file, f"{where}.values", f"must have at most {MAX_VARIANTS} "
                             f"values, got {len(values)}")
        return [_point(v, size, f"{where}.values[{i}]", file) for i, v in enumerate(values)]
    if keys != {"from", "to", "steps"}:
        raise SceneError(file, where, "must have either 'values' or all of 'from', 'to', "
                         f"'steps', got keys {sorted(map(str, keys))}")
    steps = spec["steps"]
    if isinstance(steps, bool) or not isinstance(steps, int) or steps < 2:
        raise SceneError(file, f"{where}.steps", f"must be an integer >= 2, got {steps!r}")
    if steps > MAX_VARIANTS:  # refused before a single point is made
        raise SceneError(file, f"{where}.steps", f"must be at most {MAX_VARIANTS}, got {steps}")
    start = np.atleast_1d(_point(spec["from"], size, f"{where}.from", file))
    stop = np.atleast_1d(_point(spec["to"], size, f"{where}.to", file))
    points = [start + (stop - start) * k / (steps - 1) for k in range(steps)]
    return [float(p[0]) if size == 1 else [float(x) for x in p] for p in points]


def expand_sweep(data: dict[str, Any], sweep: Any, *, file: str) -> list[tuple[dict[str, Any],
                                                                               dict[str, Any]]]:
    """Expand a ``sweep`` mapping over a scene document.

    Args:
        data: the scene document without its ``sweep`` key (not modified).
        sweep: the ``sweep`` value: parameter name -> values spec (module docstring).
        file: the scene's file, for messages.

    Returns:
        One (document, parameters) pair per combination, in row-major order of the parameters
        as written.

    Raises:
        SceneError: an unknown parameter, a malformed spec, or more than MAX_VARIANTS variants.
    """
    if not isinstance(sweep, dict) or not sweep:
        raise SceneError(file, "sweep", "must be a non-empty mapping of parameter -> values")
    for name in sweep:
        if name not in SWEEP_PARAMETERS:
            raise SceneError(file, f"sweep.{name}", "is not a sweepable parameter; choose from "
                             + ", ".join(sorted(SWEEP_PARAMETERS)))
    axes = {name: _values(name, spec, file) for name, spec in sweep.items()}
    count = math.prod(len(v) for v in axes.values())
    if count > MAX_VARIANTS:
        raise SceneError(file, "sweep", f"expands into {count} variants, more than "
                         f"{MAX_VARIANTS}")
    variants = []
    for combination in itertools.product(*axes.values()):
        document = copy.deepcopy(data)  # plain data, its size bounded by scenes.input_limits
        document.pop("expect", None)
        parameters = dict(zip(axes, combination, strict=True))
        for name, value in parameters.items():
            SWEEP_PARAMETERS[name][1](document, value)
        variants.append((document, parameters))
    return variants


def _raw_sweep(path: Path) -> tuple[dict[str, Any], Any] | None:
    """The document and its sweep when `path` is YAML with a top-level ``sweep`` key, else None.

    The file is read as :func:`scenes.load_scene` reads it (same limits, duplicate keys and
    YAML 1.2 numbers such as ``3e1``).

    Raises:
        SceneError: the file cannot be read or parsed, or exceeds a limit.
    """
    if path.suffix.lower() == ".json":
        return None
    data = read_scene_document(path)
    if not isinstance(data, dict) or "sweep" not in data:
        return None
    sweep = data.pop("sweep")
    return data, sweep


def load_variants(path: str | Path) -> list[SceneVariant]:
    """Load a scene file into its variants (one, unless the file has a ``sweep`` key).

    Variant names are the scene name followed by the parameters, e.g.
    ``"lean [friction=0.5]"``.

    Raises:
        SceneError: the file or its sweep is invalid (the message names the file and field).
    """
    path = Path(path)
    raw = _raw_sweep(path)
    if raw is None:
        return [SceneVariant(load_scene(path, build_stance=False))]
    data, sweep = raw
    variants = []
    for index, (document, parameters) in enumerate(expand_sweep(data, sweep, file=str(path))):
        label = ", ".join(f"{k}={_format(v)}" for k, v in parameters.items())
        if isinstance(document.get("name"), str):
            document["name"] = f"{document['name']} [{label}]"
        scene = scene_from_data(document, file=str(path), base_dir=path.parent,
                                build_stance=False)
        variants.append(SceneVariant(scene, parameters, index))
    return variants


def _format(value: Any) -> str:
    if isinstance(value, list):
        return "(" + ", ".join(f"{v:.4g}" for v in value) + ")"
    return f"{value:.4g}"
