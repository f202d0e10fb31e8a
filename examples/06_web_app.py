"""Start the browser app on a scene (drag contacts, edit fields, validate in simulation).

Run: .venv/bin/python examples/06_web_app.py [SCENE] [SECONDS]
(default: hand-on-wall, served until Ctrl-C; with SECONDS it stops by itself.)
"""

from __future__ import annotations

import sys
import time

from web.app import start_app
from web.settings import ServerSettings


def main(argv: list[str]) -> None:
    """Serve on 127.0.0.1 (a free port) and print the URL."""
    scene = argv[0] if argv else "hand-on-wall"
    seconds = float(argv[1]) if len(argv) > 1 else float("inf")
    app = start_app(scene, settings=ServerSettings(port=0, show_robot=False))
    print(f"open {app.url}", flush=True)
    start = time.monotonic()
    try:
        while time.monotonic() - start < seconds:
            time.sleep(0.1)
    except KeyboardInterrupt:
        pass
    finally:
        app.stop()


if __name__ == "__main__":
    main(sys.argv[1:])
