"""The built-in scene library: one YAML file per scene, each with a description and a source.

Scenes are looked up by their ``name`` (``hand-on-wall``) or file stem (``hand_on_wall``).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from scenes.exceptions import SceneError
from scenes.load import load_scene
from scenes.scene import Scene

__all__ = [
    "LIBRARY_DIR",
    "LibraryEntry",
    "library_names",
    "library_path",
    "list_library",
    "load_library_scene",
    "load_scene_reference",
]

LIBRARY_DIR = Path(__file__).resolve().parent
"""Directory of the built-in scene files."""


@dataclass(frozen=True)
class LibraryEntry:
    """One built-in scene.

    Attributes:
        name: the scene's ``name``.
        file: its YAML file.
        description: one-line description.
        source: where it comes from (thesis section, paper).
        expect: the expected verdict at its CoM ("feasible"/"infeasible"), or None.
    """

    name: str
    file: Path
    description: str
    source: str
    expect: str | None


def _files() -> list[Path]:
    return sorted(LIBRARY_DIR.glob("*.yaml"))


def library_names() -> tuple[str, ...]:
    """Return the built-in scenes' file stems, sorted (no file is read: for menus)."""
    return tuple(file.stem for file in _files())


def list_library() -> tuple[LibraryEntry, ...]:
    """Return every built-in scene (loaded and validated), sorted by file name."""
    entries = []
    for file in _files():
        scene = load_scene(file, build_stance=False)
        entries.append(LibraryEntry(scene.name, file, scene.description or "",
                                    scene.source or "", scene.expect))
    return tuple(entries)


def library_path(name: str) -> Path:
    """Return the file of the built-in scene `name` (scene name or file stem).

    Raises:
        SceneError: no such scene; the message lists the names.
    """
    stem = name.removesuffix(".yaml").replace("-", "_")
    candidate = LIBRARY_DIR / f"{stem}.yaml"
    if stem and "/" not in stem and candidate.is_file():
        return candidate
    names = ", ".join(f.stem.replace("_", "-") for f in _files())
    raise SceneError(name, "", f"no built-in scene of that name; built-in scenes are {names}")


def load_library_scene(name: str) -> Scene:
    """Load the built-in scene `name` (scene name or file stem).

    Raises:
        SceneError: unknown name.
    """
    return load_scene(library_path(name))


def load_scene_reference(reference: str) -> Scene:
    """Load `reference` as a scene file if it exists, else as a built-in scene name.

    Raises:
        SceneError: neither a readable file nor a built-in name ("file not found"), or an
            invalid scene.
    """
    path = Path(reference)
    if path.exists() or path.suffix or "/" in reference:
        return load_scene(path)
    try:
        file = library_path(reference)
    except SceneError:
        raise SceneError(reference, "", "file not found, and no built-in scene has that name "
                         "(`stancelab scenes` lists them)") from None
    return load_scene(file)  # a broken built-in scene names its own file and field
