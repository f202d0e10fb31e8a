"""A report worker lives no longer than the process that started it, and leaves Ctrl-C to it.

Run as the pool's initializer in each worker: SIGINT is ignored (the terminal sends Ctrl-C to
the whole process group; the parent alone handles it and stops the workers), and the worker is
bound to its parent: on Linux the kernel sends it SIGKILL when the parent dies
(``prctl(PR_SET_PDEATHSIG)``), elsewhere a daemon thread polls the parent's pid. So a
``kill -9`` of ``stancelab report`` leaves no worker behind.
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
import time

__all__ = ["bind_to_parent"]

_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>
_POLL_S = 0.5


def _watch_parent(parent_pid: int) -> None:
    while os.getppid() == parent_pid:
        time.sleep(_POLL_S)
    os._exit(1)


def _kill_with_parent() -> bool:
    """Ask Linux to SIGKILL this process when its parent dies; False where unavailable."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
    except OSError:
        return False
    return bool(libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) == 0)


def bind_to_parent(parent_pid: int) -> None:
    """Ignore SIGINT and die with the process `parent_pid` (a pool initializer)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if not _kill_with_parent():
        threading.Thread(target=_watch_parent, args=(parent_pid,), daemon=True).start()
    if os.getppid() != parent_pid:  # the parent died before the binding took effect
        os._exit(1)
