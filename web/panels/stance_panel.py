"""The stance panel: live numbers, the message line, and mass / CoM / robot / load edits."""

from __future__ import annotations

from typing import Any, Protocol

import numpy as np

from scenes.robot_registry import robot_names
from scenes.scene import Scene, SceneLoad
from web.edits import AddLoad, Edit, RemoveLoad, SetCom, SetLoad, SetMass, SetRobot
from web.live_analysis import LiveAnalysis
from web.number_fields import NumberField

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

    def undo(self) -> None:
        """Go back one edit."""
        ...

    def redo(self) -> None:
        """Redo the last undone edit."""
        ...

    def fit_view(self) -> None:
        """Frame the whole stance in the camera."""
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
    lines.append(_potential_line(analysis))
    return "  \n".join(lines)


def _potential_line(analysis: LiveAnalysis) -> str:
    """MCB-ACT's potential (6.96)-(6.99): argmin V_P [m] and min_k d_k there and at the CoM."""
    evaluation = analysis.evaluation
    if evaluation is None or evaluation.optimal_com is None:
        status = "pending" if evaluation is None else evaluation.optimal_com_status
        return f"**Optimal CoM (min Σ 1/d_k):** none ({status})"
    x, y = evaluation.optimal_com
    x, y = (0.0 if abs(v) < 5e-5 else float(v) for v in (x, y))  # no '-0.0000'
    text = (f"**Optimal CoM (min Σ 1/d_k):** ({x:.4f}, {y:.4f}) m, min d_k "
            f"{evaluation.optimal_min_distance:.1f}")
    if evaluation.com_min_distance is not None:
        text += f" (at the CoM {evaluation.com_min_distance:.1f})"
    return text


class StancePanel:
    """Numbers, messages and stance-wide edits of one tab (exact text fields, with units).

    Args:
        gui: the tab's Viser GUI API.
        session: the owning session.
    """

    def __init__(self, gui: Any, session: SessionLike) -> None:
        self._session = session
        scene = session.scene
        submit, notify = session.submit, session.notify
        with gui.add_folder("Stance"):
            self.status = gui.add_markdown("**Verdict:** ...")
            self.message = gui.add_markdown("", visible=False)
            self.warnings = gui.add_markdown("", visible=False)
            self.forces = gui.add_markdown("")
            self.undo = gui.add_button("Undo", hint="Undo this tab's last edit (up to 100)")
            self.redo = gui.add_button("Redo", hint="Redo the last undone edit")
            self.fit = gui.add_button("Fit view", hint="Frame every contact and the CoM")
            self.mass = NumberField(
                gui, "Mass [kg]", (scene.mass,), notify=notify,
                hint="Total mass m [kg] (the robot model's unless you set it here)",
                on_value=lambda m: submit(SetMass(m)))
            self.com = NumberField(
                gui, "CoM [m]", scene.com or (0.0, 0.0, 0.0), notify=notify,
                hint="Centre of mass c = x, y, z [m], world frame (z up); drag the ball too",
                on_value=lambda c: submit(SetCom(c)))
            self.robot = gui.add_dropdown("Robot", (NO_ROBOT, *robot_names()),
                                          initial_value=scene.robot if scene.robot
                                          in robot_names() else NO_ROBOT,
                                          hint="Robot model: contact links are mapped to its "
                                               "frames, the mass follows it unless set")
        with gui.add_folder("Loads", expand_by_default=False):
            self.load = gui.add_dropdown("Load", self._load_names(scene),
                                         hint="External wrenches applied to the robot")
            self.load_point = NumberField(
                gui, "Point [m]", (0.0, 0.0, 0.0), notify=notify, what="load point",
                hint="Application point x, y, z [m], world frame",
                on_value=lambda _: self._load_edited())
            self.load_force = NumberField(
                gui, "Force [N]", (0.0, 0.0, 0.0), notify=notify, what="load force",
                hint="Force f = fx, fy, fz [N], world axes, applied to the robot",
                on_value=lambda _: self._load_edited())
            self.load_torque = NumberField(
                gui, "Torque [N·m]", (0.0, 0.0, 0.0), notify=notify, what="load torque",
                hint="Torque about the point, tx, ty, tz [N·m], world axes",
                on_value=lambda _: self._load_edited())
            self.add_load = gui.add_button("Add load", hint="Add a zero load at the CoM")
            self.remove_load = gui.add_button("Remove load",
                                              hint="Remove the chosen load (Undo restores it)")
        self._wire()
        self.refresh(scene)

    @staticmethod
    def _load_names(scene: Scene) -> tuple[str, ...]:
        return tuple(ld.name for ld in scene.loads) or (_NO_LOADS,)

    def _wire(self) -> None:
        submit = self._session.submit

        self.undo.on_click(lambda _: self._session.undo())
        self.redo.on_click(lambda _: self._session.redo())
        self.fit.on_click(lambda _: self._session.fit_view())

        @self.robot.on_update
        def _(event: Any) -> None:
            if event.client is not None:
                value = self.robot.value
                if not submit(SetRobot(None if value == NO_ROBOT else value)):
                    self.refresh(self._session.scene)

        @self.load.on_update
        def _(event: Any) -> None:
            if event.client is not None:
                self._show_load(self._session.scene)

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

    def _load_edited(self) -> bool:
        if self.load.value == _NO_LOADS:
            self._session.notify("add a load first", error=True)
            return False
        wrench = (*self.load_force.values, *self.load_torque.values)
        return self._session.submit(SetLoad(self.load.value, self.load_point.values,
                                            wrench))  # type: ignore[arg-type]

    def _show_load(self, scene: Scene) -> None:
        loads = {ld.name: ld for ld in scene.loads}
        load = loads.get(self.load.value)
        if load is None:
            return
        self.load_point.show(load.point)
        self.load_force.show(load.wrench[:3])
        self.load_torque.show(load.wrench[3:])

    def refresh(self, scene: Scene) -> None:
        """Show `scene`'s values in the fields (programmatic: no edit is submitted)."""
        self.mass.show((scene.mass,))
        if scene.com is not None:
            self.com.show(scene.com)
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

    def show_warnings(self, warnings: list[str]) -> None:
        """Show plausibility warnings (valid values that are almost surely mistakes)."""
        self.warnings.content = "  \n".join(f"**Warning:** {w}" for w in warnings)
        self.warnings.visible = bool(warnings)
