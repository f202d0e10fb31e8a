"""The shared field types of the scene file's pydantic models (:mod:`scenes.schema`)."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, StrictFloat, StrictStr

__all__ = ["Name", "Vec2", "Vec3", "Vec4", "Vec6"]

Vec2 = Annotated[list[StrictFloat], Field(min_length=2, max_length=2)]
Vec3 = Annotated[list[StrictFloat], Field(min_length=3, max_length=3)]
Vec4 = Annotated[list[StrictFloat], Field(min_length=4, max_length=4)]
Vec6 = Annotated[list[StrictFloat], Field(min_length=6, max_length=6)]
Name = Annotated[StrictStr, Field(min_length=1)]


class _Model(BaseModel):
    """Common configuration: unknown keys are errors, numbers must be finite."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)
