"""Parsing of the region options of `check` and `polygon` (--acceleration, --accel-box, ...)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Annotated

import numpy as np
import typer

from cli.exceptions import CliInputError
from feasibility.exceptions import InvalidInputError
from feasibility.regions import AccelerationBox

__all__ = ["AccelBoxOption", "AccelerationOption", "HeightsOption", "RegionRequest",
           "TorqueFractionOption", "TorqueLimitsOption", "ZmpOption", "parse_accel_box",
           "parse_acceleration", "parse_heights", "region_request"]

DEFAULT_SECTIONS = 5
"""Sections drawn and reported for ``--heights Z1:Z2`` without a count."""


AccelerationOption = Annotated[str | None, typer.Option(
    "--acceleration", help="Region for one CoM acceleration AX,AY,AZ [m/s^2] at the CoM's "
    "height.")]
AccelBoxOption = Annotated[str | None, typer.Option(
    "--accel-box", help="Robust region for every CoM acceleration with |a_k| <= A (or AX,AY,AZ "
    "half-widths) [m/s^2].")]
HeightsOption = Annotated[str | None, typer.Option(
    "--heights", help="3-D region for CoM heights Z1:Z2[:N] [m] (N sections), holding "
    "--accel-box/--acceleration.")]
ZmpOption = Annotated[bool, typer.Option("--zmp", help="ZMP support area for the CoM.")]
TorqueLimitsOption = Annotated[bool, typer.Option(
    "--torque-limits", help="Torque-limited region of the scene's robot (default g1) at its "
    "solved posture.")]
TorqueFractionOption = Annotated[float, typer.Option(
    "--torque-fraction", help="Fraction of each joint's torque limit for --torque-limits.")]
"""The region options as `check` and `polygon` declare them (docs/regions.md)."""


@dataclass(frozen=True)
class RegionRequest:
    """Which regions beyond the static polygon to compute.

    Attributes:
        acceleration: one CoM acceleration [m/s^2], world axes, or None.
        box: a box of CoM accelerations [m/s^2], or None.
        heights: (z1 [m], z2 [m], number of sections), or None.
        zmp: the ZMP support area at the CoM.
        torque_limits: the torque-limited region of the scene's robot.
        torque_fraction: fraction of each joint's torque limit allowed.
    """

    acceleration: np.ndarray | None = None
    box: AccelerationBox | None = None
    heights: tuple[float, float, int] | None = None
    zmp: bool = False
    torque_limits: bool = False
    torque_fraction: float = 1.0

    @property
    def any(self) -> bool:
        """Whether any region is requested."""
        return (self.acceleration is not None or self.box is not None or self.heights is not None
                or self.zmp or self.torque_limits)


def _numbers(text: str) -> list[float] | None:
    parts = [p.strip() for p in text.replace(" ", ",").split(",") if p.strip()]
    try:
        values = [float(p) for p in parts]
    except ValueError:
        return None
    return values if all(np.isfinite(values)) else None


def parse_acceleration(text: str) -> np.ndarray:
    """Parse ``--acceleration AX,AY,AZ`` [m/s^2] (CliInputError unless three finite numbers)."""
    values = _numbers(text)
    if values is None or len(values) != 3:
        raise CliInputError("--acceleration", f"expected three numbers AX,AY,AZ in m/s^2, got "
                                              f"{text!r}")
    return np.array(values)


def parse_accel_box(text: str) -> AccelerationBox:
    """Parse ``--accel-box A`` (|a_x|, |a_y|, |a_z| <= A) or ``AX,AY,AZ`` half-widths [m/s^2]."""
    values = _numbers(text)
    if values is None or len(values) not in (1, 3) or min(values) < 0:
        raise CliInputError("--accel-box", f"expected a half-width A >= 0 or three AX,AY,AZ in "
                                           f"m/s^2, got {text!r}")
    half = np.array(values * 3 if len(values) == 1 else values)
    return AccelerationBox(-half, half)


def parse_heights(text: str) -> tuple[float, float, int]:
    """Parse ``--heights Z1:Z2`` or ``Z1:Z2:N`` (CoM heights [m], N sections >= 1)."""
    parts = text.split(":")
    try:
        z1, z2 = float(parts[0]), float(parts[1])
        n = int(parts[2]) if len(parts) == 3 else DEFAULT_SECTIONS
    except (ValueError, IndexError):
        z1 = z2 = float("nan")
        n = 0
    if len(parts) not in (2, 3) or not (np.isfinite(z1) and np.isfinite(z2) and z1 <= z2
                                        and n >= 1):
        raise CliInputError("--heights", f"expected Z1:Z2 or Z1:Z2:N in metres with Z1 <= Z2 "
                                         f"and N >= 1, got {text!r}")
    return z1, z2, n


def region_request(*, acceleration: str | None = None, accel_box: str | None = None,
                   heights: str | None = None, zmp: bool = False, torque_limits: bool = False,
                   torque_fraction: float = 1.0) -> RegionRequest:
    """Build a :class:`RegionRequest` from the raw option values (CliInputError on bad ones)."""
    if not torque_fraction > 0:
        raise CliInputError("--torque-fraction", f"must be > 0, got {torque_fraction}")
    try:
        return RegionRequest(
            acceleration=None if acceleration is None else parse_acceleration(acceleration),
            box=None if accel_box is None else parse_accel_box(accel_box),
            heights=None if heights is None else parse_heights(heights),
            zmp=zmp, torque_limits=torque_limits, torque_fraction=torque_fraction)
    except InvalidInputError as exc:
        raise CliInputError("--accel-box", str(exc)) from exc
