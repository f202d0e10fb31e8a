"""Where the scenes of a report run: this process, a local process pool, or a Dask cluster.

All three take the same picklable job function and items and yield ``(index, result)`` as jobs
finish, in completion order; a job whose worker died yields the exception instead of a result,
and the batch records that scene as failed. Dask (``pip install stancelab[cluster]``) is an
existing distributed engine: with a scheduler address it uses that cluster, without one it
starts a ``LocalCluster`` of `workers` processes for the batch. No scheduling is done here.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any, Literal, Protocol

from cli.exceptions import CliInputError
from cli.report.worker_lifetime import bind_to_parent

__all__ = ["BatchExecutor", "DaskExecutor", "ExecutorName", "InlineExecutor",
           "ProcessExecutor", "check_executor_options", "make_executor"]

ExecutorName = Literal["local", "dask"]


class BatchExecutor(Protocol):
    """Runs `fn` over `items` and yields (index, result or exception) as each finishes."""

    def map_unordered(self, fn: Callable[[Any], Any], items: Sequence[Any]
                      ) -> Iterator[tuple[int, Any]]:
        """Yield ``(index into items, fn(item) or the exception that lost it)``."""
        ...

    def close(self) -> None:
        """Release the workers (and a cluster started for the batch)."""
        ...

    def abort(self) -> None:
        """Stop now (Ctrl-C): kill the running jobs, drop the queued ones, release the workers."""
        ...


class InlineExecutor:
    """Runs every job in this process, one after the other (``--workers 1``)."""

    def map_unordered(self, fn: Callable[[Any], Any], items: Sequence[Any]
                      ) -> Iterator[tuple[int, Any]]:
        """See :class:`BatchExecutor` (a job's exception is yielded, like a pool's)."""
        for index, item in enumerate(items):
            try:
                result = fn(item)
            except Exception as exc:  # same contract as the pools: the batch records it
                result = exc
            yield index, result

    def close(self) -> None:
        """Nothing to release."""

    def abort(self) -> None:
        """Nothing runs once the caller stops iterating."""


class ProcessExecutor:
    """A ``concurrent.futures.ProcessPoolExecutor`` of `workers` spawned processes.

    Processes are spawned (not forked): the parent has threads (the progress bar) and loaded
    OpenGL/BLAS state that a fork would copy half-initialised. Workers ignore Ctrl-C and die
    with this process (:func:`cli.report.worker_lifetime.bind_to_parent`).
    """

    def __init__(self, workers: int) -> None:
        self._pool = ProcessPoolExecutor(max_workers=workers,
                                         mp_context=multiprocessing.get_context("spawn"),
                                         initializer=bind_to_parent, initargs=(os.getpid(),))

    def map_unordered(self, fn: Callable[[Any], Any], items: Sequence[Any]
                      ) -> Iterator[tuple[int, Any]]:
        """See :class:`BatchExecutor`."""
        futures = {self._pool.submit(fn, item): index for index, item in enumerate(items)}
        for future in as_completed(futures):
            exc = future.exception()
            yield futures[future], exc if exc is not None else future.result()

    def close(self) -> None:
        """Shut the pool down (cancelling jobs not started)."""
        self._pool.shutdown(wait=True, cancel_futures=True)

    def abort(self) -> None:
        """Terminate the worker processes, then shut the pool down."""
        # Python 3.14 has ProcessPoolExecutor.terminate_workers(); 3.11 only keeps the processes
        # in this attribute
        processes = list(getattr(self._pool, "_processes", {}).values())
        for process in processes:
            process.terminate()
        for process in processes:
            process.join(timeout=5)
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskExecutor:
    """Jobs as Dask futures on a distributed cluster.

    Args:
        scheduler: address of a running scheduler (``tcp://host:8786``), or None to start a
            ``LocalCluster`` of `workers` single-threaded worker processes.
        workers: workers of the local cluster (ignored with a scheduler address).

    Raises:
        CliInputError: Dask distributed is not installed, or the scheduler cannot be reached.
    """

    def __init__(self, *, scheduler: str | None, workers: int) -> None:
        try:
            from distributed import Client, LocalCluster
        except ImportError as exc:
            raise CliInputError("--executor dask", "needs Dask distributed: pip install "
                                "'stancelab[cluster]'") from exc
        self._cluster = None
        self._futures: list[Any] = []
        try:
            if scheduler is None:
                self._cluster = LocalCluster(n_workers=workers, threads_per_worker=1,
                                             processes=True, dashboard_address=None,
                                             silence_logs=logging.ERROR)
                self._client = Client(self._cluster)
            else:
                self._client = Client(scheduler, timeout="10s")
        except OSError as exc:  # distributed's connection errors are OSError subclasses
            self.close()
            raise CliInputError("--scheduler", f"cannot reach the Dask scheduler {scheduler!r}: "
                                f"{exc}") from exc
        except ValueError as exc:  # distributed's address parsing
            self.close()
            raise CliInputError("--scheduler", f"{scheduler!r} is not a Dask scheduler address "
                                f"such as tcp://HOST:8786 ({exc})") from exc

    def map_unordered(self, fn: Callable[[Any], Any], items: Sequence[Any]
                      ) -> Iterator[tuple[int, Any]]:
        """See :class:`BatchExecutor` (one future per item, results in completion order)."""
        from distributed import as_completed as dask_as_completed

        futures = [self._client.submit(fn, item, pure=False) for item in items]
        self._futures = futures
        index_of = {future.key: index for index, future in enumerate(futures)}
        for future in dask_as_completed(futures):
            try:
                yield index_of[future.key], future.result()
            except Exception as exc:  # a lost worker or a failed task: that scene fails
                yield index_of[future.key], exc

    def abort(self) -> None:
        """Cancel every job of the batch, then :meth:`close`."""
        client = getattr(self, "_client", None)
        if client is not None and self._futures:
            client.cancel(self._futures, force=True)
        self.close()

    def close(self) -> None:
        """Close the client, and the local cluster when this executor started one."""
        client = getattr(self, "_client", None)
        if client is not None:
            client.close()
        if self._cluster is not None:
            self._cluster.close()


def check_executor_options(name: ExecutorName, *, workers: int, scheduler: str | None) -> None:
    """Check the options of :func:`make_executor` without starting anything.

    Raises:
        CliInputError: `workers` < 1, a scheduler address without the Dask executor, or one
            that is not an address.
    """
    if workers < 1:
        raise CliInputError("--workers", f"must be >= 1, got {workers}")
    if name != "dask" and scheduler is not None:
        raise CliInputError("--scheduler", "needs --executor dask")
    if scheduler is not None:
        _check_scheduler_address(scheduler)


def _check_scheduler_address(address: str) -> None:
    """Refuse a malformed Dask address before anything starts (no connection is made)."""
    try:
        from distributed.comm.addressing import parse_address, parse_host_port
    except ImportError:
        return  # DaskExecutor reports the missing extra
    try:
        scheme, location = parse_address(address)
        if scheme in ("tcp", "tls"):
            parse_host_port(location)
    except ValueError as exc:  # distributed's address parsing
        raise CliInputError("--scheduler", f"{address!r} is not a Dask scheduler address such "
                            f"as tcp://HOST:8786 ({exc})") from exc


def make_executor(name: ExecutorName, *, workers: int, scheduler: str | None) -> BatchExecutor:
    """Return the executor `name` ("local" or "dask") for `workers` workers.

    Raises:
        CliInputError: see :func:`check_executor_options`; or Dask is unavailable.
    """
    check_executor_options(name, workers=workers, scheduler=scheduler)
    if name == "dask":
        return DaskExecutor(scheduler=scheduler, workers=workers)
    return InlineExecutor() if workers == 1 else ProcessExecutor(workers)
