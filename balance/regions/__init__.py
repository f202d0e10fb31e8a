"""Robot-dependent stability regions: the torque-limited support region (docs/regions.md)."""

from balance.regions.scene_torque_region import SceneTorqueRegion, scene_torque_region
from balance.regions.torque_rows import static_torque_rows, static_torques

__all__ = ["SceneTorqueRegion", "scene_torque_region", "static_torque_rows", "static_torques"]
