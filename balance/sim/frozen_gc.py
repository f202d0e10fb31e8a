"""Keep Python's full garbage collections out of the 1 kHz loop.

With a robot model, MuJoCo and the solvers loaded a process tracks tens of thousands of
container objects, and a collection of the oldest generation walks all of them: tens of
control steps (bench/README.md has the figures). CPython starts one on its own after enough
younger collections, and a single step then takes that long. :func:`frozen_gc` moves every
object that exists when the loop starts into CPython's permanent generation (``gc.freeze``),
which no collection walks; the objects the loop creates are collected as usual. On exit the frozen
objects return to the oldest generation (``gc.unfreeze``).
"""

from __future__ import annotations

import contextlib
import gc
from collections.abc import Iterator

__all__ = ["frozen_gc"]


@contextlib.contextmanager
def frozen_gc() -> Iterator[None]:
    """Freeze the objects tracked now for the duration of the block (see the module).

    Nested in another freeze (one already in place), it adds the objects tracked now and leaves
    the unfreezing to the outer one.
    """
    outer = gc.get_freeze_count() > 0
    gc.freeze()
    try:
        yield
    finally:
        if not outer:
            gc.unfreeze()
