"""Time plots of a validation run: CoM error, contact normal forces, CoPs (matplotlib, Agg).

No pyplot: a plain ``matplotlib.figure.Figure`` so nothing global changes. Times in [s], CoM in
[m] (world frame), forces in [N] along each contact normal, CoPs in world x/y [m].
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from balance.sim.trajectory import Trajectory
from cli.output_files import write_bytes_output

__all__ = ["save_trajectory_plots", "trajectory_figure"]


def trajectory_figure(trajectory: Trajectory, *, title: str = "") -> Figure:
    """Return a 3-row figure of CoM, normal forces and CoPs over time.

    Rows: CoM and its target; normal forces (simulated solid, commanded dashed); CoPs x and y
    of the supports (simulated, while loaded).
    """
    tr = trajectory
    figure = Figure(figsize=(9, 8), constrained_layout=True)
    axes = figure.subplots(3, 1, sharex=True)
    for k, axis_name in enumerate("xyz"):
        line, = axes[0].plot(tr.time, tr.com[:, k], label=f"CoM {axis_name}")
        axes[0].plot(tr.time, tr.com_target[:, k], "--", color=line.get_color(), linewidth=0.8)
    axes[0].set_ylabel("CoM [m]")
    axes[0].legend(loc="upper right", fontsize=8)
    n_sup = len(tr.support_names)
    measured = np.einsum("tkj,kj->tk", tr.measured[:, :, :3], tr.normals)
    commanded = np.einsum("tkj,kj->tk", tr.commanded[:, :n_sup, :3], tr.normals)
    for k, name in enumerate(tr.support_names):
        line, = axes[1].plot(tr.time, measured[:, k], label=f"{name} (sim)")
        axes[1].plot(tr.time, commanded[:, k], "--", color=line.get_color(), linewidth=0.8)
    axes[1].set_ylabel("normal force [N]")
    axes[1].legend(loc="upper right", fontsize=8)
    cops = tr.cop("measured")
    for k, name in enumerate(tr.support_names):
        loaded = measured[:, k] > 1.0
        for j, axis_name in enumerate("xy"):
            values = np.where(loaded, cops[:, k, j], np.nan)
            axes[2].plot(tr.time, values, label=f"{name} CoP {axis_name}")
    axes[2].set_ylabel("CoP [m]")
    axes[2].set_xlabel("time [s]")
    axes[2].legend(loc="upper right", fontsize=7)
    if title:
        figure.suptitle(title)
    return figure


def save_trajectory_plots(trajectory: Trajectory, path: Path, *, title: str = "") -> None:
    """Write :func:`trajectory_figure` to `path` atomically (format: .png, .svg or .pdf).

    Raises:
        CliInputError: the file cannot be written (a full disk): nothing is left behind.
    """
    figure = trajectory_figure(trajectory, title=title)
    FigureCanvasAgg(figure)
    buffer = io.BytesIO()
    figure.savefig(buffer, format=path.suffix.lower().lstrip(".") or "png")
    write_bytes_output(path, buffer.getvalue())
