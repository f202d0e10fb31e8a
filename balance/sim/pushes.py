"""`Push`: a force profile or impulse on a named robot body at a given time."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import InvalidInputError

__all__ = ["Push"]


@dataclass(frozen=True, init=False)
class Push:
    """A constant world-frame force on `body` (at its CoM) during [start, start + duration).

    Give either ``force`` [N] or ``impulse`` [N·s] (then force = impulse / duration).

    Attributes:
        body: MuJoCo body name.
        start: start time [s].
        duration: duration [s] (> 0).
        force: force (3,) [N], world axes.
    """

    body: str
    start: float
    duration: float
    force: np.ndarray

    def __init__(self, body: str, *, start: float, duration: float,
                 force: npt.ArrayLike | None = None, impulse: npt.ArrayLike | None = None) -> None:
        if not 0.0 < duration < math.inf:
            raise InvalidInputError(f"push duration must be a finite number > 0, got {duration}")
        if not 0.0 <= start < math.inf:
            raise InvalidInputError(f"push start must be a finite number >= 0, got {start}")
        if (force is None) == (impulse is None):
            raise InvalidInputError("a push needs exactly one of force and impulse")
        value = np.array(force if force is not None else impulse, dtype=float).reshape(-1)
        if value.shape != (3,) or not np.all(np.isfinite(value)):
            raise InvalidInputError(f"push force/impulse must be 3 finite numbers, got {value}")
        if impulse is not None:
            value = value / duration
        object.__setattr__(self, "body", body)
        object.__setattr__(self, "start", float(start))
        object.__setattr__(self, "duration", float(duration))
        object.__setattr__(self, "force", value)

    @property
    def impulse(self) -> np.ndarray:
        """The impulse force * duration (3,) [N·s]."""
        return self.force * self.duration

    def active(self, t: float) -> bool:
        """Whether the push acts at time `t` [s]."""
        return self.start <= t < self.start + self.duration

    @classmethod
    def parse(cls, text: str) -> Push:
        """Parse "BODY@START:FX,FY,FZ[J][/DURATION]" into a push.

        A force [N] by default (duration 0.1 s), an impulse [N·s] with "J" after the vector,
        e.g. "torso_link@2.0:0,4,0J/0.1".

        Raises:
            InvalidInputError: naming what is wrong.
        """
        try:
            body, rest = text.split("@", 1)
            start_text, vector_text = rest.split(":", 1)
            duration = 0.1
            if "/" in vector_text:
                vector_text, duration_text = vector_text.split("/", 1)
                duration = float(duration_text)
            is_impulse = vector_text.endswith("J")
            vector = [float(v) for v in vector_text.rstrip("J").split(",")]
            start = float(start_text)
        except ValueError as exc:
            raise InvalidInputError(f"push {text!r} must look like BODY@START:FX,FY,FZ[J][/DUR]"
                                    f" ({exc})") from exc
        if is_impulse:
            return cls(body, start=start, duration=duration, impulse=vector)
        return cls(body, start=start, duration=duration, force=vector)
