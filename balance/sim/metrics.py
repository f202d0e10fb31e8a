"""Metrics of a run: fall, CoM error, slip, normal forces, commanded vs simulated, speed, delta_c.

With the controller's assumptions: delta_c of Assumption 6.1 and the storage function (6.23).

Force minima, slip, delta_c and the storage are read up to the fall (the first step whose CoM
error exceeds `fall_distance`): what the robot does lying on the floor says nothing about the
stance. Slip counts a support's tangential displacement only while it carries a simulated
normal force above 1 N: a foot that lifts as the robot topples has not slipped.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from balance.sim.trajectory import Trajectory

__all__ = ["RunMetrics", "compute_metrics"]


@dataclass(frozen=True)
class RunMetrics:
    """Numbers read from a :class:`Trajectory` (times after `settle` unless said otherwise).

    Attributes:
        fell: the CoM left its set point by more than `fall_distance`, or a surface support
            toppled (see :func:`compute_metrics`), at some time.
        com_error_max: max ||x_c - x_c,d|| [m] after settling.
        com_error_final: mean ||x_c - x_c,d|| [m] over the last 0.1 s.
        slip_max: max tangential displacement [m] (in the contact plane) of a support frame
            from its start while loaded, any support with friction.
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
        fall_time: time [s] of the fall, or None.
        delta_c_max: {"force" [N], "torque" [N·m]}: max |delta_c| (6.10) after settling.
        storage_increase_max: max over t of V(t) - V(t_s) - int_{t_s}^t (nu^T tau_ext -
            v_sup^T F_sup) dt [J] (t_s: the settling time): (6.27) predicts it is the
            (negative) dissipation, so a positive value is energy the controller put in.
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
    fall_time: float | None = None
    delta_c_max: Mapping[str, float] | None = None
    storage_increase_max: float | None = None


#: a surface support whose normal tilts this far [rad] (20 deg) from its surface's has toppled
TIP_ANGLE = 0.35


def compute_metrics(trajectory: Trajectory, *, settle: float = 0.2,
                    fall_distance: float = 0.25,
                    surface_supports: Sequence[bool] | None = None,
                    frictionless: Sequence[bool] | None = None) -> RunMetrics:
    """Return the :class:`RunMetrics` of `trajectory`.

    The robot falls at the first step whose CoM error exceeds `fall_distance` [m] or where a
    surface support (`surface_supports`: one flag per support, default all) tilts more than
    :data:`TIP_ANGLE` off its surface (a toppling foot; point contacts may turn freely).
    A `frictionless` support (one flag per support) may slide (its model (3.44) allows it):
    its displacement is reported in ``slip`` but not counted in ``slip_max``.
    """
    tr = trajectory
    error = np.linalg.norm(tr.com - tr.com_target, axis=1)
    surfaces = np.ones(len(tr.support_names), dtype=bool) if surface_supports is None \
        else np.asarray(surface_supports, dtype=bool)
    cosine = np.einsum("tkj,kj->tk", tr.frame_rotations[:, :, :, 2], tr.normals)
    tipped = (cosine[:, surfaces] < np.cos(TIP_ANGLE)).any(axis=1)
    fallen = np.flatnonzero((error > fall_distance) | tipped)
    end = int(fallen[0]) if fallen.size else tr.time.size  # steps before the fall
    standing = np.arange(tr.time.size) < max(end, 1)
    after = (tr.time >= min(settle, tr.duration)) & standing
    if not after.any():
        after = standing
    last = tr.time >= tr.duration - 0.1
    names = tr.support_names
    normal_meas = np.einsum("tkj,kj->tk", tr.measured[:, :, :3], tr.normals)
    normal_cmd = np.einsum("tkj,kj->tk", tr.commanded[:, :len(names), :3], tr.normals)
    moved = tr.frame_positions - tr.frame_positions[:1]
    moved -= np.einsum("tkj,kj->tk", moved, tr.normals)[..., None] * tr.normals[None]
    displacement = np.linalg.norm(moved, axis=2)  # tangential: sinking into soft ground is not slip
    displacement[~((normal_meas > 1.0) & standing[:, None])] = 0.0
    sliding = np.zeros(len(names), dtype=bool) if frictionless is None \
        else np.asarray(frictionless, dtype=bool)
    force_gap = np.linalg.norm(tr.measured[:, :, :3] - tr.commanded[:, :len(names), :3], axis=2)
    ratio = np.abs(tr.torques) / np.maximum(tr.torque_limits, 1e-9)
    step_ms = (tr.step_time[:, 0] + tr.step_time[:, 1]) * 1e3
    failed = np.flatnonzero(~tr.qp_solved)
    settled = tr.time >= min(settle, tr.duration)
    return RunMetrics(
        fell=bool(fallen.size),
        com_error_max=float(error[settled].max()),
        com_error_final=float(error[last].mean()),
        slip_max=float(displacement[:, ~sliding].max(initial=0.0)),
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
        fall_time=float(tr.time[end]) if fallen.size else None,
        delta_c_max=_delta_c_max(tr, after),
        storage_increase_max=_storage_increase_max(tr, after),
    )


def _delta_c_max(tr: Trajectory, window: np.ndarray) -> dict[str, float] | None:
    if tr.delta_c is None:
        return None
    delta = tr.delta_c[window]
    return {"force": float(np.linalg.norm(delta[:, :3], axis=1).max()),
            "torque": float(np.linalg.norm(delta[:, 3:], axis=1).max())}


def _storage_increase_max(tr: Trajectory, window: np.ndarray) -> float | None:
    """max_t V(t) - V(t_s) - int (external - support power) dt over `window` (contiguous)."""
    if tr.storage is None or tr.power is None:
        return None
    steps = np.flatnonzero(window)
    storage, power = tr.storage[steps], tr.power[steps]
    dt = np.diff(tr.time[steps], prepend=tr.time[steps[0]])
    supplied = np.cumsum((power[:, 2] - power[:, 1]) * dt)
    return float(np.max(storage - storage[0] - supplied))
