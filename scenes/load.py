"""Read a scene file (YAML, our JSON, or pymanoid stance JSON) into a validated :class:`Scene`.

This is the adapter for PyYAML, json, pydantic and file IO: every failure of theirs comes back as
a :class:`SceneError` whose one line names the file, the field path (``contacts[2].friction``,
or ``line 7, column 3`` for a syntax error) and the problem.
"""

from __future__ import annotations

import difflib
import json
import re
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from feasibility.exceptions import InvalidInputError
from scenes.contacts import contact_from_entry
from scenes.controller_block import controller_from_model
from scenes.exceptions import SceneError
from scenes.ground_block import ground_from_model
from scenes.input_limits import (
    MAX_DEPTH,
    MAX_INT_DIGITS,
    LimitError,
    check_document,
    read_text_file,
)
from scenes.motion_block import motion_from_model
from scenes.pymanoid_json import is_pymanoid_stance, pymanoid_to_scene_data
from scenes.robot_registry import read_robot_model, resolve_robot
from scenes.scene import DEFAULT_GRAVITY, Scene, SceneLoad
from scenes.schema import SceneModel
from scenes.table_block import table_from_model
from scenes.validation_errors import describe_value, first_problem

__all__ = ["load_scene", "read_scene_document", "scene_from_data", "scene_from_text"]


_MERGE_TAG = "tag:yaml.org,2002:merge"


class _SceneYamlLoader(yaml.SafeLoader):
    """Safe loader for scene files (limits from :mod:`scenes.input_limits`).

    Rejects duplicate and non-scalar keys, nesting deeper than MAX_DEPTH and integers longer
    than MAX_INT_DIGITS; accepts merge keys (``<<: *base``); reads YAML 1.2 floats (``1e3``).
    """

    _depth = 0

    def compose_node(self, parent: Any, index: Any) -> Any:
        """Compose one node, refusing nesting deeper than MAX_DEPTH."""
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                mark = self.peek_event().start_mark
                raise _YamlLimitError(mark, f"nested more than {MAX_DEPTH} levels deep")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_yaml_int(self, node: yaml.ScalarNode) -> int:
        """An integer of at most MAX_INT_DIGITS digits."""
        digits = sum(c.isdigit() for c in str(node.value))
        if digits > MAX_INT_DIGITS:
            raise _YamlLimitError(node.start_mark, f"an integer of {digits} digits; at most "
                                  f"{MAX_INT_DIGITS}")
        return int(super().construct_yaml_int(node))

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:  # noqa: FBT001, FBT002 (PyYAML's signature)
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            if key_node.tag == _MERGE_TAG:
                continue  # merged keys may be overridden; flatten_mapping resolves them
            if not isinstance(key_node, yaml.ScalarNode):
                raise _YamlLimitError(key_node.start_mark, "a key must be a name, not a "
                                      f"{'list' if key_node.id == 'sequence' else 'mapping'}")
            key = self.construct_object(key_node, deep=deep)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise _DuplicateKeyError(key, line, key_node.start_mark.column + 1, seen[key])
            seen[key] = line
        self.flatten_mapping(node)
        return super().construct_mapping(node, deep=deep)


_SceneYamlLoader.add_constructor("tag:yaml.org,2002:int", _SceneYamlLoader.construct_yaml_int)


_SceneYamlLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


class _YamlLimitError(yaml.YAMLError):
    def __init__(self, mark: Any, problem: str) -> None:
        super().__init__(problem)
        self.problem_mark, self.problem = mark, problem


class _JsonIntegerTooLong(ValueError):
    pass


def _json_int(text: str) -> int:
    if len(text.lstrip("-")) > MAX_INT_DIGITS:
        raise _JsonIntegerTooLong(len(text.lstrip("-")))
    return int(text)


class _DuplicateKeyError(Exception):
    def __init__(self, key: Any, line: int, column: int, first_line: int) -> None:
        super().__init__(key)
        self.key, self.line, self.column, self.first_line = key, line, column, first_line


def load_scene(path: str | Path, *, build_stance: bool = True) -> Scene:
    """Read and validate a scene file.

    Args:
        path: a ``.yaml``/``.yml`` scene, a ``.json`` scene in our format, or a pymanoid stance
            ``.json`` (``com``, per-contact ``pos``, ``rpy``, ``shape``, ``friction``).
        build_stance: also build the feasibility stance (kept as ``scene.stance``), so that
            every value the contact models reject is reported here, with its field path.

    Returns:
        The scene; positions [m] and orientations are in the world frame, forces in [N].

    Raises:
        SceneError: missing or unreadable file, invalid YAML/JSON, or an invalid scene.
    """
    file = str(path)
    path = Path(path)
    text = _read_text(path, file)
    return scene_from_text(text, file=file, base_dir=path.parent, json_format=path.suffix.lower()
                           == ".json", default_name=path.stem, build_stance=build_stance)


def _read_text(path: Path, file: str) -> str:
    try:
        return read_text_file(path, what="scene file")
    except InvalidInputError as exc:
        raise SceneError(file, "", str(exc)) from None


def read_scene_document(path: str | Path) -> Any:
    """Read a scene file into its raw document (YAML, or JSON by suffix), not yet validated.

    The reading limits apply (:mod:`scenes.input_limits`): a regular file of bounded size,
    bounded nesting and values, scalar and unique keys.

    Raises:
        SceneError: the file cannot be read or parsed, or exceeds a limit.
    """
    file, path = str(path), Path(path)
    text = _read_text(path, file)
    data = _parse_json(text, file) if path.suffix.lower() == ".json" else _parse_yaml(text, file)
    _check_limits(data, file)
    return data


