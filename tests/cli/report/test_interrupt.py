"""Ctrl-C and kill -9 of a running `stancelab report` with two worker processes.

Ctrl-C (SIGINT to the process group, as a terminal sends it): one line, exit 130, no traceback,
the workers stopped. kill -9 of the parent: the workers die with it, and the folder it leaves is
accepted by the rerun. The workers are found through /proc (Linux); a worker is ready once it
ignores SIGINT (its initializer ran). Waits are bounded; nothing asserts a speed.
"""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.cli.conftest import CLI_ENV
from tests.conftest import REPO

pytestmark = pytest.mark.skipif(not Path("/proc/self/status").is_file(), reason="needs /proc")

_LONG = ("toe-off", "lean-too-far", "--validate", "--duration", "60", "--no-images",
         "--workers", "2")


def _children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry.name))
    return found


def _ignores_sigint(pid: int) -> bool:
    try:
        status = Path(f"/proc/{pid}/status").read_text()
    except OSError:
        return False
    mask = int(re.search(r"^SigIgn:\s*([0-9a-f]+)", status, re.M).group(1), 16)
    return bool(mask & (1 << (signal.SIGINT - 1)))


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _wait(condition, *, timeout: float) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.2)
    return condition()


def _start_report(out: Path) -> tuple[subprocess.Popen, list[int]]:
    """Start the long report; return it and its two ready workers."""
    env = {k: v for k, v in {**os.environ, **CLI_ENV}.items() if v is not None}
    # The child gets SIGINT as from a terminal (default): an ignored SIGINT is inherited across
    # exec, a handled one is reset, and something earlier in this process may have ignored it.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    process = subprocess.Popen([sys.executable, "-m", "cli.main", "report", *_LONG, "-o",
                                str(out)], cwd=REPO, env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, start_new_session=True)

    def ready() -> bool:
        return len([p for p in _children(process.pid) if _ignores_sigint(p)]) >= 2

    if not _wait(ready, timeout=240):
        process.kill()
        pytest.fail(f"the workers did not start: {process.communicate()}")
    time.sleep(1.0)  # the parent binding follows the signal disposition in the initializer
    return process, [p for p in _children(process.pid) if _ignores_sigint(p)]


def test_ctrl_c_prints_one_line_exits_130_and_stops_the_workers(tmp_path):
    process, workers = _start_report(tmp_path / "out")
    os.killpg(process.pid, signal.SIGINT)
    try:
        stdout, stderr = process.communicate(timeout=120)
    finally:
        process.kill()
    assert process.returncode == 130, stderr
    assert "Traceback" not in stderr
    errors = [line for line in stderr.splitlines() if "error:" in line]
    assert len(errors) == 1
    assert re.fullmatch(
        r"error: interrupted after 0 scenes; the workers are stopped, finished scenes are kept "
        rf"in {re.escape(str(tmp_path / 'out'))}: rerun the same command to resume",
        errors[0]), errors
    # the parent joined them; on a loaded machine the kernel may take a moment to reap the last
    assert _wait(lambda: not [p for p in workers if _alive(p)], timeout=30), workers


def test_kill_9_takes_the_workers_along_and_the_rerun_accepts_the_folder(tmp_path):
    from typer.testing import CliRunner

    from cli.main import app

    out = tmp_path / "out"
    process, workers = _start_report(out)
    process.kill()
    process.communicate(timeout=60)
    assert _wait(lambda: not [p for p in workers if _alive(p)], timeout=30), workers
    result = CliRunner().invoke(app, ["report", "toe-off", "-o", str(out), "--no-images",
                                      "--no-robustness", "--workers", "1"], env=CLI_ENV)
    assert result.exit_code == 0, result.output
    assert (out / "results.json").is_file()
