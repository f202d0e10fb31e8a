"""Run small dense linear algebra single-threaded (the controller's matrices are ~30 x 30).

OpenBLAS's thread pool makes 30 x 30 products ~20 times slower on a loaded 2-core machine. This
context manager finds the OpenBLAS libraries bundled with numpy and scipy (``*openblas*`` in the
processes' loaded libraries), sets them to one thread and restores the previous count on exit. It
does nothing where no OpenBLAS is found.
"""

from __future__ import annotations

import contextlib
import ctypes
from collections.abc import Iterator
from pathlib import Path

__all__ = ["single_threaded_blas"]

_SYMBOLS = (
    ("scipy_openblas_get_num_threads64_", "scipy_openblas_set_num_threads64_"),
    ("scipy_openblas_get_num_threads", "scipy_openblas_set_num_threads"),
    ("openblas_get_num_threads", "openblas_set_num_threads"),
)


def _openblas_libraries() -> list[ctypes.CDLL]:
    maps = Path("/proc/self/maps")
    if not maps.exists():
        return []
    paths = {line.split()[-1] for line in maps.read_text().splitlines()
             if "openblas" in line.lower() and line.split()[-1].startswith("/")}
    libraries = []
    for path in sorted(paths):
        try:
            lib = ctypes.CDLL(path)
        except OSError:
            continue
        for get_name, set_name in _SYMBOLS:
            getter = getattr(lib, get_name, None)
            setter = getattr(lib, set_name, None)
            if getter is not None and setter is not None:
                libraries.append((getter, setter))
                break
    return libraries


@contextlib.contextmanager
def single_threaded_blas() -> Iterator[None]:
    """Within the block, OpenBLAS uses one thread; the previous count is restored after."""
    pairs = _openblas_libraries()
    previous = [int(getter()) for getter, _ in pairs]
    for _, setter in pairs:
        setter(1)
    try:
        yield
    finally:
        for (_, setter), count in zip(pairs, previous, strict=True):
            setter(count)
