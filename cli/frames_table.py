"""`stancelab scenes --frames ROBOT`: a robot profile's contact frames, as a table or JSON."""

from __future__ import annotations

from typing import Any

__all__ = ["frame_rows", "print_frames"]


def frame_rows(robot: str) -> list[dict[str, Any]]:
    """Return each contact frame of `robot` (a built-in name or a profile file) as a dict.

    Keys: name, body, kind, translation [m] and quat_wxyz in the body, extent_x/extent_y [m]
    (rectangles, else None), pad (whether validation pads it), compliant_axes.

    Raises:
        RobotModelError: a robot without a profile (one line naming the built-in ones).
    """
    from balance.robots import resolve_profile

    profile = resolve_profile(robot)
    return [{"name": f.name, "body": f.body, "kind": f.kind,
             "translation": [round(v, 6) for v in f.translation],
             "quat_wxyz": [round(v, 6) for v in f.quat_wxyz],
             "extent_x": None if f.extent_x is None else [round(v, 6) for v in f.extent_x],
             "extent_y": None if f.extent_y is None else [round(v, 6) for v in f.extent_y],
             "pad": f.needs_pad, "compliant_axes": list(f.compliant_axes)}
            for f in profile.contact_frames]


def print_frames(robot: str, *, as_json: bool) -> None:
    """Print :func:`frame_rows` as one JSON document or a table (size in cm for rectangles)."""
    from rich.table import Table

    from cli.console import stdout_console
    from cli.json_output import emit_json

    rows = frame_rows(robot)
    if as_json:
        emit_json({"robot": robot, "frames": rows})
        return
    table = Table(box=None)
    for header in ("frame", "body", "kind", "size [cm]", "compliant"):
        table.add_column(header, no_wrap=header != "body", overflow="fold")
    axes = "x y z rx ry rz".split()
    for row in rows:
        size = ("" if row["extent_x"] is None else
                f"{100 * (row['extent_x'][1] - row['extent_x'][0]):.1f} x "
                f"{100 * (row['extent_y'][1] - row['extent_y'][0]):.1f}")
        table.add_row(row["name"], row["body"], row["kind"], size,
                      ",".join(axes[k] for k in row["compliant_axes"]))
    stdout_console().print(table)
