"""Load and "save as" inside one folder: never elsewhere, never over a file that is not a scene.

The folder is ``--save-dir`` or the loaded scene's folder (the working directory for a built-in
scene); the command prints it at start. Names are plain file names ending in ``.yaml``, ``.yml``
or ``.json``: no path separators, no leading dot, no links. :func:`save_as` refuses an existing
file unless "Overwrite" is ticked, and even then only when that file is a scene (a mapping with
``contacts``); a replaced file keeps its mode, a new one gets the usual ``0666 & ~umask``.
Messages name the file and the problem, never the file's contents. The panel is
:class:`FilesPanel`.
"""

from __future__ import annotations

import json
import os
import stat
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

import scenes.library
from feasibility.exceptions import InvalidInputError
from scenes import load_scene, load_scene_reference
from scenes.exceptions import SceneError
from scenes.library import library_names
from scenes.save import scene_to_data, scene_to_yaml, write_text_atomically
from scenes.scene import Scene

__all__ = ["SCENE_SUFFIXES", "FilesPanel", "check_name", "default_save_name", "load_in_folder",
           "save_as", "save_folder", "scene_text"]

SCENE_SUFFIXES = (".yaml", ".yml", ".json")
"""The file name endings Load and Save as accept."""


def save_folder(scene: Scene, save_dir: str | None) -> Path:
    """The folder Load and Save as use: `save_dir`, else the scene's folder, else the cwd.

    Raises:
        InvalidInputError: `save_dir` is not an existing folder.
    """
    if save_dir is not None:
        folder = Path(save_dir).expanduser()
        if not folder.is_dir():
            raise InvalidInputError(f"--save-dir {save_dir}: not an existing folder")
        return folder.resolve()
    library_dir = Path(scenes.library.__file__).resolve().parent
    path = Path(scene.file)
    if scene.file.startswith("<") or path.resolve().parent == library_dir:
        return Path.cwd().resolve()
    return path.resolve().parent


def default_save_name(scene: Scene) -> str:
    """A new file name for "save as": ``<stem>_edited.yaml`` (the scene's name for a built-in)."""
    library_dir = Path(scenes.library.__file__).resolve().parent
    path = Path(scene.file)
    if scene.file.startswith("<") or path.resolve().parent == library_dir:
        stem = "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in scene.name)
        return f"{stem}_edited.yaml"
    return f"{path.stem}_edited.yaml"


def check_name(name: str) -> str | None:
    """Why `name` is not an acceptable scene file name in the folder, or None."""
    if not name:
        return "give a file name"
    if "/" in name or "\\" in name or "\0" in name or name in (".", ".."):
        return f"{name!r}: a plain file name, without folders (files go to the save folder)"
    if name.startswith("."):
        return f"{name!r}: a name must not start with '.'"
    if Path(name).suffix.lower() not in SCENE_SUFFIXES:
        return f"{name!r}: the name must end in .yaml, .yml or .json"
    if len(name.encode()) > 255:
        return "the name is longer than 255 bytes"
    return None


def _is_scene_file(path: Path) -> bool:
    try:
        text = path.read_text(encoding="utf-8")
        data = json.loads(text) if path.suffix.lower() == ".json" else yaml.safe_load(text)
    except (OSError, UnicodeDecodeError, ValueError, yaml.YAMLError):
        return False
    return isinstance(data, dict) and "contacts" in data


def scene_text(scene: Scene, name: str) -> str:
    """The scene as the file `name` holds it: JSON for ``.json``, YAML otherwise."""
    if Path(name).suffix.lower() == ".json":
        return json.dumps(scene_to_data(scene), indent=2) + "\n"
    return scene_to_yaml(scene)


def save_as(scene: Scene, folder: Path, name: str, *, overwrite: bool) -> tuple[bool, str]:
    """Write `scene` to ``folder/name`` (YAML, or JSON for a ``.json`` name).

    Args:
        scene: the edited scene.
        folder: the save folder.
        name: a plain file name (see :func:`check_name`).
        overwrite: replace an existing scene file (the "Overwrite" box).

    Returns:
        (saved, one-line message), e.g. ``(False, "edited.yaml exists; tick 'Overwrite' to
        replace it")``.
    """
    name = name.strip()
    problem = check_name(name)
    if problem is not None:
        return False, f"save as: {problem}"
    target = folder / name
    mode = 0o666 & ~_umask()
    if target.is_symlink():
        return False, f"save as: {name} is a link; links are never written through"
    if target.exists():
        if not overwrite:
            return False, f"{name} exists; tick 'Overwrite' to replace it"
        if not target.is_file() or not _is_scene_file(target):
            return False, f"save as: {name} exists and is not a scene file; it is left as it is"
        mode = stat.S_IMODE(target.stat().st_mode)
    try:
        write_text_atomically(target, scene_text(scene, name))
        os.chmod(target, mode)
    except OSError as exc:
        return False, f"save as: {name} cannot be written: {exc.strerror or exc}"
    return True, f"saved {target}"


