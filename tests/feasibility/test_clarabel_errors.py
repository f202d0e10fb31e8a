"""Clarabel's failures become our error; Ctrl-C and exit are never swallowed."""

from __future__ import annotations

import pytest

from feasibility.clarabel_errors import clarabel_errors, is_rust_panic
from feasibility.exceptions import SolverError

PanicException = type("PanicException", (BaseException,), {"__module__": "pyo3_runtime"})
"""Stands in for PyO3's panic class (its module is pyo3_runtime; it is a BaseException)."""


def _wrap(exc: BaseException) -> SolverError:
    return SolverError(f"wrapped: {exc}")


@pytest.mark.parametrize("raised", [Exception("bad data"), PanicException("index out of bounds")])
def test_a_clarabel_failure_is_wrapped(raised) -> None:
    with pytest.raises(SolverError, match="wrapped: ") as info, clarabel_errors(_wrap):
        raise raised
    assert info.value.__cause__ is raised


@pytest.mark.parametrize("raised", [KeyboardInterrupt(), SystemExit(3), GeneratorExit()])
def test_interrupts_pass_through(raised) -> None:
    with pytest.raises(type(raised)), clarabel_errors(_wrap):
        raise raised
    assert not is_rust_panic(raised)


def test_a_real_clarabel_error_is_wrapped() -> None:
    """Clarabel's own bad-data error (mismatched sizes) comes out as the caller's error."""
    import clarabel
    from scipy import sparse

    with pytest.raises(SolverError, match="wrapped: "), clarabel_errors(_wrap):
        clarabel.DefaultSolver(sparse.csc_matrix((2, 2)), [0.0], sparse.csc_matrix((1, 2)),
                               [0.0], [clarabel.NonnegativeConeT(1)], clarabel.DefaultSettings())
