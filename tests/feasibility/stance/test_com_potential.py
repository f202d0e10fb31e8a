"""MCB-ACT's potential on P(A, b) (thesis 6.96-6.100): the minimal H-form checked against the
V-form, F_res (6.98) against the stance's required wrench, the gradient by finite differences,
the corrected sign of (6.100) by the flow it produces, and the box's moment balance."""

from __future__ import annotations

import numpy as np
import pytest

from feasibility.exceptions import EmptySetError
from feasibility.stance import build_stance_wrench_set
from feasibility.stance.com_potential import ComPotential, ResultantPolytope, wrenches_at_origin
from scenes import load_library_scene


@pytest.fixture(scope="module")
def box():
    """The lift-box scene (TORO scale: 76.4 kg, 119.7 N in the hands 30 cm ahead): stance,
    P(A, b), its minimal form, the potential and the loads as F_int,W (robot on environment)."""
    stance = load_library_scene("lift_box").stance
    wrench_set = build_stance_wrench_set(stance)
    polytope = ResultantPolytope.from_wrench_set(wrench_set)
    potential = ComPotential(polytope, stance.mass * 9.81)
    f_int = -np.sum([load.wrench_at_origin() for load in stance.loads], axis=0)
    return stance, wrench_set, polytope, potential, f_int


def test_minimal_form_rows_are_facets_of_the_v_form(box) -> None:
    """Every row is unit-norm, none repeats, every generator of P satisfies it, and it is tight
    on generators spanning 5 dimensions (a facet of the 6-D P, not a redundant row)."""
    _, wrench_set, polytope, _, _ = box
    np.testing.assert_allclose(np.linalg.norm(polytope.a, axis=1), 1.0, rtol=1e-12)
    assert np.unique(np.round(np.hstack([polytope.a, polytope.b[:, None]]), 9), axis=0
                     ).shape[0] == polytope.n_facets
    v = wrench_set.v
    assert v.lines.shape[0] == 0
    values = v.vertices @ polytope.a.T  # (n_vertices, r)
    rays = v.rays @ polytope.a.T
    scale = np.abs(polytope.b).max()
    assert np.all(values <= polytope.b + 1e-7 * scale) and np.all(rays <= 1e-9)
    for k in range(polytope.n_facets):
        tight_v = v.vertices[np.abs(values[:, k] - polytope.b[k]) <= 1e-7 * scale]
        tight_r = v.rays[np.abs(rays[:, k]) <= 1e-9]
        assert tight_v.shape[0] >= 1
        span = np.vstack([tight_v[1:] - tight_v[0], tight_r])
        assert np.linalg.matrix_rank(span, tol=1e-6 * max(1.0, np.abs(span).max())) == 5, k
    assert polytope.n_facets == 29  # both feet of (3.42), fmin 50 N


def test_duplicates_and_scaled_copies_count_once() -> None:
    """A row repeated at 3x its scale and a zero row leave the unit rows of the original."""
    a = np.array([[1.0, 0, 0, 0, 0, 0], [0, 0, -2.0, 0, 0, 0], [3.0, 0, 0, 0, 0, 0],
                  [0, 0, 0, 0, 0, 0]])
    b = np.array([1.0, 0.0, 3.0, 5.0])
    polytope = ResultantPolytope.from_rows(a, b)
    np.testing.assert_allclose(polytope.a, [[1, 0, 0, 0, 0, 0], [0, 0, -1, 0, 0, 0]])
    np.testing.assert_allclose(polytope.b, [1.0, 0.0])


def test_resultant_is_the_stances_required_wrench(box) -> None:
    """(6.98) with F_int,W from the loads equals Stance.required_contact_wrench (3.52) at any CoM
    height; tau_x = +m g y, tau_y = -m g x (AMB-24: tau = r x f)."""
    stance, _, _, potential, f_int = box
    for xy in ([0.0, 0.0], [0.05, -0.02], [-0.1, 0.07]):
        np.testing.assert_allclose(potential.resultant(xy, f_int),
                                   stance.required_contact_wrench([*xy, 0.9]), atol=1e-9)
    w = potential.resultant([0.1, 0.2])
    np.testing.assert_allclose(w, [0, 0, 749.484, 0.2 * 749.484, -0.1 * 749.484, 0], atol=1e-9)


def test_gradient_and_hessian_match_finite_differences(box) -> None:
    """grad V_P and its Hessian against central differences (h = 0.01 mm), at three CoMs."""
    _, _, _, potential, f_int = box
    h = 1e-5
    for xy in (np.array([0.0, 0.0]), np.array([0.06, 0.03]), np.array([-0.05, -0.04])):
        state = potential.evaluate(xy, f_int)
        assert np.isfinite(state.value)
        numeric = np.zeros(2)
        numeric_hess = np.zeros((2, 2))
        for i, e in enumerate(np.eye(2) * h):
            numeric[i] = (potential.evaluate(xy + e, f_int).value
                          - potential.evaluate(xy - e, f_int).value) / (2 * h)
            numeric_hess[i] = (potential.evaluate(xy + e, f_int).gradient
                               - potential.evaluate(xy - e, f_int).gradient) / (2 * h)
        scale = np.abs(state.gradient).max()
        np.testing.assert_allclose(state.gradient, numeric, rtol=1e-6, atol=1e-9 * scale)
        np.testing.assert_allclose(state.hessian, numeric_hess, rtol=1e-5,
                                   atol=1e-8 * np.abs(state.hessian).max())


