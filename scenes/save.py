"""Scene -> YAML, round-trip stable: ``load_scene(save_scene(s, p)) == s``.

Saved files are explicit: every contact's pyramid and rectangle model is written out (also when
the source relied on the default), and nothing is written over an existing file unless the
caller asks.
"""

from __future__ import annotations

import errno
import os
import stat
import tempfile
from pathlib import Path
from typing import Any

import yaml

from scenes.contacts import SceneContact
from scenes.controller_block import controller_data
from scenes.exceptions import SceneError
from scenes.ground_block import ground_data
from scenes.motion_block import motion_data
from scenes.scene import DEFAULT_GRAVITY, Scene
from scenes.table_block import table_data

__all__ = ["save_scene", "scene_to_data", "scene_to_yaml"]

_HEADER = "# Stancelab scene: see docs/scene-format.md (SI units, world frame z up)\n"


def _contact_data(contact: SceneContact) -> dict[str, Any]:
    data: dict[str, Any] = {"name": contact.name}
    if contact.link is not None:
        data["link"] = contact.link
    data["type"] = contact.kind
    data["position"] = list(contact.position)
    if contact.rpy is not None:
        data["rpy"] = list(contact.rpy)
    elif contact.quat_wxyz is not None:
        data["orientation"] = list(contact.quat_wxyz)
    geometry = contact.geometry_data()
    model = geometry.pop("model", None)
    data.update(geometry)
    data["friction"] = contact.friction
    data["pyramid"] = {"kind": contact.pyramid.kind, "edges": contact.pyramid.edges}
    if model is not None:
        data["model"] = model
    data["fmin"] = contact.fmin
    if contact.fmax is not None:
        data["fmax"] = contact.fmax
    return data


def scene_to_data(scene: Scene) -> dict[str, Any]:
    """Return the scene as a document in the scene-file layout (plain dicts, lists, floats).

    The mass is left out when it came from the robot model; gravity when it is the default.
    """
    data: dict[str, Any] = {"name": scene.name}
    for key in ("description", "source", "robot"):
        if getattr(scene, key) is not None:
            data[key] = getattr(scene, key)
    if not scene.mass_from_robot:
        data["mass"] = scene.mass
    if scene.com is not None:
        data["com"] = list(scene.com)
    if tuple(scene.gravity) != DEFAULT_GRAVITY:
        data["gravity"] = list(scene.gravity)
    if scene.expect is not None:
        data["expect"] = scene.expect
    data["contacts"] = [_contact_data(c) for c in scene.contacts]
    if scene.controller is not None:
        data["controller"] = controller_data(scene.controller)
    if scene.ground:
        data["ground"] = ground_data(scene.ground)
    if scene.motion is not None:
        data["motion"] = motion_data(scene.motion)
    if scene.table is not None:
        data["table"] = table_data(scene.table)
    if scene.loads:
        data["loads"] = [
            {"name": ld.name, "point": list(ld.point), "wrench": list(ld.wrench),
             **({"link": ld.link} if ld.link is not None else {})}
            for ld in scene.loads
        ]
    return data


def scene_to_yaml(scene: Scene) -> str:
    """Return the scene as YAML text (block mappings, flow-style number lists)."""
    body = yaml.safe_dump(scene_to_data(scene), sort_keys=False, default_flow_style=None,
                          allow_unicode=True, width=100)
    return _HEADER + body


def save_scene(scene: Scene, path: str | Path, *, overwrite: bool = False) -> Path:
    """Write the scene as YAML to `path` (atomically: a temporary file, then a rename).

    Args:
        scene: the scene.
        path: the target file.
        overwrite: replace an existing file; without it an existing file is an error.

    Returns:
        The path written.

    Raises:
        SceneError: the file exists (and not `overwrite`), or it cannot be written.
    """
    target = Path(path)
    if target.exists() and not overwrite:
        raise SceneError(str(path), "", "already exists; refusing to overwrite it")
    try:
        write_text_atomically(target, scene_to_yaml(scene))
    except OSError as exc:
        raise SceneError(str(path), "", f"cannot be written: {exc.strerror or exc}") from exc
    return target


def write_text_atomically(target: Path, text: str) -> None:
    """Write `text` (UTF-8) to `target` like :func:`write_bytes_atomically`."""
    write_bytes_atomically(target, text.encode("utf-8"))


def _new_file_mode() -> int:
    """0o666 less the process umask: the mode ``open()`` gives a new file."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("Umask:"):
                return 0o666 & ~int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)  # elsewhere: read it by setting it, and put it back at once
    os.umask(mask)
    return 0o666 & ~mask


def write_bytes_atomically(target: Path, data: bytes) -> None:
    """Write `data` to a temporary file beside `target`, then rename it over `target`.

    A reader never sees a half-written file and a failed write (a full disk) leaves nothing
    behind. A new file gets the mode ``open()`` would give it (0666 less the umask), a replaced
    one keeps its mode. A target that exists and
    is a character device or a FIFO (``/dev/null``, ``/dev/stdout``, a pipe) is written
    directly, never replaced by a regular file.

    Raises:
        OSError: the file cannot be written (the temporary file is removed), or `target` is a
            folder, a block device or a socket.
    """
    try:
        mode = target.stat().st_mode
    except FileNotFoundError:
        mode = None
    if mode is not None and (stat.S_ISCHR(mode) or stat.S_ISFIFO(mode)):
        with open(target, "wb") as handle:
            handle.write(data)
        return
    if mode is not None and not stat.S_ISREG(mode):
        what = "a folder" if stat.S_ISDIR(mode) else "not a regular file, device or FIFO"
        raise OSError(errno.EINVAL, f"is {what}")
    tmp: str | None = None
    try:
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
        os.chmod(tmp, stat.S_IMODE(mode) if mode is not None else _new_file_mode())
        os.replace(tmp, target)
    except OSError:
        if tmp is not None:
            Path(tmp).unlink(missing_ok=True)
        raise
