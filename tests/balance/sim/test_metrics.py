"""Metrics from a synthetic trajectory with known answers."""

from __future__ import annotations

import numpy as np

from balance.control.qp_status import QpStatus
from balance.sim.metrics import compute_metrics
from balance.sim.trajectory import Trajectory


def _trajectory() -> Trajectory:
    t = np.arange(1000) * 0.001
    com = np.zeros((1000, 3))
    com[:, 0] = 0.01 * np.sin(np.pi * t)  # max 1 cm at t = 0.5
    positions = np.zeros((1000, 2, 3))
    positions[:, 1, 0] = 0.002 * t  # the second support slides 2 mm along x ...
    positions[:, 1, 2] = -0.01 * t  # ... and sinks 1 cm (not slip)
    measured = np.zeros((1000, 2, 6))
    measured[:, :, 2] = 100.0
    measured[600, 0, 2] = 30.0
    commanded = np.zeros((1000, 2, 6))
    commanded[:, :, 2] = 101.0
    step = np.full((1000, 3), 1e-4)
    rotations = np.broadcast_to(np.eye(3), (1000, 2, 3, 3))
    return Trajectory(time=t, com=com, com_target=np.zeros((1000, 3)), support_names=("a", "b"),
                      frame_positions=positions, frame_rotations=rotations, commanded=commanded,
                      measured=measured, normals=np.array([[0, 0, 1.0], [0, 0, 1.0]]),
                      torques=np.full((1000, 2), 5.0), torque_limits=np.array([10.0, 20.0]),
                      qp_solved=np.ones(1000, dtype=bool), qp_status=(QpStatus.SOLVED,) * 1000,
                      step_time=step, qpos=np.zeros((50, 3)), qpos_every=20, wall_time=2.0)


def test_metrics_known_answers() -> None:
    """CoM error max 1 cm, tangential slip 2 mm (sinking excluded), min normal 30 N, force
    error 1 N, torque ratio 0.5, step 0.2 ms, real-time factor 0.999 / 2."""
    m = compute_metrics(_trajectory(), settle=0.2)
    assert abs(m.com_error_max - 0.01) < 1e-6 and not m.fell
    assert abs(m.slip["b"] - 0.002 * 0.999) < 1e-9 and m.slip["a"] == 0.0
    assert m.min_normal_force == {"a": 30.0, "b": 100.0}
    assert abs(m.force_error_rms["b"] - 1.0) < 1e-9
    assert m.torque_ratio_max == 0.5
    assert abs(m.controller_step_ms["median"] - 0.2) < 1e-9
    assert abs(m.real_time_factor - 0.999 / 2.0) < 1e-12
    assert m.qp_failures == 0 and m.first_qp_failure is None
