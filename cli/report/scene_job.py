"""What a worker does for one scene of a report: analysis, figures, and optionally validation.

A job is plain picklable data (a :class:`SceneJob`), and so is its result (a
:class:`SceneOutcome`: a JSON-ready record plus the figures as bytes), so that it runs the same
in this process, in a process pool or on a Dask worker without a shared file system. A job never
raises: any failure becomes a record with ``status: "failed"`` and the one-line error, so one
bad scene cannot stop a batch.
"""

from __future__ import annotations

import io
import time
import traceback
from dataclasses import dataclass, field
from typing import Any

from balance.controller_names import CONTROLLERS, HIERARCHY_NAMES
from cli.report.tables import json_ready
from feasibility.exceptions import InvalidInputError, StancelabError
from feasibility.support_polygon.polygon_method import PolygonMethod
from feasibility.verdict import Verdict
from scenes.scene import Scene

__all__ = ["JobSettings", "SceneJob", "SceneOutcome", "agreement", "failed_outcome",
           "run_scene_job"]


_MAX_ERROR = 300


@dataclass(frozen=True, kw_only=True)
class JobSettings:
    """Options shared by every scene of a batch (part of the cache key).

    Attributes:
        method: the support polygon method (a :class:`PolygonMethod` or its name).
        robustness: solve the force-robustness SOCP.
        validate: run the MuJoCo validation (balance.validate.validate_scene).
        duration: simulated time of a validation [s].
        controller: the balancing controller of the validation (docs/controllers.md); None:
            each scene's ``controller.kind``, else mcb.
        hierarchy: with hmcb, a Table 7.2 preset (None: each scene's levels, else confined).
        posture_image: render the 3D posture image (MuJoCo, EGL).
        regions: add the robust region (|a_k| <= ``REPORT_ACCEL_BOX``, at the CoM) and the
            torque-limited region to the record and draw them in "regions.svg".
    """

    method: PolygonMethod = PolygonMethod.RAY_SHOOTING
    robustness: bool = True
    validate: bool = False
    duration: float = 5.0
    posture_image: bool = True
    controller: str | None = None
    regions: bool = False
    hierarchy: str | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "method", PolygonMethod.parse(self.method))
        if not self.duration > 0.0:
            raise InvalidInputError(f"duration must be > 0 s, got {self.duration}")
        if self.controller is not None and self.controller not in CONTROLLERS:
            raise InvalidInputError(f"--controller must be one of {', '.join(CONTROLLERS)}, "
                                    f"got {self.controller!r}")
        if self.hierarchy is not None and (self.controller != "hmcb"
                                           or self.hierarchy not in HIERARCHY_NAMES):
            raise InvalidInputError(f"--hierarchy needs --controller hmcb and one of "
                                    f"{', '.join(HIERARCHY_NAMES)}, got {self.hierarchy!r}")


@dataclass(frozen=True)
class SceneJob:
    """One scene to report on.

    Attributes:
        id: unique id within the batch (file-name safe; names the page and figures).
        file: the scene file as given.
        parameters: swept parameter -> value (empty when not swept).
        scene: the scene.
        settings: the batch options.
    """

    id: str
    file: str
    parameters: dict[str, Any]
    scene: Scene
    settings: JobSettings


@dataclass(frozen=True)
class SceneOutcome:
    """The result of one job.

    Attributes:
        record: JSON-ready dict (keys in docs/report.md): ``id``, ``file``, ``scene``,
            ``parameters``, ``status`` ("ok" | "failed"), ``error``, ``check`` (the document of
            ``stancelab check --json``), ``validation`` (that of ``stancelab validate --json``)
            or null, ``validation_error``, ``agreement``, ``notes``, ``seconds``, ``cached``.
        figures: figure name ("polygon.svg", "posture.png", "validation.png", "margins.png")
            -> file content.
    """

    record: dict[str, Any]
    figures: dict[str, bytes] = field(default_factory=dict)


def agreement(verdict: str | None, *, passed: bool | None) -> bool | None:
    """Whether the polygon's verdict and the simulation agree.

    FEASIBLE agrees with a passed run and INFEASIBLE with a failed one; None when either side is
    missing or the verdict is UNCERTAIN (within tolerance of the boundary: no prediction).
    """
    if passed is None or verdict not in (Verdict.FEASIBLE.value, Verdict.INFEASIBLE.value):
        return None
    return (verdict == Verdict.FEASIBLE.value) == passed


def _base_record(job_id: str, file: str, scene: str | None,
                 parameters: dict[str, Any]) -> dict[str, Any]:
    return {"id": job_id, "file": file, "scene": scene, "parameters": dict(parameters),
            "status": "ok", "error": None, "check": None, "validation": None,
            "validation_error": None, "agreement": None, "notes": [], "seconds": 0.0,
            "cached": False}


def failed_outcome(job_id: str, file: str, error: str, *, scene: str | None = None,
                   parameters: dict[str, Any] | None = None) -> SceneOutcome:
    """Return the outcome of a scene that could not be loaded or run: status "failed"."""
    record = _base_record(job_id, file, scene, parameters or {})
    record.update(status="failed", error=" ".join(str(error).split()))
    return SceneOutcome(record)


