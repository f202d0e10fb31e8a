"""Validation's MCB-PC: settings, the scene's ground platforms, the controller and its report keys.

`validate --controller mcb-pc` wraps the scene's MCB (:class:`McbPcController`); ``--ground``
adds moving or compliant platforms (:mod:`scenes.ground_block`) to the scene's ``ground:``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from balance.control.energy_tanks import THESIS_TANK_CAPACITY, GroupMotionTanks
from balance.control.gains import McbGains
from balance.control.mcb_controller import McbController
from balance.control.mcb_pc import McbPcController
from balance.control.polygon_guard import PolygonGuard
from balance.control.scene_inputs import support_weights
from balance.sim.trajectory import Trajectory
from feasibility.exceptions import InvalidInputError
from feasibility.stance.stance import ExternalLoad, Stance
from feasibility.support_polygon import compute_support_polygon
from scenes.ground_block import SceneGround, ground_problems
from scenes.scene import Scene

__all__ = ["GroundList", "PcSettings", "mcb_pc", "pc_report", "scene_ground"]

GroundList = tuple[SceneGround, ...]
"""Platforms under named contacts (the scene's ``ground:`` and ``--ground``)."""


@dataclass(frozen=True, kw_only=True)
class PcSettings:
    """MCB-PC's options in validation.

    Attributes:
        tanks: T_max (x, y, z) [J] of the group-motion tanks, each starting full (default: the
            thesis's 3, 0.2 and 5 J); (0, 0, 0): the rule (6.91) without tanks.
        polygon_margin: the set point protection's margin [m] inside the static support
            polygon (:class:`PolygonGuard`); None: no protection (the thesis).
    """

    tanks: tuple[float, float, float] = THESIS_TANK_CAPACITY
    polygon_margin: float | None = 0.02

    @classmethod
    def parse(cls, tanks: str, margin: str) -> PcSettings:
        """From ``--pc-tanks TX,TY,TZ`` and ``--pc-margin M|none`` (one-line errors)."""
        try:
            values = tuple(float(v) for v in tanks.split(","))
            limit = None if margin.strip().lower() == "none" else float(margin)
        except ValueError:
            raise InvalidInputError(f"--pc-tanks {tanks!r} / --pc-margin {margin!r}: expected "
                                    "three numbers TX,TY,TZ [J] and a number [m] or none"
                                    ) from None
        if len(values) != 3:
            raise InvalidInputError(f"--pc-tanks {tanks!r}: expected three numbers TX,TY,TZ [J]")
        return cls(tanks=(values[0], values[1], values[2]), polygon_margin=limit)

    def __post_init__(self) -> None:
        if len(self.tanks) != 3 or not all(np.isfinite(t) and t >= 0.0 for t in self.tanks):
            raise InvalidInputError(f"--pc-tanks must be three finite energies >= 0 J, got "
                                    f"{self.tanks}")
        if self.polygon_margin is not None and not 0.0 <= self.polygon_margin < 0.1:
            raise InvalidInputError(f"--pc-margin must be in [0, 0.1) m, got "
                                    f"{self.polygon_margin}")


def scene_ground(scene: Scene, validation) -> GroundList:
    """Return the scene's ``ground:`` plus ``--ground`` (`validation`'s ``ground``), checked.

    Raises:
        InvalidInputError: a contact not in the scene or named twice, a position-servo robot
            (lipm-mpc builds its own world), or the estimated base state (it takes every
            support as fixed, thesis 5.2).
    """
    entries = (*scene.ground, *validation.ground)
    for path, problem in ground_problems(entries, {c.name for c in scene.contacts}):
        raise InvalidInputError(f"--ground: {problem} (scene {scene.file}, {path})")
    if entries and validation.controller == "lipm-mpc":
        raise InvalidInputError("moving or compliant ground needs a torque-controlled robot: "
                                "not --controller lipm-mpc")
    if entries and validation.state == "estimated":
        raise InvalidInputError("--state estimated takes every support as fixed (thesis 5.2): "
                                "not with moving or compliant ground (use --state true)")
    return entries


def mcb_pc(mcb: McbController, contacts: Sequence, scene: Scene, gains: McbGains,
           gravity: float, validation, notes: list[str]) -> McbController | McbPcController:
    """Return MCB-PC around `mcb` for ``--controller mcb-pc``, else `mcb` itself.

    `validation` is the :class:`~balance.validate.ValidationSettings` (its ``pc`` and
    ``timestep``); Q_sup is the scene's (:func:`support_weights`). The static support polygon is
    that of `contacts` (the controller's, clipped) with the robot's weight and the scene's loads
    at their points.

    ``--com-step`` is refused before (MCB-PC moves its own set points;
    :func:`balance.control.controller_protocol.refusal`).
    """
    if validation.controller != "mcb-pc":
        return mcb
    settings: PcSettings = validation.pc
    support = support_weights(scene, gains)
    loads = [ExternalLoad(load.name, load.point, load.wrench) for load in scene.loads]
    stance = Stance(list(contacts), mass=mcb.robot.mass, gravity=(0.0, 0.0, -gravity),
                    loads=loads)
    polygon = compute_support_polygon(stance)
    vertices = polygon.vertices if polygon.bounded and len(polygon.vertices) >= 3 else None
    guard = (None if settings.polygon_margin is None or vertices is None
             else PolygonGuard(vertices, settings.polygon_margin))
    weights = (np.tile(gains.q_sup, len(mcb.supports)) if support is None
               else np.concatenate([np.asarray(w, float) for w in support]))
    notes.append(f"controller mcb-pc (thesis 6.4): group-motion tanks T_max = "
                 f"{', '.join(f'{t:g}' for t in settings.tanks)} J (x, y, z); "
                 + ("no set point protection" if guard is None else
                    f"set points kept {settings.polygon_margin * 1e3:g} mm inside the support "
                    "polygon"))
    return McbPcController(mcb, support_weights=weights, timestep=validation.timestep,
                           tanks=GroupMotionTanks(settings.tanks), polygon=vertices, guard=guard)


def pc_report(controller, trajectory: Trajectory, notes: list[str]
              ) -> tuple[dict[str, object], Trajectory]:
    """Return the ``--json`` keys of the energy metric and MCB-PC's logs, and the trajectory.

    The trajectory gets MCB-PC's tank levels (for ``--plot``); other controllers' is unchanged.
    """
    energy = trajectory.joint_energy()
    out: dict[str, object] = {"joint_energy": float(energy[-1]) if energy.size else 0.0}
    if isinstance(controller, McbPcController):
        log = controller.log.arrays()
        trajectory = dataclasses.replace(trajectory, tank_levels=log["levels"])
        out["pc"] = {"tank_capacity": controller.tanks.capacity.tolist(),
                     "tank_levels_final": log["levels"][-1].tolist(),
                     "tank_levels_min": log["levels"].min(axis=0).tolist(),
                     "set_point_offset_max": np.abs(log["offset"]).max(axis=0).tolist(),
                     "set_point_offset_final": log["offset"][-1].tolist(),
                     "guard_steps": int(np.count_nonzero(log["clipped"])),
                     "polygon_edge_time": controller.edge_time}
        if controller.edge_time is not None:
            notes.append(f"the CoM reached the support polygon's edge at t = "
                         f"{controller.edge_time:.3f} s")
    return out, trajectory
