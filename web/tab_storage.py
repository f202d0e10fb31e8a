"""Keep a tab's edited scene across a page reload (the browser's storage, per launch).

After each finished edit the scene is written (as JSON, the scene file format) to the
browser's storage under a key of this launch (its token); a tab that connects later in the
same launch, e.g. after a reload, starts from it. The storage is the origin's, so tabs of one
launch share the last edited scene; a new launch starts from the scene file again.
"""

from __future__ import annotations

import json
from typing import Any

from scenes.exceptions import SceneError
from scenes.load import scene_from_text
from scenes.save import scene_to_data
from scenes.scene import Scene

__all__ = ["restore_scene", "store_scene", "storage_key"]

_TIMEOUT = 2.0  # seconds to wait for the browser's answer


def storage_key(token: str) -> str:
    """The storage key of one launch."""
    return f"stancelab-scene-{token[:16]}"


def store_scene(client: Any, token: str, scene: Scene) -> None:
    """Write `scene` to the tab's storage (fire and forget)."""
    client.local_storage.set_item(storage_key(token), json.dumps(scene_to_data(scene)))


def restore_scene(client: Any, token: str, original: Scene) -> Scene | None:
    """The scene this launch's tab last stored, or None (nothing stored, unreadable, refused).

    The restored scene keeps the `original`'s file (the save folder and default names).
    """
    try:
        text = client.local_storage.get_item(storage_key(token), timeout=_TIMEOUT)
    except (RuntimeError, TimeoutError):  # storage blocked, tab gone, no answer
        return None
    if not text:
        return None
    try:
        return scene_from_text(text, file=original.file, json_format=True)
    except SceneError:
        return None
