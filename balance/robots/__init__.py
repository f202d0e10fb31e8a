"""Robot profiles: built-in humanoids by name, and :class:`RobotProfile` for any other model.

Any other MJCF/URDF humanoid gets a profile in Python or as a YAML profile file
(:mod:`balance.robots.profile_file`).

``talos`` is built in but its model comes with the optional extra ``talos``; without it, building
its model raises an error that says how to install it.
"""

from __future__ import annotations

from balance.exceptions import RobotModelError
from balance.robots.profile import ContactFrame, RobotProfile

__all__ = ["ContactFrame", "RobotProfile", "builtin_profile", "builtin_robot_names",
           "resolve_profile"]


def builtin_robot_names() -> tuple[str, ...]:
    """Return the names of the robots that have a built-in profile."""
    return ("apollo", "g1", "talos")


def builtin_profile(name: str) -> RobotProfile:
    """Return the built-in profile `name` ("g1", "apollo", "talos").

    Raises:
        RobotModelError: for other names, listing the built-in ones.
    """
    if name == "g1":
        from balance.robots.g1 import G1_PROFILE

        return G1_PROFILE
    if name == "apollo":
        from balance.robots.apollo import APOLLO_PROFILE

        return APOLLO_PROFILE
    if name == "talos":
        from balance.robots.talos import TALOS_PROFILE

        return TALOS_PROFILE
    raise RobotModelError(f"no built-in profile for robot {name!r}; built-in profiles are "
                          f"{', '.join(builtin_robot_names())}")


def resolve_profile(robot: str) -> RobotProfile:
    """Return the profile of a built-in robot name or of a YAML profile file (.yaml/.yml).

    Raises:
        RobotModelError: unknown name; ProfileFileError (a RobotModelError) for a bad file.
    """
    from balance.robots.profile_file import is_profile_file, load_profile_file

    if is_profile_file(robot):
        return load_profile_file(robot)
    return builtin_profile(robot)
