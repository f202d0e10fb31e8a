"""Set points over time from a scene's ``motion:`` block: position, velocity, acceleration.

A :class:`SetPointPath` is a list of knots (t_k, p_k, R_k) interpolated per segment, linearly
or with the quintic (minimum-jerk) blend h(s) = 10 s^3 - 15 s^4 + 6 s^5 (zero velocity and
acceleration at every knot); before the first knot the first is held, after the last the last.
Rotations follow R(s) = R_k exp(h(s) log(R_k^T R_k+1)), with angular velocity and acceleration
in world axes. :class:`SinusoidPath` is the 6.3.3 CoM sinusoid. Pure numpy: the same set points
feed ``stancelab check``'s phases and the controller in validation.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.spatial import rpy_to_matrix
from scenes.motion_block import Sinusoid, Waypoint

__all__ = ["SetPoint", "SetPointPath", "SinusoidPath", "knots_from_waypoints"]


@dataclass(frozen=True)
class SetPoint:
    """A set point at one time, world frame.

    Position (3,) [m], velocity (3,) [m/s], acceleration (3,) [m/s^2], rotation (3, 3) to
    world, angular velocity (3,) [rad/s] and acceleration (3,) [rad/s^2].
    """

    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    rotation: np.ndarray
    angular_velocity: np.ndarray
    angular_acceleration: np.ndarray


def _blend(s: float, interpolation: str) -> tuple[float, float, float]:
    """h(s), h'(s), h''(s) for s in [0, 1]."""
    if interpolation == "linear":
        return s, 1.0, 0.0
    return (s ** 3 * (10 - 15 * s + 6 * s * s), 30 * s * s * (1 - s) ** 2,
            60 * s * (1 - s) * (1 - 2 * s))


def _log_so3(rotation: np.ndarray) -> np.ndarray:
    """The rotation vector (3,) of `rotation` (angle in [0, pi])."""
    cos = max(-1.0, min(1.0, (float(np.trace(rotation)) - 1.0) / 2.0))
    angle = math.acos(cos)
    skew = np.array([rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0],
                     rotation[1, 0] - rotation[0, 1]])
    if angle < 1e-9:
        return 0.5 * skew
    if math.pi - angle < 1e-6:  # near pi: the axis from the symmetric part
        axis = np.sqrt(np.maximum((np.diag(rotation) + 1.0) / 2.0, 0.0))
        axis *= np.where(skew >= 0, 1.0, -1.0)
        return angle * axis / max(float(np.linalg.norm(axis)), 1e-12)
    return angle / (2.0 * math.sin(angle)) * skew


def _exp_so3(vector: np.ndarray) -> np.ndarray:
    angle = float(np.linalg.norm(vector))
    if angle < 1e-12:
        return np.eye(3)
    k = vector / angle
    skew = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(angle) * skew + (1 - math.cos(angle)) * skew @ skew


class SetPointPath:
    """Knots (t_k, p_k, R_k), interpolated ("linear" or "smooth") between them.

    Args:
        times: (K,) strictly increasing [s].
        positions: (K, 3) [m], world frame.
        rotations: (K, 3, 3) to world, or None (identity, rotation unused).
        interpolation: "linear" or "smooth".
    """

    def __init__(self, times: Sequence[float], positions: npt.ArrayLike,
                 rotations: npt.ArrayLike | None = None, interpolation: str = "smooth") -> None:
        self.times = np.asarray(times, dtype=float)
        self.positions = np.asarray(positions, dtype=float).reshape(-1, 3)
        count = self.times.size
        self.rotations = (np.tile(np.eye(3), (count, 1, 1)) if rotations is None
                          else np.asarray(rotations, dtype=float).reshape(-1, 3, 3))
        if count == 0 or self.positions.shape[0] != count or self.rotations.shape[0] != count:
            raise ValueError("one position and rotation per knot, at least one knot")
        if np.any(np.diff(self.times) <= 0):
            raise ValueError(f"knot times must increase, got {self.times}")
        self.interpolation = interpolation
        self._logs = [_log_so3(a.T @ b) for a, b in zip(self.rotations[:-1], self.rotations[1:],
                                                         strict=True)]

    def at(self, t: float) -> SetPoint:
        """The set point at time `t` [s] (world frame)."""
        times, zero = self.times, np.zeros(3)
        if t <= times[0] or times.size == 1:
            return SetPoint(self.positions[0].copy(), zero, zero.copy(), self.rotations[0].copy(),
                            zero.copy(), zero.copy())
        if t >= times[-1]:
            return SetPoint(self.positions[-1].copy(), zero, zero.copy(),
                            self.rotations[-1].copy(), zero.copy(), zero.copy())
        k = int(np.searchsorted(times, t, side="right")) - 1
        span = float(times[k + 1] - times[k])
        h, dh, ddh = _blend((t - float(times[k])) / span, self.interpolation)
        delta = self.positions[k + 1] - self.positions[k]
        log = self._logs[k]
        base = self.rotations[k]
        rotation = base @ _exp_so3(h * log)
        axis_world = base @ log  # the segment's rotation axis is fixed: omega = R_k log h'
        return SetPoint(self.positions[k] + h * delta, delta * dh / span,
                        delta * ddh / span ** 2, rotation, axis_world * dh / span,
                        axis_world * ddh / span ** 2)


