r"""The wrench distribution problem as an LP: per-contact wrenches for one CoM (thesis 3.3, 3.6).

This is the thesis's "brute-force" feasibility check (3.6): a CoM position is statically
feasible iff there are contact wrenches F_i, each in its contact's polyhedron P_i (3.42, 3.44),
whose sum is the required wrench (3.26):

.. math:: \sum_i Ad(I, -x_i)^T F_i = w_{req}(c), \quad A_i (Ad(I, -x_i)^T F_i) \le b_i

where F_i = (f_i, tau_i) is about the contact position x_i in world axes, Ad(I, -x_i)^T moves
it to the world origin (tau_o = tau_i + x_i x f_i, (3.8)), A_i, b_i are the contact's WORLD
face rows (about the world origin, world axes) and w_req(c) is
:meth:`~feasibility.stance.stance.Stance.required_contact_wrench` (gravity and loads).

Building the LP (:func:`build_wrench_distribution`) is kept apart from solving it
(:func:`solve_wrench_distribution_lp`). The objective is a choice:

- ``"feasibility"``: c = 0, any feasible distribution (a vertex, often on a face's boundary);
- ``"min_norm"``: the L1 norm of the scaled wrenches sum_i |f_i|_1 + |tau_i|_1 / L (L the
  tolerances' length scale), an LP proxy for the thesis's least-squares WDP of Ch. 6: it keeps
  internal stress (thesis 3.3) no larger than needed. A true QP is not used so that
  :mod:`feasibility` needs only scipy here.

The shared pieces (:func:`build_contact_constraints` and
:meth:`Stance.required_contact_wrench_affine`) are reused by the support-polygon methods,
which free the CoM.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Literal

import numpy as np
import numpy.typing as npt

from feasibility.contacts.contact_map import contact_map
from feasibility.exceptions import EmptySetError, InvalidInputError, SolverError
from feasibility.lp import LpStatus, solve_lp
from feasibility.spatial import ReferenceFrame
from feasibility.stance.stance import Stance
from feasibility.tolerances import DEFAULT_TOLERANCES, Tolerances

__all__ = [
    "ContactConstraints",
    "DistributionResiduals",
    "WrenchDistribution",
    "WrenchDistributionLp",
    "build_contact_constraints",
    "build_wrench_distribution",
    "solve_wrench_distribution",
    "solve_wrench_distribution_lp",
]

_OBJECTIVES = ("feasibility", "min_norm")
_AXES = ("f_x", "f_y", "f_z", "tau_x", "tau_y", "tau_z")


@dataclass(frozen=True)
class ContactConstraints:
    """Every contact's face rows acting on stacked wrenches about the contact positions.

    The variables are F = (F_1; ...; F_n), F_i = (f_i [N], tau_i [N·m]) about contact i's
    position x_i in world axes, shape (6n,). Row block i is contact i's WORLD face form
    (``contact.wrench_cone(ReferenceFrame.WORLD).h``) times Ad(I, -x_i)^T.

    Attributes:
        A_ub: inequality rows, shape (m, 6n); ``A_ub @ F <= b_ub``.
        b_ub: right-hand sides [N], shape (m,).
        A_eq: equality rows, shape (k, 6n); ``A_eq @ F = b_eq``.
        b_eq: right-hand sides, shape (k,).
        ub_labels: one label per inequality row, e.g. ``"left_foot.face[3]"``.
        eq_labels: one label per equality row, e.g. ``"hand.eq[0]"``.
        ub_contact: index of the contact each inequality row belongs to, shape (m,).
        eq_contact: index of the contact each equality row belongs to, shape (k,).
        contact_map: G, shape (6, 6n): G @ F is the total wrench about the world origin (3.25).
        names: contact names, in stance order.
        points: contact positions x_i [m], world frame, shape (n, 3).
    """

    A_ub: np.ndarray
    b_ub: np.ndarray
    A_eq: np.ndarray
    b_eq: np.ndarray
    ub_labels: tuple[str, ...]
    eq_labels: tuple[str, ...]
    ub_contact: np.ndarray
    eq_contact: np.ndarray
    contact_map: np.ndarray
    names: tuple[str, ...]
    points: np.ndarray

    @property
    def n_contacts(self) -> int:
        """Number of contacts n."""
        return len(self.names)


def build_contact_constraints(stance: Stance) -> ContactConstraints:
    """Return the contact rows of the WDP for a stance (thesis (3.42), (3.44), Fig. 3.11 step 1).

    Args:
        stance: the contacts (their WORLD face forms are used).

    Returns:
        A :class:`ContactConstraints` on wrenches about each contact's position, world axes.

    Raises:
        InvalidInputError: if the stance has no contacts.
    """
    if not stance.contacts:
        raise InvalidInputError("stance must have at least one contact, got none")
    n = len(stance.contacts)
    points = np.array([c.position for c in stance.contacts])
    g = contact_map(points, np.zeros(3))  # block i = Ad(I, -x_i)^T: about x_i -> about origin
    ub_blocks: list[np.ndarray] = []
    eq_blocks: list[np.ndarray] = []
    b_ub: list[np.ndarray] = []
    b_eq: list[np.ndarray] = []
    ub_labels: list[str] = []
    eq_labels: list[str] = []
    ub_contact: list[int] = []
    eq_contact: list[int] = []
    for i, contact in enumerate(stance.contacts):
        h = contact.wrench_cone(ReferenceFrame.WORLD).h
        to_origin = g[:, 6 * i:6 * i + 6]
        for rows, rhs, blocks, rhs_list, labels, owner, tag in (
            (h.A, h.b, ub_blocks, b_ub, ub_labels, ub_contact, "face"),
            (h.A_eq, h.b_eq, eq_blocks, b_eq, eq_labels, eq_contact, "eq"),
        ):
            block = np.zeros((rows.shape[0], 6 * n))
            block[:, 6 * i:6 * i + 6] = rows @ to_origin
            blocks.append(block)
            rhs_list.append(rhs)
            labels.extend(f"{contact.name}.{tag}[{k}]" for k in range(rows.shape[0]))
            owner.extend([i] * rows.shape[0])
    return ContactConstraints(
        A_ub=_read_only(np.vstack(ub_blocks)), b_ub=_read_only(np.concatenate(b_ub)),
        A_eq=_read_only(np.vstack(eq_blocks)), b_eq=_read_only(np.concatenate(b_eq)),
        ub_labels=tuple(ub_labels), eq_labels=tuple(eq_labels),
        ub_contact=_read_only(np.array(ub_contact, dtype=int)),
        eq_contact=_read_only(np.array(eq_contact, dtype=int)),
        contact_map=_read_only(g), names=tuple(c.name for c in stance.contacts),
        points=_read_only(points),
    )


@dataclass(frozen=True)
class WrenchDistributionLp:
    """The built WDP LP: minimise c^T x s.t. A_ub x <= b_ub, A_eq x = b_eq (variables free).

    x = (F_1; ...; F_n[; s]): F_i (f [N], tau [N·m]) about contact i's position, world axes,
    and, for ``"min_norm"``, s (6n,) bounding |F| componentwise (torques scaled by 1 / L).

    Attributes:
        c: objective, shape (n_var,).
        A_ub: inequality rows, shape (m, n_var): the contact rows of
            :class:`ContactConstraints` first, then the L1 rows.
        b_ub: shape (m,).
        A_eq: equality rows, shape (k + 6, n_var): the contact equalities, then the six
            equilibrium rows G F = w_req (3.26).
        b_eq: shape (k + 6,).
        ub_labels: one label per inequality row (contact rows, then ``"l1[...]"`` rows).
        eq_labels: one label per equality row (then ``"equilibrium.f_x"`` ... ``".tau_z"``).
        constraints: the contact rows alone.
        required_wrench: w_req about the world origin, world axes, shape (6,).
        com: the CoM [m], world frame, shape (3,).
        objective: ``"feasibility"`` or ``"min_norm"``.
        length_scale: L [m] used to scale torques in the objective.
    """

    c: np.ndarray
    A_ub: np.ndarray
    b_ub: np.ndarray
    A_eq: np.ndarray
    b_eq: np.ndarray
    ub_labels: tuple[str, ...]
    eq_labels: tuple[str, ...]
    constraints: ContactConstraints
    required_wrench: np.ndarray
    com: np.ndarray
    objective: str
    length_scale: float

    @property
    def n_wrench_variables(self) -> int:
        """Number of wrench variables 6n (the first entries of x)."""
        return 6 * self.constraints.n_contacts


def build_wrench_distribution(
    stance: Stance,
    com: npt.ArrayLike,
    *,
    objective: Literal["min_norm", "feasibility"] = "min_norm",
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> WrenchDistributionLp:
    """Build the WDP LP for one CoM position (thesis (3.26) with the rows (3.42), (3.44)).

    Args:
        stance: contacts, mass, gravity and loads.
        com: CoM position [m], world frame, shape (3,).
        objective: ``"min_norm"`` (L1 norm of the scaled wrenches) or ``"feasibility"``.
        tolerances: ``length_scale`` scales torques in the objective.

    Returns:
        The typed :class:`WrenchDistributionLp`; nothing is solved.

    Raises:
        InvalidInputError: unknown objective, bad CoM shape, or a stance without contacts.
    """
    if objective not in _OBJECTIVES:
        raise InvalidInputError(f"objective must be one of {list(_OBJECTIVES)}, got {objective!r}")
    com_arr = np.array(com, dtype=float).ravel()
    if com_arr.shape != (3,):
        raise InvalidInputError(f"Expected com to have shape (3,) but got {com_arr.shape}")
    cons = build_contact_constraints(stance)
    required = stance.required_contact_wrench(com_arr)
    n6 = 6 * cons.n_contacts
    eq_labels = cons.eq_labels + tuple(f"equilibrium.{axis}" for axis in _AXES)
    if objective == "feasibility":
        a_ub, b_ub, ub_labels = cons.A_ub, cons.b_ub, cons.ub_labels
        a_eq = np.vstack([cons.A_eq, cons.contact_map])
        c = np.zeros(n6)
    else:
        scale = np.tile(np.r_[np.ones(3), np.full(3, 1.0 / tolerances.length_scale)],
                        cons.n_contacts)
        d, eye = np.diag(scale), np.eye(n6)
        a_ub = np.block([[cons.A_ub, np.zeros((cons.A_ub.shape[0], n6))], [d, -eye], [-d, -eye]])
        b_ub = np.concatenate([cons.b_ub, np.zeros(2 * n6)])
        l1 = [f"l1[{name}.{axis}]" for name in cons.names for axis in _AXES]
        ub_labels = cons.ub_labels + tuple(f"{s}+" for s in l1) + tuple(f"{s}-" for s in l1)
        a_eq = np.hstack([np.vstack([cons.A_eq, cons.contact_map]),
                          np.zeros((cons.A_eq.shape[0] + 6, n6))])
        c = np.r_[np.zeros(n6), np.ones(n6)]
    return WrenchDistributionLp(
        c=_read_only(c), A_ub=_read_only(a_ub), b_ub=_read_only(b_ub), A_eq=_read_only(a_eq),
        b_eq=_read_only(np.concatenate([cons.b_eq, required])), ub_labels=ub_labels,
        eq_labels=eq_labels, constraints=cons, required_wrench=_read_only(required),
        com=_read_only(com_arr), objective=objective, length_scale=tolerances.length_scale,
    )


@dataclass(frozen=True)
class DistributionResiduals:
    """How well a wrench distribution satisfies its LP, in newtons (torques divided by L).

    Rows are compared on the scaled wrench (f, tau / L) with every row normalised to unit norm,
    so each violation is a distance-like quantity in [N].

    Attributes:
        row_violations: a_r . F - b_r for every contact inequality row and |a_r . F - b_r| for
            every contact equality row (positive means violated) [N], shape (m + k,).
        row_labels: the rows' labels (inequalities, then equalities).
        equilibrium: the residual w_req - G F, scaled to (f [N], tau / L [N]), shape (6,).
    """

    row_violations: np.ndarray
    row_labels: tuple[str, ...]
    equilibrium: np.ndarray

    @property
    def max_violation(self) -> float:
        """Largest contact-row violation or equilibrium residual [N] (0 when all hold)."""
        worst_row = float(np.max(self.row_violations, initial=0.0))
        return max(worst_row, float(np.max(np.abs(self.equilibrium))), 0.0)

    @property
    def worst(self) -> str:
        """Label of the row (or ``"equilibrium.<axis>"``) with the largest violation."""
        eq = np.abs(self.equilibrium)
        if self.row_violations.size and float(np.max(self.row_violations)) >= float(np.max(eq)):
            return self.row_labels[int(np.argmax(self.row_violations))]
        return f"equilibrium.{_AXES[int(np.argmax(eq))]}"


@dataclass(frozen=True)
class WrenchDistribution:
    """Result of the WDP for one CoM (thesis 3.6 "brute-force" check).

    Attributes:
        status: OPTIMAL (a distribution exists) or INFEASIBLE.
        wrenches: F_i = (f [N], tau [N·m]) about each contact's position, world axes, shape
            (n_contacts, 6), or None when infeasible.
        residual: w_req - sum_i Ad(I, -x_i)^T F_i about the world origin, world axes
            (f [N], tau [N·m]), shape (6,), or None when infeasible.
        objective_value: the LP optimum (0 for ``"feasibility"``), or None.
        names: contact names, in stance order.
        seconds: wall time of build and solve [s].
        problem: the LP that was solved.
    """

    status: LpStatus
    wrenches: np.ndarray | None
    residual: np.ndarray | None
    objective_value: float | None
    names: tuple[str, ...]
    seconds: float
    problem: WrenchDistributionLp = field(repr=False, compare=False)

    @property
    def feasible(self) -> bool:
        """True when a distribution was found (status OPTIMAL)."""
        return self.status is LpStatus.OPTIMAL

    def wrench_at_origin(self) -> np.ndarray:
        """Return each F_i moved to the world origin (3.8), world axes, shape (n_contacts, 6)."""
        w = self._require_wrenches()
        g = self.problem.constraints.contact_map
        return np.array([g[:, 6 * i:6 * i + 6] @ w[i] for i in range(w.shape[0])])

    def verify(self) -> DistributionResiduals:
        """Return the violation of every contact row and of equilibrium (3.26) [N].

        Raises:
            EmptySetError: if there is no distribution (status INFEASIBLE).
        """
        w = self._require_wrenches().ravel()
        cons = self.problem.constraints
        length = self.problem.length_scale
        scale = np.tile(np.r_[np.ones(3), np.full(3, length)], cons.n_contacts)

        def violations(a: np.ndarray, b: np.ndarray) -> np.ndarray:
            a_scaled = a * scale  # rows acting on (f, tau / L)
            norms = np.linalg.norm(a_scaled, axis=1)
            norms[norms == 0] = 1.0
            return (a @ w - b) / norms

        rows = np.concatenate([violations(cons.A_ub, cons.b_ub),
                               np.abs(violations(cons.A_eq, cons.b_eq))])
        residual = self.problem.required_wrench - cons.contact_map @ w
        scaled = residual / np.r_[np.ones(3), np.full(3, length)]
        return DistributionResiduals(row_violations=_read_only(rows),
                                     row_labels=cons.ub_labels + cons.eq_labels,
                                     equilibrium=_read_only(scaled))

    def _require_wrenches(self) -> np.ndarray:
        if self.wrenches is None:
            raise EmptySetError(
                f"no wrench distribution to use: the LP is {self.status.value}"
            )
        return self.wrenches


def solve_wrench_distribution_lp(problem: WrenchDistributionLp) -> WrenchDistribution:
    """Solve a built WDP LP on HiGHS (via :func:`feasibility.lp.solve_lp`).

    Args:
        problem: from :func:`build_wrench_distribution`.

    Returns:
        A :class:`WrenchDistribution` with wrenches about each contact's position, world axes.

    Raises:
        SolverError: if HiGHS fails or reports the (bounded) LP unbounded.
    """
    start = time.perf_counter()
    result = solve_lp(problem.c, A_ub=problem.A_ub, b_ub=problem.b_ub, A_eq=problem.A_eq,
                      b_eq=problem.b_eq)
    names = problem.constraints.names
    if result.status is LpStatus.UNBOUNDED:  # the objective is >= 0 or 0: cannot happen
        raise SolverError("HiGHS reported the wrench distribution LP unbounded")
    if result.status is not LpStatus.OPTIMAL or result.x is None:
        return WrenchDistribution(status=LpStatus.INFEASIBLE, wrenches=None, residual=None,
                                  objective_value=None, names=names,
                                  seconds=time.perf_counter() - start, problem=problem)
    n6 = problem.n_wrench_variables
    wrenches = result.x[:n6].reshape(-1, 6).copy()
    residual = problem.required_wrench - problem.constraints.contact_map @ result.x[:n6]
    return WrenchDistribution(
        status=LpStatus.OPTIMAL, wrenches=_read_only(wrenches), residual=_read_only(residual),
        objective_value=result.objective, names=names, seconds=time.perf_counter() - start,
        problem=problem,
    )


def solve_wrench_distribution(
    stance: Stance,
    com: npt.ArrayLike,
    *,
    objective: Literal["min_norm", "feasibility"] = "min_norm",
    tolerances: Tolerances = DEFAULT_TOLERANCES,
) -> WrenchDistribution:
    """Find contact wrenches that hold the stance statically with the CoM at `com` (3.26, 3.6).

    Args:
        stance: contacts, mass, gravity and loads (the loads enter the required wrench).
        com: CoM position [m], world frame, shape (3,).
        objective: ``"min_norm"`` (least L1 norm, little internal stress) or ``"feasibility"``.
        tolerances: ``length_scale`` scales torques in the objective.

    Returns:
        A :class:`WrenchDistribution`: status, wrenches (n_contacts, 6) about each contact's
        position in world axes, residual and :meth:`WrenchDistribution.verify`.
    """
    start = time.perf_counter()
    problem = build_wrench_distribution(stance, com, objective=objective, tolerances=tolerances)
    result = solve_wrench_distribution_lp(problem)
    return WrenchDistribution(
        status=result.status, wrenches=result.wrenches, residual=result.residual,
        objective_value=result.objective_value, names=result.names,
        seconds=time.perf_counter() - start, problem=problem,
    )


def _read_only(array: np.ndarray) -> np.ndarray:
    out = np.array(array, dtype=float if array.dtype.kind == "f" else array.dtype, copy=True)
    out.setflags(write=False)
    return out
