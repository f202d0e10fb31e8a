"""The numbers the app redraws on every edit: support polygon, CoM margin, verdict, robustness.

:class:`LiveAnalyzer` is owned by one session (no shared state) and runs the one analysis
pipeline, :func:`scenes.evaluation.analyse`, so the browser's verdict is `stancelab check`'s:
the wrench check (3.51) at the CoM. Each scene contact builds its feasibility contact once and
edits keep the contacts they do not touch, so a gizmo drag rebuilds only the contact that
moved; P(A, b) is kept per set of contacts, so CoM, mass and load edits reuse it. While a
contact is dragged (``live=True``) the wrench check waits for the drag's end (the verdict is
pending, None); the polygon uses the fast ray-shooting method (Bretl & Lall) by default.
Robustness (an SOCP) is computed separately, off the drag path.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass, field

import numpy as np

from balance.robots.scene_soles import analyse_on_robot
from feasibility.exceptions import StancelabError
from feasibility.stance import StanceWrenchSet
from feasibility.stance.stance import Stance
from feasibility.support_polygon import ComMargin, PolygonMethod, SupportPolygon
from feasibility.verdict import Verdict
from scenes.contacts import SceneContact
from scenes.evaluation import AnalysisOptions, SceneEvaluation, robustness_at
from scenes.scene import Scene

__all__ = ["LiveAnalysis", "LiveAnalyzer"]

_CACHE_LIMIT = 64


@dataclass(frozen=True)
class LiveAnalysis:
    """The analysis of one scene as the panel shows it.

    Attributes:
        scene: the analysed scene.
        polygon: static support polygon [m], world x-y (3.52-3.56).
        margin: signed CoM distance [m] to the polygon boundary (positive inside), or None
            without a CoM.
        verdict: the wrench check's verdict (3.51) at the CoM, as `stancelab check` gives it;
            without a CoM, FEASIBLE when the polygon is not empty; None while a contact drag
            is in flight (the check runs when it ends).
        seconds: wall time [s] of the analysis.
        evaluation: the full :class:`SceneEvaluation` it was read from.
    """

    scene: Scene
    polygon: SupportPolygon
    margin: ComMargin | None
    verdict: Verdict | None
    seconds: float
    evaluation: SceneEvaluation | None = field(default=None, compare=False)


class LiveAnalyzer:
    """Runs :func:`~scenes.evaluation.analyse` for the app, keeping P(A, b) per contact set.

    Args:
        method: support polygon method (ray shooting for drags).
    """

    def __init__(self, *, method: PolygonMethod | str = PolygonMethod.RAY_SHOOTING) -> None:
        self.options = AnalysisOptions(method=PolygonMethod.parse(method), robustness=False,
                                       load_capacities=False)
        self._wrench_sets: dict[tuple[SceneContact, ...], StanceWrenchSet] = {}

    @property
    def method(self) -> PolygonMethod:
        """The support polygon method."""
        return self.options.method

    def stance(self, scene: Scene) -> Stance:
        """Return the scene's stance (world poses); unchanged contacts are the same objects.

        Raises:
            SceneError: a contact constructor rejects a value.
        """
        return scene.stance

    def analyse(self, scene: Scene, *, live: bool = False) -> LiveAnalysis:
        """Compute the polygon, CoM margin and verdict of `scene`.

        Args:
            scene: the scene.
            live: an intermediate drag pose: skip building P(A, b) for new contacts.

        Returns:
            A :class:`LiveAnalysis`; polygon and margin in the world x-y plane [m].

        Raises:
            StancelabError: the pipeline cannot evaluate this scene.
        """
        start = time.perf_counter()
        wrench_set = self._wrench_sets.get(scene.contacts)
        options = self.options
        if live and wrench_set is None:
            options = dataclasses.replace(options, wrench_check=False)
        evaluation = analyse_on_robot(scene, options, wrench_set=wrench_set)  # as `check` does
        if evaluation.wrench_set is not None and wrench_set is None:
            if len(self._wrench_sets) >= _CACHE_LIMIT:
                self._wrench_sets.clear()
            self._wrench_sets[scene.contacts] = evaluation.wrench_set
        return LiveAnalysis(scene, evaluation.polygon, evaluation.com_margin, evaluation.verdict,
                            time.perf_counter() - start, evaluation)

    def robustness(self, scene: Scene) -> tuple[float | None, str]:
        """Force robustness [N] at the scene's CoM (Del Prete et al. 2016) and its status.

        Returns:
            (value or None when not finite / not computable, status text).
        """
        if scene.com is None:
            return None, "no com"
        try:
            return robustness_at(scene.stance, np.array(scene.com, dtype=float),
                                 tolerances=self.options.tolerances)
        except StancelabError as exc:
            return None, f"failed: {exc}"
