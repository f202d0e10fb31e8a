"""Tests of the force-robustness SOCP (exact Coulomb cones, Del Prete et al. 2016)."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.contacts import PointContact, RectangleContact
from feasibility.exceptions import InvalidInputError, SolverError
from feasibility.spatial import Transform
from feasibility.stance.robustness import RobustnessStatus, force_robustness
from feasibility.stance.stance import Stance
from tests.known_answers import INNER4, TILTED_SCENES, G, robustness_four_points
from tests.references import robustness_by_cvxpy

REL = 1e-6  # Clarabel's accuracy on these problems, relative


def test_four_points_under_the_centroid_give_the_closed_form():
    """Known answer: m g sin(atan mu) / 4 = 38.055 N (54 kg, mu 0.3, points (+-0.05, +-0.1))."""
    stance, com, rho = robustness_four_points()
    result = force_robustness(stance, com)
    assert result.status is RobustnessStatus.OPTIMAL
    assert rho == pytest.approx(38.055, abs=5e-4)
    assert result.value == pytest.approx(rho, rel=REL)
    for f in result.forces:
        np.testing.assert_allclose(f, [[0.0, 0.0, 54 * G / 4]], atol=1e-4)


def test_a_rectangle_with_those_corners_gives_the_same_answer():
    """A 0.1 x 0.2 m flat rectangle has its force points at the same corners: 38.055 N."""
    _, com, rho = robustness_four_points()
    foot = RectangleContact.centred("foot", Transform.identity(), size=(0.1, 0.2),
                                    friction=0.3, pyramid=INNER4)
    result = force_robustness(Stance([foot], mass=54.0), com)
    assert result.value == pytest.approx(rho, rel=REL)
    np.testing.assert_allclose(result.points[0][:, :2],
                               [[-0.05, -0.1], [0.05, -0.1], [0.05, 0.1], [-0.05, 0.1]])


def test_forces_balance_the_required_wrench_and_certify_the_value():
    """The forces sum to the required wrench and their smallest cone distance is rho."""
    stance, _, _ = robustness_four_points()
    com = np.array([0.02, -0.03, 0.9])
    result = force_robustness(stance, com)
    forces, points = np.vstack(result.forces), np.vstack(result.points)
    wrench = np.r_[forces.sum(axis=0), np.cross(points, forces).sum(axis=0)]
    np.testing.assert_allclose(wrench, stance.required_contact_wrench(com), atol=1e-5)
    distances = np.concatenate(result.cone_distances)
    assert float(distances.min()) == pytest.approx(result.value, rel=REL)
    # off-centre CoM: the lightest point carries less than m g / 4
    assert 0 < result.value < robustness_four_points()[2]


def test_tilted_contact_uses_its_own_normal():
    """A point under the CoM on a 10 deg tilted plane: rho = m g sin(atan mu - 10 deg).

    The vertical force makes a 10 deg angle with the normal, so its distance to the cone's
    surface is |f| sin(half-angle - 10 deg).
    """
    tilt = np.radians(10.0)
    p = PointContact("p", Transform.from_rpy(translation=(0.2, 0.1, 0.0), rpy=(tilt, 0, 0)),
                     friction=0.6, pyramid=INNER4)
    result = force_robustness(Stance([p], mass=30.0), (0.2, 0.1, 1.0))
    assert result.value == pytest.approx(30 * G * np.sin(np.arctan(0.6) - tilt), rel=REL)


def test_no_friction_gives_zero_robustness():
    """mu = 0: forces must be normal, and no force error is tolerated: rho = 0."""
    stance, com, _ = robustness_four_points()
    frictionless = [PointContact(c.name, c.transform_contact_to_world, friction=0.0,
                                 pyramid=INNER4) for c in stance.contacts]
    result = force_robustness(Stance(frictionless, mass=54.0), com)
    assert result.value == pytest.approx(0.0, abs=1e-5)  # 1e-8 of the weight


def test_squeezing_two_walls_is_unbounded_until_fmax():
    """Two hands squeezing opposite walls: internal stress raises rho without bound.

    With fmax per contact the value is finite: both press with fmax, each carries m g / 2
    tangentially, so rho = (mu fmax - m g / 2) / sqrt(1 + mu^2).
    """
    mu, mass, fmax = 0.8, 20.0, 400.0

    def walls(bound):
        return [PointContact(name, Transform.from_rpy(translation=(0.0, y, 1.0), rpy=(r, 0, 0)),
                             friction=mu, pyramid=INNER4, fmax=bound)
                for name, y, r in (("left", 0.3, np.pi / 2), ("right", -0.3, -np.pi / 2))]

    unbounded = force_robustness(Stance(walls(None), mass=mass), (0.0, 0.0, 1.0))
    assert unbounded.status is RobustnessStatus.UNBOUNDED
    assert unbounded.value == np.inf and unbounded.forces is None
    bounded = force_robustness(Stance(walls(fmax), mass=mass), (0.0, 0.0, 1.0))
    expected = (mu * fmax - mass * G / 2) / np.sqrt(1 + mu**2)
    assert bounded.value == pytest.approx(expected, rel=REL)


def test_fmin_above_the_weight_is_infeasible():
    """One flat point with fmin > m g cannot balance: INFEASIBLE, value nan."""
    p = PointContact("p", Transform.identity(), friction=0.5, pyramid=INNER4, fmin=600.0)
    result = force_robustness(Stance([p], mass=50.0), (0.0, 0.0, 1.0))
    assert result.status is RobustnessStatus.INFEASIBLE
    assert np.isnan(result.value) and result.forces is None and result.cone_distances is None


def test_solver_failures_become_solver_errors(monkeypatch):
    """A failure inside Clarabel (here a stand-in for a Rust panic) is a SolverError, cause kept."""
    import clarabel

    class Panic(BaseException):  # PyO3's PanicException: a BaseException of pyo3_runtime
        pass

    Panic.__module__ = "pyo3_runtime"

    def boom(*args, **kwargs):
        raise Panic("Clarabel panicked")

    monkeypatch.setattr(clarabel, "DefaultSolver", boom)
    stance, com, _ = robustness_four_points()
    with pytest.raises(SolverError, match="robustness SOCP failed in Clarabel") as info:
        force_robustness(stance, com)
    assert isinstance(info.value.__cause__, Panic)


def test_clarabel_stopping_short_is_a_solver_error(monkeypatch):
    """A status other than solved / infeasible / unbounded (e.g. MaxIterations) raises."""
    import clarabel

    real = clarabel.DefaultSettings

    def one_iteration():
        settings = real()
        settings.max_iter = 1
        return settings

    monkeypatch.setattr(clarabel, "DefaultSettings", one_iteration)
    stance, com, _ = robustness_four_points()
    with pytest.raises(SolverError, match="Clarabel status 'MaxIterations'"):
        force_robustness(stance, com)


REFERENCE_STATUS = {"optimal": RobustnessStatus.OPTIMAL, "infeasible": RobustnessStatus.INFEASIBLE,
                     "unbounded": RobustnessStatus.UNBOUNDED}


def test_direct_clarabel_form_agrees_with_cvxpy_on_the_tilted_stances():
    """Differential test: the same SOCP through cvxpy's reduction gives the same status and rho."""
    for name, build in TILTED_SCENES.items():
        stance, com = build(), np.array([0.05, 0.0, 0.8])
        ours = force_robustness(stance, com)
        status, rho = robustness_by_cvxpy(stance, com)
        assert ours.status is REFERENCE_STATUS[status], name
        if ours.status is RobustnessStatus.OPTIMAL:
            assert ours.value == pytest.approx(rho, abs=1e-6 * stance.weight), name


