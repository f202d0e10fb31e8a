"""`clarabel_errors`: Clarabel's failures as one of our errors, Ctrl-C left alone.

Clarabel's bindings raise a plain ``Exception`` on bad data and, on a Rust panic, PyO3's
``pyo3_runtime.PanicException``, which derives from ``BaseException`` (not ``Exception``). Both
become the caller's error; KeyboardInterrupt, SystemExit and every other BaseException pass.
"""

from __future__ import annotations

from collections.abc import Callable
from types import TracebackType
from typing import Literal

__all__ = ["clarabel_errors", "is_rust_panic"]


def is_rust_panic(exc: BaseException) -> bool:
    """Whether `exc` is a Rust panic raised through PyO3 (``pyo3_runtime.PanicException``)."""
    return type(exc).__module__ == "pyo3_runtime"


class clarabel_errors:  # noqa: N801 - used as a context manager, like contextlib's
    """Re-raise a Clarabel failure inside the ``with`` block as ``wrap(exc)`` (chained).

    A class, not a generator: it runs around every solve of the 1 kHz control loop.

    Raises:
        The exception `wrap` returns, for an ``Exception`` or a Rust panic.
    """

    __slots__ = ("_wrap",)

    def __init__(self, wrap: Callable[[BaseException], Exception]) -> None:
        self._wrap = wrap

    def __enter__(self) -> None:
        return None

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 traceback: TracebackType | None) -> Literal[False]:
        # Clarabel raises plain Exception on bad problem data, a Rust panic as a BaseException;
        # KeyboardInterrupt, SystemExit and the like pass through untouched
        if exc is None or not (isinstance(exc, Exception) or is_rust_panic(exc)):
            return False
        raise self._wrap(exc) from exc
