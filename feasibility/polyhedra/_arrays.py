"""Array checks shared by the polyhedron types (private)."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from feasibility.exceptions import PolyhedronError


def as_matrix(value: npt.ArrayLike | None, name: str, dim: int | None) -> np.ndarray:
    """Return a read-only float64 copy of `value` with shape (k, dim); None gives (0, dim)."""
    if value is None:
        if dim is None:
            raise PolyhedronError(f"{name}: cannot infer the dimension from an empty input")
        arr = np.zeros((0, dim))
    else:
        arr = np.array(value, dtype=float, copy=True)
        if arr.ndim == 1 and arr.size == 0:
            arr = arr.reshape(0, dim if dim is not None else 0)
        if arr.ndim == 1 and dim is not None and arr.size == dim:
            arr = arr.reshape(1, dim)
        if arr.ndim != 2:
            raise PolyhedronError(f"{name} must be a 2-D array, got shape {arr.shape}")
        if dim is not None and arr.shape[1] != dim:
            if arr.shape[0] == 0:
                arr = np.zeros((0, dim))
            else:
                raise PolyhedronError(
                    f"{name} must have {dim} columns, got shape {arr.shape}"
                )
    if not np.all(np.isfinite(arr)):
        raise PolyhedronError(f"{name} contains NaN or infinite entries")
    arr.setflags(write=False)
    return arr


def as_vector(value: npt.ArrayLike | None, name: str, length: int) -> np.ndarray:
    """Return a read-only float64 copy of `value` with shape (length,)."""
    arr = np.zeros(length) if value is None else np.array(value, dtype=float, copy=True).ravel()
    if arr.shape != (length,):
        raise PolyhedronError(f"{name} must have shape ({length},), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise PolyhedronError(f"{name} contains NaN or infinite entries")
    arr.setflags(write=False)
    return arr
