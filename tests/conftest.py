"""Shared test configuration: hypothesis profiles and the path of the test data (tests/data/)."""

from __future__ import annotations

import os
from pathlib import Path

from hypothesis import HealthCheck, settings

# MuJoCo picks its OpenGL backend at first import; render headless whatever a test imports first.
os.environ.setdefault("MUJOCO_GL", "egl")

settings.register_profile(
    "ci", max_examples=60, deadline=None, derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("dev", max_examples=300, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "tests" / "data"
"""Test data kept in the repository (each folder's README gives its provenance)."""
CDD_DIR = DATA / "cdd"
