"""Per-DoF energy tanks of the group motion (thesis 6.92)-(6.93) on the simplified rule (6.91).

Per translational DoF k (world x, y, z) of the CoM set point, with v_bar the Q-weighted mean
support twist and F_res the resultant support wrench of :mod:`balance.control.pc_power`:

* the injected power p_k = -(v_bar)_k (F_res)_k (AMB-8: the sign of (6.76); > 0 injects);
* a tank T_k in [0, T_max,k] with T_k' = -p_k (beta^act) while its set point is still (AMB-9:
  the consistent semantics of thesis-ch6b.md section 2.7): it absorbs injection and stores
  dissipation, saturating at T_max (extra dissipation is just dissipated);
* while T_k > 0 the set point does not move (MCB-PC is exactly MCB, line 1 of 6.93);
* at T_k = 0 the rule (6.91) applies: the set point velocity (Omega_c v_c,d)_k = (v_bar)_k when
  p_k > 0 (drain: the set point moves with the floor and beta^drain = -(Omega v_c,d)_k F_k
  cancels the injection, T_k' = 0), and also when p_k <= 0 and the move reduces |d_k| (return
  toward the initial set point, with the dissipated power: T_k' = 0 again); otherwise the set
  point holds and the dissipated power refills the tank.

With T_max = 0 the tanks never fill: that is the simplified strategy (6.91) without tanks, the
one of the thesis's rocker-board and gym-mat experiments. d_k is the set point's offset from its
initial value (AMB-11: translations only; the rotational set points do not move, AMB-12).
Discrete time: levels integrate p_k dt and are clamped to [0, T_max] at each step; a return
move is clipped so that it does not overshoot d_k = 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

__all__ = ["THESIS_TANK_CAPACITY", "GroupMotionTanks", "TankStep", "group_motion_rule"]

THESIS_TANK_CAPACITY = (3.0, 0.2, 5.0)
"""T_max [J] of the x, y and z group-motion tanks in the thesis's energy-tank experiment (6.4.5),
each tank starting full."""


def group_motion_rule(mean_velocity: npt.ArrayLike, resultant_force: npt.ArrayLike,
                      offset: npt.ArrayLike) -> np.ndarray:
    """Return (Omega_c v_c,d) (3,) [m/s] of the simplified strategy (6.91), per DoF.

    Args:
        mean_velocity: (v_bar)_xyz (3,) [m/s], world axes.
        resultant_force: (F_res)_xyz (3,) [N], world axes.
        offset: d (3,) [m], the set point minus its initial value.

    (v_bar)_k where p_k = -(v_bar)_k (F_res)_k > 0 or where the move reduces |d_k|
    (d_k (v_bar)_k < 0); 0 elsewhere.
    """
    v = np.asarray(mean_velocity, dtype=float)
    injected = -v * np.asarray(resultant_force, dtype=float) > 0.0
    returning = np.asarray(offset, dtype=float) * v < 0.0
    return np.where(injected | returning, v, 0.0)


@dataclass(frozen=True)
class TankStep:
    """One step of :class:`GroupMotionTanks` (x, y, z, world axes).

    Attributes:
        velocity: (Omega_c v_c,d) (3,) [m/s], the set point velocity commanded this step.
        levels: T (3,) [J] after the step.
        injected: p (3,) [W], -(v_bar)_k (F_res)_k.
        moving: (3,) bool, the DoFs whose set point moves (their tank is empty).
    """

    velocity: np.ndarray
    levels: np.ndarray
    injected: np.ndarray
    moving: np.ndarray


class GroupMotionTanks:
    """Three energy tanks, one per translational DoF of the CoM set point (6.92)-(6.93).

    Args:
        capacity: T_max (3,) [J], >= 0 (0: the rule (6.91) without tanks).
        initial: T(0) (3,) [J] in [0, T_max] (default: full, as in the thesis).
    """

    def __init__(self, capacity: npt.ArrayLike = THESIS_TANK_CAPACITY,
                 initial: npt.ArrayLike | None = None) -> None:
        self.capacity = np.array(capacity, dtype=float).reshape(3)
        if not np.all(np.isfinite(self.capacity)) or np.any(self.capacity < 0.0):
            raise ValueError(f"tank capacities must be finite and >= 0 J, got {self.capacity}")
        self.levels = (self.capacity.copy() if initial is None
                       else np.array(initial, dtype=float).reshape(3))
        if np.any(self.levels < 0.0) or np.any(self.levels > self.capacity):
            raise ValueError(f"initial tank levels must be in [0, T_max], got {self.levels}")

    def step(self, mean_velocity: npt.ArrayLike, resultant_force: npt.ArrayLike,
             offset: npt.ArrayLike, dt: float) -> TankStep:
        """Advance the tanks by `dt` [s] and return the set point velocity of this step.

        Args: as :func:`group_motion_rule`; `dt` the control period [s]. (Three DoFs in Python
        floats: at 1 kHz numpy's per-call overhead would dominate.)
        """
        v = np.asarray(mean_velocity, dtype=float)[:3].tolist()
        force = np.asarray(resultant_force, dtype=float)[:3].tolist()
        d = np.asarray(offset, dtype=float)[:3].tolist()
        levels = self.levels.tolist()
        capacity = self.capacity.tolist()
        velocity, injected, moving = [0.0] * 3, [0.0] * 3, [False] * 3
        for k in range(3):
            p = -v[k] * force[k]
            injected[k] = p
            if levels[k] <= 0.0:
                if p > 0.0:  # drain: follow the floor, the injection cancelled
                    velocity[k] = v[k]
                elif d[k] * v[k] < 0.0:  # return, stopping at d_k = 0
                    limit = abs(d[k]) / dt
                    velocity[k] = min(max(v[k], -limit), limit)
            moving[k] = velocity[k] != 0.0
            if not moving[k]:  # still: beta^act = -p_k fills or empties the tank
                levels[k] = min(max(levels[k] - p * dt, 0.0), capacity[k])
        self.levels = np.array(levels)
        return TankStep(velocity=np.array(velocity), levels=np.array(levels),
                        injected=np.array(injected), moving=np.array(moving))
