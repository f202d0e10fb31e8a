"""The built-in library: what it covers, its metadata, and that every verdict is the expected one.

Besides each scene's own verdict, the multi-contact scenes are checked for the property they
illustrate: removing the extra contact (or the loads) makes the same CoM infeasible.
"""

from __future__ import annotations

import dataclasses

import pytest

from feasibility.verdict import Verdict
from scenes import list_library, load_library_scene
from scenes.evaluation import AnalysisOptions, analyse

ENTRIES = list_library()


def test_at_least_twelve_scenes_with_description_and_source():
    """>= 12 scenes, each with a one-line description, a source, and name = file stem."""
    assert len(ENTRIES) >= 12
    for entry in ENTRIES:
        assert entry.description and "\n" not in entry.description
        assert entry.source
        assert entry.name == entry.file.stem.replace("_", "-")
    assert sum(e.expect == "infeasible" for e in ENTRIES) >= 1


@pytest.mark.parametrize("entry", ENTRIES, ids=lambda e: e.name)
def test_verdict_at_the_scene_com_is_the_expected_one(entry):
    """Each scene is feasible or infeasible at its CoM exactly as its `expect` says."""
    scene = load_library_scene(entry.name)
    assert scene.com is not None
    evaluation = analyse(scene, AnalysisOptions(robustness=False))
    assert evaluation.verdict.value == entry.expect


def _without(name: str, contacts: tuple[str, ...] = (), *, loads: bool = False):
    scene = load_library_scene(name)
    kept = tuple(c for c in scene.contacts if c.name not in contacts)
    return dataclasses.replace(scene, contacts=kept, loads=() if loads else scene.loads)


@pytest.mark.parametrize(("name", "removed"), [
    ("hand-on-wall", ("right_hand",)),
    ("knees-confined-space", ("left_knee", "right_knee")),
    ("ladder-hands-on-rungs", ("left_palm", "right_palm")),
    ("one-foot-and-hand", ("right_palm",)),
])
def test_the_extra_contacts_are_needed(name, removed):
    """Without its hand, knee or palm contacts the scene's CoM no longer balances."""
    evaluation = analyse(_without(name, removed), AnalysisOptions(robustness=False))
    assert evaluation.verdict is Verdict.INFEASIBLE


def test_the_push_is_what_lets_the_robot_lean():
    """push-table's CoM is beyond the toes: feasible only with the table pushing back."""
    assert analyse(_without("push-table", loads=True),
                   AnalysisOptions(robustness=False)).verdict is Verdict.INFEASIBLE


def test_neither_ridge_foot_can_stand_alone():
    """Fig. 3.3: tan(30 deg) > mu~, so each inclined foot alone has an empty support polygon."""
    for foot in ("left_foot", "right_foot"):
        evaluation = analyse(_without("ridge-fig-3-3", (foot,)), AnalysisOptions(robustness=False))
        assert evaluation.polygon.empty


def test_flat_double_support_polygon_is_the_hull_of_the_feet():
    """With f_min = 0 on flat ground the polygon is conv(feet) (Def. 3.5, Fig. 3.10), 0.2 x 0.27."""
    evaluation = analyse(load_library_scene("flat-double-support"),
                         AnalysisOptions(robustness=False))
    assert evaluation.polygon.area == pytest.approx(0.2 * 0.27, abs=1e-12)
    assert evaluation.com_margin.distance == pytest.approx(0.1, abs=1e-12)


def test_a_broken_built_in_scene_names_its_own_problem(tmp_path, monkeypatch):
    """A library name whose file is invalid reports that file's field, not "file not found"."""
    import scenes.library as library
    from scenes import load_scene_reference
    from scenes.exceptions import SceneError

    (tmp_path / "broken.yaml").write_text("name: broken\ncontacts: 5\n")
    monkeypatch.setattr(library, "LIBRARY_DIR", tmp_path)
    with pytest.raises(SceneError, match=r"broken\.yaml: contacts: must be a list, got 5"):
        load_scene_reference("broken")
    with pytest.raises(SceneError, match="file not found, and no built-in scene"):
        load_scene_reference("no_such_scene")
