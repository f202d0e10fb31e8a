"""`python -m web SCENE [--port P] [--host H] [--save-dir D] [--graphics G] ...`: serve the app.

This is what `stancelab web` runs in a child process: cli/ and web/ are sibling top layers and
neither imports the other (tests/test_layering.py). The child dies with its parent (Linux
``PR_SET_PDEATHSIG``), stops cleanly on SIGTERM and Ctrl-C (the port is freed), and every
failure it can name is one stderr line and exit 2.
"""

from __future__ import annotations

import argparse
import ctypes
import os
import signal
import sys
import threading

from feasibility.exceptions import StancelabError
from web.app import run_app
from web.settings import ServerSettings

_PR_SET_PDEATHSIG = 1


def die_with_parent() -> None:
    """Ask Linux to send SIGTERM when the parent exits (no-op where prctl is missing)."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
    except (OSError, AttributeError):  # not Linux: the parent's SIGTERM handler still applies
        return


def main(argv: list[str] | None = None) -> int:
    """Parse the options, serve until Ctrl-C / SIGTERM; a StancelabError is one line, exit 2."""
    parser = argparse.ArgumentParser(prog="stancelab web", description=__doc__)
    parser.add_argument("scene", nargs="?", default="flat_double_support")
    parser.add_argument("--port", type=int, default=8080)
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--save-dir", default=None)
    parser.add_argument("--graphics", default="auto")
    parser.add_argument("--parent", type=int, default=None)
    parser.add_argument("--no-robustness", dest="robustness", action="store_false")
    parser.add_argument("--no-robot", dest="robot", action="store_false")
    args = parser.parse_args(argv)
    die_with_parent()
    if args.parent is not None and os.getppid() != args.parent:
        return 0  # the parent is gone already
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    try:
        settings = ServerSettings(host=args.host, port=args.port, robustness=args.robustness,
                                  show_robot=args.robot, save_dir=args.save_dir,
                                  graphics=args.graphics)
        run_app(args.scene, settings=settings, stop=stop)
    except StancelabError as exc:
        print(f"error: {exc}", file=sys.stderr)  # noqa: T201
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
