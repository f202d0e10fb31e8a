"""Load another scene, and save the edited one as YAML ("save as": never a silent overwrite).

:func:`save_as` refuses an existing file unless the user ticked "Overwrite" for exactly that
path, and the default file name is a new one beside the loaded file (``<stem>_edited.yaml``), so
the loaded file is replaced only when asked. The panel is :class:`FilesPanel`.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import scenes.library
from scenes import list_library, load_scene_reference, save_scene
from scenes.exceptions import SceneError
from scenes.scene import Scene

__all__ = ["FilesPanel", "default_save_path", "load_reference", "save_as"]


def default_save_path(scene: Scene) -> str:
    """A new file name for "save as": beside the loaded file, ``<stem>_edited.yaml``.

    For a built-in scene (its file is inside the package) or an in-memory one it is
    ``<name>_edited.yaml`` in the working directory.
    """
    path = Path(scene.file)
    library_dir = Path(scenes.library.__file__).resolve().parent
    if scene.file.startswith("<") or path.resolve().parent == library_dir:
        return f"{scene.name.replace(' ', '_')}_edited.yaml"
    return str(path.with_name(f"{path.stem}_edited.yaml"))


def save_as(scene: Scene, path: str, *, overwrite: bool) -> tuple[bool, str]:
    """Write `scene` as YAML to `path`.

    Args:
        scene: the edited scene.
        path: target file (relative to the working directory).
        overwrite: replace an existing file (the "Overwrite" box); otherwise it is refused.

    Returns:
        (saved, one-line message): e.g. ``(False, "edited.yaml exists; tick 'Overwrite' to
        replace it")``.
    """
    target = path.strip()
    if not target:
        return False, "save as: give a file name"
    if Path(target).exists() and not overwrite:
        return False, f"{target} exists; tick 'Overwrite' to replace it"
    try:
        written = save_scene(scene, target, overwrite=overwrite)
    except SceneError as exc:
        return False, str(exc)
    return True, f"saved {written}"


def load_reference(reference: str) -> Scene | str:
    """Load a scene file or built-in scene name; the error line instead of raising."""
    try:
        return load_scene_reference(reference.strip())
    except SceneError as exc:
        return str(exc)


class FilesPanel:
    """Load / save-as controls of one tab.

    Args:
        gui: the tab's Viser GUI API.
        scene: the loaded scene (for the default names).
        on_load: called with the loaded :class:`Scene`.
        current: returns the scene to save.
        notify: shows a message (text, error flag).
    """

    def __init__(self, gui: Any, scene: Scene, *, on_load: Callable[[Scene], None],
                 current: Callable[[], Scene], notify: Callable[..., None]) -> None:
        self._notify = notify
        library = tuple(entry.file.stem for entry in list_library())
        with gui.add_folder("File", expand_by_default=False):
            self.library = gui.add_dropdown("Built-in scene", ("(choose)", *library))
            self.path = gui.add_text("Scene file", "" if scene.file.startswith("<")
                                     else scene.file)
            self.load = gui.add_button("Load")
            self.save_path = gui.add_text("Save as", default_save_path(scene))
            self.overwrite = gui.add_checkbox("Overwrite", initial_value=False)
            self.save = gui.add_button("Save as")

        @self.library.on_update
        def _(event: Any) -> None:
            if event.client is not None and self.library.value != "(choose)":
                self.path.value = self.library.value

        @self.load.on_click
        def _(_: Any) -> None:
            loaded = load_reference(self.path.value)
            if isinstance(loaded, str):
                notify(loaded, error=True)
                return
            self.save_path.value = default_save_path(loaded)
            on_load(loaded)
            notify(f"loaded {loaded.name}", error=False)

        @self.save.on_click
        def _(_: Any) -> None:
            saved, message = save_as(current(), self.save_path.value,
                                     overwrite=bool(self.overwrite.value))
            self.overwrite.value = False  # asking again for the next save
            notify(message, error=not saved)
