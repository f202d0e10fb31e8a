"""Validate a stance in MuJoCo under the MCB controller and plot the CoM error and forces.

Run: .venv/bin/python examples/04_validate_and_plot.py [OUT.png] [SECONDS]
(default: validation.png, 1 s simulated on the G1 standing on flat feet.)
"""

from __future__ import annotations

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from balance import ValidationSettings, validate_scene  # noqa: E402
from scenes import load_scene_reference  # noqa: E402


def main(argv: list[str]) -> None:
    """Print the outcome and write the plot [m, N over s]."""
    out = argv[0] if argv else "validation.png"
    seconds = float(argv[1]) if len(argv) > 1 else 1.0
    report = validate_scene(load_scene_reference("flat-double-support"),
                            settings=ValidationSettings(duration=seconds))
    print(f"{report.scene} on {report.robot}: {report.outcome.message}")
    trajectory = report.trajectory
    error = np.linalg.norm(trajectory.com - trajectory.com_target, axis=1)
    figure, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(6, 5))
    top.plot(trajectory.time, 1e3 * error)
    top.set_ylabel("CoM error [mm]")
    for k, name in enumerate(trajectory.support_names):
        normal = trajectory.normals[k]
        bottom.plot(trajectory.time, trajectory.measured[:, k, :3] @ normal, label=name)
    bottom.set_ylabel("normal force [N]")
    bottom.set_xlabel("time [s]")
    bottom.legend()
    figure.savefig(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1:])
