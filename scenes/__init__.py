"""Scene files: the YAML format, loading, saving, the built-in library, and the one analysis.

The door::

    scene = load_scene("my_scene.yaml")          # or load_scene_reference("hand-on-wall")
    result = analyse(scene, AnalysisOptions(method="ray_shooting", robustness=False))
    result.verdict, result.polygon.vertices, result.com_margin.distance

- :func:`load_scene`, :func:`scene_from_text`, :func:`scene_from_data` read and validate a
  scene (one-line :class:`SceneError` naming the file and the field); :func:`save_scene` and
  :func:`scene_to_yaml` write one; :func:`scene_json_schema` is its JSON Schema.
- :class:`Scene` (contacts, mass, CoM, gravity, :class:`SceneLoad` s), its contacts the typed
  family :class:`RectangleSceneContact`, :class:`PointSceneContact`,
  :class:`PolygonSceneContact` (base :class:`SceneContact`), each with ``to_contact()``; the
  stance is ``scene.stance`` (built once).
- :func:`analyse` with :class:`AnalysisOptions` -> :class:`SceneEvaluation`: what
  `stancelab check`, `report` and the web app show (loaded on first use, so that
  ``import scenes`` does not load the solvers).
- The built-in library: :func:`list_library`, :func:`load_library_scene`,
  :func:`load_scene_reference` (a file or a library name); :func:`robot_names`.
"""

from feasibility.lazy_exports import lazy_exports
from feasibility.version import __version__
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

_LAZY = {"AnalysisOptions": "scenes.evaluation", "SceneEvaluation": "scenes.evaluation",
         "analyse": "scenes.evaluation"}
__getattr__, __dir__ = lazy_exports(__name__, _LAZY, globals())

__all__ = [  # noqa: F822 - the lazy names resolve through __getattr__
    "AnalysisOptions",
    "DEFAULT_PYRAMID",
    "LibraryEntry",
    "PointSceneContact",
    "PolygonSceneContact",
    "RectangleSceneContact",
    "Scene",
    "SceneContact",
    "SceneError",
    "SceneEvaluation",
    "SceneEvaluationError",
    "SceneLoad",
    "__version__",
    "analyse",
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
