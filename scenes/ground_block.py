"""A scene's optional ``ground:`` list: moving and compliant ground under named contacts.

Validation (MCB-PC, thesis 6.4) builds each as a platform under the contact's surface that
slides along the contact normal (:mod:`balance.sim.world_builder`):

* ``moving``: driven by a position servo along a prescribed motion: ``cycles`` periods of
  d(t) = amplitude (1 - cos(2 pi (t - start) / period)) / 2 from ``start`` [s] (the platform
  first rises by ``amplitude`` [m] and comes back, like the thesis's rocker board);
* ``compliant``: passive, on a spring [N/m] and a damper [N·s/m] (3 x 8 cm gym-mat foam under
  a foot is about 1e4 N/m and 200 N·s/m).

The same entries come from ``validate --ground moving:CONTACT:AMPLITUDE:PERIOD[:CYCLES[:START]]``
and ``--ground compliant:CONTACT:STIFFNESS:DAMPING`` (:func:`parse_ground`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Annotated, Literal

from pydantic import Field, StrictFloat, StrictInt

from scenes.schema_types import Name, _Model

__all__ = ["CompliantGround", "GroundModel", "MovingGround", "SceneGround", "ground_data",
           "ground_from_model", "ground_problems", "parse_ground"]

MAX_AMPLITUDE = 0.2
"""Largest |amplitude| [m] of a moving platform."""


@dataclass(frozen=True)
class MovingGround:
    """A platform under `contact` moved by a position servo along its normal.

    Attributes:
        contact: the scene contact it carries.
        amplitude: the displacement at half period [m] along the contact normal (> 0: up first).
        period: [s] of one up-and-down cycle.
        cycles: how many cycles.
        start: when the motion starts [s].
    """

    contact: str
    amplitude: float
    period: float
    cycles: int = 2
    start: float = 0.5

    def displacement(self, t: float) -> tuple[float, float]:
        """Return (d [m], d' [m/s]) along the contact normal at time `t` [s]."""
        phase = (t - self.start) / self.period
        if phase <= 0.0 or phase >= self.cycles:
            return 0.0, 0.0
        angle = 2.0 * math.pi * phase
        return (0.5 * self.amplitude * (1.0 - math.cos(angle)),
                math.pi * self.amplitude / self.period * math.sin(angle))

    @property
    def end(self) -> float:
        """When the motion ends [s]."""
        return self.start + self.cycles * self.period


@dataclass(frozen=True)
class CompliantGround:
    """A passive platform under `contact` on a spring-damper along its normal.

    Attributes:
        contact: the scene contact it carries.
        stiffness: [N/m] > 0.
        damping: [N·s/m] >= 0.
    """

    contact: str
    stiffness: float
    damping: float


SceneGround = MovingGround | CompliantGround
_Positive = Annotated[StrictFloat, Field(gt=0.0)]


class GroundModel(_Model):
    """One ``ground:`` entry: a moving or a compliant platform under a contact."""

    contact: Name = Field(description="The scene contact the platform carries.")
    kind: Literal["moving", "compliant"] = Field(description="moving (a position servo) or "
                                                 "compliant (a spring-damper).")
    amplitude: StrictFloat | None = Field(default=None, description="moving: displacement at "
                                          "half period [m] along the contact normal (> 0: up).")
    period: _Positive | None = Field(default=None, description="moving: one cycle [s].")
    cycles: Annotated[StrictInt, Field(ge=1)] = Field(default=2, description="moving: cycles.")
    start: Annotated[StrictFloat, Field(ge=0.0)] = Field(default=0.5, description="moving: "
                                                         "start time [s].")
    stiffness: _Positive | None = Field(default=None, description="compliant: spring [N/m].")
    damping: Annotated[StrictFloat, Field(ge=0.0)] | None = Field(
        default=None, description="compliant: damper [N·s/m].")


def ground_from_model(models: Iterable[GroundModel], file: str) -> tuple[SceneGround, ...]:
    """Return the typed entries of a parsed ``ground:`` list.

    Raises:
        SceneError: naming ``ground[i].KEY`` for a key the entry's kind needs.
    """
    from scenes.exceptions import SceneError

    entries: list[SceneGround] = []
    for i, m in enumerate(models):
        needed = ("amplitude", "period") if m.kind == "moving" else ("stiffness", "damping")
        for key in needed:
            if getattr(m, key) is None:
                raise SceneError(file, f"ground[{i}].{key}", f"is required for kind {m.kind!r}")
        if m.kind == "moving":
            entries.append(MovingGround(m.contact, float(m.amplitude or 0.0),
                                        float(m.period or 0.0), m.cycles, m.start))
        else:
            entries.append(CompliantGround(m.contact, float(m.stiffness or 0.0),
                                           float(m.damping or 0.0)))
    return tuple(entries)


def ground_data(entries: Iterable[SceneGround]) -> list[dict[str, object]]:
    """Return the ``ground:`` list as written to a scene file."""
    out: list[dict[str, object]] = []
    for g in entries:
        if isinstance(g, MovingGround):
            out.append({"contact": g.contact, "kind": "moving", "amplitude": g.amplitude,
                        "period": g.period, "cycles": g.cycles, "start": g.start})
        else:
            out.append({"contact": g.contact, "kind": "compliant", "stiffness": g.stiffness,
                        "damping": g.damping})
    return out


def ground_problems(entries: Iterable[SceneGround], contacts: set[str]
                    ) -> Iterator[tuple[str, str]]:
    """Yield (path, problem) for each entry naming no contact, a contact twice, or bad values."""
    seen: set[str] = set()
    for i, g in enumerate(entries):
        if g.contact not in contacts:
            yield f"ground[{i}].contact", (f"{g.contact!r} is not a contact of the scene "
                                           f"({', '.join(sorted(contacts))})")
        if g.contact in seen:
            yield f"ground[{i}].contact", f"{g.contact!r} already has a platform"
        seen.add(g.contact)
        if isinstance(g, MovingGround):
            if not abs(g.amplitude) <= MAX_AMPLITUDE:
                yield f"ground[{i}].amplitude", (f"must be within +-{MAX_AMPLITUDE} m, got "
                                                 f"{g.amplitude}")
            if not g.period >= 0.2:
                yield f"ground[{i}].period", f"must be >= 0.2 s, got {g.period}"
        elif not (g.stiffness > 0.0 and g.damping >= 0.0 and math.isfinite(g.stiffness)
                  and math.isfinite(g.damping)):
            yield f"ground[{i}]", (f"needs stiffness > 0 N/m and damping >= 0 N·s/m, got "
                                   f"{g.stiffness}, {g.damping}")


def parse_ground(text: str) -> SceneGround:
    """Parse validate's ``--ground``: a moving or a compliant platform.

    ``moving:CONTACT:AMPLITUDE:PERIOD[:CYCLES[:START]]`` or
    ``compliant:CONTACT:STIFFNESS:DAMPING``.

    Raises:
        InvalidInputError: one line naming the option and what is wrong.
    """
    from feasibility.exceptions import InvalidInputError

    parts = text.split(":")
    kind = parts[0]
    forms = {"moving": "moving:CONTACT:AMPLITUDE:PERIOD[:CYCLES[:START]]",
             "compliant": "compliant:CONTACT:STIFFNESS:DAMPING"}
    sizes = {"moving": (4, 5, 6), "compliant": (4,)}
    if kind not in forms or len(parts) not in sizes[kind] or not parts[1]:
        raise InvalidInputError(f"--ground {text!r}: expected {forms['moving']} or "
                                f"{forms['compliant']}")
    try:
        numbers = [float(p) for p in parts[2:]]
    except ValueError:
        raise InvalidInputError(f"--ground {text!r}: {forms[kind]} needs numbers after the "
                                "contact") from None
    if not all(math.isfinite(v) for v in numbers):
        raise InvalidInputError(f"--ground {text!r}: the numbers must be finite")
    entry: SceneGround
    if kind == "moving":
        cycles = numbers[2] if len(numbers) > 2 else 2.0
        if cycles != int(cycles) or cycles < 1:
            raise InvalidInputError(f"--ground {text!r}: CYCLES must be a whole number >= 1")
        start = numbers[3] if len(numbers) > 3 else 0.5
        if start < 0.0:
            raise InvalidInputError(f"--ground {text!r}: START must be >= 0 s")
        entry = MovingGround(parts[1], numbers[0], numbers[1], int(cycles), start)
    else:
        entry = CompliantGround(parts[1], numbers[0], numbers[1])
    for _, problem in ground_problems([entry], {entry.contact}):
        raise InvalidInputError(f"--ground {text!r}: {problem}")
    return entry