def _umask() -> int:
    current = os.umask(0o022)
    os.umask(current)
    return current


def _content_free(exc: SceneError, name: str) -> str:
    problem = exc.problem.split(", got ")[0]
    where = f"{exc.field_path}: " if exc.field_path else ""
    return f"{name}: {where}{problem}"


def load_in_folder(reference: str, folder: Path) -> Scene | str:
    """Load a built-in scene name or a scene file of `folder`; else the one-line reason.

    The reason names the file and the problem, never the file's contents.
    """
    reference = reference.strip()
    builtin = set(library_names())
    if reference in builtin:
        return load_scene_reference(reference)
    problem = check_name(reference)
    if problem is not None:
        return f"load: {problem} (or a built-in scene name)"
    path = folder / reference
    if path.is_symlink():
        return f"load: {reference} is a link; only files in the folder are loaded"
    try:
        return load_scene(path)
    except SceneError as exc:
        return _content_free(exc, reference)


class FilesPanel:
    """Load / save-as controls of one tab (inside the one folder).

    Args:
        gui: the tab's Viser GUI API.
        scene: the loaded scene (for the default names).
        folder: the save folder.
        on_load: called with the loaded :class:`Scene`.
        current: returns the scene to save.
        notify: shows a message (text, error flag).
        download: sends a file (name, bytes) to the browser's downloads.
        polygon_svg: returns the current polygon figure as SVG text.
    """

    def __init__(self, gui: Any, scene: Scene, folder: Path, *,
                 on_load: Callable[[Scene], None], current: Callable[[], Scene],
                 notify: Callable[..., None], download: Callable[[str, bytes], None],
                 polygon_svg: Callable[[], str]) -> None:
        library = library_names()
        self.folder = folder
        with gui.add_folder("File", expand_by_default=False):
            gui.add_markdown(f"Folder: `{folder}`")
            self.library = gui.add_dropdown("Built-in scene", ("(choose)", *library),
                                            hint="Fill 'Scene file' with a built-in scene")
            self.path = gui.add_text("Scene file", "" if scene.file.startswith("<")
                                     else Path(scene.file).name,
                                     hint="A built-in scene name, or a .yaml/.yml/.json file "
                                          "name in the folder above")
            self.load = gui.add_button("Load", hint="Replace this tab's scene")
            self.save_path = gui.add_text("Save as", default_save_name(scene),
                                          hint="File name in the folder (.yaml, .yml, .json)")
            self.overwrite = gui.add_checkbox("Overwrite", initial_value=False,
                                              hint="Replace an existing scene file once")
            self.save = gui.add_button("Save as", hint="Write the edited scene")
            self.export_scene = gui.add_button(
                "Download scene (YAML)", hint="The current scene as a YAML download")
            self.export_svg = gui.add_button(
                "Download polygon (SVG)", hint="Top view of polygon, contacts and CoM [m]")

        @self.export_scene.on_click
        def _(_: Any) -> None:
            scene = current()
            download(default_save_name(scene).replace("_edited", ""),
                     scene_text(scene, "scene.yaml").encode())

        @self.export_svg.on_click
        def _(_: Any) -> None:
            name = default_save_name(current()).replace("_edited.yaml", "_polygon.svg")
            download(name, polygon_svg().encode())

        @self.library.on_update
        def _(event: Any) -> None:
            if event.client is not None and self.library.value != "(choose)":
                self.path.value = self.library.value

        @self.load.on_click
        def _(_: Any) -> None:
            loaded = load_in_folder(self.path.value, self.folder)
            if isinstance(loaded, str):
                notify(loaded, error=True)
                return
            self.save_path.value = default_save_name(loaded)
            on_load(loaded)
            notify(f"loaded {loaded.name}", error=False)

        @self.save.on_click
        def _(_: Any) -> None:
            saved, message = save_as(current(), self.folder, self.save_path.value,
                                     overwrite=bool(self.overwrite.value))
            self.overwrite.value = False  # asking again for the next save
            notify(message, error=not saved)
