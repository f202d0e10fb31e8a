"""The colour legend: what each colour of the 3D view means."""

from __future__ import annotations

from typing import Any

from feasibility.verdict import Verdict
from web.force_view import FORCE_COLOR
from web.polygon_view import PENDING_COLOR, POLYGON_COLOR, VERDICT_COLORS
from web.scene_view import CONE_COLOR, LOAD_COLOR, PATCH_COLOR

__all__ = ["LEGEND", "add_legend", "legend_html"]

LEGEND = (
    (POLYGON_COLOR, "support polygon (ground and CoM height)"),
    (VERDICT_COLORS[Verdict.FEASIBLE], "CoM inside the polygon"),
    (VERDICT_COLORS[Verdict.INFEASIBLE], "CoM outside the polygon"),
    (VERDICT_COLORS[Verdict.UNCERTAIN], "CoM verdict uncertain (within tolerance)"),
    (PENDING_COLOR, "CoM verdict pending (while dragging)"),
    (PATCH_COLOR, "contact patch"),
    (CONE_COLOR, "friction pyramid"),
    (FORCE_COLOR, "contact force, min-norm (2 mm/N)"),
    (LOAD_COLOR, "external load force (4 mm/N)"),
)
"""(RGB, meaning) of every colour the view uses."""


def legend_html() -> str:
    """The legend as HTML: a coloured square and the meaning per line."""
    rows = "".join(
        f'<div style="font-size:0.8em"><span style="display:inline-block;width:0.8em;'
        f'height:0.8em;margin-right:0.4em;background:rgb{rgb}"></span>{text}</div>'
        for rgb, text in LEGEND)
    return f'<div data-legend="stancelab">{rows}</div>'


def add_legend(gui: Any) -> Any:
    """Add the folder with the legend; returns the HTML handle."""
    with gui.add_folder("Legend", expand_by_default=False):
        return gui.add_html(legend_html())
