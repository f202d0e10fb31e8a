"""The support polygon methods by their one name (thesis 3.52-3.56, Bretl & Lall, an LP oracle)."""

from __future__ import annotations

import enum

from feasibility.exceptions import InvalidInputError

__all__ = ["ALIASES", "PolygonMethod"]


class PolygonMethod(enum.StrEnum):
    """How a static support polygon is computed (a ``str``: ``PolygonMethod.SLICE == "slice"``).

    - ``slice``: slice the stance's wrench set P(A, b) at the gravity wrench (3.53-3.56);
    - ``ray_shooting``: Bretl-Lall incremental projection with warm-started LPs;
    - ``lp``: a per-CoM LP feasibility oracle (slow, obviously correct: the reference).
    """

    SLICE = "slice"
    RAY_SHOOTING = "ray_shooting"
    LP = "lp"

    @classmethod
    def parse(cls, text: str) -> PolygonMethod:
        """The method called `text`; ``bretl`` (the CLI's earlier name) means ray_shooting.

        Raises:
            InvalidInputError: no method has that name.
        """
        name = ALIASES.get(str(text), str(text))
        try:
            return cls(name)
        except ValueError:
            choices = ", ".join(m.value for m in cls)
            raise InvalidInputError(f"method must be one of {choices}, got {text!r}") from None


ALIASES = {"bretl": "ray_shooting"}
"""Old spellings still accepted on input (the command line's ``--method bretl``)."""
