"""The optional OSQP adapter agrees with Clarabel on the wrench QP to its tolerance."""

from __future__ import annotations

import numpy as np

from balance.control.clarabel_solver import ClarabelWrenchSolver
from balance.control.osqp_solver import OsqpWrenchSolver
from balance.control.wrench_qp import build_wrench_qp
from tests.balance.control.test_wrench_qp import _problem


def test_osqp_matches_clarabel() -> None:
    """Same QP, two solvers: OSQP (ADMM, 1e-6 tolerances) is within 2 % of the 175 N foot
    loads of Clarabel's answer and satisfies A F <= b (1e-4): faster, less exact."""
    _, _, _, kwargs = _problem(fmin=10.0)
    qp = build_wrench_qp(**kwargs)
    reference = ClarabelWrenchSolver(qp).solve(qp)
    solver = OsqpWrenchSolver(qp)
    solution = solver.solve(qp)
    solution = solver.solve(qp)  # warm-started re-solve after an update
    assert reference.solved and solution.solved
    np.testing.assert_allclose(solution.x, reference.x, atol=0.02 * 175.0)
    assert np.all(qp.a @ solution.x <= qp.b + 1e-4)
