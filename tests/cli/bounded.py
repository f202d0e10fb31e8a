"""Run many `stancelab` commands in one child process with bounded memory and CPU time.

:func:`run_bounded` starts ``python -m tests.cli.bounded`` under ``RLIMIT_AS`` (address space)
and gives each command its own CPU-time budget (``RLIMIT_CPU`` raised per case, SIGXCPU turned
into an exception): a command that hangs or eats memory fails its case, never the machine. The
imports are paid once for the whole table. Each result has the exit code, stdout, stderr and
whether the case ran out of its budget. No wall-clock time is asserted anywhere.
"""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

from tests.cli.conftest import CLI_ENV
from tests.conftest import REPO

MEMORY_MB = 1536
"""Address space of the child (the imports of the CLI take about 500 MB of it)."""
CASE_CPU_S = 10
"""CPU seconds each command may use (the faults fixed here took minutes before)."""


def _limits(megabytes: int, file_size: int | None) -> None:
    limit = megabytes * 1024 * 1024
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    if file_size is not None:  # writes past it fail with EFBIG, like ENOSPC on a full disk
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (file_size, file_size))


def run_bounded(cases: list[list[str]], *, memory_mb: int = MEMORY_MB,
                cpu_s: int = CASE_CPU_S, file_size: int | None = None,
                cwd: Path | None = None) -> list[dict[str, Any]]:
    """Run each argument list as ``stancelab ARGS`` in one child; return their results.

    `file_size` [bytes] caps every file the child writes (a full disk).
    """
    env = {k: v for k, v in {**os.environ, **CLI_ENV}.items() if v is not None}
    env["PYTHONPATH"] = str(REPO)
    child = subprocess.run(
        [sys.executable, "-m", "tests.cli.bounded", str(cpu_s)],
        input=json.dumps(cases), capture_output=True, text=True, env=env, cwd=cwd or REPO,
        preexec_fn=lambda: _limits(memory_mb, file_size), timeout=120 + 30 * len(cases),
        check=False)
    if child.returncode != 0:
        raise AssertionError(f"the bounded runner died ({child.returncode}): {child.stderr}")
    return json.loads(child.stdout)


class _OutOfTime(BaseException):  # not an Exception: passes stancelab's handlers
    pass


def _on_sigxcpu(signum: int, frame: Any) -> None:
    raise _OutOfTime


def _main() -> None:
    import warnings

    from typer.testing import CliRunner

    from cli.main import app

    cpu_s = int(sys.argv[1])
    cases = json.loads(sys.stdin.read())
    signal.signal(signal.SIGXCPU, _on_sigxcpu)
    warnings.simplefilter("default")  # a warning is printed (and seen) as a user would see it
    results = []
    for args in cases:
        used = resource.getrusage(resource.RUSAGE_SELF)
        spent = int(used.ru_utime + used.ru_stime) + 1
        resource.setrlimit(resource.RLIMIT_CPU, (spent + cpu_s, resource.RLIM_INFINITY))
        try:
            result = CliRunner().invoke(app, args, env=CLI_ENV, catch_exceptions=True)
            record = {"exit_code": result.exit_code, "stdout": result.stdout,
                      "stderr": result.stderr, "out_of_time": False,
                      "exception": repr(result.exception)
                      if result.exception and not isinstance(result.exception, SystemExit)
                      else None}
        except _OutOfTime:
            record = {"exit_code": None, "stdout": "", "stderr": "", "out_of_time": True,
                      "exception": None}
        results.append(record)
    resource.setrlimit(resource.RLIMIT_CPU, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))
    sys.stdout.write(json.dumps(results))


if __name__ == "__main__":
    _main()
