"""What a planner uses all day, in the browser: undo/redo, a confirmed Remove, live contact
forces, labels and legend, tooltips, validation settings, downloads, confined saving and edits
kept across a reload. Every test fails on a browser console error."""

from __future__ import annotations

import numpy as np
import pytest

from scenes import load_scene
from scenes.load import scene_from_text
from tests.web.conftest import field, open_page, set_text, wait_for
from web.edits import SetContactField


@pytest.fixture()
def tab(browser, app, console_errors):
    page, session = open_page(browser, app, console_errors)
    yield page, session
    page.close()


def _click(page, name: str) -> None:
    page.get_by_role("button", name=name, exact=True).click()


def test_undo_and_redo_in_the_page_and_60_steps(tab) -> None:
    """Undo/Redo buttons step through edits; 60 edits undo back to the loaded scene."""
    page, session = tab
    loaded = session.scene
    set_text(page, "Friction", "0.3")
    wait_for(lambda: session.scene.contact("left_foot").friction == 0.3)
    _click(page, "Undo")
    wait_for(lambda: session.scene.contact("left_foot").friction == 0.7)
    _click(page, "Redo")
    wait_for(lambda: session.scene.contact("left_foot").friction == 0.3)
    for i in range(60):
        assert session.submit(SetContactField("left_foot", "fmin", float(i)))
    for _ in range(61):
        session.undo()
    assert session.scene == loaded
    assert session.history.steps == (0, 61)


def test_remove_contact_asks_first_and_undo_restores_it(tab) -> None:
    """Remove shows a confirmation; only Confirm removes; Undo brings the contact back."""
    page, session = tab
    _click(page, "Remove contact")
    page.get_by_role("button", name="Confirm: remove left_foot").wait_for(timeout=10000)
    assert len(session.scene.contacts) == 2
    page.get_by_role("button", name="Confirm: remove left_foot").click()
    wait_for(lambda: [c.name for c in session.scene.contacts] == ["right_foot"])
    _click(page, "Undo")
    wait_for(lambda: len(session.scene.contacts) == 2)


def test_live_min_norm_forces_hold_the_weight(tab) -> None:
    """The panel lists each contact's normal force; they sum to m g (flat feet, no loads) and
    follow a CoM edit without Validate."""
    page, session = tab
    weight = session.scene.mass * 9.81
    wait_for(lambda: session.forces is not None and not isinstance(session.forces, str))
    assert session.forces.normal.sum() == pytest.approx(weight, rel=1e-6)
    page.get_by_text(f"left_foot: normal {session.forces.normal[0]:.1f} N").wait_for(
        timeout=10000)
    set_text(page, "CoM [m]", "0, 0.05, 0.7")
    wait_for(lambda: session.forces.normal[0] > session.forces.normal[1] + 10)
    assert session.forces.normal.sum() == pytest.approx(weight, rel=1e-6)


def test_legend_labels_and_tooltips(tab) -> None:
    """The legend explains the colours; contacts carry labels; a field's tooltip gives units."""
    page, session = tab
    page.get_by_text("Legend", exact=True).click()
    page.get_by_text("CoM outside the polygon").wait_for(timeout=10000)
    assert session.view._contacts["left_foot"].label.text == "left_foot"
    field(page, "fmin [N]").hover()
    page.get_by_text("Minimum normal force [N] (>= 0)").wait_for(timeout=10000)


def test_validation_duration_and_pushes_in_the_page(tab) -> None:
    """Duration and pushes typed in the page reach the simulation; a bad push is refused."""
    page, session = tab
    set_text(page, "Duration [s]", "3e-1")
    set_text(page, "Pushes", "nonsense")
    _click(page, "Validate")
    page.get_by_text("pushes: push 'nonsense' must look like").wait_for(timeout=10000)
    set_text(page, "Pushes", "pelvis@0.1:0,20,0/0.1")
    _click(page, "Validate")
    page.get_by_text("Outcome:").wait_for(timeout=60000)
    assert session.report.trajectory.duration == pytest.approx(0.3, abs=0.01)


def test_the_controller_choice_reaches_the_validation(tab) -> None:
    """The Controller dropdown lists every controller `validate` runs; the chosen one runs."""
    from balance.controller_names import CONTROLLERS

    page, session = tab
    assert tuple(session.validation_panel.controller.options) == CONTROLLERS
    page.get_by_text("Controller", exact=True).wait_for(timeout=10000)
    session.validation_panel.controller.value = "li-mpc-reduced"
    set_text(page, "Duration [s]", "0.2")
    _click(page, "Validate")
    page.get_by_text("controller li-mpc-reduced (thesis 8.2)").wait_for(timeout=90000)
    assert "controller li-mpc-reduced (thesis 8.2)" in session.report.notes


