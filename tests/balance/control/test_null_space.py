"""Null-space projection (6.31)-(6.32) and the joint PD (6.33)."""

from __future__ import annotations

import numpy as np

from balance.control.null_space import null_space_projector, null_space_torque, posture_torque


def test_projected_torque_produces_no_task_acceleration() -> None:
    """J' M^-1 N tau = 0: the projected torque does not accelerate the tasks (dyn. consistent);
    N is a projector annihilating J'^T; an upper triangle of M that is not M's changes nothing."""
    rng = np.random.default_rng(4)
    a = rng.normal(size=(12, 12))
    m = a @ a.T + 12 * np.eye(12)
    jp = rng.normal(size=(6, 12))
    tau = rng.normal(size=12)
    projected = null_space_torque(jp, m, tau, regularisation=0.0)
    np.testing.assert_allclose(jp @ np.linalg.solve(m, projected), 0.0, atol=1e-10)
    n = null_space_projector(jp, m, regularisation=0.0)
    np.testing.assert_allclose(n @ n, n, atol=1e-10)
    np.testing.assert_allclose(n @ jp.T, 0.0, atol=1e-10)
    # only M's lower triangle is read (the controller passes M_qq's dsyrk form)
    garbage = m + np.triu(rng.normal(size=(12, 12)), 1)
    np.testing.assert_allclose(null_space_torque(jp, garbage, tau, regularisation=0.0),
                               projected, atol=1e-12)


def test_posture_torque() -> None:
    """tau = -K (q - q_d) - D q_dot (6.33)."""
    np.testing.assert_allclose(posture_torque([1.0, 0.0], [0.0, 2.0], [0.5, 0.0], stiffness=10.0,
                                              damping=0.5), [-5.0, -1.0])
