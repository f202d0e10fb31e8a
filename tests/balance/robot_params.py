"""Built-in robot names for ``pytest.mark.parametrize``: a robot whose optional extra is missing
(``talos`` without ``example-robot-data``) is skipped with the line that says how to install it;
``make test`` installs the extras, so there every robot runs."""

from __future__ import annotations

from importlib import metadata

import pytest

from balance.robots import builtin_robot_names
from scenes.robot_registry import EXTRA_ROBOTS


def extra_missing(name: str) -> str | None:
    """Return the install hint when robot `name` comes with an extra that is not installed."""
    extra = EXTRA_ROBOTS.get(name)
    if extra is None:
        return None
    try:
        metadata.distribution(extra.distribution)
    except metadata.PackageNotFoundError:
        return extra.install_hint(name)
    return None


def robot_params() -> list:
    """Return the built-in robot names, the ones of missing extras marked skip."""
    params = []
    for name in builtin_robot_names():
        hint = extra_missing(name)
        marks = [pytest.mark.skip(reason=hint)] if hint else []
        params.append(pytest.param(name, marks=marks, id=name))
    return params


def require_robot(name: str) -> None:
    """Skip the calling test when robot `name`'s extra is not installed."""
    hint = extra_missing(name)
    if hint:
        pytest.skip(hint)


def assert_holds_double_support(report, weight: float, *, before: float) -> None:
    """A two-foot validation `report` passed: feet on their targets (1 mm), CoM back within 1 cm,
    slip < 5 mm, no QP failure, and each foot carried half of `weight` [N] (2 %) before time
    `before` [s] (e.g. a push)."""
    import numpy as np

    from balance.validate import Outcome

    assert report.outcome is Outcome.PASSED, report.notes
    for name in ("contact:left_foot", "contact:right_foot"):
        assert report.posture_residuals[name] < 1e-3
    m = report.metrics
    assert m.com_error_final < 0.01 and m.slip_max < 0.005 and m.qp_failures == 0
    traj = report.trajectory
    normal = np.einsum("tkj,kj->tk", traj.measured[traj.time < before, :, :3], traj.normals)
    np.testing.assert_allclose(normal.mean(axis=0), [weight / 2, weight / 2], rtol=0.02)
