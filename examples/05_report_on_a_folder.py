"""Run `stancelab report` on a folder of scenes (here: two built-in scenes copied into one).

Run: .venv/bin/python examples/05_report_on_a_folder.py [OUT_DIR]
(default: report-example/; open OUT_DIR/index.html in a browser.)
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

from cli.main import app
from scenes.library import library_path


def main(argv: list[str]) -> None:
    """Copy two library scenes into OUT_DIR/scenes-in, report on them, print the verdicts."""
    out = Path(argv[0] if argv else "report-example")
    folder = out / "scenes-in"
    folder.mkdir(parents=True, exist_ok=True)
    for name in ("flat-double-support", "lean-too-far"):
        shutil.copy(library_path(name), folder)
    report = out / "report"
    app(["report", str(folder), "-o", str(report), "--no-images", "--workers", "1",
         "--no-robustness"], standalone_mode=False)
    for record in json.loads((report / "results.json").read_text())["scenes"]:
        print(f"{record['scene']}: {record['check']['verdict']}")
    print(f"open {report / 'index.html'}")


if __name__ == "__main__":
    main(sys.argv[1:])
