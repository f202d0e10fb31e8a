"""Wall time of `stancelab --help` and `stancelab check SCENE` from a cold interpreter.

Goals (issue 18): `--help` under 0.3 s and `check SCENE` under 1.0 s of wall time for the
library scenes. Each command runs in a fresh process (the installed ``stancelab`` entry point),
`repeats` times interleaved with two baselines measured in the same rounds: ``python -c pass``
(the interpreter and its site hooks) and ``python -c "import numpy"``, so the load of the
moment shows in the baselines too. Reported: the median wall time and the median CPU time
(user + system, from the child's rusage), which a loaded machine inflates less than the wall.
The children may write bytecode caches (``PYTHONDONTWRITEBYTECODE`` is dropped from their
environment), as an installed package has them; a warm-up round is not counted.

Run: .venv/bin/python bench/bench_startup.py
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from bench.goals import goal_line  # noqa: E402

BIN = Path(sys.executable).parent
HELP_GOAL_S = 0.3
CHECK_GOAL_S = 1.0


def _library_names() -> list[str]:
    from scenes import list_library

    return [entry.name for entry in list_library()]


def _timed(command: list[str]) -> tuple[float, float]:
    """(wall [s], user + system CPU [s]) of one run of `command`, output discarded."""
    before = os.times()
    start = time.perf_counter()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    subprocess.run(command, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                   check=False, env={**env, "NO_COLOR": "1"})
    wall = time.perf_counter() - start
    after = os.times()
    cpu = (after.children_user - before.children_user
           + after.children_system - before.children_system)
    return wall, cpu


def run(*, repeats: int = 5, scenes: list[str] | None = None) -> list[dict]:
    """Return one row per command: label, median wall [s], median CPU [s], goal [s] or None."""
    python = [sys.executable, "-c"]
    commands = {"python -c pass": (python + ["pass"], None),
                "python -c 'import numpy'": (python + ["import numpy"], None),
                "stancelab --help": ([str(BIN / "stancelab"), "--help"], HELP_GOAL_S)}
    for name in scenes if scenes is not None else _library_names():
        commands[f"stancelab check {name}"] = ([str(BIN / "stancelab"), "check", name],
                                               CHECK_GOAL_S)
    samples: dict[str, list[tuple[float, float]]] = {label: [] for label in commands}
    for round_ in range(repeats + 1):  # interleaved: every command sees the same load
        for label, (command, _goal) in commands.items():
            timing = _timed(command)
            if round_:  # round 0 warms the bytecode and file caches
                samples[label].append(timing)
    rows = []
    for label, (_command, goal) in commands.items():
        walls, cpus = zip(*samples[label], strict=True)
        rows.append({"command": label, "wall": statistics.median(walls),
                     "cpu": statistics.median(cpus), "goal": goal})
    return rows


def report(rows: list[dict]) -> str:
    """A table of the rows and one goal line each for --help and check."""
    lines = ["Start-up (fresh process per run; median of repeats, interleaved with the "
             "baselines; seconds)",
             f"{'command':40s} {'wall':>6s} {'cpu':>6s}  goal"]
    for r in rows:
        goal = "" if r["goal"] is None else f"< {r['goal']:.1f}"
        lines.append(f"{r['command']:40s} {r['wall']:6.2f} {r['cpu']:6.2f}  {goal}")
    return "\n".join(lines)


def goal_lines(rows: list[dict]) -> list[str]:
    """One line per goal (help, check) with MET / MISSED on the median wall time."""
    help_row = next(r for r in rows if r["command"] == "stancelab --help")
    checks = [r for r in rows if r["command"].startswith("stancelab check")]
    worst = max(checks, key=lambda r: r["wall"])
    base = next(r for r in rows if r["command"] == "python -c pass")
    help_text = (f"start-up, `stancelab --help` < {HELP_GOAL_S} s: {help_row['wall']:.2f} s "
                 f"wall ({help_row['cpu']:.2f} s CPU; `python -c pass` {base['wall']:.2f} s)")
    check_text = (f"start-up, `stancelab check SCENE` < {CHECK_GOAL_S} s on {len(checks)} "
                  f"library scenes: worst {worst['wall']:.2f} s wall "
                  f"({worst['command'].split()[-1]}; {worst['cpu']:.2f} s CPU)")
    return [goal_line(help_text, met=help_row["wall"] < HELP_GOAL_S),
            goal_line(check_text, met=worst["wall"] < CHECK_GOAL_S)]


if __name__ == "__main__":
    table = run()
    print(report(table), *goal_lines(table), sep="\n")
