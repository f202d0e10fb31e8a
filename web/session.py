"""One browser tab: its own scene copy, analyzer, views, gizmos and panels.

A :class:`Session` is created in the server's ``on_client_connect`` and owns everything it
draws (through ``client.scene`` / ``client.gui``), so several tabs edit independent scenes. Every
change goes through :meth:`Session.submit`: the pure :func:`web.edits.apply_edit`, then the live
analysis; a rejected edit or a scene the pipeline cannot evaluate shows a message and leaves the
last valid scene in place. Gizmo drags are processed latest-first (intermediate poses that
arrive while one is being computed are dropped); robustness, wrench slices, posture and
validation run on background threads and never block a drag.
"""

from __future__ import annotations

import dataclasses
import threading
from concurrent.futures import ThreadPoolExecutor
from typing import TYPE_CHECKING, Any

import numpy as np

from feasibility.exceptions import StancelabError
from scenes.motion_phases import phases
from scenes.scene import Scene
from web.camera import frame_scene
from web.edits import Edit, EditRejected, MoveContact, SetCom, apply_edit
from web.files import FilesPanel
from web.force_view import ForceView, contact_forces, forces_markdown
from web.gizmos import add_com_gizmo, add_contact_gizmo, set_gizmo_pose
from web.history import EditHistory
from web.live_analysis import LiveAnalysis, LiveAnalyzer
from web.panels.cone_slice_panel import ConeSlicePanel
from web.panels.contact_panel import ContactPanel
from web.panels.legend_panel import add_legend
from web.panels.regions_panel import RegionsPanel
from web.panels.stance_panel import StancePanel
from web.panels.validation_panel import ValidationPanel, report_markdown
from web.plausibility import plausibility_warnings
from web.polygon_view import PolygonView
from web.robot_actions import ActionFailed, solve_posture_qpos
from web.scene_view import SceneView
from web.svg_export import polygon_svg
from web.tab_storage import restore_scene, store_scene, tab_state

if TYPE_CHECKING:
    from web.app import AppContext

__all__ = ["Session"]


