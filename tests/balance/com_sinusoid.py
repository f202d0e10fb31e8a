"""The CoM set point of the thesis's MCB+ experiment (6.3.3) as a harness schedule.

A sinusoid along world y at 1/3 Hz whose amplitude ramps 0 -> A over `ramp` s, holds A for
`hold` s and ramps back to 0 over `ramp` s (the thesis: 5/10/5 s), with its exact velocity and
acceleration, through ``set_com_reference``. The scene-level motion timeline builds on the
same setters; this is the test's own, closed-form reference.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

FREQUENCY = 1.0 / 3.0  # [Hz]


def com_sinusoid(center: np.ndarray, amplitude: float, ramp: float, hold: float, *,
                 derivatives: bool = True) -> Callable[[float, object], None]:
    """Return schedule(t, controller) setting x_c,d(t) = center + (0, a(t) sin(w t), 0).

    With `derivatives` False only the position moves (``set_com_target``: regulation to a
    moving point, v_d = 0, the MCB as it ran before set-point velocities existed).
    """
    omega = 2.0 * np.pi * FREQUENCY
    total = 2.0 * ramp + hold
    center = np.array(center, dtype=float)

    def envelope(t: float) -> tuple[float, float]:
        if t < ramp:
            return amplitude * t / ramp, amplitude / ramp
        if t < ramp + hold:
            return amplitude, 0.0
        if t < total:
            return amplitude * (total - t) / ramp, -amplitude / ramp
        return 0.0, 0.0

    def schedule(t: float, controller) -> None:
        a, da = envelope(t)
        sin, cos = np.sin(omega * t), np.cos(omega * t)
        y = a * sin
        dy = da * sin + a * omega * cos
        ddy = 2.0 * da * omega * cos - a * omega * omega * sin
        if not derivatives:
            controller.set_com_target(center + (0.0, y, 0.0))
            return
        controller.set_com_reference(center + (0.0, y, 0.0), (0.0, dy, 0.0), (0.0, ddy, 0.0))

    return schedule
