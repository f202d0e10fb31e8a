r"""Force robustness with exact Coulomb cones: an SOCP on Clarabel (Del Prete et al. 2016).

In the spirit of Del Prete, Tonneau and Mansard (2016), "Fast algorithms to test robust static
equilibrium for legged robots": the robustness rho [N] of a static stance is the largest force
error that every contact point force can take while staying in its EXACT Coulomb cone (3.33).
With point forces f_ij at each contact's force points x_ij (rectangle or polygon corners, the
origin of a point contact; world positions through the contact transform):

.. math::

    \max_{f, \rho} \rho \quad \text{s.t.} \quad
    \|f_{ij,t}\| \le \mu_i f_{ij,n} - \rho \sqrt{1 + \mu_i^2},\quad
    \sum_{ij} f_{ij} = f_{req},\quad \sum_{ij} x_{ij} \times f_{ij} = \tau_{req},\quad
    f^{min}_i \le \sum_j f_{ij,n} \le f^{max}_i

where f_n = n_i . f and f_t are the normal and tangential parts in contact i's frame and
(f_req, tau_req) is :meth:`~feasibility.stance.stance.Stance.required_contact_wrench` about the
world origin. (mu f_n - ||f_t||) / sqrt(1 + mu^2) is the Euclidean distance of f from the cone's
surface, so every force can move by rho in any direction and stay in its cone. A negative rho
says the stance cannot balance with exact cones by that much.

Known answer: N equal point forces under a CoM over their centroid give
rho = m g sin(atan mu) / N.

The SOCP is built directly in Clarabel's conic form (one solver, built once per call, as the
controller's wrench QP is); the tests check it against the same problem written in cvxpy. Every
Clarabel failure is re-raised as :class:`~feasibility.exceptions.SolverError`.
"""

from __future__ import annotations

import enum
import time
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt

from feasibility.clarabel_errors import clarabel_errors
from feasibility.csc import dense_to_csc
from feasibility.exceptions import InvalidInputError, SolverError
from feasibility.spatial import skew
from feasibility.stance.stance import Stance
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = ["ForceRobustness", "RobustnessStatus", "force_robustness"]

_ZERO_FORCE = 1e-7  # |robustness| below this fraction of the weight is reported as 0 N


class RobustnessStatus(enum.Enum):
    """Outcome of the robustness SOCP."""

    OPTIMAL = "optimal"
    OPTIMAL_INACCURATE = "optimal_inaccurate"  # Clarabel stopped at reduced accuracy
    INFEASIBLE = "infeasible"  # the normal-force bounds and equilibrium contradict
    UNBOUNDED = "unbounded"  # internal stress without fmax makes rho arbitrarily large


_STATUS = {  # Clarabel's status names; dual infeasibility is an unbounded primal
    "Solved": RobustnessStatus.OPTIMAL,
    "AlmostSolved": RobustnessStatus.OPTIMAL_INACCURATE,
    "PrimalInfeasible": RobustnessStatus.INFEASIBLE,
    "AlmostPrimalInfeasible": RobustnessStatus.INFEASIBLE,
    "DualInfeasible": RobustnessStatus.UNBOUNDED,
    "AlmostDualInfeasible": RobustnessStatus.UNBOUNDED,
}


@dataclass(frozen=True)
class ForceRobustness:
    """Result of :func:`force_robustness`.

    Attributes:
        value: rho [N]; +inf when UNBOUNDED, nan when INFEASIBLE.
        status: the SOCP outcome.
        forces: point forces f_ij [N] in world axes, one (k_i, 3) array per contact, or None.
        points: the force points x_ij [m] in the world frame, one (k_i, 3) array per contact.
        cone_distances: each force's distance inside its exact cone,
            (mu f_n - ||f_t||) / sqrt(1 + mu^2) [N], one (k_i,) array per contact, or None;
            their minimum is `value` at the optimum.
        names: contact names, in stance order.
        seconds: wall time [s] (build and Clarabel solve).
    """

    value: float
    status: RobustnessStatus
    forces: tuple[np.ndarray, ...] | None
    points: tuple[np.ndarray, ...]
    cone_distances: tuple[np.ndarray, ...] | None
    names: tuple[str, ...]
    seconds: float


