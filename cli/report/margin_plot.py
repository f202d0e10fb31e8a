"""Time plot of the simulated CoM's margin to the predicted support polygon (matplotlib, Agg).

The margin at time t is the signed distance [m] of the simulated CoM's world x-y to the static
support polygon of the analysis (positive inside, thesis Def. 3.5); the normal forces' margins
to fmin [N] are drawn below it. No pyplot: a plain ``Figure``, nothing global changes.
"""

from __future__ import annotations

import io

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from feasibility.support_polygon import SupportPolygon

__all__ = ["com_margins", "margin_plot_png"]

_SAMPLES = 400


def com_margins(polygon: SupportPolygon, com_xy: np.ndarray) -> np.ndarray:
    """Signed distances [m] of CoM positions to the polygon, shape (T,) for `com_xy` (T, 2)."""
    return np.array([polygon.signed_distance(p) for p in np.asarray(com_xy, dtype=float)])


def margin_plot_png(trajectory: object, polygon: SupportPolygon, fmin: dict[str, float], *,
                    title: str = "") -> bytes:
    """Return PNG bytes of two rows: CoM margin [m] over time [s]; normal force minus fmin [N].

    Args:
        trajectory: a :class:`balance.sim.trajectory.Trajectory` (time (T,), com (T, 3) world,
            measured (T, k, 6), normals (k, 3) world, support_names).
        polygon: the predicted static support polygon, world x-y [m].
        fmin: contact name -> its minimum normal force [N].
        title: figure title.
    """
    time = np.asarray(trajectory.time)
    stride = max(1, time.size // _SAMPLES)
    t = time[::stride]
    figure = Figure(figsize=(9, 5), layout="constrained")
    FigureCanvasAgg(figure)
    top, bottom = figure.subplots(2, 1, sharex=True)
    if polygon.empty:
        top.text(0.5, 0.5, "empty support polygon: no CoM balances", transform=top.transAxes,
                 ha="center", va="center")
    else:
        top.plot(t, com_margins(polygon, np.asarray(trajectory.com)[::stride, :2]),
                 label="CoM to polygon edge")
        top.legend(loc="upper right", fontsize=8)
    top.axhline(0.0, color="0.4", linewidth=0.8)
    top.set_ylabel("CoM margin [m]")
    measured = np.asarray(trajectory.measured)[::stride, :, :3]
    normal = np.einsum("tkj,kj->tk", measured, np.asarray(trajectory.normals))
    for k, name in enumerate(trajectory.support_names):
        bottom.plot(t, normal[:, k] - fmin.get(name, 0.0), label=name)
    bottom.axhline(0.0, color="0.4", linewidth=0.8)
    bottom.set_ylabel("normal force - fmin [N]")
    bottom.set_xlabel("time [s]")
    bottom.legend(loc="upper right", fontsize=8)
    if title:
        figure.suptitle(title)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=100)
    return buffer.getvalue()
