"""Build the 8.2 MPC controllers for a prepared stance: P(A, b), defaults, the CoM preview.

* :class:`ComStep`: a step in the CoM set point (``--com-step DX,DY,DZ@T``), the preview the MPC
  sees over its horizon.
* :func:`locked_inertia_controller`: a :class:`LockedInertiaMpc` on the MCB's supports, gains and
  set points; for the reduced variant P(A, b) of the contacts the controller constrains, from
  our pipeline (:func:`feasibility.stance.build_stance_wrench_set`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from balance.control.locked_inertia_mpc import LockedInertiaMpc, MpcSettings
from balance.control.mcb_controller import McbController
from balance.exceptions import QpSolverError
from feasibility.contacts import Contact
from feasibility.exceptions import InvalidInputError
from feasibility.stance import Stance, build_stance_wrench_set

__all__ = ["ComStep", "locked_inertia_controller", "stance_wrench_rows", "validation_settings"]

TORO_MASS = 76.4
"""[kg]: the thesis's robot; its 15 N default hand force (8.2.2) is scaled by mass."""
TORO_HAND_DEFAULT = 15.0


@dataclass(frozen=True)
class ComStep:
    """x_c,d(t) = x_c,d(0) + offset for t >= time.

    Attributes:
        offset: (dx, dy, dz) [m], world frame.
        time: [s].
    """

    offset: tuple[float, float, float]
    time: float

    @classmethod
    def parse(cls, text: str) -> ComStep:
        """Parse "DX,DY,DZ@T" (metres, seconds).

        Raises:
            InvalidInputError: one line naming what is wrong.
        """
        head, sep, tail = text.partition("@")
        parts = head.split(",")
        if not sep or len(parts) != 3:
            raise InvalidInputError(f"--com-step: expected DX,DY,DZ@T (metres, seconds), got "
                                    f"{text!r}")
        try:
            offset = tuple(float(p) for p in parts)
            at = float(tail)
        except ValueError:
            raise InvalidInputError(f"--com-step: {text!r} holds a value that is not a number"
                                    ) from None
        if not all(np.isfinite([*offset, at])):
            raise InvalidInputError(f"--com-step: {text!r} must hold finite numbers")
        if at < 0.0:
            raise InvalidInputError(f"--com-step: the time must be >= 0 s, got {at:g}")
        if max(abs(v) for v in offset) > 0.5:
            raise InvalidInputError(f"--com-step: each offset must be within 0.5 m, got {head}")
        return cls(offset, at)  # type: ignore[arg-type]

    def preview(self, start: np.ndarray) -> Callable[[float], np.ndarray]:
        """Return t -> x_c,d(t) [m] from the initial set point `start`."""
        base = np.array(start, float)
        moved = base + np.array(self.offset)

        def target(t: float) -> np.ndarray:
            return moved if t >= self.time else base

        return target


def stance_wrench_rows(contacts: Sequence[Contact], mass: float, gravity: float
                       ) -> tuple[np.ndarray, np.ndarray]:
    """Return (A_P, b_P) of P(A, b), about the world origin, world axes (our pipeline).

    Raises:
        QpSolverError: P(A, b) is lower-dimensional (equalities), which the reduced MPC's rows
            do not hold.
    """
    wrench_set = build_stance_wrench_set(Stance(contacts, mass=mass, gravity=(0, 0, -gravity)))
    if wrench_set.h.A_eq.shape[0]:
        raise QpSolverError("P(A, b) of these contacts is not full-dimensional: the reduced "
                            "MPC needs contacts that span every wrench direction", "LowDim")
    return np.asarray(wrench_set.h.A, float), np.asarray(wrench_set.h.b, float)


def validation_settings(mass: float, *, reduced: bool, timestep: float) -> MpcSettings:
    """Return `validate`'s MPC settings: N = 10, T = 50 ms, the hand default scaled by mass.

    Re-solve rates (the thesis re-solved every 1 ms; neither variant is real time here, see
    bench/README.md): the full MPC every 10 ms, F[0] held between; the reduced one every
    T = 50 ms, its first step's distribution re-solved every step against the last plan
    (``first_step_between``).
    """
    base = MpcSettings()
    every = base.period if reduced else 0.01
    return dataclasses.replace(base, point_default=TORO_HAND_DEFAULT * mass / TORO_MASS,
                               resolve_every=max(1, round(every / timestep)),
                               first_step_between=reduced)


def locked_inertia_controller(template: McbController, contacts: Sequence[Contact], *,
                              reduced: bool, settings: MpcSettings | None = None,
                              com_preview: Callable[[float], np.ndarray] | None = None,
                              gravity: float = 9.81, timestep: float = 0.001
                              ) -> LockedInertiaMpc:
    """Return the 8.2 MPC on `template`'s supports, set points and gains.

    `settings` default: :func:`validation_settings`.

    `contacts` are the feasibility contacts the supports were built from (the reduced variant's
    P(A, b)). Interaction tasks are not part of 8.2 (psi_int = 0).

    Raises:
        InvalidInputError: the template has interaction tasks.
    """
    if template.interactions:
        raise InvalidInputError("the locked-inertia MPC (8.2) treats every end effector as a "
                                "support; this scene has interaction tasks (held loads)")
    robot = template.robot
    if settings is None:
        settings = validation_settings(robot.mass, reduced=reduced, timestep=timestep)
    wrench_set = stance_wrench_rows(contacts, robot.mass, gravity) if reduced else None
    return LockedInertiaMpc(robot, supports=template.supports,
                            com_target=template.com_target.copy(),
                            base_rotation_target=template.base_rotation_target.copy(),
                            joint_targets=template.joint_targets, gains=template.gains,
                            settings=settings, wrench_set=wrench_set, com_preview=com_preview,
                            gravity=gravity, timestep=timestep)
