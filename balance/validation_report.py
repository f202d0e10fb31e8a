"""`ValidationReport`: the verdict and the metrics of one `validate` run, and its JSON."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from balance.dynamics.support_rank import BlindDirections, SupportRank
from balance.motion_metrics import PhaseMetrics
from balance.sim.metrics import RunMetrics
from balance.sim.scene_loads import AppliedLoad
from balance.sim.trajectory import Trajectory
from balance.validation_settings import Outcome

__all__ = ["ValidationReport"]


@dataclass(frozen=True, kw_only=True)
class ValidationReport:
    """The verdict and the metrics of a validation run.

    Attributes:
        scene: scene name; robot: robot name.
        outcome: :class:`Outcome`; passed: outcome is PASSED.
        metrics: the :class:`RunMetrics`.
        fmin: contact name -> its scene fmin [N].
        posture_residuals: task -> residual of the initial posture.
        notes: decisions taken for this scene (scaling, where each load acts).
        trajectory: the recorded run.
        model: the MuJoCo model that ran it (robot, surfaces), for rendering.
        loads_applied: every scene load as simulated (body, point, wrench).
        mass_simulated: the robot's mass in the simulation [kg].
        balance_sacrificed: |delta_c| exceeded ``ValidationSettings.delta_c_limit``.
        support_rank: rank of J_sup and J'_sup at the posture (7.31).
        blind_directions: per body in contact with nothing, the force directions routed into
            the supports unseen by the controller (7.32); bodies with none are left out.
        base_orientation_error_max: with an estimated base state, the largest angle [rad]
            between the estimated and the true base orientation; None otherwise.
        phases: with a motion, one :class:`PhaseMetrics` per phase (else empty).
        task_residuals: hmcb's per-task residuals delta_k over the run (hmcb_setup); else None.
        energy: ``joint_energy`` and MCB-PC's ``pc`` (:func:`pc_report`), merged into to_dict.
    """

    scene: str
    robot: str
    outcome: Outcome
    metrics: RunMetrics
    fmin: Mapping[str, float]
    posture_residuals: Mapping[str, float]
    notes: tuple[str, ...]
    trajectory: Trajectory = field(repr=False, compare=False)
    model: object | None = field(default=None, repr=False, compare=False)
    loads_applied: tuple[AppliedLoad, ...] = field(default=(), compare=False)
    mass_simulated: float = 0.0
    balance_sacrificed: bool = False
    support_rank: SupportRank | None = None
    blind_directions: tuple[BlindDirections, ...] = field(default=(), compare=False)
    base_orientation_error_max: float | None = None
    phases: tuple[PhaseMetrics, ...] = field(default=(), compare=False)
    task_residuals: Mapping[str, Mapping[str, object]] | None = None
    energy: Mapping[str, object] = field(default_factory=dict, compare=False)

    @property
    def passed(self) -> bool:
        """Whether the outcome is PASSED."""
        return self.outcome is Outcome.PASSED

    def to_dict(self) -> dict[str, object]:
        """Return the JSON object of ``stancelab validate --json`` (stable keys)."""
        m = self.metrics
        return {
            "scene": self.scene, "robot": self.robot, "outcome": self.outcome.value,
            "passed": self.passed, "fell": m.fell, "com_error_max": m.com_error_max,
            "com_error_final": m.com_error_final, "slip_max": m.slip_max, "slip": dict(m.slip),
            "min_normal_force": dict(m.min_normal_force), "fmin": dict(self.fmin),
            "min_commanded_normal_force": dict(m.min_commanded_normal_force),
            "force_error_rms": dict(m.force_error_rms), "torque_ratio_max": m.torque_ratio_max,
            "qp_failures": m.qp_failures, "real_time_factor": m.real_time_factor,
            "controller_step_ms": dict(m.controller_step_ms),
            "breakdown_ms": dict(m.breakdown_ms), "duration": self.trajectory.duration,
            "posture_residuals": dict(self.posture_residuals), "notes": list(self.notes),
            "loads_applied": [load.to_dict() for load in self.loads_applied],
            "mass_simulated": self.mass_simulated, "fall_time": m.fall_time,
            "delta_c_max": m.delta_c_max, "storage_increase_max": m.storage_increase_max,
            "balance_sacrificed": self.balance_sacrificed,
            "support_rank": None if self.support_rank is None else self.support_rank.to_dict(),
            "blind_directions": [b.to_dict() for b in self.blind_directions],
            "base_orientation_error_max": self.base_orientation_error_max,
            "task_residuals": None if self.task_residuals is None else dict(self.task_residuals),
            **({"phases": [p.to_dict() for p in self.phases]} if self.phases else {}),
            **self.energy,
        }
