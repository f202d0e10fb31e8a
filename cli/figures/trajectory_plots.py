"""Time plots of a validation run: CoM, forces, CoPs, delta_c, storage, energy (matplotlib, Agg).

No pyplot: a plain ``matplotlib.figure.Figure`` so nothing global changes. Times in [s], CoM in
[m] (world frame), forces in [N] along each contact normal, CoPs in world x/y [m].
"""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from balance.sim.trajectory import Trajectory
from cli.output_files import write_bytes_output

__all__ = ["save_trajectory_plots", "trajectory_figure"]


def _fall_index(tr: Trajectory, fall_time: float | None) -> int:
    return tr.time.size if fall_time is None else int(np.searchsorted(tr.time, fall_time))


def _clip(axis, values: np.ndarray, end: int, *, floor: float | None = None) -> None:
    """Limit `axis` to the range of `values` (T, ...) before step `end`, with a 10 % margin."""
    shown = values[:max(end, 1)]
    shown = shown[np.isfinite(shown)]
    if shown.size == 0:
        return
    low, high = float(shown.min()), float(shown.max())
    if floor is not None:
        low = min(low, floor)
    pad = 0.1 * max(high - low, 1e-3)
    axis.set_ylim(low - pad, high + pad)


Span = tuple[float, float, str]
"""(start [s], end [s], label): a motion's phase or contact transition."""


def _mark_motion(axes, phases: Sequence[Span], transitions: Sequence[Span]) -> None:
    """Shade each contact transition and draw each phase boundary, named on the top axis."""
    for k, (start, end, _) in enumerate(transitions):
        for axis in axes:
            axis.axvspan(start, end, color="0.85", alpha=0.6, linewidth=0,
                         label="contact transition (6.7.3)" if k == 0 else None)
    for start, _, name in phases:
        for axis in axes:
            axis.axvline(start, color="0.4", linestyle=":", linewidth=0.8)
        axes[0].annotate(name, (start, 1.0), xycoords=("data", "axes fraction"),
                         xytext=(2, -2), textcoords="offset points", fontsize=7, va="top")


