"""Executors: the same (index, result or exception) stream in-process, in a pool and on Dask."""

from __future__ import annotations

import math

import pytest

from cli.exceptions import CliInputError
from cli.report.executors import InlineExecutor, ProcessExecutor, make_executor

ITEMS = [4.0, -1.0, 9.0]


def _collect(executor) -> dict[int, object]:
    try:
        return dict(executor.map_unordered(math.sqrt, ITEMS))
    finally:
        executor.close()


@pytest.mark.parametrize("make", [InlineExecutor, lambda: ProcessExecutor(2)],
                         ids=["inline", "process pool"])
def test_results_by_index_and_failures_as_exceptions(make):
    """sqrt over [4, -1, 9]: 2 and 3 at indices 0 and 2; index 1 yields its ValueError."""
    results = _collect(make())
    assert results[0] == 2.0 and results[2] == 3.0
    assert isinstance(results[1], ValueError) and str(results[1]) == "math domain error"


@pytest.mark.parametrize(("name", "workers", "scheduler", "message"), [
    ("local", 0, None, "--workers: must be >= 1, got 0"),
    ("local", 2, "tcp://127.0.0.1:8786", "--scheduler: needs --executor dask"),
])
def test_bad_options_are_refused_with_one_line(name, workers, scheduler, message):
    """Unusable executor options raise CliInputError with the exact message."""
    with pytest.raises(CliInputError) as info:
        make_executor(name, workers=workers, scheduler=scheduler)
    assert str(info.value) == message


def test_one_worker_runs_in_process():
    """--workers 1 with the local executor is the in-process executor (no pool to start)."""
    assert isinstance(make_executor("local", workers=1, scheduler=None), InlineExecutor)
