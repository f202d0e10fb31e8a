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
