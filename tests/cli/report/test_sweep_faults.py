"""Hostile swept files: each is one failed row with its one-line error, the batch goes on.

A swept file is read like any scene file (duplicate keys refused, ``3e1`` is a number, the
limits of scenes.input_limits), and the variant count is capped before anything is expanded.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from cli.report.sweeps import MAX_VARIANTS, load_variants
from scenes.exceptions import SceneError
from scenes.library import library_path
from tests.cli.bounded import run_bounded

SCENE = library_path("lean-too-far").read_text()
SWEEP = "sweep:\n  friction: {values: [0.3, 0.9]}\n"

# (id, file text, exact message after "<file>: ")
BAD = [
    ("list_as_key", SCENE + SWEEP + "? [a, b]\n: 1\n", "a key must be a name, not a list"),
    ("deep", SCENE + "sweep:\n  friction: {values: " + "[" * 200 + "]" * 200 + "}\n",
     "nested more than 32 levels deep"),
    ("steps_5000", SCENE + "sweep:\n  friction: {from: 0.3, to: 0.9, steps: 5000}\n",
     f"sweep.friction.steps: must be at most {MAX_VARIANTS}, got 5000"),
    ("steps_1e8", SCENE + "sweep:\n  friction: {from: 0.3, to: 0.9, steps: 100000000}\n",
     "sweep.friction.steps: must be at most 1e+07 in magnitude (the documented limit), got "
     "1e+08"),
    ("steps_float", SCENE + "sweep:\n  friction: {from: 0.3, to: 0.9, steps: 2.5}\n",
     "sweep.friction.steps: must be an integer >= 2, got 2.5"),
    ("product", SCENE + "sweep:\n  friction: {from: 0.3, to: 0.9, steps: 1000}\n"
     "  mass: {from: 30.0, to: 40.0, steps: 1000}\n",
     f"sweep: expands into 1000000 variants, more than {MAX_VARIANTS}"),
    ("value_bomb", SCENE + "bomb: &b [" + ", ".join(["1.0"] * 400) + "]\n"
     "bombs: &c [" + ", ".join(["*b"] * 400) + "]\n" + "sweep:\n  friction: {values: *b}\n",
     "holds more than 100000 values (each use of a YAML alias counts again)"),
    ("duplicate_key", SCENE + SWEEP + "sweep:\n  mass: {values: [30.0]}\n",
     "duplicate key 'sweep'"),
]


@pytest.mark.parametrize(("case_id", "text", "message"), BAD, ids=[b[0] for b in BAD])
def test_bad_swept_file_is_one_error(tmp_path: Path, case_id, text, message):
    path = tmp_path / f"{case_id}.yaml"
    path.write_text(text)
    with pytest.raises(SceneError) as info:
        load_variants(path)
    assert str(info.value).startswith(f"{path}: ")
    assert message in str(info.value)
    assert "\n" not in str(info.value)


def test_yaml_12_numbers_are_numbers_in_a_swept_file(tmp_path: Path):
    """``mass: 3e1`` is 30 kg in a swept file as in any scene file."""
    path = tmp_path / "lean.yaml"
    path.write_text(SCENE.replace("robot: g1\n", "mass: 3e1\n", 1) + SWEEP)
    variants = load_variants(path)
    assert [v.scene.mass for v in variants] == [30.0, 30.0]
    assert [v.parameters for v in variants] == [{"friction": 0.3}, {"friction": 0.9}]


def test_a_batch_of_hostile_sweeps_survives_in_bounded_memory(tmp_path: Path):
    """All the bad files and one good scene in one report: a failed row each, the good one ok,
    exit 1, in the runner's memory and CPU budget (steps 1e8 took 3 GiB before)."""
    for case_id, text, _ in BAD:
        (tmp_path / f"{case_id}.yaml").write_text(text)
    out = tmp_path.parent / f"{tmp_path.name}-out"
    [result] = run_bounded([["report", str(tmp_path), "toe-off", "-o", str(out),
                             "--no-images", "--no-robustness", "--workers", "1"]], cpu_s=30)
    assert result["exit_code"] == 1, result
    records = json.loads((out / "results.json").read_text())["scenes"]
    status = {r["id"]: r["status"] for r in records}
    assert status == {**{case_id: "failed" for case_id, _, _ in BAD}, "toe_off": "ok"}
    assert "Traceback" not in result["stderr"]
