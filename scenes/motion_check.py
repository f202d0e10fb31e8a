"""`stancelab check` on a motion: every phase at its CoM set points, every transition's switch.

Per phase (:mod:`scenes.motion_phases`) the stance of its active contacts, with each load at
the fraction acting then, is tested at CoM set points sampled every ``SAMPLE_PERIOD`` (and at
the phase's ends) with the wrench check (3.51) against its P(A, b); the phase's verdict is
the worst sample's, its margin the smallest signed distance to its support polygon.

A contact switch at t_s is feasible when the CoM set point at t_s balances in the contact sets
both before and after it (thesis 6.7.3 and Sec. 7.3.2: "the CoM inside both polygons before and
after the transition"); :attr:`MotionCheck.warnings` has one line per switch that is not.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from feasibility.contacts import Contact
from feasibility.stance import (
    ExternalLoad,
    Stance,
    StanceWrenchSet,
    build_stance_wrench_set,
    check_com_wrench,
)
from feasibility.support_polygon import PolygonMethod, com_margin, compute_support_polygon
from feasibility.tolerances import DEFAULT_TOLERANCES
from feasibility.verdict import Verdict
from scenes.motion_phases import Phase, com_path, load_factor, phases
from scenes.scene import Scene

__all__ = ["SAMPLE_PERIOD", "MotionCheck", "PhaseCheck", "TransitionCheck", "check_motion"]

SAMPLE_PERIOD = 0.05
"""Spacing [s] of the CoM set points tested in a phase (at most ``MAX_SAMPLES`` per phase)."""
MAX_SAMPLES = 400


@dataclass(frozen=True)
class PhaseCheck:
    """One phase's feasibility.

    Attributes:
        phase: the phase.
        verdict: the worst sample's (INFEASIBLE > UNCERTAIN > FEASIBLE).
        margin: smallest signed distance [m] of a sampled CoM set point to the phase's support
            polygon (world x-y; positive inside), or None when no polygon could be built.
        worst_time: when the smallest margin occurs [s].
        first_infeasible: the first sampled time [s] whose set point does not balance, or None.
        samples: how many set points were tested.
    """

    phase: Phase
    verdict: Verdict
    margin: float | None
    worst_time: float
    first_infeasible: float | None
    samples: int

    def to_dict(self) -> dict[str, object]:
        """Plain data for ``check --json``."""
        return {**self.phase.to_dict(), "verdict": self.verdict.value, "margin": self.margin,
                "worst_time": self.worst_time, "first_infeasible": self.first_infeasible,
                "samples": self.samples}


@dataclass(frozen=True)
class TransitionCheck:
    """The CoM set point at a contact switch, tested in the contact sets before and after."""

    time: float
    event: str
    com: tuple[float, float, float]
    before: Verdict
    after: Verdict

    @property
    def feasible(self) -> bool:
        """Whether both contact sets balance the set point (UNCERTAIN counts as feasible)."""
        return Verdict.INFEASIBLE not in (self.before, self.after)

    def to_dict(self) -> dict[str, object]:
        """Plain data for ``check --json``."""
        return {"time": self.time, "event": self.event, "com": list(self.com),
                "before": self.before.value, "after": self.after.value,
                "feasible": self.feasible}


@dataclass(frozen=True)
class MotionCheck:
    """The motion's per-phase and per-transition results, and one warning line per problem."""

    phases: tuple[PhaseCheck, ...]
    transitions: tuple[TransitionCheck, ...]
    warnings: tuple[str, ...] = field(default=())

    @property
    def feasible(self) -> bool:
        """No phase and no transition is INFEASIBLE."""
        return (all(p.verdict is not Verdict.INFEASIBLE for p in self.phases)
                and all(t.feasible for t in self.transitions))

    def to_dict(self) -> dict[str, object]:
        """Plain data for ``check --json``."""
        return {"phases": [p.to_dict() for p in self.phases],
                "transitions": [t.to_dict() for t in self.transitions],
                "warnings": list(self.warnings), "feasible": self.feasible}


_RANK = {Verdict.FEASIBLE: 0, Verdict.UNCERTAIN: 1, Verdict.INFEASIBLE: 2}


