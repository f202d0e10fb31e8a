"""The one analysis pipeline: :func:`analyse` serves `stancelab check`, `report` and the web app.

For a scene it takes the stance built once at load (``scene.stance``) and computes the total
contact wrench set P(A, b) (thesis Fig. 3.11), the static support polygon (3.52-3.56) by the
chosen method and, at the CoM, the wrench check (3.51), the CoM's signed distance to the polygon
edge, the force robustness (Del Prete et al. 2016) and
how much of each load the stance could carry. The verdict is the wrench check's at the CoM
(exact for the wrench, whatever the polygon method); without a CoM it says whether any CoM
balances (a non-empty polygon). Every caller gets its verdict from here, so the browser and
`stancelab check` cannot disagree near a boundary.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from feasibility.contacts import Contact
from feasibility.exceptions import EmptySetError, NumericalError, StancelabError
from feasibility.stance import (
    BarrierOptimum,
    ComWrenchCheck,
    Stance,
    StanceWrenchSet,
    build_stance_wrench_set,
    check_com_wrench,
    force_robustness,
    optimal_com,
)
from feasibility.support_polygon import (
    ComMargin,
    PolygonMethod,
    SupportPolygon,
    com_margin,
    compute_support_polygon,
    slicing,
)
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances
from feasibility.verdict import Verdict
from scenes.contacts import SceneContact
from scenes.exceptions import SceneError, SceneEvaluationError
from scenes.scene import Scene

__all__ = [
    "LOAD_CAPACITY_CAP",
    "AnalysisOptions",
    "ContactSummary",
    "LoadCapacity",
    "PolygonMethod",
    "SceneEvaluation",
    "analyse",
    "load_capacities",
    "robustness_at",
]

LOAD_CAPACITY_CAP = 100.0
"""Largest load factor searched by :func:`load_capacities` (dimensionless)."""

_BISECTION_STEPS = 50


@dataclass(frozen=True, kw_only=True)
class AnalysisOptions:
    """What :func:`analyse` computes (frozen; each default lives here only).

    Attributes:
        method: the support polygon method (a :class:`PolygonMethod` or its name; ray
            shooting by default, the slice as the cross-check: docs/support-polygon.md).
        wrench_check: build P(A, b) and run (3.51) at the CoM, which gives the verdict; False
            (the web app while a contact is dragged) leaves the verdict pending (None).
        robustness: also solve the force-robustness SOCP.
        load_capacities: also find how much of each load the stance could carry.
        tolerances: numerical tolerances for every step.
    """

    method: PolygonMethod = PolygonMethod.RAY_SHOOTING
    wrench_check: bool = True
    robustness: bool = True
    load_capacities: bool = True
    tolerances: Tolerances = DEFAULT_TOLERANCES

    def __post_init__(self) -> None:
        object.__setattr__(self, "method", PolygonMethod.parse(self.method))


@dataclass(frozen=True)
class ContactSummary:
    """What `check` prints per contact.

    Attributes:
        scene_contact: the contact as the scene gives it (pyramid, whether it is the default...).
        n_faces: inequality plus equality rows of its wrench cone (face form, contact frame).
        n_generators: vertices, rays and lines of its wrench cone (span form).
    """

    scene_contact: SceneContact
    n_faces: int
    n_generators: int


@dataclass(frozen=True)
class LoadCapacity:
    """How much of one load the stance could carry at the CoM, the other loads unchanged.

    Attributes:
        name: the load's name.
        carried: whether the stance balances with the load as given (factor 1).
        factor: the largest factor s in [0, LOAD_CAPACITY_CAP] such that the load times s is
            still carried, or None when no factor in [0, 1] is; equal to the cap when capped.
    """

    name: str
    carried: bool
    factor: float | None


@dataclass(frozen=True)
class SceneEvaluation:
    """Everything `stancelab check` reports for one scene.

    Attributes:
        scene: the evaluated scene (with the CoM that was evaluated).
        method: the support polygon method.
        verdict: FEASIBLE / INFEASIBLE / UNCERTAIN (see the module docstring); None when the
            options skipped the wrench check.
        contacts: one summary per contact, scene order.
        wrench_set: P(A, b) about the world origin, world axes (None when skipped).
        polygon: the static support polygon [m], world x-y.
        com: the CoM [m], world frame, shape (3,), or None.
        com_check: the (3.51) check of the required wrench at the CoM, or None.
        com_margin: the CoM's signed distance [m] to the polygon boundary, or None.
        robustness: force robustness [N] at the CoM; None when not finite or not computed.
        robustness_status: "optimal", "optimal_inaccurate", "unbounded" (internal stress
            without fmax), "infeasible", "skipped" or "no com".
        loads: per-load capacities (empty without loads or without a CoM).
        timings: wall time [s] per step ("stance", "wrench_set", "polygon", "com", "robustness",
            "loads", "optimal_com", "total").
        optimal_com: the horizontal CoM [m] (world x, y) minimising V_P = sum 1/d_k over the
            slice of P(A, b) (6.96)-(6.99), or None when the slice has no interior or V_P no
            minimiser (``optimal_com_status`` says which).
        optimal_com_status: "optimal", "empty", "unbounded" or "skipped" (no P(A, b) built).
        optimal_min_distance: min_k d_k (6.96) at the optimal CoM [N, N·m mixed; unit rows in
            world coordinates], or None with ``optimal_com``.
        com_min_distance: min_k d_k at the scene's CoM (negative outside P(A, b)), or None.
        notes: what the caller changed before evaluating (e.g. soles clipped to the robot's).
        soles: "robot" (the robot's soles), "scene" (the scene's rectangles, which extend
            beyond them) or None (no robot, or not asked): see
            ``balance.robots.scene_soles.analyse_on_robot``.
    """

    scene: Scene
    method: str
    verdict: Verdict | None
    contacts: tuple[ContactSummary, ...]
    wrench_set: StanceWrenchSet | None
    polygon: SupportPolygon
    com: np.ndarray | None
    com_check: ComWrenchCheck | None
    com_margin: ComMargin | None
    robustness: float | None
    robustness_status: str
    loads: tuple[LoadCapacity, ...]
    timings: dict[str, float] = field(default_factory=dict)
    optimal_com: np.ndarray | None = None
    optimal_com_status: str = "optimal"
    notes: tuple[str, ...] = ()
    optimal_min_distance: float | None = None
    com_min_distance: float | None = None
    soles: str | None = None


def _timed(timings: dict[str, float], key: str, fn: Callable[[], Any]) -> Any:
    start = time.perf_counter()
    result = fn()
    timings[key] = time.perf_counter() - start
    return result


def _summary(scene_contact: SceneContact, contact: Contact) -> ContactSummary:
    face, span = contact.face_matrix(), contact.span_matrix()
    n_faces = face.A.shape[0] + face.A_eq.shape[0]
    n_generators = span.vertices.shape[0] + span.rays.shape[0] + span.lines.shape[0]
    return ContactSummary(scene_contact, n_faces, n_generators)


def analyse(
    scene: Scene,
    options: AnalysisOptions | None = None,
    *,
    wrench_set: StanceWrenchSet | None = None,
) -> SceneEvaluation:
    """Run the feasibility pipeline on a scene at its CoM (``scene.com``, may be None).

    Args:
        scene: the scene (use ``scene.with_com(...)`` to evaluate another CoM).
        options: what to compute; default :class:`AnalysisOptions()`.
        wrench_set: P(A, b) of this scene's contacts when the caller already has it (the web
            app keeps it while only the CoM, mass or loads change).

    Returns:
        A :class:`SceneEvaluation`; polygon and CoM in the world frame [m], wrenches about the
        world origin [N], [N·m].

    Raises:
        SceneError: a value the contact models reject.
        SceneEvaluationError: the pipeline failed on this scene (e.g. a numerically ambiguous
            sign test in the double description), naming the scene's file.
    """
    try:
        return _analyse(scene, options or AnalysisOptions(), wrench_set)
    except (SceneError, SceneEvaluationError):
        raise
    except StancelabError as exc:
        raise SceneEvaluationError(scene.file, str(exc)) from exc


def _analyse(scene: Scene, options: AnalysisOptions, wrench_set: StanceWrenchSet | None
             ) -> SceneEvaluation:
    timings: dict[str, float] = {}
    tolerances, method = options.tolerances, options.method
    start = time.perf_counter()
    stance = _timed(timings, "stance", lambda: scene.stance)
    summaries = tuple(_summary(sc, c)
                      for sc, c in zip(scene.contacts, stance.contacts, strict=True))
    if wrench_set is None and (options.wrench_check or method is PolygonMethod.SLICE):
        wrench_set = _timed(timings, "wrench_set",
                            lambda: build_stance_wrench_set(stance, tolerances=tolerances))
    if method is PolygonMethod.SLICE:  # reuse P(A, b) instead of building it a second time
        polygon = _timed(timings, "polygon", lambda: slicing.compute(
            stance, tolerances=tolerances, wrench_set=wrench_set))
    else:
        polygon = _timed(timings, "polygon", lambda: compute_support_polygon(
            stance, method=method, tolerances=tolerances))
    com = None if scene.com is None else np.array(scene.com, dtype=float)
    com_check = margin = None
    robust_value, robust_status = None, "no com" if com is None else "skipped"
    loads: tuple[LoadCapacity, ...] = ()
    verdict: Verdict | None = None
    checked = wrench_set if options.wrench_check else None
    if com is not None:
        if checked is not None:
            required = stance.required_contact_wrench(com)
            com_check = _timed(timings, "com", lambda: check_com_wrench(
                checked, required, tolerances=tolerances))
            verdict = com_check.verdict
        margin = com_margin(polygon, com, tolerances=tolerances)
        if options.robustness:
            robust_value, robust_status = _timed(timings, "robustness", lambda: robustness_at(
                stance, com, tolerances=tolerances))
        if checked is not None and options.load_capacities:
            loads = _timed(timings, "loads", lambda: load_capacities(
                checked, stance, com, tolerances=tolerances))
    else:
        verdict = Verdict.INFEASIBLE if polygon.empty else Verdict.FEASIBLE
    best, best_status = _timed(timings, "optimal_com", lambda: _optimal_com(stance, wrench_set))
    timings["total"] = time.perf_counter() - start
    at_com = None if com is None or wrench_set is None else float(
        -wrench_set.h.normalized().violations(stance.required_contact_wrench(com)).max())
    return SceneEvaluation(scene, polygon.method or method, verdict, summaries, wrench_set,
                           polygon, com, com_check, margin, robust_value, robust_status, loads,
                           timings, None if best is None else best.point, best_status,
                           optimal_min_distance=None if best is None
                           else float(best.distances.min()), com_min_distance=at_com)


def _optimal_com(stance: Stance, wrench_set: StanceWrenchSet | None
                 ) -> tuple[BarrierOptimum | None, str]:
    """Argmin V_P over the slice (feasibility.stance.optimal_com), or None and why not."""
    if wrench_set is None:
        return None, "skipped"
    try:
        return optimal_com(stance, wrench_set), "optimal"
    except EmptySetError:
        return None, "empty"
    except NumericalError:
        return None, "unbounded"


def robustness_at(
    stance: Stance, com: np.ndarray, *, tolerances: Tolerances = DEFAULT_TOLERANCES
) -> tuple[float | None, str]:
    """Force robustness [N] at `com` [m] (world frame; Del Prete et al. 2016) and its status.

    Returns:
        (value, or None when not finite, and the solver status such as "optimal").
    """
    result = force_robustness(stance, com, tolerances=tolerances)
    status = str(getattr(result.status, "value", result.status))
    value = float(result.value)
    return (value if np.isfinite(value) else None), status


def load_capacities(
    wrench_set: StanceWrenchSet,
    stance: Stance,
    com: np.ndarray,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> tuple[LoadCapacity, ...]:
    """For each load, the largest factor it can be scaled by and still be carried at `com`.

    The required contact wrench is linear in each load's factor s: w(s) = w_others - s l, with
    l the load about the world origin (Stance.required_contact_wrench, (3.51)); the feasible
    factors form an interval, found by bisection on the (3.51) verdict.

    Returns:
        One :class:`LoadCapacity` per load of `stance`, in order.
    """
    required = stance.required_contact_wrench(com)

    def feasible(base: np.ndarray, load: np.ndarray, factor: float) -> bool:
        check = check_com_wrench(wrench_set, base - factor * load, tolerances=tolerances)
        return check.verdict is Verdict.FEASIBLE

    out = []
    for load in stance.loads:
        l_origin = load.wrench_at_origin()
        base = required + l_origin  # the requirement without this load
        carried = feasible(base, l_origin, 1.0)
        if carried:
            low, high = 1.0, LOAD_CAPACITY_CAP
        elif feasible(base, l_origin, 0.0):
            low, high = 0.0, 1.0
        else:
            out.append(LoadCapacity(load.name, carried=False, factor=None))
            continue
        if feasible(base, l_origin, high):
            out.append(LoadCapacity(load.name, carried=carried, factor=high))
            continue
        for _ in range(_BISECTION_STEPS):
            mid = 0.5 * (low + high)
            low, high = (mid, high) if feasible(base, l_origin, mid) else (low, mid)
        out.append(LoadCapacity(load.name, carried=carried, factor=low))
    return tuple(out)
