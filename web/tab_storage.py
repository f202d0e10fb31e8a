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
from dataclasses import dataclass
from typing import Any

from viser._messages import RunJavascriptMessage

from scenes.exceptions import SceneError
from scenes.load import scene_from_text
from scenes.save import scene_to_data
from scenes.scene import Scene

__all__ = ["TabState", "restore_scene", "storage_key", "store_scene", "tab_state"]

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
  const scene = window.localStorage.getItem("{prefix}{scene_key}-" + id);
  window.localStorage.setItem("{handover}", JSON.stringify({{tab: id, scene: scene}}));
}} catch (error) {{}}"""


@dataclass(frozen=True)
class TabState:
    """What the browser keeps for one tab: its id and the scene text it last stored (or None)."""

    tab: str
    scene_text: str | None


def tab_state(client: Any, token: str) -> TabState | None:
    """Return this tab's id and the scene it stored, in one round trip (or None).

    The id is the tab's sessionStorage's (kept across reloads); None when storage is blocked or
    the browser does not answer.
    """
    handover = f"stancelab-handover-{secrets.token_hex(8)}"
    source = _HANDOVER.format(tab=_TAB_KEY, prefix=_VISER_PREFIX,
                              scene_key=_scene_prefix(token), handover=_VISER_PREFIX + handover)
    # Viser has no public call for a script; its local_storage handle queues the same way
    client._websock_connection.queue_message(RunJavascriptMessage(source=source))  # noqa: SLF001
    try:
        value = client.local_storage.get_item(handover, timeout=_TIMEOUT)
    except (RuntimeError, TimeoutError):  # storage blocked, tab gone, no answer
        return None
    client.local_storage.remove_item(handover)
    try:
        data = json.loads(value or "")
    except json.JSONDecodeError:
        return None
    tab, text = data.get("tab"), data.get("scene")
    if not isinstance(tab, str) or not tab:
        return None
    return TabState(tab[:40], text if isinstance(text, str) else None)


def _scene_prefix(token: str) -> str:
    return f"stancelab-scene-{token[:16]}"


def storage_key(token: str, tab: str) -> str:
    """The storage key of one launch and one tab."""
    return f"{_scene_prefix(token)}-{tab[:40]}"


def store_scene(client: Any, token: str, tab: str | None, scene: Scene) -> None:
    """Write `scene` to the tab's storage (fire and forget; nothing without a tab id)."""
    if tab is not None:
        client.local_storage.set_item(storage_key(token, tab),
                                      json.dumps(scene_to_data(scene)))


def restore_scene(state: TabState | None, original: Scene) -> Scene | None:
    """The scene a tab last stored (`state`, from :func:`tab_state`), or None (none, unreadable).

    The restored scene keeps the `original`'s file (the save folder and default names).
    """
    if state is None or not state.scene_text:
        return None
    try:
        return scene_from_text(state.scene_text, file=original.file, json_format=True)
    except SceneError:
        return None
