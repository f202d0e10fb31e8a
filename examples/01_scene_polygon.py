"""Load a scene (a file or a built-in name) and print its support polygon and verdict.

Run: .venv/bin/python examples/01_scene_polygon.py [SCENE]   (default: hand-on-wall)
"""

from __future__ import annotations

import sys

from scenes import AnalysisOptions, analyse, load_scene_reference


def main(argv: list[str]) -> None:
    """Print the polygon's vertices [m] (world x-y), the CoM margin [m] and the verdict."""
    scene = load_scene_reference(argv[0] if argv else "hand-on-wall")
    result = analyse(scene, AnalysisOptions(method="ray_shooting", robustness=False))
    print(f"{scene.name}: {result.polygon.vertices.shape[0]} vertices, "
          f"area {result.polygon.area:.4f} m^2")
    for x, y in result.polygon.vertices:
        print(f"  ({x:+.4f}, {y:+.4f}) m")
    if result.com_margin is not None:
        print(f"CoM margin {result.com_margin.distance:+.4f} m: {result.verdict.message}")


if __name__ == "__main__":
    main(sys.argv[1:])