def knots_from_waypoints(waypoints: Sequence[Waypoint], *, start_time: float,
                         start_position: npt.ArrayLike, start_rotation: npt.ArrayLike,
                         offset_origin: npt.ArrayLike | None = None,
                         ) -> tuple[list[float], list[np.ndarray], list[np.ndarray]]:
    """Return the knots (times, positions, rotations) of waypoints after a start knot.

    A waypoint's ``offset`` is relative to `offset_origin` (default `start_position`); a
    waypoint without ``rpy`` keeps the rotation of the knot before it; one at `start_time`
    replaces the start knot.
    """
    origin = np.asarray(start_position if offset_origin is None else offset_origin, float)
    times = [float(start_time)]
    positions = [np.asarray(start_position, float).reshape(3).copy()]
    rotations = [np.asarray(start_rotation, float).reshape(3, 3).copy()]
    for point in waypoints:
        position = (np.asarray(point.position, float) if point.position is not None else
                    origin + np.asarray(point.offset if point.offset is not None else
                                        (0.0, 0.0, 0.0), float))
        rotation = rotations[-1] if point.rpy is None else rpy_to_matrix(point.rpy)
        if point.t <= times[-1] + 1e-12:
            times[-1], positions[-1], rotations[-1] = point.t, position, np.asarray(rotation)
            continue
        times.append(float(point.t))
        positions.append(position)
        rotations.append(np.asarray(rotation, float))
    return times, positions, rotations


class SinusoidPath:
    """x_d(t) = x_0 + a(t) sin(2 pi f (t - start)) u with the ramp/hold/ramp envelope a(t).

    Velocity and acceleration are the exact derivatives (the envelope's kinks included).
    """

    def __init__(self, sinusoid: Sinusoid, origin: npt.ArrayLike,
                 rotation: npt.ArrayLike | None = None) -> None:
        self.sinusoid = sinusoid
        self.origin = np.asarray(origin, dtype=float).reshape(3)
        self.axis = np.asarray(sinusoid.axis, dtype=float)
        self.rotation = np.eye(3) if rotation is None else np.asarray(rotation, float)

    def _envelope(self, t: float) -> tuple[float, float]:
        """a(t) [m] and a'(t) [m/s]."""
        s = self.sinusoid
        tau = t - s.start
        amp = s.amplitude
        if tau <= 0.0 or tau >= s.ramp_up + s.hold + s.ramp_down:
            return 0.0, 0.0
        if tau < s.ramp_up:
            return amp * tau / s.ramp_up, amp / s.ramp_up
        if tau <= s.ramp_up + s.hold:
            return amp, 0.0
        rest = s.ramp_up + s.hold + s.ramp_down - tau
        return amp * rest / s.ramp_down, -amp / s.ramp_down

    def at(self, t: float) -> SetPoint:
        """The set point at time `t` [s] (world frame; rotation fixed)."""
        a, da = self._envelope(t)
        omega = 2.0 * math.pi * self.sinusoid.frequency
        phase = omega * (t - self.sinusoid.start)
        sin, cos = math.sin(phase), math.cos(phase)
        zero = np.zeros(3)
        return SetPoint(self.origin + a * sin * self.axis,
                        (da * sin + a * omega * cos) * self.axis,
                        (2 * da * omega * cos - a * omega * omega * sin) * self.axis,
                        self.rotation.copy(), zero, zero.copy())
