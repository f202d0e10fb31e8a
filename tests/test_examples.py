"""Every script in examples/ runs and prints what it promises (numbers checked)."""

from __future__ import annotations

import subprocess
import sys
import urllib.request

from tests.conftest import REPO

EXAMPLES = REPO / "examples"


def _run(name: str, *args: str, timeout: float = 300.0) -> str:
    result = subprocess.run([sys.executable, str(EXAMPLES / name), *args], cwd=REPO,
                            capture_output=True, text=True, timeout=timeout, check=False)
    assert result.returncode == 0, result.stderr
    return result.stdout


def test_every_example_has_a_test() -> None:
    """The numbered scripts are the six this file runs."""
    assert sorted(p.name for p in EXAMPLES.glob("*.py")) == sorted(TESTED)


def test_01_scene_polygon() -> None:
    """hand-on-wall: a 7-vertex polygon; its CoM 5 cm inside, feasible."""
    out = _run("01_scene_polygon.py")
    assert "hand-on-wall: 7 vertices" in out
    assert "CoM margin +0.0500 m: feasible" in out


def test_02_custom_stance() -> None:
    """Feet and a hand on a wall: feasible between the feet, infeasible 0.5 m ahead."""
    out = _run("02_custom_stance.py")
    assert "CoM (0.02, -0.05, 0.9): feasible" in out
    assert "CoM (0.5, 0.0, 0.9): infeasible" in out


def test_03_convert_cdd(tmp_path) -> None:
    """The cube [-1, 1]^3 has the 8 vertices (+-1, +-1, +-1)."""
    source = tmp_path / "cube.ine"
    target = tmp_path / "cube.ext"
    source.write_text("H-representation\nbegin\n 6 4 integer\n 1 1 0 0\n 1 -1 0 0\n 1 0 1 0\n"
                      " 1 0 -1 0\n 1 0 0 1\n 1 0 0 -1\nend\n")
    assert "8 vertices" in _run("03_convert_cdd.py", str(source), str(target))
    rows = target.read_text().split("begin\n")[1].split("end")[0].splitlines()[1:]
    points = {tuple(float(v) for v in row.split()[1:]) for row in rows}
    assert points == {(x, y, z) for x in (-1.0, 1.0) for y in (-1.0, 1.0) for z in (-1.0, 1.0)}


def test_04_validate_and_plot(tmp_path) -> None:
    """0.5 s on flat feet passes and the plot is written."""
    figure = tmp_path / "validation.png"
    out = _run("04_validate_and_plot.py", str(figure), "0.5")
    assert "flat-double-support on g1: passed" in out
    assert figure.read_bytes().startswith(b"\x89PNG")


def test_05_report_on_a_folder(tmp_path) -> None:
    """Two scenes reported: flat feet feasible, leaning too far infeasible."""
    out = _run("05_report_on_a_folder.py", str(tmp_path / "example"))
    assert "flat-double-support: feasible" in out and "lean-too-far: infeasible" in out
    assert (tmp_path / "example" / "report" / "index.html").is_file()


def test_06_web_app() -> None:
    """The app serves its page on the printed URL, then stops by itself."""
    process = subprocess.Popen([sys.executable, str(EXAMPLES / "06_web_app.py"),
                                "flat-double-support", "20"], cwd=REPO, text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    try:
        line = ""
        while not line.startswith("open "):
            line = process.stdout.readline()
            assert line, "the example exited before printing its URL"
        with urllib.request.urlopen(line.split()[1], timeout=30) as response:  # noqa: S310
            assert response.status == 200 and b"<html" in response.read().lower()
    finally:
        process.terminate()
        process.wait(timeout=30)


TESTED = [f"{name.removeprefix('test_')}.py" for name in list(globals())
          if name.startswith("test_") and name[5:7].isdigit()]
