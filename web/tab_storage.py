"""Keep a tab's edited scene across a page reload (the browser's per-tab storage).

A tab is named by an id kept in the browser's ``sessionStorage``, which survives a reload of that
tab but is not shared with other tabs (a duplicated tab gets a copy). On connect the server runs
a few lines of JavaScript that create the id if the tab has none and hand it over through the
origin's ``localStorage`` under a one-time key (Viser's messages are handled in order, so the
script has run when the server reads the key, and the key is removed right away). After each
finished edit the scene is written (as JSON, the scene file format) under a key of this launch
(its token) and this tab; a reloaded tab starts from it, a new tab or a new launch from the scene
file.
"""

from __future__ import annotations

import json
import secrets
from typing import Any

from viser._messages import RunJavascriptMessage

from scenes.exceptions import SceneError
from scenes.load import scene_from_text
from scenes.save import scene_to_data
from scenes.scene import Scene

__all__ = ["restore_scene", "storage_key", "store_scene", "tab_id"]

_TIMEOUT = 2.0  # seconds to wait for the browser's answer
_VISER_PREFIX = "viser-user:"  # the prefix Viser's local_storage API puts before every key
_TAB_KEY = "stancelab-tab"  # the sessionStorage key of this tab's id

_HANDOVER = """try {{
  let id = window.sessionStorage.getItem("{tab}");
  if (!id) {{
    id = (window.crypto && window.crypto.randomUUID) ? window.crypto.randomUUID()
      : String(Math.random()).slice(2) + String(Date.now());
    window.sessionStorage.setItem("{tab}", id);
  }}
  window.localStorage.setItem("{key}", id);
}} catch (error) {{}}"""


def tab_id(client: Any) -> str | None:
    """This tab's id (kept in its sessionStorage across reloads), or None (storage blocked)."""
    handover = f"stancelab-handover-{secrets.token_hex(8)}"
    source = _HANDOVER.format(tab=_TAB_KEY, key=_VISER_PREFIX + handover)
    # Viser has no public call for a script; its local_storage handle queues the same way
    client._websock_connection.queue_message(RunJavascriptMessage(source=source))  # noqa: SLF001
    try:
        value = client.local_storage.get_item(handover, timeout=_TIMEOUT)
    except (RuntimeError, TimeoutError):  # storage blocked, tab gone, no answer
        return None
    client.local_storage.remove_item(handover)
    return value or None


def storage_key(token: str, tab: str) -> str:
    """The storage key of one launch and one tab."""
    return f"stancelab-scene-{token[:16]}-{tab[:40]}"


def store_scene(client: Any, token: str, tab: str | None, scene: Scene) -> None:
    """Write `scene` to the tab's storage (fire and forget; nothing without a tab id)."""
    if tab is not None:
        client.local_storage.set_item(storage_key(token, tab),
                                      json.dumps(scene_to_data(scene)))


def restore_scene(client: Any, token: str, tab: str | None, original: Scene) -> Scene | None:
    """The scene this launch's tab `tab` last stored, or None (nothing stored, unreadable).

    The restored scene keeps the `original`'s file (the save folder and default names).
    """
    if tab is None:
        return None
    try:
        text = client.local_storage.get_item(storage_key(token, tab), timeout=_TIMEOUT)
    except (RuntimeError, TimeoutError):  # storage blocked, tab gone, no answer
        return None
    if not text:
        return None
    try:
        return scene_from_text(text, file=original.file, json_format=True)
    except SceneError:
        return None
