"""The stance panel: live numbers, the message line, and mass / CoM / robot / load edits."""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from scenes.robot_registry import robot_names
from scenes.scene import Scene, SceneLoad
from web.edits import AddLoad, Edit, RemoveLoad, SetCom, SetLoad, SetMass, SetRobot
from web.live_analysis import LiveAnalysis

__all__ = ["NO_ROBOT", "SessionLike", "StancePanel", "status_markdown"]

NO_ROBOT = "(none)"
_NO_LOADS = "(no loads)"


class SessionLike(Protocol):
    """What a panel needs from its session."""

    scene: Scene

    def submit(self, edit: Edit) -> bool:
        """Apply an edit (False and a message when rejected)."""
        ...

    def notify(self, message: str, *, error: bool) -> None:
        """Show a line in the message area."""
        ...


def status_markdown(analysis: LiveAnalysis, robustness: str) -> str:
    """The panel's numbers for one analysis, as Markdown (margin in mm, area in m^2)."""
    polygon = analysis.polygon
    verdict = ("pending (checked when the drag ends)" if analysis.verdict is None
               else analysis.verdict.value)
    lines = [f"**Verdict:** {verdict}"]
    if analysis.margin is not None:
        lines.append(f"**CoM margin:** {1000.0 * analysis.margin.distance:.1f} mm")
    else:
        lines.append("**CoM margin:** no CoM")
    area = polygon.area if np.isfinite(polygon.area) else float("inf")
    lines.append(f"**Polygon:** {polygon.kind.name.lower()}, {polygon.vertices.shape[0]} "
                 f"vertices, area {area:.4f} m²")
    lines.append(f"**Force robustness:** {robustness}")
    lines.append(f"**Update:** {1000.0 * analysis.seconds:.1f} ms ({polygon.method})")
    return "  \n".join(lines)


def _vec(value: Any) -> tuple[float, float, float]:
    return (float(value[0]), float(value[1]), float(value[2]))


class StancePanel:
    """Numbers, messages and stance-wide edits of one tab.

    Args:
        gui: the tab's Viser GUI API.
        session: the owning session.
    """

    def __init__(self, gui: Any, session: SessionLike) -> None:
        self._session = session
        scene = session.scene
        with gui.add_folder("Stance"):
            self.status = gui.add_markdown("**Verdict:** ...")
            self.message = gui.add_markdown("", visible=False)
            self.mass = gui.add_number("Mass [kg]", float(scene.mass), min=0.0, step=0.1)
            self.com = gui.add_vector3("CoM [m]", scene.com or (0.0, 0.0, 0.0), step=0.01)
            self.robot = gui.add_dropdown("Robot", (NO_ROBOT, *robot_names()),
                                          initial_value=scene.robot if scene.robot
                                          in robot_names() else NO_ROBOT)
        with gui.add_folder("Loads", expand_by_default=False):
            self.load = gui.add_dropdown("Load", self._load_names(scene))
            self.load_point = gui.add_vector3("Point [m]", (0.0, 0.0, 0.0), step=0.01)
            self.load_force = gui.add_vector3("Force [N]", (0.0, 0.0, 0.0), step=1.0)
            self.load_torque = gui.add_vector3("Torque [N·m]", (0.0, 0.0, 0.0), step=0.1)
            self.add_load = gui.add_button("Add load")
            self.remove_load = gui.add_button("Remove load")
        self._wire()
        self.refresh(scene)

    @staticmethod
    def _load_names(scene: Scene) -> tuple[str, ...]:
        return tuple(ld.name for ld in scene.loads) or (_NO_LOADS,)

    def _wire(self) -> None:
        submit = self._session.submit

        @self.mass.on_update
        def _(event: Any) -> None:
            if event.client is not None:
                submit(SetMass(float(self.mass.value)))

        @self.com.on_update
        def _(event: Any) -> None:
            if event.client is not None:
                submit(SetCom(_vec(self.com.value)))

        @self.robot.on_update
        def _(event: Any) -> None:
            if event.client is not None:
                value = self.robot.value
                submit(SetRobot(None if value == NO_ROBOT else value))

        @self.load.on_update
        def _(event: Any) -> None:
            if event.client is not None:
                self._show_load(self._session.scene)

        for handle in (self.load_point, self.load_force, self.load_torque):
            handle.on_update(self._load_edited)

        @self.add_load.on_click
        def _(_: Any) -> None:
            scene = self._session.scene
            names = {ld.name for ld in scene.loads}
            name = next(f"load_{i}" for i in range(1, 1000) if f"load_{i}" not in names)
            point = scene.com or scene.contacts[0].position
            if submit(AddLoad(SceneLoad(name=name, point=point, wrench=(0.0,) * 6))):
                self.load.value = name
                self._show_load(self._session.scene)

        @self.remove_load.on_click
        def _(_: Any) -> None:
            if self.load.value != _NO_LOADS:
                submit(RemoveLoad(self.load.value))

    def _load_edited(self, event: Any) -> None:
        if event.client is None or self.load.value == _NO_LOADS:
            return
        wrench = (*_vec(self.load_force.value), *_vec(self.load_torque.value))
        self._session.submit(SetLoad(self.load.value, _vec(self.load_point.value), wrench))

    def _show_load(self, scene: Scene) -> None:
        loads = {ld.name: ld for ld in scene.loads}
        load = loads.get(self.load.value)
        if load is None:
            return
        self.load_point.value = load.point
        self.load_force.value = tuple(load.wrench[:3])
        self.load_torque.value = tuple(load.wrench[3:])

    def refresh(self, scene: Scene) -> None:
        """Show `scene`'s values in the fields (programmatic: no edit is submitted)."""
        self.mass.value = float(scene.mass)
        if scene.com is not None:
            self.com.value = tuple(scene.com)
        self.robot.value = scene.robot if scene.robot in robot_names() else NO_ROBOT
        names = self._load_names(scene)
        if tuple(self.load.options) != names:
            self.load.options = names
        if self.load.value not in names:
            self.load.value = names[0]
        self._show_load(scene)

    def show_status(self, analysis: LiveAnalysis, robustness: str) -> None:
        """Show the live numbers of `analysis`."""
        self.status.content = status_markdown(analysis, robustness)

    def show_message(self, message: str, *, error: bool) -> None:
        """Show (or with "" hide) the message line; errors are prefixed "Rejected:"."""
        if not message:
            self.message.visible = False
            return
        self.message.content = (f"**Rejected:** {message}" if error else message)
        self.message.visible = True
