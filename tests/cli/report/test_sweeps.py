"""Sweeps: a ``sweep:`` key expands a scene file into variants with the swept values set."""

from __future__ import annotations

from pathlib import Path

import pytest

from cli.report.sweeps import expand_sweep, load_variants
from scenes.exceptions import SceneError
from scenes.library import library_path

BASE = {"name": "s", "mass": 10.0, "expect": "feasible",
        "contacts": [{"name": "a", "friction": 0.5}, {"name": "b", "friction": 0.5}]}


def test_friction_range_is_evenly_spaced_and_set_on_every_contact():
    """friction from 0.3 to 0.9 in 4 steps gives 0.3, 0.5, 0.7, 0.9 on both contacts, no expect."""
    variants = expand_sweep(BASE, {"friction": {"from": 0.3, "to": 0.9, "steps": 4}}, file="f")
    assert [p["friction"] for _, p in variants] == pytest.approx([0.3, 0.5, 0.7, 0.9])
    for document, parameters in variants:
        assert [c["friction"] for c in document["contacts"]] == [parameters["friction"]] * 2
        assert "expect" not in document
    assert BASE["contacts"][0]["friction"] == 0.5  # the input document is not modified


def test_com_line_and_product_of_two_parameters():
    """A CoM line of 3 points times 2 masses gives 6 variants in row-major order."""
    variants = expand_sweep(BASE, {"com": {"from": [0, 0, 0.7], "to": [0.2, 0, 0.7], "steps": 3},
                                   "mass": {"values": [20.0, 30.0]}}, file="f")
    assert len(variants) == 6
    assert [p["com"][0] for _, p in variants] == pytest.approx([0, 0, 0.1, 0.1, 0.2, 0.2])
    assert [d["mass"] for d, _ in variants] == [20.0, 30.0] * 3
    assert variants[3][0]["com"] == pytest.approx([0.1, 0.0, 0.7])


@pytest.mark.parametrize(("sweep", "message"), [
    ({"gravity": {"values": [1.0]}},
     "f: sweep.gravity: is not a sweepable parameter; choose from com, friction, mass"),
    ({"friction": {"from": 0.3, "to": 0.9, "steps": 1}},
     "f: sweep.friction.steps: must be an integer >= 2, got 1"),
    ({"com": {"values": [[0.0, 0.1]]}},
     "f: sweep.com.values[0]: must be a list of 3 numbers, got [0.0, 0.1]"),
    ({"friction": {"from": 0.3}},
     "f: sweep.friction: must have either 'values' or all of 'from', 'to', 'steps', got keys "
     "['from']"),
    ({"mass": {"values": list(range(1, 40))}, "friction": {"values": list(range(1, 40))}},
     "f: sweep: expands into 1521 variants, more than 1000"),
])
def test_bad_sweeps_name_the_field(sweep, message):
    """A malformed sweep raises SceneError with the exact one-line message naming the field."""
    with pytest.raises(SceneError) as info:
        expand_sweep(BASE, sweep, file="f")
    assert str(info.value) == message


def test_load_variants_of_a_library_scene_with_a_sweep(tmp_path: Path):
    """A library scene plus a 2-point friction sweep loads as 2 named, validated scenes."""
    text = library_path("lean-too-far").read_text()
    path = tmp_path / "swept.yaml"
    path.write_text(text + "sweep:\n  friction: {values: [0.4, 0.8]}\n")
    variants = load_variants(path)
    assert [v.scene.name for v in variants] == ["lean-too-far [friction=0.4]",
                                                "lean-too-far [friction=0.8]"]
    assert [c.friction for c in variants[1].scene.contacts] == [0.8, 0.8]
    assert [v.index for v in variants] == [0, 1]
    assert all(v.scene.expect is None for v in variants)


def test_a_file_without_sweep_is_one_variant():
    """An unswept file is one variant, equal to load_scene's scene, with no parameters."""
    (variant,) = load_variants(library_path("toe-off"))
    assert variant.scene.name == "toe-off" and variant.parameters == {}