def test_flow_along_minus_gradient_increases_min_distance(box) -> None:
    """From a CoM 9 cm ahead (near the toes, d_min small), x' = F_Pc = -k_P grad V_P (Euler
    steps of <= 1 mm) raises min_k d_k at every step and ends at argmin V_P; the thesis's
    printed sign (+k_P grad, AMB-15) lowers min_k d_k and leaves the slice."""
    _, _, _, potential, f_int = box
    k_p = potential.matched_gain(0.5, f_int, softest=False)  # Euler steps of 1: stable
    optimum = potential.minimiser(f_int)
    start = np.array([0.09, 0.0])
    x, margins = start.copy(), [potential.evaluate(start, f_int).min_distance]
    for _ in range(400):  # Euler steps of at most 1 mm along F_Pc
        force = potential.descent_force(x, f_int, k_p=k_p)
        x = x + force * min(1.0, 1e-3 / np.linalg.norm(force))
        margins.append(potential.evaluate(x, f_int).min_distance)
    assert margins[0] < 25.0
    assert np.all(np.diff(margins[:50]) > 0.0)
    assert margins[-1] == pytest.approx(optimum.distances.min(), rel=1e-3)
    np.testing.assert_allclose(x, optimum.point, atol=1e-3)
    printed, x = [margins[0]], start.copy()
    for _ in range(100):
        force = -potential.descent_force(x, f_int, k_p=k_p)  # +k_P grad V_P
        x = x + force * min(1.0, 1e-3 / np.linalg.norm(force))
        state = potential.evaluate(x, f_int)
        if not np.isfinite(state.value):
            break
        printed.append(state.min_distance)
    assert np.all(np.diff(printed) < 0.0) and not np.isfinite(state.value)
    with pytest.raises(EmptySetError):
        potential.descent_force(x, f_int, k_p=k_p)


def test_box_moves_the_minimiser_back_by_the_moment_balance(box) -> None:
    """The box's 119.7 N at 30 cm moves argmin V_P back by about F l / (m g) (lever from the CoP
    of the unloaded optimum) while the resultant's CoP, -tau_y / f_z, moves < 3 mm."""
    stance, _, _, potential, f_int = box
    free = potential.minimiser().point
    loaded = potential.minimiser(f_int).point
    force, lever = 119.682, 0.3 - free[0]
    expected = -force * lever / potential.weight
    assert loaded[0] - free[0] == pytest.approx(expected, rel=0.15)
    assert expected == pytest.approx(-0.044, abs=0.003)

    def cop_x(xy, f):
        w = potential.resultant(xy, f)
        return -w[4] / w[2]

    assert abs(cop_x(loaded, f_int) - cop_x(free, None)) < 0.003
    assert stance.mass == 76.4


def test_wrenches_at_origin_moves_each_wrench() -> None:
    """(f, tau) about p moves to (f, tau + p x f): 10 N down at (0.3, 0.1, 1) gives tau
    (-1, 3, 0) N·m, plus a pure 2 N·m torque about z elsewhere."""
    w = wrenches_at_origin([[0.3, 0.1, 1.0], [5.0, 5.0, 5.0]],
                           [[0, 0, -10.0, 0, 0, 0], [0, 0, 0, 0, 0, 2.0]])
    np.testing.assert_allclose(w, [0, 0, -10.0, -1.0, 3.0, 2.0], atol=1e-12)


def test_check_reports_the_minimiser_and_min_distance(box) -> None:
    """`check`'s optimal_min_distance and com_min_distance (scenes.analyse, DD facets) equal
    V_P's min d_k from the minimal form at argmin V_P and at the scene's CoM (0, 0)."""
    from scenes import analyse

    _, _, _, potential, f_int = box
    evaluation = analyse(load_library_scene("lift_box"))
    optimum = potential.minimiser(f_int)
    np.testing.assert_allclose(evaluation.optimal_com, optimum.point, atol=1e-9)
    assert evaluation.optimal_min_distance == pytest.approx(optimum.distances.min(), rel=1e-9)
    at_com = potential.evaluate([0.0, 0.0], f_int).min_distance
    assert evaluation.com_min_distance == pytest.approx(at_com, rel=1e-9)
    assert 0.0 < at_com < evaluation.optimal_min_distance == pytest.approx(65.555, abs=1e-3)
