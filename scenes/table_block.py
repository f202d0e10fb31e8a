"""A scene's optional ``table:``: a heavy table that the hands push along world +x (E-ACT2, 6.5).

Validation builds it as a MuJoCo body (:mod:`balance.sim.table`): a box on a slide joint along
world x whose Coulomb friction on the floor is the joint's friction loss [N], its face (normal
-x) touching a 1 cm pad at the frame of each pushing load. The pushing loads' interaction set
points move ``reach`` [m] along +x, ramped linearly over ``ramp`` [s]: the hands push until the
table slides, then follow it (the thesis's table push: set points 25 cm forward on TORO).

Each pushing load must name a robot contact frame (``link``): its pad sits at that frame.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Annotated

from pydantic import Field, StrictFloat

from scenes.schema_types import Name, Vec2, _Model

__all__ = ["SceneTable", "TableModel", "table_data", "table_from_model", "table_problems"]

MAX_REACH = 0.5
"""Largest |reach| [m] of the hands' set points."""


@dataclass(frozen=True)
class SceneTable:
    """A table sliding along world +x, pushed by the hands of `loads`.

    Attributes:
        loads: names of the scene loads whose frames push on its face.
        mass: [kg].
        friction: its Coulomb friction on the floor [N] (a force, not a coefficient).
        reach: how far the pushing loads' set points move along +x [m].
        ramp: (start, end) of their linear motion [s].
    """

    loads: tuple[str, ...]
    mass: float = 40.0
    friction: float = 50.0
    reach: float = 0.0
    ramp: tuple[float, float] = (0.3, 3.3)

    def offset(self, t: float) -> float:
        """Return the set points' displacement along +x [m] at time `t` [s]."""
        start, end = self.ramp
        return self.reach * min(1.0, max(0.0, (t - start) / (end - start)))


_NonNegative = Annotated[StrictFloat, Field(ge=0.0)]


class TableModel(_Model):
    """The ``table:`` entry: a sliding table pushed by named loads' hands."""

    loads: Annotated[list[Name], Field(min_length=1)] = Field(
        description="Scene loads (each naming a contact frame as `link`) whose frames push "
        "on the table's face.")
    mass: Annotated[StrictFloat, Field(gt=0.0)] = Field(default=40.0, description="[kg].")
    friction: _NonNegative = Field(default=50.0, description="Coulomb friction of the table "
                                   "on the floor [N] (a force).")
    reach: StrictFloat = Field(default=0.0, description="How far the pushing loads' set points "
                               "move along +x [m].")
    ramp: Vec2 = Field(default_factory=lambda: [0.3, 3.3], description="(start, end) [s] of "
                       "the set points' linear motion.")


def table_from_model(model: TableModel | None) -> SceneTable | None:
    """Return the typed ``table:`` entry (None when absent)."""
    if model is None:
        return None
    return SceneTable(tuple(model.loads), float(model.mass), float(model.friction),
                      float(model.reach), (float(model.ramp[0]), float(model.ramp[1])))


def table_data(table: SceneTable) -> dict[str, object]:
    """Return the ``table:`` entry as written to a scene file."""
    return {"loads": list(table.loads), "mass": table.mass, "friction": table.friction,
            "reach": table.reach, "ramp": list(table.ramp)}


def table_problems(table: SceneTable | None, loads: Sequence[tuple[str, str | None]]
                   ) -> Iterator[tuple[str, str]]:
    """Yield (path, problem) for each bad value of `table`.

    A load it names that the scene lacks (`loads`: its (name, link) pairs), that has no
    ``link``, or that it names twice, and out-of-range numbers.
    """
    if table is None:
        return
    links = dict(loads)
    for i, name in enumerate(table.loads):
        if name not in links:
            yield f"table.loads[{i}]", (f"{name!r} is not a load of the scene "
                                        f"({', '.join(sorted(links)) or 'none'})")
        elif links[name] is None:
            yield f"table.loads[{i}]", (f"load {name!r} names no `link` (the contact frame "
                                        "whose pad pushes the table)")
        if name in table.loads[:i]:
            yield f"table.loads[{i}]", f"{name!r} is named twice"
    if not (table.mass > 0.0 and math.isfinite(table.mass)):
        yield "table.mass", f"must be > 0 kg, got {table.mass:g}"
    if not (table.friction >= 0.0 and math.isfinite(table.friction)):
        yield "table.friction", f"must be >= 0 N, got {table.friction:g}"
    if not abs(table.reach) <= MAX_REACH:
        yield "table.reach", f"must be within +-{MAX_REACH} m, got {table.reach:g}"
    start, end = table.ramp
    if not (0.0 <= start < end and math.isfinite(end)):
        yield "table.ramp", f"needs 0 <= start < end [s], got [{start:g}, {end:g}]"
