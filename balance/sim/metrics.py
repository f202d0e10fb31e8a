"""Metrics of a run: fell, CoM error, slip, minimum normal forces, commanded vs simulated, speed."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from balance.sim.trajectory import Trajectory

__all__ = ["RunMetrics", "compute_metrics"]


@dataclass(frozen=True)
class RunMetrics:
    """Numbers read from a :class:`Trajectory` (times after `settle` unless said otherwise).

    Attributes:
        fell: the CoM left its set point by more than `fall_distance` at some time.
        com_error_max: max ||x_c - x_c,d|| [m] after settling.
        com_error_final: mean ||x_c - x_c,d|| [m] over the last 0.1 s.
        slip_max: max tangential displacement [m] (in the contact plane) of a support frame
            from its start, any support.
        slip: support name -> its max displacement [m].
        min_normal_force: support name -> min simulated normal force [N].
        min_commanded_normal_force: support name -> min commanded normal force [N].
        force_error_rms: support name -> RMS of ||f_simulated - f_commanded|| [N].
        torque_ratio_max: max |tau_j| / tau_max,j over joints and time.
        qp_failures: steps whose QP was not solved.
        first_qp_failure: time [s] of the first failed QP, or None.
        controller_step_ms: {"median", "p99"} of dynamics + QP time [ms].
        breakdown_ms: median {"dynamics", "qp", "simulation"} [ms].
        real_time_factor: simulated time / wall time of the whole loop.
    """

    fell: bool
    com_error_max: float
    com_error_final: float
    slip_max: float
    slip: Mapping[str, float]
    min_normal_force: Mapping[str, float]
    min_commanded_normal_force: Mapping[str, float]
    force_error_rms: Mapping[str, float]
    torque_ratio_max: float
    qp_failures: int
    first_qp_failure: float | None
    controller_step_ms: Mapping[str, float]
    breakdown_ms: Mapping[str, float]
    real_time_factor: float


def compute_metrics(trajectory: Trajectory, *, settle: float = 0.2,
                    fall_distance: float = 0.25) -> RunMetrics:
    """Return the :class:`RunMetrics` of `trajectory`."""
    tr = trajectory
    error = np.linalg.norm(tr.com - tr.com_target, axis=1)
    after = tr.time >= min(settle, tr.duration)
    last = tr.time >= tr.duration - 0.1
    names = tr.support_names
    moved = tr.frame_positions - tr.frame_positions[:1]
    moved -= np.einsum("tkj,kj->tk", moved, tr.normals)[..., None] * tr.normals[None]
    displacement = np.linalg.norm(moved, axis=2)  # tangential: sinking into soft ground is not slip
    normal_meas = np.einsum("tkj,kj->tk", tr.measured[:, :, :3], tr.normals)
    normal_cmd = np.einsum("tkj,kj->tk", tr.commanded[:, :len(names), :3], tr.normals)
    force_gap = np.linalg.norm(tr.measured[:, :, :3] - tr.commanded[:, :len(names), :3], axis=2)
    ratio = np.abs(tr.torques) / np.maximum(tr.torque_limits, 1e-9)
    step_ms = (tr.step_time[:, 0] + tr.step_time[:, 1]) * 1e3
    failed = np.flatnonzero(~tr.qp_solved)
    return RunMetrics(
        fell=bool(np.any(error > fall_distance)),
        com_error_max=float(error[after].max()),
        com_error_final=float(error[last].mean()),
        slip_max=float(displacement.max()),
        slip={n: float(displacement[:, k].max()) for k, n in enumerate(names)},
        min_normal_force={n: float(normal_meas[after, k].min()) for k, n in enumerate(names)},
        min_commanded_normal_force={n: float(normal_cmd[after, k].min())
                                    for k, n in enumerate(names)},
        force_error_rms={n: float(np.sqrt(np.mean(force_gap[after, k] ** 2)))
                         for k, n in enumerate(names)},
        torque_ratio_max=float(ratio.max()),
        qp_failures=int(failed.size),
        first_qp_failure=float(tr.time[failed[0]]) if failed.size else None,
        controller_step_ms={"median": float(np.median(step_ms)),
                            "p99": float(np.percentile(step_ms, 99))},
        breakdown_ms={"dynamics": float(np.median(tr.step_time[:, 0]) * 1e3),
                      "qp": float(np.median(tr.step_time[:, 1]) * 1e3),
                      "simulation": float(np.median(tr.step_time[:, 2]) * 1e3)},
        real_time_factor=float(tr.duration / tr.wall_time) if tr.wall_time > 0 else 0.0,
    )
