"""The numbers the app redraws on every edit: support polygon, CoM margin, force robustness.

:class:`LiveAnalyzer` is owned by one session (no shared state). It caches the feasibility
contact built for each :class:`~scenes.contacts.SceneContact` (a frozen, hashable value), so a
gizmo drag rebuilds only the contact that moved; the polygon uses the fast ray-shooting method
(Bretl & Lall) by default. Robustness (an SOCP) is computed separately, off the drag path.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from feasibility.contacts import Contact
from feasibility.exceptions import StancelabError
from feasibility.stance import force_robustness
from feasibility.stance.stance import ExternalLoad, Stance
from feasibility.support_polygon import (
    ComMargin,
    SupportPolygon,
    com_margin,
    compute_support_polygon,
)
from feasibility.verdict import Verdict
from scenes.contacts import SceneContact
from scenes.scene import Scene

__all__ = ["LiveAnalysis", "LiveAnalyzer"]

_CACHE_LIMIT = 256


@dataclass(frozen=True)
class LiveAnalysis:
    """The analysis of one scene as the panel shows it.

    Attributes:
        scene: the analysed scene.
        polygon: static support polygon [m], world x-y (3.52-3.56).
        margin: signed CoM distance [m] to the polygon boundary (positive inside), or None
            without a CoM.
        verdict: the margin's verdict (FEASIBLE also when there is no CoM but a polygon).
        seconds: wall time [s] of the stance + polygon + margin computation.
    """

    scene: Scene
    polygon: SupportPolygon
    margin: ComMargin | None
    verdict: Verdict
    seconds: float
    extras: dict = field(default_factory=dict, compare=False)


class LiveAnalyzer:
    """Builds stances with a per-contact cache and computes the live polygon and margin.

    Args:
        method: support polygon method ("ray_shooting" for drags).
    """

    def __init__(self, *, method: str = "ray_shooting") -> None:
        self.method = method
        self._contacts: dict[SceneContact, Contact] = {}

    def stance(self, scene: Scene) -> Stance:
        """Return the scene's stance (world poses), reusing cached contacts.

        Raises:
            InvalidInputError: a contact constructor rejects a value.
        """
        contacts = []
        for scene_contact in scene.contacts:
            contact = self._contacts.get(scene_contact)
            if contact is None:
                if len(self._contacts) >= _CACHE_LIMIT:
                    self._contacts.clear()
                contact = scene_contact.to_contact()
                self._contacts[scene_contact] = contact
            contacts.append(contact)
        loads = [ExternalLoad(ld.name, ld.point, ld.wrench) for ld in scene.loads]
        return Stance(contacts, mass=scene.mass, gravity=scene.gravity, loads=loads)

    def analyse(self, scene: Scene) -> LiveAnalysis:
        """Compute the polygon and CoM margin of `scene`.

        Returns:
            A :class:`LiveAnalysis`; polygon and margin in the world x-y plane [m].

        Raises:
            StancelabError: the pipeline cannot evaluate this scene.
        """
        start = time.perf_counter()
        stance = self.stance(scene)
        polygon = compute_support_polygon(stance, method=self.method)
        margin = None if scene.com is None else com_margin(polygon, scene.com)
        if margin is not None:
            verdict = margin.verdict
        else:
            verdict = Verdict.INFEASIBLE if polygon.empty else Verdict.FEASIBLE
        return LiveAnalysis(scene, polygon, margin, verdict, time.perf_counter() - start)

    def robustness(self, scene: Scene) -> tuple[float | None, str]:
        """Force robustness [N] at the scene's CoM (Del Prete et al. 2016) and its status.

        Returns:
            (value or None when not finite / not computable, status text).
        """
        if scene.com is None:
            return None, "no com"
        try:
            result = force_robustness(self.stance(scene), np.array(scene.com, dtype=float))
        except StancelabError as exc:
            return None, f"failed: {exc}"
        value = float(result.value)
        status = str(getattr(result.status, "value", result.status))
        return (value if np.isfinite(value) else None), status
