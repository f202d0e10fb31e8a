"""The scene layer's error: one line naming the file, the field path and the problem."""

from __future__ import annotations

from feasibility.exceptions import StancelabError

__all__ = ["SceneError", "SceneEvaluationError"]


class SceneError(StancelabError):
    """A scene file cannot be read, parsed or validated.

    ``str(error)`` is the one line the command line prints, ``"<file>: <field>: <problem>"``
    (the field part is left out when the problem concerns the whole file, e.g. invalid YAML).

    Attributes:
        file: the file as the user named it (or ``"<scene>"`` for a scene built in memory).
        field_path: where in the document, e.g. ``"contacts[2].friction"``; ``""`` for the file.
        problem: what is wrong and, where the valid set is finite, the valid choices.
    """

    def __init__(self, file: str, field_path: str, problem: str) -> None:
        self.file = str(file)
        self.field_path = str(field_path)
        self.problem = " ".join(str(problem).split())  # always one line
        super().__init__(self.message)

    @property
    def message(self) -> str:
        """The one-line message: ``"<file>: <field>: <problem>"``."""
        if self.field_path:
            return f"{self.file}: {self.field_path}: {self.problem}"
        return f"{self.file}: {self.problem}"

    def __str__(self) -> str:
        return self.message


class SceneEvaluationError(StancelabError):
    """The feasibility pipeline could not evaluate a valid scene.

    For example a numerically degenerate contact layout; it wraps the pipeline's own error and
    names the scene's file.

    ``str(error)`` is ``"<file>: cannot evaluate the scene: <cause>"``.

    Attributes:
        file: the scene's file (or ``"<scene>"``).
        cause: the pipeline's error message.
    """

    def __init__(self, file: str, cause: str) -> None:
        self.file = str(file)
        self.cause = " ".join(str(cause).split())
        super().__init__(f"{self.file}: cannot evaluate the scene: {self.cause}")
