"""JSON documents of command results, with stable keys, and the single writer to stdout.

``--json`` output is exactly one JSON document, no ANSI codes; non-finite numbers (an unbounded
margin) are written as null. Keys of `check` (see :func:`evaluation_to_json`):

- ``scene`` (name), ``verdict`` ("feasible" | "infeasible" | "uncertain"), ``feasible`` (bool,
  derived from the verdict here and only here), ``expect``, ``method``;
- ``mass`` [kg], ``mass_from_robot``, ``robot``, ``gravity`` [m/s^2];
- ``com`` [m] or null, ``com_margin`` [m] (signed, positive inside) or null, ``com_inside``,
  ``wrench_margin`` [N] ((3.51) distance to the nearest facet) or null, ``robustness`` [N] or
  null and ``robustness_status`` ("optimal", "unbounded", "infeasible", "skipped", "no com");
- ``support_polygon``: ``vertices`` [[x, y], ...] ccw [m], ``area`` [m^2], ``bounded``,
  ``empty``, ``kind``, ``method``;
- ``cwc``: ``facets``, ``equalities``, ``generators`` of P(A, b);
- ``contacts``: per contact ``name``, ``type``, ``link``, ``friction``, ``pyramid`` {``kind``,
  ``edges``, ``default``}, ``model``, ``fmin`` [N], ``fmax`` [N], ``faces``, ``generators``;
- ``loads``: per load ``name``, ``carried``, ``factor`` (largest carried multiple, or null);
- ``optimal_com`` [x, y] [m] or null: the CoM minimising V_P = sum 1/d_k over the facets of the
  slice of P(A, b) (6.96)-(6.99), the most robust CoM; ``optimal_com_status`` ("optimal",
  "empty", "unbounded"); ``optimal_min_distance`` and ``com_min_distance``: min_k d_k (6.96) at
  the optimal CoM and at the scene's CoM (negative outside P(A, b)) [N, N·m: unit rows in world
  coordinates], or null (MCB-ACT's margin);
- ``soles``: "robot" (the rectangles are the robot's soles: they lie within them, or
  ``--soles robot`` clipped them, as ``validate`` does), "scene" (the scene's rectangles, which
  extend beyond the robot's soles) or null (no robot); ``notes``: which, and why;
- ``timings``: seconds per step;
- with the region options, ``acceleration_region``, ``robust_region``, ``height_region``,
  ``zmp_area``, ``torque_region`` (keys in :mod:`cli.region_report`, docs/regions.md).
"""

from __future__ import annotations

import json
import math
import sys
from typing import Any

from feasibility.verdict import Verdict
from scenes.evaluation import SceneEvaluation

__all__ = ["emit_json", "emit_text", "evaluation_to_json", "is_feasible"]


def is_feasible(verdict: Verdict) -> bool:
    """The JSON key ``feasible``: true only for FEASIBLE (UNCERTAIN is not shown feasible)."""
    return verdict is Verdict.FEASIBLE


def _clean(value: Any) -> Any:
    """Make a value JSON-safe: tuples/arrays to lists, non-finite floats to None."""
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_clean(v) for v in value]
    if hasattr(value, "tolist"):
        return _clean(value.tolist())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    return value


def evaluation_to_json(evaluation: SceneEvaluation) -> dict[str, Any]:
    """Return the `check` document of one evaluation (keys in the module docstring)."""
    scene, polygon = evaluation.scene, evaluation.polygon
    margin = evaluation.com_margin
    return _clean({
        "scene": scene.name,
        "verdict": evaluation.verdict.value,
        "feasible": is_feasible(evaluation.verdict),
        "expect": scene.expect,
        "method": evaluation.method,
        "mass": scene.mass,
        "mass_from_robot": scene.mass_from_robot,
        "robot": scene.robot,
        "gravity": list(scene.gravity),
        "com": None if evaluation.com is None else evaluation.com,
        "com_margin": None if margin is None else float(margin.distance),
        "com_inside": None if margin is None else bool(margin.distance >= 0),
        "wrench_margin": None if evaluation.com_check is None else evaluation.com_check.margin,
        "robustness": evaluation.robustness,
        "robustness_status": evaluation.robustness_status,
        "support_polygon": {
            "vertices": polygon.vertices,
            "area": float(polygon.area),
            "bounded": bool(polygon.bounded),
            "empty": bool(polygon.empty),
            "kind": polygon.kind.value,
            "method": evaluation.method,
        },
        "cwc": {
            "facets": evaluation.wrench_set.h.A.shape[0],
            "equalities": evaluation.wrench_set.h.A_eq.shape[0],
            "generators": evaluation.wrench_set.n_generators,
        },
        "contacts": [_contact_json(c) for c in evaluation.contacts],
        "loads": [{"name": ld.name, "carried": ld.carried, "factor": ld.factor}
                  for ld in evaluation.loads],
        "optimal_com": evaluation.optimal_com,
        "optimal_com_status": evaluation.optimal_com_status,
        "optimal_min_distance": evaluation.optimal_min_distance,
        "com_min_distance": evaluation.com_min_distance,
        "soles": evaluation.soles,
        "notes": list(evaluation.notes),
        "timings": dict(evaluation.timings),
    })


def _contact_json(summary: Any) -> dict[str, Any]:
    contact = summary.scene_contact
    return {
        "name": contact.name,
        "type": contact.kind,
        "link": contact.link,
        "friction": contact.friction,
        "pyramid": {"kind": contact.pyramid.kind, "edges": contact.pyramid.edges,
                    "default": contact.pyramid_is_default},
        "model": contact.model_name(),
        "fmin": contact.fmin,
        "fmax": contact.fmax,
        "faces": summary.n_faces,
        "generators": summary.n_generators,
    }


def emit_json(document: dict[str, Any]) -> None:
    """Write one JSON document (indented, then a newline) to stdout."""
    sys.stdout.write(json.dumps(_clean(document), indent=2, allow_nan=False) + "\n")
    sys.stdout.flush()


def emit_text(text: str) -> None:
    """Write plain text (a file's content, a schema) to stdout, unchanged."""
    sys.stdout.write(text)
    sys.stdout.flush()
