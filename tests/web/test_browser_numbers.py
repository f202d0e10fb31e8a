"""Exact numbers in the browser: any float notation, full precision, field messages, warnings,
a robot switch that keeps the scene valid, and a wrench slice whose arrow colour is right.
Every test fails on a browser console error."""

from __future__ import annotations

import pytest

from scenes import load_scene
from tests.web.conftest import open_page, set_text, text_of, wait_for


@pytest.fixture()
def tab(browser, app, console_errors):
    page, session = open_page(browser, app, console_errors)
    yield page, session
    page.close()


def test_scientific_notation_and_full_precision_are_kept(tab) -> None:
    """1e-1, 5e-1 and 0.452 arrive exactly (not -11, -51 or 0.45); the text shows them."""
    page, session = tab
    set_text(page, "CoM [m]", "1e-1, 0, 7E-1")
    wait_for(lambda: session.scene.com == (0.1, 0.0, 0.7))
    set_text(page, "Friction", "5e-1")
    wait_for(lambda: session.scene.contact("left_foot").friction == 0.5)
    set_text(page, "Position [m]", "0.452, 0.1, 0")
    wait_for(lambda: session.scene.contact("left_foot").position == (0.452, 0.1, 0.0))
    assert text_of(page, "Position [m]") == "0.452, 0.1, 0"
    set_text(page, "Mass [kg]", "4.25e1")
    wait_for(lambda: session.scene.mass == 42.5)
    set_text(page, "Mass [kg]", "1e308")  # read as 1e308 (not 1308); its weight overflows
    page.get_by_text("mass: the weight m g of 1e+308 kg is not a finite number").wait_for(
        timeout=10000)
    assert session.scene.mass == 42.5


def test_display_rounding_never_changes_a_value(tab) -> None:
    """A long value shows rounded; editing another component keeps it exactly."""
    page, session = tab
    from web.edits import SetCom

    assert session.submit(SetCom((0.0123456789012, 0.0, 0.7)))
    wait_for(lambda: text_of(page, "CoM [m]") == "0.0123457, 0, 0.7")
    set_text(page, "CoM [m]", "0.0123457, 0, 0.75")
    wait_for(lambda: session.scene.com[2] == 0.75)
    assert session.scene.com[0] == 0.0123456789012


def test_text_that_is_not_a_number_is_refused_and_the_value_shown_again(tab) -> None:
    """'abc' gives the field's message; the field shows the last valid value; nothing changed."""
    page, session = tab
    scene = session.scene
    set_text(page, "Friction", "abc")
    page.get_by_text("friction: expected a number, got 'abc'").wait_for(timeout=10000)
    wait_for(lambda: text_of(page, "Friction") == "0.7")
    set_text(page, "CoM [m]", "0, 0")
    page.get_by_text("CoM: expected 3 numbers separated by commas, got '0, 0'").wait_for(
        timeout=10000)
    assert session.scene == scene


def test_plausibility_warnings(tab) -> None:
    """A CoM below the contacts and a 1000 m foot are accepted with a warning."""
    page, session = tab
    set_text(page, "CoM [m]", "0, 0, -0.5")
    page.get_by_text("the CoM (z = -0.5 m) is below every contact").wait_for(timeout=10000)
    assert session.scene.com == (0.0, 0.0, -0.5)
    set_text(page, "Size [m]", "1000, 0.07")
    page.get_by_text("left_foot is 1000 m across").wait_for(timeout=10000)


def test_robot_switch_remaps_links_and_mass_and_saves_a_valid_scene(tab, tmp_path) -> None:
    """g1 -> apollo maps left_foot to l_foot_link and takes apollo's mass; the saved scene
    loads; h1 (no foot frames) is refused with the reason and the robot stays apollo."""
    from scenes.save import save_scene

    page, session = tab
    page.locator("xpath=(//label[text()='Robot']/ancestor::div[2]//input)[1]").click()
    page.get_by_role("option", name="apollo", exact=True).click()
    wait_for(lambda: session.scene.robot == "apollo")
    assert [c.link for c in session.scene.contacts] == ["l_foot_link", "r_foot_link"]
    assert session.scene.mass == pytest.approx(80.8978, abs=1e-3)
    save_scene(session.scene, tmp_path / "apollo.yaml")
    assert load_scene(tmp_path / "apollo.yaml").robot == "apollo"
    page.locator("xpath=(//label[text()='Robot']/ancestor::div[2]//input)[1]").click()
    page.get_by_role("option", name="h1", exact=True).click()
    page.get_by_text("h1 has no frame for left_foot's link 'l_foot_link'").wait_for(
        timeout=10000)
    assert session.scene.robot == "apollo"


def test_slice_arrow_is_red_when_outside_and_loads_draw_cleanly(tab) -> None:
    """With the CoM far outside, the slice says OUTSIDE and the arrow is red; adding a load
    logs nothing in the console (the colours-length bug)."""
    page, session = tab
    set_text(page, "CoM [m]", "0.6, 0, 0.7")
    wait_for(lambda: session.scene.com == (0.6, 0.0, 0.7))
    page.get_by_text("Wrench slice").click()
    page.locator("xpath=(//label[text()='Slice']/ancestor::div[2]//input)[1]").click()
    page.get_by_role("option", name="forces at the CoM (required torque)").click()
    page.get_by_text("OUTSIDE", exact=True).wait_for(timeout=30000)
    assert tuple(session.slice_panel.arrow.colors.ravel()) == (230, 30, 30)
    page.get_by_text("Loads", exact=True).click()
    page.get_by_role("button", name="Add load").click()
    wait_for(lambda: len(session.scene.loads) == 1)
    set_text(page, "Force [N]", "10, 0, -5")
    wait_for(lambda: session.scene.loads[0].wrench[:3] == (10.0, 0.0, -5.0))
    page.wait_for_timeout(1500)  # let the browser draw the arrows
