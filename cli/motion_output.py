"""`stancelab check` on a scene with a ``motion:`` block: one row per phase, the switch warnings.

The analysis is :func:`scenes.motion_check.check_motion`; this module only lays it out.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from rich.console import Console
from rich.table import Table
from rich.text import Text

from feasibility.verdict import Verdict
from scenes.motion_check import MotionCheck
from scenes.scene import Scene

if TYPE_CHECKING:
    from balance.motion_metrics import PhaseMetrics

__all__ = ["motion_exit_verdict", "motion_spans", "print_motion_check", "print_phase_rows"]

_STYLE = {Verdict.FEASIBLE: "green", Verdict.INFEASIBLE: "red", Verdict.UNCERTAIN: "yellow"}


def print_motion_check(console: Console, report: MotionCheck) -> None:
    """Print the phase table and one ``warning:`` line per infeasible phase or switch.

    The table has each phase's start, end, contacts, verdict and smallest CoM margin.
    """
    table = Table(title="motion phases", box=None, pad_edge=False, padding=(0, 1),
                  title_justify="left")
    for header, justify in (("#", "right"), ("phase", "left"), ("start s", "right"),
                            ("end s", "right"), ("contacts", "left"), ("verdict", "left"),
                            ("margin mm", "right")):
        table.add_column(header, justify=justify)  # type: ignore[arg-type]
    for check in report.phases:
        phase = check.phase
        margin = "-" if check.margin is None else f"{check.margin * 1e3:.1f}"
        table.add_row(str(phase.index + 1), phase.name, f"{phase.start:.2f}", f"{phase.end:.2f}",
                      ", ".join(phase.contacts),
                      Text(check.verdict.value, style=_STYLE[check.verdict]), margin)
    console.print(table)
    for warning in report.warnings:
        console.print(Text.assemble(("warning: ", "yellow"), warning), soft_wrap=True)


def motion_exit_verdict(report: MotionCheck) -> Verdict:
    """The verdict `check` exits with on a motion: the worst phase's.

    The scene's own verdict is that of every contact at once, which no phase may have.
    """
    verdicts = {c.verdict for c in report.phases}
    if Verdict.INFEASIBLE in verdicts:
        return Verdict.INFEASIBLE
    if Verdict.UNCERTAIN in verdicts:
        return Verdict.UNCERTAIN
    return Verdict.FEASIBLE


def print_phase_rows(console: Console, rows: Sequence[PhaseMetrics]) -> None:
    """Print `validate`'s row per phase: times, contacts, passed, CoM error, force minima."""
    table = Table(title="phases", box=None, pad_edge=False, padding=(0, 1), title_justify="left")
    for header, justify in (("#", "right"), ("phase", "left"), ("start s", "right"),
                            ("end s", "right"), ("passed", "left"), ("CoM err cm", "right"),
                            ("min normal force N", "left"), ("dtau N·m", "right")):
        table.add_column(header, justify=justify)  # type: ignore[arg-type]
    for row in rows:
        phase = row.phase
        forces = ", ".join(f"{name} {value:.0f}" for name, value in row.min_normal_force.items())
        table.add_row(str(phase.index + 1), phase.name, f"{phase.start:.2f}", f"{phase.end:.2f}",
                      Text("yes" if row.passed else "NO", style="green" if row.passed else "red"),
                      f"{row.com_error_max * 100:.2f}", forces, f"{row.torque_step_max:.2f}")
    console.print(table)


def motion_spans(scene: Scene, rows: Sequence[PhaseMetrics]) -> dict[str, list[tuple]]:
    """The phases and contact transitions of `scene`'s motion as plot spans (start, end, name)."""
    if scene.motion is None:
        return {"phases": [], "transitions": []}
    return {"phases": [(r.phase.start, r.phase.end, r.phase.name) for r in rows],
            "transitions": [(e.t, e.end, f"{e.action} {e.contact}")
                            for e in scene.motion.contacts]}
