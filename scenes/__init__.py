"""Scene files: the YAML format, loading, saving, the built-in library, Scene -> Stance.

Evaluating a scene with the whole feasibility pipeline is :func:`scenes.evaluation.evaluate_scene`
(kept out of this facade so that ``import scenes`` does not load the solvers).
"""

from scenes.contacts import (
    DEFAULT_PYRAMID,
    PointSceneContact,
    PolygonSceneContact,
    RectangleSceneContact,
    SceneContact,
)
from scenes.exceptions import SceneError, SceneEvaluationError
from scenes.json_schema import scene_json_schema
from scenes.library import (
    LibraryEntry,
    list_library,
    load_library_scene,
    load_scene_reference,
)
from scenes.load import load_scene, scene_from_data, scene_from_text
from scenes.robot_registry import robot_names
from scenes.save import save_scene, scene_to_data, scene_to_yaml
from scenes.scene import Scene, SceneLoad
from scenes.to_stance import scene_to_stance

__all__ = [
    "DEFAULT_PYRAMID",
    "LibraryEntry",
    "PointSceneContact",
    "PolygonSceneContact",
    "RectangleSceneContact",
    "Scene",
    "SceneContact",
    "SceneError",
    "SceneEvaluationError",
    "SceneLoad",
    "list_library",
    "load_library_scene",
    "load_scene",
    "load_scene_reference",
    "robot_names",
    "save_scene",
    "scene_from_data",
    "scene_from_text",
    "scene_json_schema",
    "scene_to_data",
    "scene_to_stance",
    "scene_to_yaml",
]
