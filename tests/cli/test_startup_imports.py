"""Which modules each command imports (lazy imports keep `--help` and `check` light).

Each case runs the command in a fresh interpreter (a subprocess: this test process has imported
everything already) and reads ``sys.modules`` after it; no wall-clock timing is asserted.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.conftest import REPO

_PROBE = """
import json, sys
from cli.main import app
try:
    app(sys.argv[1:], prog_name="stancelab")
except SystemExit:
    pass
print(json.dumps(sorted({name.split(".")[0] for name in sys.modules})), file=sys.stderr)
"""

# the simulation and plotting stacks: only validate, web, polygon and report may load them
HEAVY = {"balance", "mujoco", "pinocchio", "cvxpy", "matplotlib", "viser", "trimesh", "av",
         "web", "scipy", "osqp", "distributed"}


def _imported(*args: str) -> set[str]:
    done = subprocess.run([sys.executable, "-c", _PROBE, *args], cwd=REPO, capture_output=True,
                          text=True, timeout=120, env={"PATH": "/usr/bin:/bin", "NO_COLOR": "1"},
                          check=False)
    return set(json.loads(done.stderr.strip().splitlines()[-1]))


def test_help_imports_typer_and_the_standard_library_only():
    """`stancelab --help` loads no numpy, no scene code, no Rich and nothing heavy."""
    modules = _imported("--help")
    assert "typer" in modules
    assert not modules & (HEAVY | {"numpy", "scenes", "pydantic", "yaml", "rich", "highspy",
                                    "clarabel"})


@pytest.mark.parametrize("args", [("check", "toe-off"), ("check", "hand-on-wall", "--json"),
                                  ("check", "toe-off", "--method", "bretl")])
def test_check_imports_the_geometry_and_its_solvers_only(args):
    """`stancelab check` loads numpy, highspy, Clarabel and the scene code; nothing heavy."""
    modules = _imported(*args)
    assert {"numpy", "highspy", "clarabel", "scenes", "feasibility"} <= modules
    # a scene naming a robot is checked against the robot's soles (its profile: data only)
    assert not modules & (HEAVY - {"balance"}), sorted(modules & HEAVY)


def test_check_of_a_robot_scene_reads_only_the_robot_profile():
    """The soles come from balance's robot profile; nothing of the dynamics or the simulator."""
    code = ("import json, sys; from cli.main import app\n"
            "try:\n    app(['check', 'toe-off'], prog_name='stancelab')\n"
            "except SystemExit:\n    pass\n"
            "print(json.dumps(sorted(m for m in sys.modules if m.startswith('balance'))), "
            "file=sys.stderr)")
    done = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True,
                          timeout=120, env={"PATH": "/usr/bin:/bin", "NO_COLOR": "1"},
                          check=False)
    loaded = json.loads(done.stderr.strip().splitlines()[-1])
    allowed = ("balance", "balance.exceptions", "balance.robots", "balance.control",
               "balance.control.gains")
    assert "balance.robots.soles" in loaded
    assert all(m in allowed or m.startswith("balance.robots.") for m in loaded), loaded
    assert not {"balance.dynamics", "balance.sim", "balance.validate"} & set(loaded)


def test_convert_and_scenes_import_nothing_heavy(tmp_path):
    """`stancelab scenes` and `stancelab convert` need neither the simulator nor plots."""
    assert not _imported("scenes") & HEAVY
    square = tmp_path / "square.ine"
    square.write_text("H-representation\nbegin\n4 3 real\n1 1 0\n1 -1 0\n1 0 1\n1 0 -1\n"
                      "end\n", encoding="utf-8")
    assert not _imported("convert", str(square)) & HEAVY


def test_the_probe_sees_lazy_imports_when_a_command_needs_them(tmp_path):
    """`stancelab polygon` draws with matplotlib: the probe reports it (so it can fail)."""
    assert "matplotlib" in _imported("polygon", "toe-off", "-o", str(tmp_path / "p.svg"))
