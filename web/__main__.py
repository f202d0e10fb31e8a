"""`python -m web SCENE [--port P] [--host H] [--no-robustness] [--no-robot]`: serve the app.

This is what `stancelab web` runs in a child process: cli/ and web/ are sibling top layers and
neither imports the other (tests/test_layering.py).
"""

from __future__ import annotations

import argparse
import sys

from feasibility.exceptions import StancelabError
from web.app import run_app
from web.settings import ServerSettings


def main(argv: list[str] | None = None) -> int:
    """Parse the options, serve until Ctrl-C; a StancelabError is one stderr line, exit 2."""
    parser = argparse.ArgumentParser(prog="stancelab web", description=__doc__)
    parser.add_argument("scene", nargs="?", default="flat_double_support")
    parser.add_argument("--port", type=int, default=8080)
    parser.add_argument("--host", default="127.0.0.1")
    parser.add_argument("--no-robustness", dest="robustness", action="store_false")
    parser.add_argument("--no-robot", dest="robot", action="store_false")
    args = parser.parse_args(argv)
    settings = ServerSettings(host=args.host, port=args.port, robustness=args.robustness,
                              show_robot=args.robot)
    try:
        run_app(args.scene, settings=settings)
    except StancelabError as exc:
        print(f"error: {exc}", file=sys.stderr)  # noqa: T201
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
