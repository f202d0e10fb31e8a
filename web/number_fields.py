"""Exact numeric fields: text inputs with our own float parsing (the number widget rounds).

Viser's number and vector widgets round to their step and mangle scientific notation
(``1e-1`` became -11), so every numeric field of the app is a text input parsed here:

- :func:`parse_number` accepts any decimal float notation (``0.452``, ``-1e-1``, ``5E-1``,
  ``.5``, ``1e308``) exactly as Python's ``float`` reads it, and rejects anything else,
  non-finite values and out-of-range exponents with the field's one-line message;
- :func:`format_number` shows a value short (at most 6 significant digits when its exact text
  is long) and :func:`parse_numbers` keeps the exact value of every component whose shown text
  was not changed, so a display rounding never changes a number ("display rounded, value not").

:class:`NumberField` wires one text input: a valid entry calls back with the exact values, an
invalid one shows the message and the last valid text again.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["NumberField", "format_number", "format_numbers", "parse_number", "parse_numbers"]

_FLOAT = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")
_SHORT = 10  # longest exact text shown as is


def format_number(value: float) -> str:
    """The text a field shows for `value`: its shortest exact form, or 6 significant digits."""
    exact = repr(float(value))
    if exact.endswith(".0") and "e" not in exact:
        exact = exact[:-2]
    return exact if len(exact) <= _SHORT else f"{float(value):.6g}"


def format_numbers(values: Sequence[float]) -> str:
    """Several values as ``"x, y, z"`` (each as :func:`format_number`)."""
    return ", ".join(format_number(v) for v in values)


def parse_number(text: str, what: str) -> float | str:
    """Parse one number exactly; return it, or the one-line reason naming `what`."""
    token = text.strip()
    if not _FLOAT.fullmatch(token):
        return f"{what}: expected a number, got {token!r}"
    value = float(token)
    if not math.isfinite(value):
        return f"{what}: {token} is out of range (larger than {1.7976931348623157e308:.3g})"
    return value


def parse_numbers(text: str, count: int, what: str,
                  current: Sequence[float] | None = None) -> tuple[float, ...] | str:
    """Parse `count` numbers separated by commas or spaces, exactly.

    A component whose text equals what :func:`format_number` shows for the `current` value
    keeps that exact value (the display may be rounded).

    Returns:
        The values, or the one-line reason naming `what`.
    """
    tokens = [t for t in re.split(r"[,\s;]+", text.strip()) if t]
    if len(tokens) != count:
        return f"{what}: expected {count} numbers separated by commas, got {text.strip()!r}"
    values = []
    for index, token in enumerate(tokens):
        if current is not None and token == format_number(current[index]):
            values.append(float(current[index]))
            continue
        parsed = parse_number(token, what)
        if isinstance(parsed, str):
            return parsed
        values.append(parsed)
    return tuple(values)


class NumberField:
    """One exact numeric text input (`count` numbers, shown as ``"x, y, z"``).

    Args:
        gui: the tab's Viser GUI API.
        label: the field's label, with its unit (e.g. ``"CoM [m]"``).
        values: the initial values.
        hint: the tooltip (what the field is, its unit and frame).
        on_value: called with the exact values (a tuple, or a float when `count` is 1) after a
            valid user entry; it returns False when the edit was refused (the text then
            shows the last valid values again).
        notify: shows an error line.
        what: the name used in error messages (default: the label without its unit).
    """

    def __init__(self, gui: Any, label: str, values: Sequence[float], *, hint: str,
                 on_value: Callable[[Any], bool], notify: Callable[..., None],
                 what: str | None = None) -> None:
        self.count = len(values)
        self.what = what or label.split(" [")[0]
        self._values = tuple(float(v) for v in values)
        self._on_value = on_value
        self._notify = notify
        self.handle = gui.add_text(label, format_numbers(self._values), hint=hint)
        self.handle.on_update(self._edited)

    @property
    def values(self) -> tuple[float, ...]:
        """The last valid (exact) values."""
        return self._values

    @property
    def visible(self) -> bool:
        """Whether the field is shown."""
        return bool(self.handle.visible)

    @visible.setter
    def visible(self, shown: bool) -> None:
        self.handle.visible = shown

    def show(self, values: Sequence[float]) -> None:
        """Show new exact values (programmatic: nothing is submitted)."""
        self._values = tuple(float(v) for v in values)
        text = format_numbers(self._values)
        if self.handle.value != text:
            self.handle.value = text

    def _edited(self, event: Any) -> None:
        if event.client is None:
            return
        parsed = parse_numbers(self.handle.value, self.count, self.what, self._values)
        if isinstance(parsed, str):
            self._notify(parsed, error=True)
            self.show(self._values)
            return
        previous = self._values
        self._values = parsed
        accepted = self._on_value(parsed[0] if self.count == 1 else parsed)
        if accepted is False:
            self._values = previous
            self.show(previous)
