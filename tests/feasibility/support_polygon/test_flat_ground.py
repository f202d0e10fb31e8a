"""The flat-ground closed form (hull of the contact areas) against the LP walk and the LP oracle,
and the cases it must leave to the LPs."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PointContact, PolygonContact, RectangleContact
from feasibility.contacts.friction_pyramid import PyramidSpec
from feasibility.spatial import Transform
from feasibility.stance.stance import ExternalLoad, Stance
from feasibility.support_polygon import lp_oracle, ray_shooting
from tests.known_answers import hausdorff

PYRAMID = PyramidSpec(kind="inner", edges=4)


def _random_flat_contacts(rng: np.random.Generator, height: float):
    contacts = []
    for k in range(int(rng.integers(1, 5))):
        pose = Transform.from_rpy(translation=[*rng.uniform(-0.4, 0.4, 2), height],
                                  rpy=[0.0, 0.0, rng.uniform(-np.pi, np.pi)])
        mu = float(rng.choice([0.0, 0.3, 0.8]))
        kind = rng.integers(3)
        if kind == 0:
            x0, y0 = -rng.uniform(0.02, 0.12, 2)
            x1, y1 = rng.uniform(0.02, 0.12, 2)
            contacts.append(RectangleContact(f"r{k}", pose, extent_x=(x0, x1), extent_y=(y0, y1),
                                             friction=max(mu, 0.3), pyramid=PYRAMID,
                                             model=str(rng.choice(["thesis", "corners"]))))
        elif kind == 1:
            contacts.append(PointContact(f"p{k}", pose, friction=mu, pyramid=PYRAMID))
        else:
            angles = np.sort(rng.uniform(0, 2 * np.pi, 5))
            vertices = 0.05 * np.column_stack([np.cos(angles), np.sin(angles)])
            contacts.append(PolygonContact(f"g{k}", pose, vertices=vertices, friction=max(mu, 0.3),
                                           pyramid=PYRAMID))
    return contacts


@pytest.mark.parametrize("seed", range(12))
def test_closed_form_equals_the_walk_and_the_oracle(seed: int) -> None:
    """Random rectangles (both models, any yaw), points (frictionless too) and polygons on one
    plane: the hull equals the LP walk's polygon (1e-9 m) and the LP oracle's (3e-6 m)."""
    rng = np.random.default_rng(seed)
    stance = Stance(_random_flat_contacts(rng, height=float(rng.uniform(-1, 1))), mass=40.0)
    closed = ray_shooting.compute(stance)
    walk = ray_shooting.compute(stance, closed_form=False)
    assert closed.extras["path"] == "flat_ground" and walk.extras["path"] == "lp"
    assert closed.kind is walk.kind
    assert hausdorff(closed.vertices, walk.vertices) < 1e-9
    if closed.vertices.shape[0] >= 3:
        oracle = lp_oracle.compute(stance)
        assert hausdorff(closed.vertices, oracle.vertices) < 3e-6


def _two_feet(**changes) -> list[RectangleContact]:
    feet = []
    for y in (0.1, -0.1):
        pose = changes.get("pose", lambda y: Transform.from_rpy(translation=[0, y, 0],
                                                                 rpy=[0, 0, 0]))(y)
        feet.append(RectangleContact(f"f{y}", pose, extent_x=(-0.08, 0.13),
                                     extent_y=(-0.04, 0.04), friction=0.7, pyramid=PYRAMID,
                                     model=changes.get("model", "thesis"),
                                     fmin=changes.get("fmin", 0.0),
                                     fmax=changes.get("fmax")))
    return feet


@pytest.mark.parametrize("stance", [
    Stance(_two_feet(), mass=40.0, loads=[ExternalLoad("push", np.array([0.3, 0.0, 1.0]),
                                                        np.array([5.0, 0, 0, 0, 0, 0]))]),
    Stance(_two_feet(), mass=40.0, loads=[ExternalLoad("twist", np.array([0.3, 0.0, 1.0]),
                                                        np.array([0, 0, -5.0, 0, 0, 1.0]))]),
    Stance(_two_feet(pose=lambda y: Transform.from_rpy(translation=[0, y, 0],
                                                        rpy=[1e-6, 0, 0])), mass=40.0),
    Stance(_two_feet(pose=lambda y: Transform.from_rpy(translation=[0, y, 0.05 * (y > 0)],
                                                        rpy=[0, 0, 0])), mass=40.0),
], ids=["push", "tau_z", "tilted-1e-6", "step-5cm"])
def test_outside_the_flat_case_the_lps_run(stance: Stance) -> None:
    """A horizontal push, a load with a moment about z, a 1e-6 rad tilt or a 5 cm height step:
    the LP path runs (friction or height then shape the polygon)."""
    assert ray_shooting.compute(stance).extras["path"] == "lp"


def test_the_height_condition_matters() -> None:
    """Corner-model feet 0.3 m apart in height: opposite x forces make a moment about y (and the
    corner forces cancel its z part), so the polygon reaches about 3 cm beyond the feet's hull in
    x (the closed form would be wrong there). An independent LP over the 8 corners' pyramids,
    written here from scratch, agrees at x = 0.15 (feasible) and 0.20 (not)."""
    feet = _two_feet(model="corners", pose=lambda y: Transform.from_rpy(
        translation=[0, y, 0.3 * (y > 0)], rpy=[0, 0, 0]))
    stance = Stance(feet, mass=40.0)
    polygon = ray_shooting.compute(stance)
    assert polygon.extras["path"] == "lp"
    assert 0.15 < polygon.vertices[:, 0].max() < 0.20
    assert polygon.contains([0.15, 0.0]) and not polygon.contains([0.20, 0.0])
    assert _corner_lp_feasible(0.15) and not _corner_lp_feasible(0.20)
    assert -0.20 < polygon.vertices[:, 0].min() < -0.10


def _corner_lp_feasible(com_x: float) -> bool:
    """Static equilibrium by HiGHS over point forces in the inner 4-edge pyramids (mu 0.7) at
    the corners of the two feet of test_the_height_condition_matters, CoM at (com_x, 0)."""
    from scipy.optimize import linprog

    weight, tangent = 40.0 * 9.81, 0.7 / np.sqrt(2.0)
    columns = []
    for y, z in ((0.1, 0.3), (-0.1, 0.0)):
        for x in (-0.08, 0.13):
            for dy in (-0.04, 0.04):
                for sx in (-1.0, 1.0):
                    for sy in (-1.0, 1.0):
                        edge = np.array([sx * tangent, sy * tangent, 1.0])
                        columns.append(np.concatenate([edge, np.cross([x, y + dy, z], edge)]))
    required = np.array([0.0, 0.0, weight, 0.0, -com_x * weight, 0.0])  # -(c x m g)
    result = linprog(np.zeros(len(columns)), A_eq=np.array(columns).T, b_eq=required,
                     bounds=(0, None), method="highs")
    return result.status == 0


def _limited(rng: np.random.Generator) -> Stance:
    """Random flat contacts with fmin and fmax (a third each) and vertical point loads."""
    contacts = []
    for contact in _random_flat_contacts(rng, height=float(rng.uniform(-1, 1))):
        kind = int(rng.integers(3))
        fmin = float(rng.uniform(5.0, 60.0)) if kind >= 1 else 0.0
        fmax = float(rng.uniform(150.0, 400.0)) if kind == 2 else None
        contacts.append(_relimit(contact, fmin, fmax))
    loads = [ExternalLoad(f"box{k}", np.array([*rng.uniform(-0.3, 0.3, 2), 1.0]),
                          np.array([0.0, 0.0, -float(rng.uniform(5.0, 60.0)), 0.0, 0.0, 0.0]))
             for k in range(int(rng.integers(0, 3)))]
    return Stance(contacts, mass=40.0, loads=loads)


def _relimit(contact, fmin: float, fmax: float | None):
    """The same contact with other force limits (the constructors take fmin and fmax)."""
    pose, common = contact.transform_contact_to_world, {"friction": contact.friction,
                                                        "pyramid": contact.pyramid,
                                                        "fmin": fmin, "fmax": fmax}
    if isinstance(contact, RectangleContact):
        return RectangleContact(contact.name, pose, extent_x=contact.extent_x,
                                extent_y=contact.extent_y, model=contact.model, **common)
    if isinstance(contact, PolygonContact):
        return PolygonContact(contact.name, pose, vertices=contact.vertices, **common)
    return PointContact(contact.name, pose, **common)


@pytest.mark.parametrize("seed", range(12))
def test_limits_and_vertical_loads_closed_form_equals_the_walk(seed: int) -> None:
    """Flat contacts with fmin, fmax and vertical point loads: the hull of the Minkowski sums
    at the vertices of the force-limit polytope equals the LP walk (1e-9 m, same kind) and,
    with area, the LP oracle (3e-6 m)."""
    stance = _limited(np.random.default_rng(100 + seed))
    closed = ray_shooting.compute(stance)
    walk = ray_shooting.compute(stance, closed_form=False)
    assert closed.extras["path"] == "flat_ground" and walk.extras["path"] == "lp"
    assert closed.kind is walk.kind
    if closed.vertices.shape[0]:
        assert hausdorff(closed.vertices, walk.vertices) < 1e-9
    if closed.vertices.shape[0] >= 3:
        oracle = lp_oracle.compute(stance)
        assert hausdorff(closed.vertices, oracle.vertices) < 3e-6


def test_limits_that_cannot_hold_the_weight_give_an_empty_polygon() -> None:
    """Two feet with fmax = 150 N cannot carry 40 kg (392 N): EMPTY by the closed form and by
    the walk; with fmax = 250 N the polygon is the band where each foot carries at most 250 N."""
    stance = Stance(_two_feet(fmax=150.0), mass=40.0)
    assert ray_shooting.compute(stance).empty
    assert ray_shooting.compute(stance, closed_form=False).empty
    held = ray_shooting.compute(Stance(_two_feet(fmax=250.0), mass=40.0))
    # largest c_y: the left foot (y = 0.1) at 250 N with its CoP at its edge y = 0.14, the
    # right foot the rest of the weight W at its inner edge y = -0.06
    weight = 40.0 * 9.81
    reach = (250.0 * 0.14 + (weight - 250.0) * -0.06) / weight
    assert held.extras["path"] == "flat_ground"
    assert held.vertices[:, 1].max() == pytest.approx(reach, abs=1e-9)
    assert held.vertices[:, 1].min() == pytest.approx(-reach, abs=1e-9)
