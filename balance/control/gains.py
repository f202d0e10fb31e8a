"""`McbGains`: every gain and weight of the MCB controller (thesis 6.1-6.2), in one frozen place.

The thesis gives no numbers (thesis-ch4-6a.md section 7, item 1); the defaults below are ours, tuned
for the Unitree G1 (33 kg) at 1 kHz and scaled per robot by the profiles. Only the orderings come
from the thesis: Q_c >> Q_int >> Q_sup (Table 6.1) and foot torques weighted above foot forces in
Q_sup (Exp. 3).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from feasibility.exceptions import InvalidInputError

__all__ = ["McbGains"]

_Vec3 = tuple[float, float, float]
_Vec6 = tuple[float, float, float, float, float, float]


@dataclass(frozen=True, kw_only=True)
class McbGains:
    """Gains of the CoM/base compliance (6.1), interaction compliances (6.3), cQP (6.9) and (6.33).

    Attributes:
        com_stiffness: diagonal of K_trans [N/m], world axes (ref W, (4.15)).
        com_damping: diagonal of the translational damping [N·s/m].
        base_rot_stiffness: diagonal of K_rot [N·m/rad] for the base orientation; enters through
            the co-stiffness K~ = tr(K)/2 I - K (4.22, 4.28).
        base_rot_damping: diagonal of the rotational damping [N·m·s/rad].
        int_stiffness: diagonal (trans, trans, trans, rot, rot, rot) of an interaction compliance
            [N/m, N·m/rad].
        int_damping: its damping [N·s/m, N·m·s/rad].
        sup_stiffness: diagonal of a support compliance (6.107) [N/m, N·m/rad] (only with
            ``McbOptions.support_compliance``); sup_damping: its damping.
        q_com: diagonal of Q_c (6.9), weight of delta_c [1/N^2, 1/(N·m)^2].
        q_int: diagonal of Q_int for one interaction frame.
        q_sup: diagonal of Q_sup for one support (forces then torques).
        posture_stiffness: K_pose [N·m/rad] of the null-space joint PD (6.33), every joint.
        posture_damping: D_pose [N·m·s/rad].
        torque_limit_fraction: fraction of each joint's torque limit allowed to the cQP (6.14).
        qp_tolerance: Clarabel's gap and feasibility tolerance. Q_c / Q_sup = 1e4 keeps the
            null-space part of the distribution above that tolerance.
    """

    com_stiffness: _Vec3 = (1500.0, 1500.0, 2000.0)
    com_damping: _Vec3 = (250.0, 250.0, 300.0)
    base_rot_stiffness: _Vec3 = (300.0, 300.0, 150.0)
    base_rot_damping: _Vec3 = (30.0, 30.0, 15.0)
    int_stiffness: _Vec6 = (800.0, 800.0, 800.0, 20.0, 20.0, 20.0)
    int_damping: _Vec6 = (30.0, 30.0, 30.0, 1.0, 1.0, 1.0)
    sup_stiffness: _Vec6 = (3000.0, 3000.0, 3000.0, 100.0, 100.0, 100.0)
    sup_damping: _Vec6 = (100.0, 100.0, 100.0, 2.0, 2.0, 2.0)
    q_com: _Vec6 = (10.0, 10.0, 10.0, 10.0, 10.0, 10.0)
    q_int: _Vec6 = (1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
    q_sup: _Vec6 = (1e-3, 1e-3, 1e-3, 3e-3, 3e-3, 3e-3)
    posture_stiffness: float = 40.0
    posture_damping: float = 1.0
    torque_limit_fraction: float = 0.95
    qp_tolerance: float = 1e-9

    def __post_init__(self) -> None:
        for field in dataclasses.fields(self):
            value = getattr(self, field.name)
            values = value if isinstance(value, tuple) else (value,)
            if any(not float(v) >= 0.0 for v in values):
                raise InvalidInputError(f"{field.name} must be >= 0, got {value}")
        for name in ("q_com", "q_sup", "q_int"):
            if min(getattr(self, name)) <= 0.0:
                raise InvalidInputError(f"{name} must be > 0 (a positive-definite weight), "
                                        f"got {getattr(self, name)}")
        if not 0.0 < self.torque_limit_fraction <= 1.0:
            raise InvalidInputError("torque_limit_fraction must be in (0, 1], "
                                    f"got {self.torque_limit_fraction}")

    def scaled(self, *, mass_ratio: float) -> McbGains:
        """Return gains for a robot `mass_ratio` times heavier (stiffness and damping scale)."""
        def mul(values: tuple[float, ...]) -> tuple[float, ...]:
            return tuple(v * mass_ratio for v in values)

        return dataclasses.replace(
            self, com_stiffness=mul(self.com_stiffness), com_damping=mul(self.com_damping),
            base_rot_stiffness=mul(self.base_rot_stiffness),
            base_rot_damping=mul(self.base_rot_damping),
            posture_stiffness=self.posture_stiffness * mass_ratio,
            posture_damping=self.posture_damping * mass_ratio)