def trajectory_figure(trajectory: Trajectory, *, title: str = "",
                      fall_time: float | None = None, phases: Sequence[Span] = (),
                      transitions: Sequence[Span] = ()) -> Figure:
    """Return a figure of CoM, normal forces, CoPs and the controller's assumptions over time.

    Rows: CoM and its target (dashed); normal forces (simulated solid, commanded dashed); CoPs
    x and y of the supports (simulated, while loaded); |delta_c| (6.10) force and torque; the
    storage V (6.23) and the work the pushes and loads put in; the motors' energy
    int qdot^T tau dt with MCB-PC's tank levels. Each axis is scaled to the
    values before `fall_time` [s] (the stance's scale), which a red line marks. A motion's
    `phases` start at dotted lines named on the top row; its contact `transitions` are shaded.
    """
    tr = trajectory
    end = _fall_index(tr, fall_time)
    rows = 3 + (tr.delta_c is not None) + (tr.storage is not None) + (tr.joint_power is not None)
    figure = Figure(figsize=(9, 2.7 * rows), constrained_layout=True)
    axes = figure.subplots(rows, 1, sharex=True)
    for k, axis_name in enumerate("xyz"):
        line, = axes[0].plot(tr.time, tr.com[:, k], label=f"CoM {axis_name}")
        axes[0].plot(tr.time, tr.com_target[:, k], "--", color=line.get_color(), linewidth=0.8,
                     label=f"CoM {axis_name} (commanded)")
    axes[0].set_ylabel("CoM [m]")
    _clip(axes[0], np.concatenate([tr.com, tr.com_target], axis=1), end)
    n_sup = len(tr.support_names)
    measured = np.einsum("tkj,kj->tk", tr.measured[:, :, :3], tr.normals)
    commanded = np.einsum("tkj,kj->tk", tr.commanded[:, :n_sup, :3], tr.normals)
    for k, name in enumerate(tr.support_names):
        line, = axes[1].plot(tr.time, measured[:, k], label=f"{name} (sim)")
        axes[1].plot(tr.time, commanded[:, k], "--", color=line.get_color(), linewidth=0.8,
                     label=f"{name} (commanded)")
    axes[1].set_ylabel("normal force [N]")
    _clip(axes[1], np.concatenate([measured, commanded], axis=1), end, floor=0.0)
    cops = tr.cop("measured")
    for k, name in enumerate(tr.support_names):
        loaded = measured[:, k] > 1.0
        for j, axis_name in enumerate("xy"):
            values = np.where(loaded, cops[:, k, j], np.nan)
            axes[2].plot(tr.time, values, label=f"{name} CoP {axis_name}")
    axes[2].set_ylabel("CoP [m]")
    _clip(axes[2], np.where((measured > 1.0)[..., None], cops, np.nan), end)
    row = 3
    if tr.delta_c is not None:
        force = np.linalg.norm(tr.delta_c[:, :3], axis=1)
        torque = np.linalg.norm(tr.delta_c[:, 3:], axis=1)
        axes[row].plot(tr.time, force, label="|delta_c| force [N]")
        axes[row].plot(tr.time, torque, label="|delta_c| torque [N·m]")
        axes[row].set_ylabel("delta_c (6.10)")
        _clip(axes[row], np.stack([force, torque], axis=1), end, floor=0.0)
        row += 1
    if tr.storage is not None and tr.power is not None:
        dt = np.diff(tr.time, prepend=tr.time[0])
        supplied = np.cumsum((tr.power[:, 2] - tr.power[:, 1]) * dt)
        axes[row].plot(tr.time, tr.storage - tr.storage[0], label="V - V(0)")
        axes[row].plot(tr.time, supplied, "--", label="work of pushes, loads and supports")
        axes[row].set_ylabel("storage [J]")
        _clip(axes[row], np.stack([tr.storage - tr.storage[0], supplied], axis=1), end)
        row += 1
    if tr.joint_power is not None:
        _energy_row(axes[row], tr, end)
    axes[-1].set_xlabel("time [s]")
    _mark_motion(axes, phases, transitions)
    for axis in axes:
        if fall_time is not None:
            axis.axvline(fall_time, color="red", linewidth=1.0, label="fall")
        axis.legend(loc="upper right", fontsize=7)
    if title:
        figure.suptitle(title)
    return figure


def _energy_row(axis, tr: Trajectory, end: int) -> None:
    """E = int qdot^T tau dt (thesis 6.4.5) and MCB-PC's tank levels (dotted, same axis)."""
    energy = tr.joint_energy()
    axis.plot(tr.time, energy, label="E = int qdot^T tau dt")
    shown = [energy[:, None]]
    if tr.tank_levels is not None:
        for k, name in enumerate("xyz"):
            axis.plot(tr.time, tr.tank_levels[:, k], ":", label=f"tank {name}")
        shown.append(tr.tank_levels)
    axis.set_ylabel("energy [J]")
    _clip(axis, np.concatenate(shown, axis=1), end)


def save_trajectory_plots(trajectory: Trajectory, path: Path, *, title: str = "",
                          fall_time: float | None = None, phases: Sequence[Span] = (),
                          transitions: Sequence[Span] = ()) -> None:
    """Write :func:`trajectory_figure` to `path` atomically (format: .png, .svg or .pdf).

    Raises:
        CliInputError: the file cannot be written (a full disk): nothing is left behind.
    """
    figure = trajectory_figure(trajectory, title=title, fall_time=fall_time, phases=phases,
                               transitions=transitions)
    FigureCanvasAgg(figure)
    buffer = io.BytesIO()
    figure.savefig(buffer, format=path.suffix.lower().lstrip(".") or "png")
    write_bytes_output(path, buffer.getvalue())
