"""The robot panel: "Solve posture", "Validate" with progress, metrics, trajectory playback.

Validation runs MuJoCo in the background (see :mod:`web.session`); the buttons are disabled
meanwhile.
"""

from __future__ import annotations

from typing import Any

from balance.controller_names import CONTROLLERS, HIERARCHY_NAMES
from web.number_fields import NumberField
from web.playback import Playback

__all__ = ["ValidationPanel", "report_markdown"]


def report_markdown(report: Any) -> str:
    """The metrics of a balance ``ValidationReport`` as Markdown (SI units)."""
    m = report.metrics
    lines = [
        f"**Outcome:** {report.outcome.value} ({'PASS' if report.passed else 'FAIL'})",
        f"**Robot:** {report.robot}, {report.trajectory.duration:.2f} s simulated",
        f"**CoM error:** max {1000 * m.com_error_max:.1f} mm, final "
        f"{1000 * m.com_error_final:.1f} mm",
        f"**Slip:** max {1000 * m.slip_max:.2f} mm",
        "**Min normal force:** " + ", ".join(f"{k} {v:.1f} N"
                                             for k, v in m.min_normal_force.items()),
        f"**QP failures:** {m.qp_failures}; real-time factor {m.real_time_factor:.2f}",
    ]
    for task, entry in (getattr(report, "task_residuals", None) or {}).items():
        state = "SACRIFICED" if entry["sacrificed"] else "held"
        lines.append(f"**Task {task}** (level {entry['level']}): max residual "
                     f"{entry['max_force']:.2f} N, {entry['max_torque']:.3f} N·m ({state})")
    lines.extend(f"*{note}*" for note in report.notes)
    return "  \n".join(lines)


class ValidationPanel:
    """Posture and validation controls of one tab.

    Args:
        gui: the tab's Viser GUI API.
        on_solve: called (no arguments) when "Solve posture" is clicked.
        on_validate: called (no arguments) when "Validate" is clicked.
        pose: poses the drawn robot from a MuJoCo qpos (for playback).
        duration: the initial simulated time [s] of a validation.
        notify: shows an error line (bad duration text).
        robot_opacity: called with the robot's opacity in [0, 1] (the slider).
        reasons: why posture / validation are not available (None where they are), as
            :func:`web.robot_actions.availability` returns.
        on_event: called with a :class:`~web.motion_edits.AddContactEvent` from the playback.
    """

    def __init__(self, gui: Any, *, on_solve: Any, on_validate: Any, pose: Any,
                 duration: float, notify: Any, robot_opacity: Any,
                 reasons: dict[str, str | None], on_event: Any = None) -> None:
        with gui.add_folder("Robot"):
            self.opacity = gui.add_slider("Robot opacity", min=0.0, max=1.0, step=0.05,
                                          initial_value=0.5,
                                          hint="See the CoM and polygon through the robot")
            self.solve = gui.add_button("Solve posture",
                                        hint="Pose the robot: contacts on their poses, CoM on "
                                             "target (posture generation)")
            self.duration = NumberField(
                gui, "Duration [s]", (duration,), notify=notify, what="validation duration",
                hint="Simulated time [s] of a validation run (> 0)",
                on_value=self._duration_edited)
            self.pushes = gui.add_text(
                "Pushes", "", hint="BODY@START:FX,FY,FZ[/DUR] force [N] or ...J impulse "
                                   "[N·s], world axes, ';' between pushes; e.g. "
                                   "pelvis@1:0,40,0/0.1")
            self.controller = gui.add_dropdown(
                "Controller", CONTROLLERS, initial_value=CONTROLLERS[0],
                hint="Balancing controller of the validation: mcb (thesis 6.1), mcb+ (6.3, "
                     "tracking feedforward), mcb-pc (6.4, for the scene's moving or compliant "
                     "ground:), mcb-act (6.5, the CoM driven by V_P over P(A, b)), hmcb (7.2, a "
                     "strict task hierarchy), li-mpc (8.2), li-mpc-reduced (8.2 with P(A, b) "
                     "after the first step), lipm-mpc (8.1); docs/controllers.md says when to "
                     "pick which")
            self.hierarchy = gui.add_dropdown(
                "HMCB hierarchy", ("scene", *HIERARCHY_NAMES), initial_value="scene",
                hint="With hmcb: the task hierarchy (thesis Table 7.2); scene: the scene's "
                     "controller.levels, else confined")
            self.validate = gui.add_button("Validate",
                                           hint="Simulate the scene in MuJoCo with the "
                                                "balance controller")
            self.progress = gui.add_progress_bar(0.0, visible=False, animated=True)
            self.result = gui.add_markdown(" ".join(r for r in reasons.values() if r))
            self.playback = Playback(gui, pose, on_event)
        self._notify = notify
        self.solve.on_click(lambda _: on_solve())
        self.validate.on_click(lambda _: on_validate())
        self.opacity.on_update(lambda _: robot_opacity(float(self.opacity.value)))

    def _duration_edited(self, value: float) -> bool:
        if not value > 0:
            self._notify(f"validation duration: must be > 0 [s], got {value:g}", error=True)
            return False
        return True

    def start(self, text: str) -> None:
        """Disable the buttons and show the progress bar and `text` while a job runs."""
        self.solve.disabled = self.validate.disabled = True
        self.progress.value = 0.0
        self.progress.visible = True
        self.result.content = text

    def finish(self) -> None:
        """Enable the buttons again and hide the progress bar."""
        self.solve.disabled = self.validate.disabled = False
        self.progress.visible = False

    def set_progress(self, fraction: float) -> None:
        """Show progress in [0, 1]."""
        self.progress.value = float(100.0 * fraction)