class _PhaseStance:
    """P(A, b) and the polygon of one contact set (built once), tested at (CoM, time)."""

    def __init__(self, scene: Scene, contacts: tuple[str, ...]) -> None:
        by_name: dict[str, Contact] = {c.name: c for c in scene.stance.contacts}
        self.scene = scene
        self.contacts = [by_name[n] for n in contacts]
        base = Stance(self.contacts, mass=scene.mass, gravity=scene.gravity)
        self.wrench_set: StanceWrenchSet = build_stance_wrench_set(base)
        self.polygon = compute_support_polygon(base, method=PolygonMethod.RAY_SHOOTING)

    def verdict(self, com: np.ndarray, t: float) -> Verdict:
        loads = [ExternalLoad(ld.name, ld.point, factor * np.asarray(ld.wrench))
                 for ld in self.scene.loads if (factor := load_factor(self.scene, ld.name, t))]
        stance = Stance(self.contacts, mass=self.scene.mass, gravity=self.scene.gravity,
                        loads=loads)
        return check_com_wrench(self.wrench_set, stance.required_contact_wrench(com),
                                tolerances=DEFAULT_TOLERANCES).verdict

    def margin(self, com: np.ndarray) -> float:
        return com_margin(self.polygon, com).distance


def _sample_times(phase: Phase) -> np.ndarray:
    span = phase.end - phase.start
    count = int(min(MAX_SAMPLES, max(2, np.ceil(span / SAMPLE_PERIOD) + 1)))
    return np.linspace(phase.start, phase.end, count)


def check_motion(scene: Scene) -> MotionCheck:
    """Evaluate every phase and contact switch of `scene`'s motion (see the module docstring).

    Returns:
        The :class:`MotionCheck`; CoM set points [m] and margins [m] in the world frame.

    Raises:
        ValueError: the scene has no motion or no CoM to start it from.
    """
    if scene.motion is None or scene.com is None:
        raise ValueError("check_motion needs a scene with a motion and a com")
    path = com_path(scene)
    stances: dict[tuple[str, ...], _PhaseStance] = {}

    def stance_of(contacts: tuple[str, ...]) -> _PhaseStance:
        if contacts not in stances:
            stances[contacts] = _PhaseStance(scene, contacts)
        return stances[contacts]

    checks, warnings = [], []
    timeline = phases(scene)
    for phase in timeline:
        stance = stance_of(phase.contacts)
        worst, margin, worst_time, first_bad = Verdict.FEASIBLE, np.inf, phase.start, None
        times = _sample_times(phase)
        for t in times:
            com = path.at(float(t)).position
            verdict = stance.verdict(com, float(t))
            if _RANK[verdict] > _RANK[worst]:
                worst = verdict
            if verdict is Verdict.INFEASIBLE and first_bad is None:
                first_bad = float(t)
            distance = stance.margin(com)
            if distance < margin:
                margin, worst_time = distance, float(t)
        checks.append(PhaseCheck(phase, worst, float(margin) if np.isfinite(margin) else None,
                                 worst_time, first_bad, int(times.size)))
        if first_bad is not None:
            warnings.append(f"phase {phase.index + 1} ({phase.name}, {phase.start:g}-"
                            f"{phase.end:g} s): the CoM set point does not balance from "
                            f"t = {first_bad:.2f} s on (contacts {', '.join(phase.contacts)})")
    transitions = []
    for before, after in zip(timeline[:-1], timeline[1:], strict=True):
        t = after.start
        com = path.at(t).position
        check = TransitionCheck(t, after.name, (float(com[0]), float(com[1]), float(com[2])),
                                stance_of(before.contacts).verdict(com, t),
                                stance_of(after.contacts).verdict(com, t))
        transitions.append(check)
        if not check.feasible:
            side = " and ".join(s for s, v in (("before", check.before), ("after", check.after))
                                if v is Verdict.INFEASIBLE)
            warnings.append(f"transition at t = {t:g} s ({after.name}): the CoM set point "
                            f"({com[0]:.3f}, {com[1]:.3f}) m is outside the support region "
                            f"{side} the switch (phase {after.index + 1})")
    return MotionCheck(tuple(checks), tuple(transitions), tuple(warnings))