def run_scene_job(job: SceneJob) -> SceneOutcome:
    """Run one job (in any process); never raises.

    Returns:
        The outcome; on failure its record has ``status: "failed"`` and ``error`` (for an
        unexpected exception, its type and message: it is a bug, but the batch goes on).
    """
    start = time.perf_counter()
    try:
        outcome = _run(job)
    except StancelabError as exc:
        outcome = failed_outcome(job.id, job.file, str(exc), scene=job.scene.name,
                                 parameters=job.parameters)
    except Exception as exc:  # isolation boundary of the batch: a bug must not stop it
        outcome = failed_outcome(job.id, job.file, _internal(exc), scene=job.scene.name,
                                 parameters=job.parameters)
    outcome.record["seconds"] = time.perf_counter() - start
    return SceneOutcome(json_ready(outcome.record), outcome.figures)


def _internal(exc: Exception) -> str:
    """One line for an unexpected exception (a bug somewhere), cut to _MAX_ERROR characters."""
    detail = " ".join(traceback.format_exception_only(type(exc), exc)[-1].split())
    if len(detail) > _MAX_ERROR:
        detail = detail[:_MAX_ERROR] + " ..."
    return f"internal error: {detail}"


def _run(job: SceneJob) -> SceneOutcome:
    from balance.robots.scene_soles import analyse_on_robot
    from cli.figures.polygon_figure import polygon_figure
    from cli.json_output import evaluation_to_json
    from scenes.evaluation import AnalysisOptions

    settings = job.settings
    evaluation = analyse_on_robot(job.scene, AnalysisOptions(  # as `check` evaluates it
        method=settings.method, robustness=settings.robustness))
    record = _base_record(job.id, job.file, job.scene.name, job.parameters)
    record["check"] = evaluation_to_json(evaluation)
    if job.scene.motion is not None and job.scene.com is not None:
        from scenes.motion_check import check_motion

        record["check"]["motion"] = check_motion(job.scene).to_dict()
    figures = {"polygon.svg": _svg_bytes(polygon_figure(evaluation))}
    if settings.regions:
        _regions(evaluation, record, figures)
    if settings.posture_image:
        _posture_image(job.scene, figures, record["notes"])
    if settings.validate:
        _validation(job, evaluation, record, figures)
    return SceneOutcome(record, figures)


REPORT_ACCEL_BOX = 1.0
"""Half-width [m/s^2] of the CoM acceleration box of a report's robust region."""


def _regions(evaluation: Any, record: dict[str, Any], figures: dict[str, bytes]) -> None:
    """Robust and torque-limited regions into the record's check and "regions.svg"."""
    from cli.figures.polygon_figure import polygon_figure
    from cli.region_options import RegionRequest
    from cli.region_report import compute_regions, regions_to_json
    from feasibility.regions import AccelerationBox

    box = AccelerationBox.cube(REPORT_ACCEL_BOX) if evaluation.com is not None else None
    try:
        regions = compute_regions(evaluation, RegionRequest(box=box, torque_limits=True))
    except StancelabError as exc:
        record["notes"].append(f"no torque-limited region: {exc}")
        regions = compute_regions(evaluation, RegionRequest(box=box))
    record["check"].update(regions_to_json(regions))
    figures["regions.svg"] = _svg_bytes(polygon_figure(evaluation, regions))


def _svg_bytes(figure: Any) -> bytes:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="svg", metadata={"Date": None})
    return buffer.getvalue()


def _posture_image(scene: Scene, figures: dict[str, bytes], notes: list[str]) -> None:
    from cli.report.posture_image import render_posture_png

    try:
        figures["posture.png"] = render_posture_png(scene)
    except StancelabError as exc:
        notes.append(f"no posture image: {exc}")
    except Exception as exc:  # a bug in the balance layer must not cost the analysis
        notes.append(f"no posture image: {_internal(exc)}")


def _validation(job: SceneJob, evaluation: Any, record: dict[str, Any],
                figures: dict[str, bytes]) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from balance.validate import ValidationSettings, validate_scene
    from cli.figures.trajectory_plots import trajectory_figure
    from cli.motion_output import motion_spans
    from cli.report.margin_plot import margin_plot_png

    try:
        motion = job.scene.motion  # a motion runs its own length
        report = validate_scene(job.scene, settings=ValidationSettings(
            duration=job.settings.duration if motion is None else motion.duration,
            controller=job.settings.controller, hierarchy=job.settings.hierarchy))
    except StancelabError as exc:
        record["validation_error"] = " ".join(str(exc).split())
        return
    except Exception as exc:  # a bug in the balance layer must not cost the analysis
        record["validation_error"] = _internal(exc)
        return
    record["validation"] = report.to_dict()
    record["agreement"] = agreement(record["check"]["verdict"], passed=report.passed)
    title = f"{job.scene.name} ({report.robot}): {report.outcome.value}"
    figure = trajectory_figure(report.trajectory, title=title, fall_time=report.metrics.fall_time,
                               **motion_spans(job.scene, report.phases))
    FigureCanvasAgg(figure)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=90)
    figures["validation.png"] = buffer.getvalue()
    figures["margins.png"] = margin_plot_png(report.trajectory, evaluation.polygon,
                                             dict(report.fmin), title=title)