def test_downloads_of_the_polygon_svg_and_the_scene(tab) -> None:
    """The SVG has the polygon and CoM; the YAML download loads back to the tab's scene."""
    page, session = tab
    page.get_by_text("File", exact=True).click()
    with page.expect_download() as svg:
        _click(page, "Download polygon (SVG)")
    text = open(svg.value.path(), encoding="utf-8").read()
    assert text.startswith("<svg") and 'class="support-polygon"' in text and 'class="com"' in text
    with page.expect_download() as yaml_file:
        _click(page, "Download scene (YAML)")
    loaded = scene_from_text(open(yaml_file.value.path(), encoding="utf-8").read())
    assert loaded.contacts == session.scene.contacts and loaded.com == session.scene.com


def test_save_in_the_page_is_confined_to_the_folder(tab, tmp_path, monkeypatch) -> None:
    """'../x.yaml' is refused in the page; a plain name is saved in the folder and loads."""
    page, session = tab
    session.files_panel.folder = tmp_path
    page.get_by_text("File", exact=True).click()
    set_text(page, "Save as", "../escape.yaml")
    _click(page, "Save as")
    page.get_by_text("a plain file name, without folders").wait_for(timeout=10000)
    set_text(page, "Save as", "mine.yml")
    _click(page, "Save as")
    wait_for(lambda: (tmp_path / "mine.yml").exists())
    assert load_scene(tmp_path / "mine.yml").contacts == session.scene.contacts
    assert not (tmp_path.parent / "escape.yaml").exists()


def test_edits_survive_a_reload(browser, app, console_errors) -> None:
    """A reloaded tab starts from its last edited scene; Undo returns to the file's scene."""
    page, session = open_page(browser, app, console_errors)
    set_text(page, "Friction", "0.25")
    wait_for(lambda: session.scene.contact("left_foot").friction == 0.25)
    page.wait_for_timeout(500)
    page.reload()
    wait_for(lambda: len(app.sessions) == 1 and next(iter(app.sessions.values())) is not session)
    (reloaded,) = app.sessions.values()
    assert reloaded.scene.contact("left_foot").friction == 0.25
    reloaded.undo()
    assert reloaded.scene.contact("left_foot").friction == 0.7
    page.close()


def test_edits_are_kept_per_tab(browser, app, console_errors) -> None:
    """Two tabs of one browser: each reload restores that tab's own edits; a new tab the file's."""
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    pages = []
    for n, friction in enumerate(("0.25", "0.35"), start=1):
        page = context.new_page()
        page.on("console", lambda m: console_errors.append(m.text) if m.type == "error" else None)
        page.goto(app.url)
        wait_for(lambda n=n: len(app.sessions) == n, timeout=20.0)
        field(page, "Friction").wait_for(timeout=20000)
        set_text(page, "Friction", friction)
        wait_for(lambda f=float(friction): any(
            s.scene.contact("left_foot").friction == f for s in app.sessions.values()))
        page.wait_for_timeout(500)
        pages.append(page)
    tabs = {s.tab for s in app.sessions.values()}
    assert len(tabs) == 2 and None not in tabs
    before = {id(s) for s in app.sessions.values()}
    pages[0].reload()
    wait_for(lambda: len(app.sessions) == 2
             and {id(s) for s in app.sessions.values()} != before, timeout=20.0)
    assert sorted(s.scene.contact("left_foot").friction
                  for s in app.sessions.values()) == [0.25, 0.35]
    fresh = context.new_page()
    fresh.goto(app.url)
    wait_for(lambda: len(app.sessions) == 3, timeout=20.0)
    frictions = sorted(s.scene.contact("left_foot").friction for s in app.sessions.values())
    assert frictions == [0.25, 0.35, 0.7]
    context.close()


def test_the_robot_stands_in_its_solved_posture_on_load(browser, console_errors) -> None:
    """Opening a scene with a robot solves its posture and poses the meshes in it (no click)."""
    from web.app import start_app
    from web.robot_actions import solve_posture_qpos
    from web.settings import ServerSettings

    settings = ServerSettings(port=0, show_robot=True, robustness=False, graphics="light",
                              validation_duration=0.4)
    server = start_app("flat_double_support", settings=settings)
    try:
        page, session = open_page(browser, server, console_errors)
        wait_for(lambda: session.qpos is not None and session.view.robot is not None,
                 timeout=60.0)
        expected = solve_posture_qpos(session.scene)
        assert np.allclose(session.qpos, expected.qpos, atol=1e-9)
        meshes = session.view.robot
        solved = np.array([p for p, _ in meshes.geom_poses(session.qpos)])
        standing = np.array([p for p, _ in meshes.geom_poses(None)])
        assert np.abs(solved - standing).max() > 1e-2  # the posture is not the default pose
        wait_for(lambda: np.allclose(session.view.robot_positions, solved, atol=1e-6))
        wait_for(lambda: "Posture solved" in session.validation_panel.result.content)
        page.close()
    finally:
        server.stop()
