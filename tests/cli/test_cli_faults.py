"""Bad options, devices and full disks across the commands: one exact line, exit 2, nothing left.

Run in bounded children (tests/cli/bounded.py); a full disk is a file-size limit (RLIMIT_FSIZE,
SIGXFSZ ignored: writes fail with EFBIG as they fail with ENOSPC on a full disk) or /dev/full.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from tests.cli.bounded import run_bounded
from tests.conftest import CDD_DIR

CUBE = str(CDD_DIR / "examples-ine3d_cube3.ine")
HAS_DEV_FULL = Path("/dev/full").exists()

# (id, arguments, exact stderr)
CASES = [
    ("missing_argument", ["check"],
     "error: stancelab check: Missing argument 'scene' (see 'stancelab check -h')\n"),
    ("unknown_option", ["check", "toe-off", "--bogus"],
     "error: stancelab check: No such option: --bogus (see 'stancelab check -h')\n"),
    ("unknown_command", ["nosuch"],
     "error: stancelab: No such command 'nosuch' (see 'stancelab -h')\n"),
    ("unknown_top_option", ["--bogus"],
     "error: stancelab: No such option: --bogus (see 'stancelab -h')\n"),
    ("bad_method", ["check", "toe-off", "--method", "nope"],
     "error: --method: must be one of slice, ray_shooting, lp, got 'nope'\n"),
    ("bad_float", ["validate", "toe-off", "--duration", "soon"],
     "error: stancelab validate: Invalid value for '--duration': Input should be a valid "
     "number, unable to parse string as a number (see 'stancelab validate -h')\n"),
    ("validate_duration_inf", ["validate", "toe-off", "--duration", "inf"],
     "error: duration must be > 0 and at most 3600 s (simulated), got inf\n"),
    ("validate_push_nan_start", ["validate", "toe-off", "--push", "torso_link@nan:0,4,0"],
     "error: push start must be a finite number >= 0, got nan\n"),
    ("validate_push_nan_duration", ["validate", "toe-off", "--push", "torso_link@1:0,4,0/nan"],
     "error: push duration must be a finite number > 0, got nan\n"),
    ("report_duration_inf", ["report", "toe-off", "-o", "{tmp}/r1", "--duration", "inf"],
     "error: --duration: must be > 0 and at most 3600 s, got inf\n"),
    ("report_scheduler_garbage", ["report", "toe-off", "-o", "{tmp}/r2", "--executor", "dask",
                                  "--scheduler", "garbage"],
     "error: --scheduler: 'garbage' is not a Dask scheduler address such as tcp://HOST:8786 "
     "(missing port number in address 'garbage')\n"),
    ("report_workers_0", ["report", "toe-off", "-o", "{tmp}/r3", "--workers", "0"],
     "error: --workers: must be >= 1, got 0\n"),
    ("convert_dev_zero", ["convert", "/dev/zero"],
     "error: /dev/zero: is not a regular file (a device, FIFO or socket); give a cddlib file\n"),
]
DEVICE_CASES = [
    ("convert_dev_full", ["convert", CUBE, "-o", "/dev/full"],
     "error: /dev/full: cannot be written: No space left on device\n"),
    ("schema_dev_full", ["schema", "-o", "/dev/full"],
     "error: /dev/full: cannot be written: No space left on device\n"),
    ("polygon_dev_full", ["polygon", "toe-off", "-o", "/dev/full"],
     "error: /dev/full: cannot be written: No space left on device\n"),
]


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory) -> dict[str, dict]:
    tmp = tmp_path_factory.mktemp("faults")
    cases = CASES + (DEVICE_CASES if HAS_DEV_FULL else [])
    results = run_bounded([[a.format(tmp=tmp) for a in args] for _, args, _ in cases])
    return {case_id: {**result, "tmp": tmp}
            for (case_id, _, _), result in zip(cases, results, strict=True)}


@pytest.mark.parametrize(("case_id", "stderr"), [(c[0], c[2]) for c in CASES + DEVICE_CASES],
                         ids=[c[0] for c in CASES + DEVICE_CASES])
def test_bad_option_or_target_gives_one_line_and_exit_2(outcomes, case_id, stderr):
    if case_id not in outcomes:
        pytest.skip("no /dev/full here")
    result = outcomes[case_id]
    assert not result["out_of_time"] and result["exception"] is None
    assert result["stderr"] == stderr
    assert result["exit_code"] == 2


def test_refused_reports_create_no_folder(outcomes):
    """The report's option errors come before the output folder is made."""
    tmp = outcomes["report_duration_inf"]["tmp"]
    assert not any((tmp / name).exists() for name in ("r1", "r2", "r3"))


@pytest.mark.skipif(not Path("/dev/null").exists(), reason="no /dev/null")
def test_a_character_device_is_written_not_replaced(tmp_path):
    """-o /dev/null: written (exit 0, no --force needed), and still a character device."""
    results = run_bounded([["convert", CUBE, "-o", "/dev/null"], ["schema", "-o", "/dev/null"]])
    assert [r["exit_code"] for r in results] == [0, 0], results
    assert [r["stderr"] for r in results] == ["wrote /dev/null\n"] * 2
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


def test_a_full_disk_leaves_no_file_and_one_line(tmp_path):
    """A write that fails midway (file size limit: EFBIG): one line, exit 2, no partial file,
    no leftover temporary file; for a report, the error names the cache entry."""
    figure, out = tmp_path / "p.svg", tmp_path / "report"
    results = run_bounded([["polygon", "toe-off", "-o", str(figure)],
                           ["report", "toe-off", "-o", str(out), "--no-images",
                            "--no-robustness", "--workers", "1"]], file_size=2000)
    polygon, report = results
    assert polygon["stderr"] == f"error: {figure}: cannot be written: File too large\n"
    assert polygon["exit_code"] == 2
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report"]
    assert report["exit_code"] == 2 and report["exception"] is None
    last = report["stderr"].splitlines()[-1]
    assert last.startswith(f"error: {out / '.cache'}/") and last.endswith(
        ".json: cannot be written: File too large")
    assert "Traceback" not in report["stderr"]
    assert not [p for p in (out / ".cache").iterdir() if p.name.endswith(".tmp")]