def force_robustness(
    stance: Stance,
    com: npt.ArrayLike,
    *,
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> ForceRobustness:
    """Return the force robustness rho [N] of a static stance with exact Coulomb cones.

    Args:
        stance: contacts (friction mu, force points, fmin, fmax), mass, gravity and loads.
        com: CoM position [m], world frame, shape (3,).
        tolerances: unused except for input validation; Clarabel's own tolerances apply.

    Returns:
        A :class:`ForceRobustness` (value [N], status, forces [N] in world axes).

    Raises:
        InvalidInputError: bad CoM shape or a stance without contacts.
        SolverError: if Clarabel fails (including Rust panics) or stops short of an answer.
    """
    del tolerances  # Clarabel's defaults (1e-8) are tighter than anything we report
    start = time.perf_counter()
    com_arr = np.array(com, dtype=float).ravel()
    if com_arr.shape != (3,):
        raise InvalidInputError(f"Expected com to have shape (3,) but got {com_arr.shape}")
    if not stance.contacts:
        raise InvalidInputError("stance must have at least one contact, got none")
    required = stance.required_contact_wrench(com_arr)
    points = tuple(c.transform_contact_to_world.apply(c.force_points()) for c in stance.contacts)
    sizes = [p.shape[0] for p in points]
    k = sum(sizes)
    rotations = np.concatenate([np.repeat(c.transform_contact_to_world.rotation[None], n, axis=0)
                                for c, n in zip(stance.contacts, sizes, strict=True)])
    mu = np.concatenate([np.full(n, c.friction) for c, n in zip(stance.contacts, sizes,
                                                                strict=True)])
    owner = np.repeat(np.arange(len(sizes)), sizes)
    # linear maps from the stacked forces f (3k,) to their parts
    basis = [np.zeros((k, 3 * k)) for _ in range(3)]  # contact x, y, z components
    for j in range(k):
        for axis in range(3):
            basis[axis][j, 3 * j:3 * j + 3] = rotations[j][:, axis]
    total = np.tile(np.eye(3), k)
    moment = np.hstack([skew(p) for p in np.vstack(points)])
    per_contact = np.zeros((len(sizes), k))
    per_contact[owner, np.arange(k)] = 1.0
    value, status, f = _solve_socp(
        basis=basis, mu=mu, total=total, moment=moment, per_contact=per_contact,
        required=required, fmin=np.array([c.fmin for c in stance.contacts]),
        fmax=np.array([np.inf if c.fmax is None else c.fmax for c in stance.contacts]),
    )
    if abs(value) <= _ZERO_FORCE * max(1.0, stance.weight):
        value = 0.0  # e.g. a frictionless contact: the solver returns +-1e-9 N, not a signed 0
    forces = distances = None
    if f is not None:
        cuts = np.cumsum(sizes)[:-1]
        forces = tuple(_read_only(part) for part in np.split(f.reshape(k, 3), cuts))
        f_n = basis[2] @ f
        f_t = np.hypot(basis[0] @ f, basis[1] @ f)
        inside = (mu * f_n - f_t) / np.sqrt(1.0 + mu**2)
        distances = tuple(_read_only(part) for part in np.split(inside, cuts))
    return ForceRobustness(value=value, status=status, forces=forces,
                           points=tuple(_read_only(p) for p in points),
                           cone_distances=distances,
                           names=tuple(c.name for c in stance.contacts),
                           seconds=time.perf_counter() - start)


def _solve_socp(*, basis: list[np.ndarray], mu: np.ndarray, total: np.ndarray,
                moment: np.ndarray, per_contact: np.ndarray, required: np.ndarray,
                fmin: np.ndarray, fmax: np.ndarray,
                ) -> tuple[float, RobustnessStatus, np.ndarray | None]:
    """Build the SOCP in Clarabel's form, solve it once, translate statuses and errors.

    Variables x = (f, rho), f (3k,) stacked in world axes; Clarabel minimises -rho subject to
    A x + s = b with s in (zero cone: equilibrium, 6 rows) x (nonnegative cone: fmin, fmax
    rows) x (one 3-D second-order cone per force point: s = (mu f_n - rho sqrt(1 + mu^2), f_t)).
    """
    import clarabel  # loaded by the first robustness query: `import feasibility` loads no solver

    k = mu.shape[0]
    n = 3 * k + 1
    normal_rows = per_contact @ basis[2]
    bounded = np.isfinite(fmax)
    blocks_a = [np.hstack([total, np.zeros((3, 1))]), np.hstack([moment, np.zeros((3, 1))]),
                np.hstack([-normal_rows, np.zeros((len(fmin), 1))]),
                np.hstack([normal_rows[bounded], np.zeros((int(bounded.sum()), 1))])]
    blocks_b = [required[:3], required[3:], -fmin, fmax[bounded]]
    cones_a = np.zeros((3 * k, n))
    cones_a[0::3, :-1] = -mu[:, None] * basis[2]
    cones_a[0::3, -1] = np.sqrt(1.0 + mu**2)
    cones_a[1::3, :-1] = -basis[0]
    cones_a[2::3, :-1] = -basis[1]
    a = np.vstack([*blocks_a, cones_a])
    b = np.concatenate([*blocks_b, np.zeros(3 * k)])
    q = np.zeros(n)
    q[-1] = -1.0
    cones = [clarabel.ZeroConeT(6), clarabel.NonnegativeConeT(len(fmin) + int(bounded.sum()))]
    cones += [clarabel.SecondOrderConeT(3) for _ in range(k)]
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    with clarabel_errors(lambda exc: SolverError(f"the robustness SOCP failed in Clarabel: "
                                                 f"{exc}")):
        solution = clarabel.DefaultSolver(dense_to_csc(np.zeros((n, n))), q, dense_to_csc(a),
                                          b, cones, settings).solve()
    name = str(solution.status).split(".")[-1]
    status = _STATUS.get(name)
    if status is None:
        raise SolverError(f"the robustness SOCP ended with Clarabel status {name!r}")
    if status is RobustnessStatus.UNBOUNDED:
        return np.inf, status, None
    if status is RobustnessStatus.INFEASIBLE:
        return np.nan, status, None
    x = np.array(solution.x, dtype=float)
    return float(x[-1]), status, x[:-1]


def _read_only(array: np.ndarray) -> np.ndarray:
    out = np.array(array, dtype=float, copy=True)
    out.setflags(write=False)
    return out
