"""solve_lp (highspy directly) against scipy.optimize.linprog (method "highs"), the reference."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linprog

from feasibility.exceptions import SolverError
from feasibility.lp import LpStatus, solve_lp

_SCIPY_STATUS = {0: LpStatus.OPTIMAL, 2: LpStatus.INFEASIBLE, 3: LpStatus.UNBOUNDED}


def _random_lp(rng: np.random.Generator, kind: str):
    n = int(rng.integers(2, 8))
    m = int(rng.integers(n + 1, 3 * n + 2))
    a_ub = rng.normal(size=(m, n))
    b_ub = rng.uniform(0.1, 1.0, m)  # x = 0 strictly inside
    c = rng.normal(size=n)
    lp = {"c": c, "A_ub": a_ub, "b_ub": b_ub}
    if kind == "bounded":  # add a box so that the optimum exists
        lp["bounds"] = [(-1.0, float(rng.uniform(0.5, 2.0))) for _ in range(n)]
    if kind == "equality":
        lp["A_eq"], lp["b_eq"] = rng.normal(size=(1, n)), np.zeros(1)
        lp["bounds"] = [(-2.0, 2.0)] * n
    if kind == "infeasible":  # x_0 >= 1 and x_0 <= -1
        lp["A_ub"] = np.vstack([a_ub, np.eye(n)[:1], -np.eye(n)[:1]])
        lp["b_ub"] = np.r_[b_ub + 5.0, -1.0, -1.0]
    if kind == "unbounded":  # only x_0 <= 1 and c_0 < 0 ... plus a free direction
        lp = {"c": -np.eye(n)[0], "A_ub": -np.eye(n)[:1], "b_ub": np.ones(1)}
    return lp


@pytest.mark.parametrize("kind", ["bounded", "equality", "infeasible", "unbounded", "plain"])
def test_same_status_objective_solution_and_duals_as_linprog(kind):
    """Status, objective, x (unique generic optimum) and inequality duals agree to 1e-8."""
    rng = np.random.default_rng(len(kind))
    outcomes = []
    for _ in range(40):
        lp = _random_lp(rng, kind)
        ours = solve_lp(**lp)
        ref = linprog(**{**lp, "bounds": lp.get("bounds", (None, None))}, method="highs")
        assert ref.status in _SCIPY_STATUS
        assert ours.status is _SCIPY_STATUS[ref.status]
        outcomes.append(ours.status)
        if ours.status is LpStatus.OPTIMAL:
            assert ours.objective == pytest.approx(ref.fun, abs=1e-8)
            np.testing.assert_allclose(ours.x, ref.x, atol=1e-7)
            np.testing.assert_allclose(ours.ineq_duals, ref.ineqlin.marginals, atol=1e-7)
    expected = {"infeasible": LpStatus.INFEASIBLE, "unbounded": LpStatus.UNBOUNDED}
    assert set(outcomes) >= {expected.get(kind, LpStatus.OPTIMAL)}


def test_no_inequalities_gives_no_duals_and_bounds_apply():
    """Only bounds: x at the cheap ends of its box, no inequality duals."""
    result = solve_lp([1.0, -2.0], bounds=[(0.5, 1.0), (-1.0, 3.0)])
    assert result.status is LpStatus.OPTIMAL
    np.testing.assert_allclose(result.x, [0.5, 3.0])
    assert result.objective == pytest.approx(-5.5)
    assert result.ineq_duals is None


def test_malformed_input_is_a_solver_error():
    """Bounds for the wrong number of variables and mismatched right-hand sides raise."""
    with pytest.raises(SolverError, match="3 bounds for 2 variables"):
        solve_lp([1.0, 1.0], bounds=[(0, 1)] * 3)
    with pytest.raises(SolverError, match="2 rows but 1 right-hand sides"):
        solve_lp([1.0, 1.0], A_ub=np.eye(2), b_ub=[1.0])
