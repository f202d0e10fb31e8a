"""`stancelab scenes`: the library listing, one scene's YAML, the robots."""

from __future__ import annotations

import json

from scenes import list_library

REQUIRED = {"flat-double-support", "hand-on-wall", "lift-box", "knees-confined-space",
            "ridge-fig-3-3", "ladder-hands-on-rungs", "stairs-with-handrail", "tilted-feet",
            "push-table", "one-foot-and-hand", "toe-off", "infeasible-slope", "table-push-g1"}


def test_lists_every_library_scene(run_cli):
    """The text listing names every scene; --json gives name, description, source for each."""
    text = run_cli("scenes")
    assert text.exit_code == 0
    for name in REQUIRED:
        assert name in text.stdout
    document = json.loads(run_cli("scenes", "--json").stdout)
    names = [s["name"] for s in document["scenes"]]
    assert names == [e.name for e in list_library()] and REQUIRED <= set(names)
    assert all(s["description"] and s["source"] for s in document["scenes"])


def test_prints_one_scene_as_yaml(run_cli):
    """`stancelab scenes hand-on-wall` prints that file unchanged (a template)."""
    result = run_cli("scenes", "hand-on-wall")
    entry = next(e for e in list_library() if e.name == "hand-on-wall")
    assert result.exit_code == 0 and result.stdout == entry.file.read_text()


def test_unknown_scene_name_exits_2(run_cli):
    """An unknown name lists the built-in names, exit 2."""
    result = run_cli("scenes", "moonwalk")
    assert result.exit_code == 2
    assert result.stderr.startswith("error: moonwalk: no built-in scene of that name; built-in "
                                    "scenes are flat-double-support, hand-on-strut, hand-on-wall,")


def test_robots_lists_masses(run_cli):
    """--robots --json gives each built-in robot's summed mass (G1: 33.34 kg)."""
    document = json.loads(run_cli("scenes", "--robots", "--json").stdout)
    masses = {r["name"]: r["mass"] for r in document["robots"]}
    assert abs(masses["g1"] - 33.341142) < 1e-9 and set(masses) >= {"apollo", "h1", "t1"}


def test_exit_101_on_an_internal_error(run_cli, monkeypatch):
    """A bug in the listing exits 101."""
    import scenes as scenes_module  # the command imports list_library when it runs

    monkeypatch.setattr(scenes_module, "list_library", lambda: [None])
    assert run_cli("scenes").exit_code == 101