class Session:
    """The state and handles of one connected tab.

    Args:
        client: the Viser ``ClientHandle``.
        app: the shared, read-mostly app context (settings, initial scene, mesh cache).

    Attributes:
        scene: the last valid scene of this tab.
        analysis: its live analysis (polygon, margin, verdict).
        robustness: the robustness line shown in the panel.
        message: the last message shown ("" for none) and whether it was an error.
        report: the last validation report, or None.
        tab: this tab's id (its sessionStorage's, kept across reloads), or None.
    """

    def __init__(self, client: Any, app: AppContext) -> None:
        self.client = client
        self.app = app
        self.scene: Scene = app.scene
        state = tab_state(client, app.token) if app.settings.keep_edits else None
        self.tab = None if state is None else state.tab
        restored = restore_scene(state, app.scene)
        if restored is not None and restored != app.scene:
            self.scene = restored
        self.analyzer = LiveAnalyzer(method=app.settings.live_method)
        self.analysis: LiveAnalysis = self.analyzer.analyse(self.scene)
        self.robustness = "..."
        self.message, self.message_is_error = "", False
        self.report: Any = None
        self.qpos: Any = None
        self._lock = threading.RLock()
        self._background = ThreadPoolExecutor(max_workers=1,
                                              thread_name_prefix="stancelab-session")
        self._jobs = ThreadPoolExecutor(max_workers=1, thread_name_prefix="stancelab-job")
        self._generation = 0
        self._pending_move: MoveContact | None = None
        self._moving = False
        self._drag_ended = False
        self._gizmos: dict[str, Any] = {}
        self.history = EditHistory()
        if self.scene is not app.scene:
            self.history.record(app.scene)  # Undo goes back to the scene as loaded
        self._in_drag = False
        self.forces: Any = None
        self.view = SceneView(client.scene, poses=app.meshes.poses)
        self.polygon_view = PolygonView(client.scene)
        self.force_view = ForceView(client.scene)
        self.com_gizmo = add_com_gizmo(client.scene, self.scene.com, self.on_com_gizmo)
        self.stance_panel = StancePanel(client.gui, self)
        self.contact_panel = ContactPanel(client.gui, self)
        self.slice_panel = ConeSlicePanel(client.gui, client.scene, self.request_slice)
        self.regions_panel = RegionsPanel(client.gui, client.scene, lambda: self._background.submit(
            lambda: self.regions_panel.update(self.scene)))
        self.validation_panel = ValidationPanel(
            client.gui, on_solve=self.solve_posture, on_validate=self.validate,
            pose=self.view.set_robot_pose, duration=app.settings.validation_duration,
            notify=self.notify, robot_opacity=self.view.set_robot_opacity,
            reasons=app.availability.result(), on_event=self.submit)
        self.legend = add_legend(client.gui)
        self.files_panel = FilesPanel(client.gui, self.scene, app.folder,
                                      on_load=self.load_scene,
                                      current=lambda: self.scene, notify=self.notify,
                                      download=self._download,
                                      polygon_svg=lambda: polygon_svg(self.analysis))
        self._sync_gizmos(self.scene)
        self.view.draw(self.scene)
        self._show(self.analysis)
        self._background.submit(self._load_robot, self.scene.robot)
        if self.scene is not app.scene:
            self.notify("restored this tab's edits (Undo returns to the file's scene)",
                        error=False)

    # ---- edits -----------------------------------------------------------------------------

    def submit(self, edit: Edit, *, live: bool = False) -> bool:
        """Apply an edit from a panel or gizmo.

        Args:
            edit: the edit.
            live: an intermediate drag pose: the robustness SOCP waits for the drag's end.

        Returns:
            True when the scene changed; False when it was rejected (the message says why).
        """
        with self._lock:
            edited = apply_edit(self.scene, edit)
            if isinstance(edited, EditRejected):
                self._reject(edited.message, edit)
                return False
            try:
                analysis = self.analyzer.analyse(edited, live=live)
            except StancelabError as exc:
                self._reject(f"cannot evaluate this stance: {exc}", edit)
                return False
            except Exception as exc:  # a pipeline bug must not take the tab down  # noqa: BLE001
                self._reject(f"internal error ({type(exc).__name__}: {exc}); the last valid "
                             "scene is kept", edit)
                return False
            robot_changed = edited.robot != self.scene.robot
            if not self._in_drag:
                self.history.record(self.scene)
            self._in_drag = live
            self._accept(edited, analysis, redraw=not isinstance(edit, MoveContact | SetCom),
                         live=live)
        if robot_changed:
            self._background.submit(self._load_robot, edited.robot)
        return True

    def _reject(self, message: str, edit: Edit) -> None:
        self.notify(message, error=True)
        self._in_drag = False
        if isinstance(edit, MoveContact) and edit.name in self._gizmos:
            set_gizmo_pose(self._gizmos[edit.name], self.scene.contact(edit.name))
        if isinstance(edit, SetCom) and self.scene.com is not None:
            self.com_gizmo.position = self.scene.com
        self.contact_panel.refresh(self.scene)
        self.stance_panel.refresh(self.scene)

    def _accept(self, scene: Scene, analysis: LiveAnalysis, *, redraw: bool,
                live: bool = False) -> None:
        self.scene, self.analysis = scene, analysis
        if self.message_is_error:
            self.notify("", error=False)
        self.polygon_view.show(analysis)
        if redraw:
            self.view.remove_missing(scene)
            self._sync_gizmos(scene)
            self.view.draw(scene)
            self.contact_panel.refresh(scene)
            self.stance_panel.refresh(scene)
        else:
            self.contact_panel.position.show(
                scene.contact(self.contact_panel.selected.value).position)
            if scene.com is not None:
                self.stance_panel.com.show(scene.com)
        if scene.com is not None and not live and not np.array_equal(
                np.asarray(self.com_gizmo.position, dtype=float), scene.com):
            self.com_gizmo.position = scene.com
        self.stance_panel.show_warnings(plausibility_warnings(scene))
        if not live and self.app.settings.keep_edits:
            store_scene(self.client, self.app.token, self.tab, scene)
        self._generation += 1
        self._background.submit(self._forces, scene, self._generation)
        self.robustness = "..." if self.app.settings.robustness else "off"
        self.stance_panel.show_status(analysis, self.robustness)
        if self.app.settings.robustness and not live:
            self._background.submit(self._robustness, scene, self._generation)

    def on_gizmo(self, edit: MoveContact, phase: str) -> None:
        """Handle a gizmo update: latest pose first, intermediate ones dropped.

        Robustness and the wrench slice are recomputed when the drag ends (`phase` "end").
        """
        with self._lock:
            if phase == "end":
                self._drag_ended = True
            self._pending_move = edit
            if self._moving:
                return
            self._moving = True
        while True:
            with self._lock:
                move, self._pending_move = self._pending_move, None
                ended, self._drag_ended = self._drag_ended, False
                if move is None:
                    self._moving = False
                    break
            self.submit(move, live=not ended)
            if ended and self.slice_panel.kind is not None:
                self.request_slice()

    def fit_view(self) -> None:
        """Point this tab's camera so the whole stance (contacts, CoM, loads) is in view."""
        position, look_at = frame_scene(self.scene)
        self.client.camera.position = position
        self.client.camera.look_at = look_at

    def on_com_gizmo(self, com: tuple[float, float, float], phase: str) -> None:
        """Handle a CoM gizmo update (a :class:`SetCom` edit; the drag is one undo step)."""
        self.submit(SetCom(com), live=phase != "end")

    def undo(self) -> None:
        """Go back to the scene before the last edit (or say there is none)."""
        self._step("undo")

    def redo(self) -> None:
        """Redo the last undone edit (or say there is none)."""
        self._step("redo")

    def _step(self, direction: str) -> None:
        with self._lock:
            scene = (self.history.undo if direction == "undo" else self.history.redo)(self.scene)
            if scene is None:
                self.notify(f"nothing to {direction}", error=False)
                return
            self._restore(scene)

    def _restore(self, scene: Scene) -> None:
        old_robot = self.scene.robot
        self._in_drag = False
        self._accept(scene, self.analyzer.analyse(scene), redraw=True)
        if scene.robot != old_robot:
            self._background.submit(self._load_robot, scene.robot)

    def notify(self, message: str, *, error: bool) -> None:
        """Show a message line in the Stance panel ("" hides it)."""
        self.message, self.message_is_error = message, error and bool(message)
        self.stance_panel.show_message(message, error=error)

    # ---- scene changes ---------------------------------------------------------------------

    def load_scene(self, scene: Scene) -> None:
        """Replace this tab's scene by a loaded one (the robot pose resets)."""
        with self._lock:
            try:
                analysis = self.analyzer.analyse(scene)
            except StancelabError as exc:
                self.notify(f"cannot evaluate {scene.name}: {exc}", error=True)
                return
            old_robot = self.scene.robot
            self.qpos = None
            self.history.record(self.scene)
            self._accept(scene, analysis, redraw=True)
            self.fit_view()
        if scene.robot != old_robot:
            self._background.submit(self._load_robot, scene.robot)
        else:
            self.view.set_robot_pose(None)
            self._pose_on_load()

    def _sync_gizmos(self, scene: Scene) -> None:
        names = {c.name for c in scene.contacts}
        for name in list(self._gizmos):
            if name not in names:
                self._gizmos.pop(name).remove()
        for contact in scene.contacts:
            handle = self._gizmos.get(contact.name)
            if handle is None:
                self._gizmos[contact.name] = add_contact_gizmo(self.client.scene, contact,
                                                               self.on_gizmo)
            else:
                set_gizmo_pose(handle, contact)

    def _show(self, analysis: LiveAnalysis) -> None:
        self.polygon_view.show(analysis)
        self.stance_panel.show_status(analysis, self.robustness)
        self.stance_panel.show_warnings(plausibility_warnings(self.scene))
        self._background.submit(self._forces, self.scene, self._generation)
        if self.app.settings.robustness:
            self._background.submit(self._robustness, self.scene, self._generation)

    # ---- background work -------------------------------------------------------------------

    def _forces(self, scene: Scene, generation: int) -> None:
        with self._lock:
            if generation != self._generation:
                return  # a newer edit is queued; its forces follow
        forces = contact_forces(scene, self.analyzer.stance(scene))
        with self._lock:
            if generation == self._generation:
                self.forces = forces
                self.force_view.show(forces)
                self.stance_panel.forces.content = forces_markdown(forces)

    def _robustness(self, scene: Scene, generation: int) -> None:
        value, status = self.analyzer.robustness(scene)
        text = f"{value:.1f} N ({status})" if value is not None else status
        with self._lock:
            if generation == self._generation:
                self.robustness = text
                self.stance_panel.show_status(self.analysis, text)

    def _load_robot(self, robot: str | None) -> None:
        if not self.app.settings.show_robot or robot is None:
            self.view.set_robot(None)
            return
        try:
            meshes = self.app.meshes.get(robot)
        except StancelabError as exc:
            self.notify(f"robot not drawn: {exc}", error=False)
            self.view.set_robot(None)
            return
        self.view.set_robot(meshes)
        if self.qpos is not None and self.qpos.shape == meshes.qpos0.shape:
            self.view.set_robot_pose(self.qpos)
        elif self.qpos is None:
            self._pose_on_load()

    def _pose_on_load(self) -> None:
        """Stand the robot in the scene's solved posture (``ServerSettings.pose_on_load``)."""
        settings = self.app.settings
        if (settings.pose_on_load and settings.show_robot and self.scene.robot is not None
                and self.app.availability.result()["posture"] is None):
            self.solve_posture()

    def request_slice(self) -> None:
        """Recompute the wrench slice of the current scene in the background."""
        self._background.submit(lambda: self.slice_panel.update(self.scene))

    def solve_posture(self) -> None:
        """Run posture generation in the background and pose the robot."""
        panel = self.validation_panel
        panel.start("Solving posture...")

        def job() -> None:
            scene = self.scene
            try:
                outcome = solve_posture_qpos(scene)
                if isinstance(outcome, ActionFailed):
                    panel.result.content = f"**{outcome.message}**"
                    return
                if self.scene.robot != outcome.robot:
                    self.view.set_robot(self.app.meshes.get(outcome.robot))
                self.qpos = outcome.qpos
                self.view.set_robot_pose(outcome.qpos)
                on_target = {k: abs(v) for k, v in outcome.residuals.items()
                             if k.startswith("contact") or k == "com"}
                worst = max(on_target.values(), default=0.0)
                panel.result.content = (f"**Posture solved** for {outcome.robot} (largest "
                                        f"contact/CoM residual {worst:.1e})")
            except Exception as exc:  # noqa: BLE001 - report, never lose a job's failure
                panel.result.content = f"**posture failed:** {type(exc).__name__}: {exc}"
            finally:
                panel.finish()

        self._jobs.submit(job)

    def validate(self) -> None:
        """Run the MuJoCo validation in the background, then load the playback."""
        from web.robot_actions import parse_pushes, run_validation

        panel = self.validation_panel
        duration = panel.duration.values[0]
        if self.scene.motion is not None:  # a motion runs its own length
            duration = self.scene.motion.duration
        pushes = parse_pushes(panel.pushes.value)
        if isinstance(pushes, ActionFailed):
            self.notify(pushes.message, error=True)
            return
        controller = str(panel.controller.value)
        hierarchy = str(panel.hierarchy.value) if controller == "hmcb" else "scene"
        panel.start(f"Validating with {controller} ({duration:g} s simulated, "
                    f"{len(pushes)} push(es))...")

        def job() -> None:
            try:
                report = run_validation(self.scene, duration=duration,
                                        progress=panel.set_progress, pushes=pushes,
                                        controller=controller,
                                        hierarchy=None if hierarchy == "scene" else hierarchy)
                if isinstance(report, ActionFailed):
                    panel.result.content = f"**{report.message}**"
                    return
                self.report = report
                panel.result.content = report_markdown(report)
                meshes = self.app.meshes.get(report.robot)
                if self.view.robot is not meshes:
                    self.view.set_robot(meshes)
                trajectory = report.trajectory
                times = trajectory.time[::trajectory.qpos_every][:trajectory.qpos.shape[0]]
                panel.playback.load(times, trajectory.qpos[:, :meshes.model.nq])
                panel.playback.timeline(phases(self.scene) if self.scene.motion else (),
                                        tuple(c.name for c in self.scene.contacts))
            except StancelabError as exc:
                panel.result.content = f"**validation failed:** {exc}"
            except Exception as exc:  # noqa: BLE001 - report, never lose a job's failure
                panel.result.content = f"**validation failed:** {type(exc).__name__}: {exc}"
            finally:
                panel.finish()

        self._jobs.submit(job)

    def _download(self, name: str, content: bytes) -> None:
        self.client.send_file_download(name, content, save_immediately=True)
        self.notify(f"downloaded {name}", error=False)

    @property
    def gizmo_names(self) -> tuple[str, ...]:
        """Names of the contacts that have a gizmo, sorted."""
        return tuple(sorted(self._gizmos))

    def close(self) -> None:
        """Stop this session's background threads (the tab disconnected)."""
        self._background.shutdown(wait=False, cancel_futures=True)
        self._jobs.shutdown(wait=False, cancel_futures=True)

    def snapshot(self) -> dict[str, Any]:
        """The session state tests and the benchmark read (polygon [m], margin [m], message)."""
        with self._lock:
            margin = None if self.analysis.margin is None else self.analysis.margin.distance
            return {"scene": dataclasses.replace(self.scene),
                    "polygon": self.analysis.polygon.vertices.copy(),
                    "area": self.analysis.polygon.area, "margin": margin,
                    "verdict": (None if self.analysis.verdict is None
                                else self.analysis.verdict.value),
                    "message": self.message,
                    "message_is_error": self.message_is_error,
                    "robustness": self.robustness}
