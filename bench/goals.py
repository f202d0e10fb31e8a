"""One line per benchmark goal: what was measured, then MET or MISSED."""

from __future__ import annotations


def goal_line(text: str, *, met: bool) -> str:
    """``"goal <text>: MET"`` or ``...: MISSED``."""
    return f"goal {text}: {'MET' if met else 'MISSED'}"