def _check_limits(data: Any, file: str) -> None:
    try:
        check_document(data)
    except LimitError as exc:
        raise SceneError(file, exc.field, exc.problem) from None


def scene_from_text(
    text: str,
    *,
    file: str = "<scene>",
    base_dir: Path | None = None,
    json_format: bool = False,
    default_name: str = "scene",
    build_stance: bool = True,
) -> Scene:
    """Parse scene text (YAML, or JSON when `json_format`) and validate it.

    Args:
        text: the document.
        file: name used in error messages.
        base_dir: directory for relative robot paths.
        json_format: parse as JSON (our format or a pymanoid stance) instead of YAML.
        default_name: scene name for a pymanoid stance (which has none).
        build_stance: see :func:`load_scene`.

    Raises:
        SceneError: see :func:`load_scene`.
    """
    data = _parse_json(text, file) if json_format else _parse_yaml(text, file)
    if json_format and is_pymanoid_stance(data):
        data = pymanoid_to_scene_data(data, file=file, name=default_name)
    return scene_from_data(data, file=file, base_dir=base_dir, build_stance=build_stance)


def _parse_yaml(text: str, file: str) -> Any:
    try:
        data = yaml.load(text, Loader=_SceneYamlLoader)  # noqa: S506 (a SafeLoader subclass)
    except _DuplicateKeyError as exc:
        raise SceneError(file, f"line {exc.line}, column {exc.column}",
                         f"duplicate key {exc.key!r} (first at line {exc.first_line})") from exc
    except _YamlLimitError as exc:
        mark = exc.problem_mark
        raise SceneError(file, f"line {mark.line + 1}, column {mark.column + 1}",
                         exc.problem) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise SceneError(file, where, f"invalid YAML: {problem}") from exc
    if data is None:
        raise SceneError(file, "", "the file is empty")
    return data


def _parse_json(text: str, file: str) -> Any:
    try:
        return json.loads(text, parse_int=_json_int)
    except json.JSONDecodeError as exc:
        raise SceneError(file, f"line {exc.lineno}, column {exc.colno}",
                         f"invalid JSON: {exc.msg}") from exc
    except _JsonIntegerTooLong as exc:
        raise SceneError(file, "", f"an integer of {exc.args[0]} digits; at most "
                         f"{MAX_INT_DIGITS}") from None
    except RecursionError:  # the C decoder's own depth limit, far beyond MAX_DEPTH
        raise SceneError(file, "", f"nested more than {MAX_DEPTH} levels deep") from None


def scene_from_data(
    data: Any, *, file: str = "<scene>", base_dir: Path | None = None, build_stance: bool = True
) -> Scene:
    """Validate a parsed document (nested dicts and lists) and build the :class:`Scene`.

    Raises:
        SceneError: see :func:`load_scene`.
    """
    if not isinstance(data, dict):
        raise SceneError(file, "", "a scene must be a mapping with keys such as name and "
                         f"contacts, got {describe_value(data)}")
    _check_limits(data, file)
    try:
        model = SceneModel.model_validate(data)
    except ValidationError as exc:
        raise SceneError(file, *first_problem(exc, SceneModel)) from exc
    mass, mass_from_robot, frames = _mass_and_frames(model, file, base_dir)
    for index, contact in enumerate(model.contacts):
        if frames is not None and contact.link is not None and contact.link not in frames:
            raise SceneError(file, f"contacts[{index}].link",
                             _unknown_link(contact.link, str(model.robot), frames))
    scene = Scene(
        name=model.name,
        contacts=tuple(contact_from_entry(c, file=file, path=f"contacts[{i}]")
                       for i, c in enumerate(model.contacts)),
        mass=mass,
        mass_from_robot=mass_from_robot,
        com=_tuple(model.com),
        gravity=_tuple(model.gravity) or DEFAULT_GRAVITY,
        loads=tuple(SceneLoad(name=ld.name, point=_tuple(ld.point), wrench=_tuple(ld.wrench),
                              link=ld.link)
                    for ld in model.loads),
        robot=model.robot,
        description=model.description,
        source=model.source,
        expect=model.expect,
        controller=None if model.controller is None else controller_from_model(model.controller),
        ground=ground_from_model(model.ground, file),
        motion=None if model.motion is None else motion_from_model(model.motion),
        table=table_from_model(model.table),
        file=file,
    )
    if build_stance:
        _ = scene.stance  # built once here, kept for the analysis
    return scene


def _mass_and_frames(
    model: SceneModel, file: str, base_dir: Path | None
) -> tuple[float, bool, frozenset[str] | None]:
    if model.robot is None:
        if model.mass is None:
            raise SceneError(file, "mass", "is required when no robot is given")
        return model.mass, False, None
    try:
        info = read_robot_model(resolve_robot(model.robot, base_dir=base_dir))
    except InvalidInputError as exc:
        raise SceneError(file, "robot", str(exc)) from exc
    if model.mass is not None:
        return model.mass, False, info.frames
    if not info.mass > 0:
        raise SceneError(file, "mass", f"is required: robot {model.robot!r} lists no masses")
    return info.mass, True, info.frames


def _unknown_link(link: str, robot: str, frames: frozenset[str]) -> str:
    close = difflib.get_close_matches(link, sorted(frames), n=1, cutoff=0.6)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    return f"{link!r} is not a body or site of robot {robot!r}{hint}"


def _tuple(values: list[float] | None) -> Any:
    return None if values is None else tuple(float(v) for v in values)
