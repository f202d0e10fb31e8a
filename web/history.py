"""Undo / redo of one tab's edits: a bounded stack of the scenes before each accepted edit."""

from __future__ import annotations

from collections import deque

from scenes.scene import Scene

__all__ = ["HISTORY_LIMIT", "EditHistory"]

HISTORY_LIMIT = 100
"""Most undo steps kept per tab (the oldest are dropped)."""


class EditHistory:
    """Scenes to go back and forward to (scenes are frozen values, so storing them is cheap).

    Args:
        limit: most undo steps kept.
    """

    def __init__(self, limit: int = HISTORY_LIMIT) -> None:
        self._undo: deque[Scene] = deque(maxlen=limit)
        self._redo: list[Scene] = []

    def record(self, before: Scene) -> None:
        """An edit replaced `before`: it becomes the next undo step; the redo steps are gone."""
        self._undo.append(before)
        self._redo.clear()

    def undo(self, current: Scene) -> Scene | None:
        """The scene before the last edit (None when there is none); `current` becomes redoable."""
        if not self._undo:
            return None
        self._redo.append(current)
        return self._undo.pop()

    def redo(self, current: Scene) -> Scene | None:
        """The scene the last undo left (None when there is none)."""
        if not self._redo:
            return None
        self._undo.append(current)
        return self._redo.pop()

    @property
    def steps(self) -> tuple[int, int]:
        """(undo steps, redo steps) available."""
        return len(self._undo), len(self._redo)
