"""single_threaded_blas sets OpenBLAS to one thread inside and restores the count after."""

from __future__ import annotations

from balance.sim.blas_threads import _openblas_libraries, single_threaded_blas


def test_thread_count_is_one_inside_and_restored() -> None:
    """Every OpenBLAS found reports 1 thread inside the block and its old count after it."""
    libraries = _openblas_libraries()
    before = [int(get()) for get, _ in libraries]
    with single_threaded_blas():
        assert all(int(get()) == 1 for get, _ in libraries)
    assert [int(get()) for get, _ in libraries] == before