def test_direct_clarabel_form_agrees_with_cvxpy_on_random_stances():
    """Random 1-5 point/rectangle stances with fmin, fmax and tilts: same status, same rho."""
    rng = np.random.default_rng(18)
    statuses = []
    for _ in range(25):
        contacts = []
        for i in range(int(rng.integers(1, 6))):
            pose = Transform.from_rpy(translation=rng.uniform(-0.4, 0.4, 3) * (1, 1, 0.5),
                                      rpy=rng.uniform(-0.4, 0.4, 3) * (1, 1, 3))
            fmax = None if rng.random() < 0.5 else float(rng.uniform(200, 900))
            kind = dict(friction=float(rng.uniform(0.2, 1.0)), pyramid=INNER4,
                        fmin=float(rng.uniform(0, 40)), fmax=fmax)
            contacts.append(PointContact(f"p{i}", pose, **kind) if rng.random() < 0.5 else
                            RectangleContact.centred(f"r{i}", pose, size=(0.1, 0.2), **kind))
        stance = Stance(contacts, mass=float(rng.uniform(20, 70)))
        com = np.r_[rng.uniform(-0.2, 0.2, 2), 0.8]
        ours = force_robustness(stance, com)
        status, rho = robustness_by_cvxpy(stance, com)
        assert ours.status is REFERENCE_STATUS[status]
        statuses.append(ours.status)
        if ours.status is RobustnessStatus.OPTIMAL:
            assert ours.value == pytest.approx(rho, abs=1e-6 * stance.weight)
    assert statuses.count(RobustnessStatus.OPTIMAL) >= 5
    assert len(set(statuses)) >= 2  # the draws reach more than one outcome


def test_bad_com_is_rejected():
    """A CoM of the wrong shape raises InvalidInputError, message verbatim."""
    stance, _, _ = robustness_four_points()
    with pytest.raises(InvalidInputError) as info:
        force_robustness(stance, (0.0, 0.0))
    assert str(info.value) == "Expected com to have shape (3,) but got (2,)"
