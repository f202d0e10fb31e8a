"""`ReducedWrenchQp`: the cQP (6.9)-(6.14) on reduced variables, refilled in place each step.

The same problem as :func:`balance.control.wrench_qp.build_wrench_qp`, written on
x = (z_1, ..., z_psi_sup, F_int) with each support wrench in its own contact axes and its
equalities substituted (:class:`SupportReduction`):

    F = T x + F0,   T = blkdiag(R^_1 N_1, ..., R^_sup N_sup, I),  F0 = (R^_i o_i; 0),

R^_i = blkdiag(R_i, R_i) (contact to world). Then, with G = Ad^T and H = G T,

    P = H^T Q_c H + T^T Q T,   q = H^T Q_c (G F0 - w) + T^T Q (F0 - F_ref)          (6.9)-(6.12)
    A_i N_i z_i <= b_i - A_i o_i  (constant in contact axes)                         (6.13)
    -tau_max <= -J'^T F = -(B x + c) <= tau_max,  B = J'^T T, c = J'^T F0             (6.14)

with Q = blkdiag(Q_sup, Q_int) and F_ref = (F_sup^def; -F_int^cpl).

Lifted form (``lifted=True``, the default for more than 12 variables): H^T Q_c H couples every
variable, so P is dense. With y = Q_c^(1/2) H x (6 extra variables, 6 equality rows) the same
cost is

    1/2 y^T y + y^T Q_c^(1/2) (G F0 - w) + 1/2 x^T T^T Q T x + x^T T^T Q (F0 - F_ref),
    Q_c^(1/2) H x - y = 0,

whose P = blkdiag(T^T Q T, I) is block diagonal (constant for isotropic support weights): the
interior-point KKT systems factor with less fill. The minimiser's x is the same. Which form
is faster depends on the size (bench/README.md, dense against lifted on the G1).

Fixed size (6.108)-(6.112): every support stays in the QP; an inactive one's contact rows are
relaxed to b_i + RELAXED_SLACK |a_i| (:meth:`ReducedWrenchQp.relax_support`), so that a contact
switch changes only the weights (:meth:`ReducedWrenchQp.set_weights`), F^def and b, never the
structure. The solvers re-read P and b when ``p_version`` or ``b_version`` changes.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

from balance.control.support_reduction import SupportReduction

__all__ = ["RELAXED_SLACK", "ReducedWrenchQp"]

#: How far [N, N·m per unit-norm row] an inactive support's rows are moved out (b_i -> "an
#: unrealistically high value", 6.7.2, finite for the solvers: AMB-21 of the thesis notes).
RELAXED_SLACK = 1e6

#: Above this many reduced variables the lifted form is the default (measured on the G1:
#: bench/README.md).
LIFT_ABOVE = 12


class ReducedWrenchQp:
    """Preallocated data of the reduced cQP; :meth:`update` refills it from one step's state.

    Variables: x (nx,) then, when `lifted`, y (6,); n_vars = nx (+ 6).

    Attributes (after :meth:`update`):
        p: (n_vars, n_vars) symmetric; q: (n_vars,). p_constant: P never changes; p_mask: its
            structural nonzeros (block diagonal when lifted).
        eq_a: (n_eq, n_vars), eq_b: (n_eq,): equality rows eq_a x = eq_b (n_eq = 6 when
            lifted, else 0); eq_mask: eq_a's structural nonzeros.
        contact_a: (r, n_vars) block diagonal, constant; contact_b: (r,), constant.
        torque_map: B (n, n_vars), formed on first use after each update (a step certified
            on its last active set needs only a few of its rows, :meth:`torque_rows`);
            torque_offset: c (n,), so tau = -(B x + c) [N·m].
        joint_jacobian: J' (6 psi, n) of the last update (the caller's array).
        contact_unit_a: the contact rows unit-normalised (r, n_vars); contact_unit_b: (r,).
        transform: T (6 psi, nx); offset: F0 (6 psi,) [N, N·m], world axes.
        torque_limits: tau_max (n,) [N·m].
        has_offset: some support has F0 != 0 (else c = 0 and F = T x).
    """

    def __init__(self, reductions: Sequence[SupportReduction], n_interaction: int, *,
                 q_com: npt.ArrayLike, q_sup: npt.ArrayLike, q_int: npt.ArrayLike,
                 torque_limits: npt.ArrayLike, lifted: bool | None = None) -> None:
        self.reductions = tuple(reductions)
        n_sup = len(self.reductions)
        sizes = [r.size for r in self.reductions] + [6] * n_interaction
        self.columns = np.concatenate([[0], np.cumsum(sizes)]).astype(int)
        self.nx = nx = int(self.columns[-1])
        self.lifted = nx > LIFT_ABOVE if lifted is None else bool(lifted)
        self.n_vars = nv = nx + 6 if self.lifted else nx
        psi = n_sup + n_interaction
        self.n_support = n_sup
        self.q_com = np.asarray(q_com, float).copy()
        self.weights = np.concatenate([np.asarray(q_sup, float), np.asarray(q_int, float)])
        if self.weights.shape != (6 * psi,) or self.q_com.shape != (6,):
            raise ValueError("q_com must have 6 entries, q_sup and q_int 6 per task")
        self._sqrt_q_com = np.sqrt(self.q_com)
        self.torque_limits = np.asarray(torque_limits, float).copy()
        n = self.torque_limits.shape[0]
        self.transform = np.zeros((6 * psi, nx))
        for k in range(n_interaction):
            c = self.columns[n_sup + k]
            self.transform[6 * (n_sup + k):6 * (n_sup + k) + 6, c:c + 6] = np.eye(6)
        self.offset = np.zeros(6 * psi)
        self.has_offset = any(np.any(r.offset != 0.0) for r in self.reductions)
        self.contact_a, self.contact_b = self._contact_rows()
        self._init_relaxation()
        self.reference = np.zeros(6 * psi)
        self._gram = self._constant_gram()
        self.p = np.zeros((nv, nv))
        self.q = np.zeros(nv)
        self.p_constant = self.lifted and self._gram is not None
        self.p_mask = np.ones((nv, nv), dtype=bool)
        self.eq_a = np.zeros((6 if self.lifted else 0, nv))
        self.eq_b = np.zeros(self.eq_a.shape[0])
        self.eq_mask = np.zeros(self.eq_a.shape, dtype=bool)
        if self.lifted:
            self._lift()
        self._h = np.zeros((6, nx))
        self._t_blocks, looped = self._rotation_blocks()
        self._looped_blocks = self._looped_views(looped)
        self._int_cols = slice(int(self.columns[n_sup]), nx)
        self._int_weights = self.weights[6 * n_sup:]
        self._neg_sqrt_q_com = -self._sqrt_q_com
        self._sqrt_q_com_col = self._sqrt_q_com[:, None]
        self._scaled_map = np.zeros((6, 6 * psi))
        norms = np.maximum(np.linalg.norm(self.contact_a, axis=1), 1e-300)
        self.contact_unit_a = self.contact_a / norms[:, None]
        self.contact_unit_b = self.contact_b / norms
        self._torque_map = np.zeros((n, nv))
        self._torque_map_stale = True
        self.joint_jacobian = np.zeros((6 * psi, n))
        self.torque_offset = np.zeros(n)

    def _init_relaxation(self) -> None:
        """Every support active; each one's slice of the contact rows; versions at 0."""
        self._support_rows, start = [], 0
        for r in self.reductions:
            self._support_rows.append(slice(start, start + r.a.shape[0]))
            start += r.a.shape[0]
        self._b_active = self.contact_b.copy()
        self.relaxed = np.zeros(self.n_support, dtype=bool)
        #: bumped whenever P's constant part or the contact b change (the solvers re-read them)
        self.p_version = 0
        self.b_version = 0

    def relax_support(self, k: int, *, relaxed: bool) -> None:
        """Relax (or restore) support k's contact rows: b_i + RELAXED_SLACK |a_i| (6.111).

        Raises:
            ValueError: support k has equality rows (substituted out: they cannot be relaxed).
        """
        if bool(self.relaxed[k]) == bool(relaxed):
            return
        if relaxed and self.reductions[k].size < 6:
            raise ValueError("a support with equality rows cannot be made inactive")
        rows = self._support_rows[k]
        norms = np.linalg.norm(self.contact_a[rows], axis=1)
        self.contact_b[rows] = self._b_active[rows] + (RELAXED_SLACK * norms if relaxed else 0.0)
        self.contact_unit_b[rows] = self.contact_b[rows] / np.maximum(norms, 1e-300)
        self.relaxed[k] = relaxed
        self.b_version += 1

    def set_weights(self, k: int, weights: npt.ArrayLike) -> None:
        """Set task k's diagonal (6,) of Q (supports first, then interactions), world axes."""
        w = np.asarray(weights, float)
        if w.shape != (6,) or np.any(w <= 0.0):
            raise ValueError("a weight is a positive 6-vector")
        self.weights[6 * k:6 * k + 6] = w
        self._gram = self._constant_gram()
        self.p_constant = self.lifted and self._gram is not None
        if self.lifted and self._gram is not None:
            self.p[:self.nx, :self.nx] = self._gram
        self.p_version += 1

    def _rotation_blocks(self) -> tuple[np.ndarray | None, tuple[int, ...]]:
        """Return a view of T's R_i blocks, and the supports written one by one.

        The view (j, 2, 3, 3) covers the first j supports without equalities (N_i = I, so
        T_i = blkdiag(R_i, R_i)); the others are written each step from their bases.
        """
        j = 0
        while j < self.n_support and self.reductions[j].size == 6 and np.array_equal(
                self.reductions[j].basis, np.eye(6)) and not np.any(self.reductions[j].offset):
            j += 1
        rows, cols = self.transform.strides
        view = None
        if j:
            view = np.lib.stride_tricks.as_strided(
                self.transform, shape=(j, 2, 3, 3),
                strides=(6 * (rows + cols), 3 * (rows + cols), rows, cols), writeable=True)
        return view, tuple(range(j, self.n_support))

    def _looped_views(self, looped: tuple[int, ...]) -> list[tuple]:
        """Return the blocks of T written support by support each step.

        Per support: (k, T's force block (3, k_i) as a view, N_f or None when it is zero, the
        torque block, N_t or None). A point contact's N_t is zero: its block is never written.
        """
        blocks = []
        for k in looped:
            rows, cols = 6 * k, slice(self.columns[k], self.columns[k + 1])
            basis = self.reductions[k].basis
            blocks.append((k, self.transform[rows:rows + 3, cols],
                           basis[:3].copy() if np.any(basis[:3]) else None,
                           self.transform[rows + 3:rows + 6, cols],
                           basis[3:].copy() if np.any(basis[3:]) else None))
        return blocks

    def _contact_rows(self) -> tuple[np.ndarray, np.ndarray]:
        """Return the constant contact rows (r, n_vars), block diagonal, and their (r,) b."""
        rows = sum(r.a.shape[0] for r in self.reductions)
        a, b = np.zeros((rows, self.n_vars)), np.zeros(rows)
        start = 0
        for k, r in enumerate(self.reductions):
            stop = start + r.a.shape[0]
            a[start:stop, self.columns[k]:self.columns[k + 1]] = r.a
            b[start:stop] = r.b
            start = stop
        return a, b

    def _constant_gram(self) -> np.ndarray | None:
        """Return T^T Q T (nx, nx) when it is constant, else None.

        It is constant when every support weight is isotropic within its force and its torque
        block (R^T q I R = q I): then it is blkdiag(N_i^T Q_i N_i, Q_int).
        """
        w = self.weights[:6 * self.n_support].reshape(-1, 2, 3)
        if not np.all(w == w[:, :, :1]):
            return None
        gram = np.zeros((self.nx, self.nx))
        for k in range(len(self.columns) - 1):
            cols = slice(self.columns[k], self.columns[k + 1])
            basis = self.reductions[k].basis if k < self.n_support else np.eye(6)
            gram[cols, cols] = basis.T @ (self.weights[6 * k:6 * k + 6, None] * basis)
        return gram

    def _lift(self) -> None:
        """Set the lifted form's constant parts: P = blkdiag(T_i^T Q_i T_i, I), the -I of y."""
        nx = self.nx
        self.p_mask[:] = False
        for k in range(len(self.columns) - 1):
            cols = slice(self.columns[k], self.columns[k + 1])
            self.p_mask[cols, cols] = True
        self.p_mask[nx:, nx:] = np.eye(6, dtype=bool)
        self.p[nx:, nx:] = np.eye(6)
        if self._gram is not None:
            self.p[:nx, :nx] = self._gram
        self.eq_a[:, nx:] = -np.eye(6)
        self.eq_mask[:, :nx] = self._h_pattern()
        self.eq_mask[:, nx:] = np.eye(6, dtype=bool)

    def _h_pattern(self) -> np.ndarray:
        """H = G T's structural nonzeros (6, nx): G's force rows hold only identities."""
        g = np.zeros((6, self.transform.shape[0]), dtype=bool)
        for k in range(self.transform.shape[0] // 6):
            g[:, 6 * k:6 * k + 6] = True
            g[:3, 6 * k + 3:6 * k + 6] = False
        t = np.zeros(self.transform.shape, dtype=bool)
        for k in range(len(self.columns) - 1):
            cols = slice(self.columns[k], self.columns[k + 1])
            if k < self.n_support:
                basis = self.reductions[k].basis != 0.0
                t[6 * k:6 * k + 3, cols] = basis[:3].any(axis=0)  # R N_f: rotations mix rows
                t[6 * k + 3:6 * k + 6, cols] = basis[3:].any(axis=0)
            else:
                t[6 * k:6 * k + 6, cols] = True
        return (g.astype(float) @ t.astype(float)) != 0.0

    def update(self, *, wrench_map: np.ndarray, joint_jacobian: np.ndarray,
               support_rotations: np.ndarray, com_wrench: np.ndarray,
               interaction_wrench: np.ndarray, support_default: np.ndarray | None = None
               ) -> None:
        """Refill P, q (and the equality rows), B, c for one step.

        Args:
            wrench_map: G = Ad^T (6, 6 psi), world axes (3.21).
            joint_jacobian: J' (6 psi, n) (3.22).
            support_rotations: R_i (psi_sup, 3, 3), contact to world.
            com_wrench: w = m g0 + F_c^cpl (6,) [N, N·m] at the CoM, world axes.
            interaction_wrench: F_int^cpl (6 psi_int,).
            support_default: F_sup^def (6 psi_sup,), world axes (default 0).
        """
        t, f0, nx = self.transform, self.offset, self.nx
        if self._t_blocks is not None:  # T_i = blkdiag(R_i, R_i), all such supports at once
            self._t_blocks[:] = support_rotations[:self._t_blocks.shape[0], None]
        for k, force_view, force_basis, torque_view, torque_basis in self._looped_blocks:
            rot = support_rotations[k]
            if force_basis is not None:  # R N_f, R N_t; a zero block stays zero
                np.matmul(rot, force_basis, out=force_view)
            if torque_basis is not None:
                np.matmul(rot, torque_basis, out=torque_view)
            if self.has_offset:
                r, rows = self.reductions[k], 6 * k
                f0[rows:rows + 3] = rot @ r.offset[:3]
                f0[rows + 3:rows + 6] = rot @ r.offset[3:]
        if self._gram is None:
            t_q_t = t.T @ (self.weights[:, None] * t)
        q_x, q_y = self.q[:nx], self.q[nx:]
        plain = support_default is None and not self.has_offset
        if plain:  # T^T Q (F0 - F_ref) = (0; Q_int F_int^cpl): T's interaction block is I
            q_x[:self._int_cols.start] = 0.0
            np.multiply(self._int_weights, interaction_wrench, out=q_x[self._int_cols])
        else:
            n6, ref = 6 * self.n_support, self.reference
            ref[:n6] = 0.0 if support_default is None else support_default
            np.negative(interaction_wrench, out=ref[n6:])
            np.matmul(t.T, self.weights * (f0 - ref), out=q_x)
        # the CoM residual's linear part: G F0 - w
        residual = wrench_map @ f0 - com_wrench if self.has_offset else None
        if self.lifted:  # Q_c^(1/2) H = (Q_c^(1/2) G) T; q_y = Q_c^(1/2) (G F0 - w)
            np.multiply(self._sqrt_q_com_col, wrench_map, out=self._scaled_map)
            np.matmul(self._scaled_map, t, out=self.eq_a[:, :nx])
            if residual is None:
                np.multiply(self._neg_sqrt_q_com, com_wrench, out=q_y)
            else:
                np.multiply(self._sqrt_q_com, residual, out=q_y)
            if self._gram is None:
                self.p[:nx, :nx] = t_q_t
        else:  # P = H^T Q_c H + T^T Q T, q += H^T Q_c (G F0 - w)
            h = np.matmul(wrench_map, t, out=self._h)
            qh = self.q_com[:, None] * h
            np.matmul(h.T, qh, out=self.p)
            self.p += self._gram if self._gram is not None else t_q_t
            q_x -= qh.T @ com_wrench if residual is None else -(qh.T @ residual)
        if self.has_offset:
            np.matmul(joint_jacobian.T, f0, out=self.torque_offset)
        self.joint_jacobian = joint_jacobian
        self._torque_map_stale = True

    @property
    def torque_map(self) -> np.ndarray:
        """B = J'^T T (n, n_vars) of the last update (the lifted y's columns are zero)."""
        if self._torque_map_stale:
            np.matmul(self.joint_jacobian.T, self.transform, out=self._torque_map[:, :self.nx])
            self._torque_map_stale = False
        return self._torque_map

    def torque_rows(self, joints: np.ndarray, out: np.ndarray) -> None:
        """Write B's rows `joints` (k,) into `out` (k, nx): (J'_j)^T T, without forming B."""
        np.matmul(self.joint_jacobian.T[joints], self.transform, out=out)

    def joint_torques(self, wrenches: np.ndarray, out: np.ndarray) -> None:
        """Write B x + c = J'^T F (n,) [N·m] of the wrenches F = T x + F0 into `out`."""
        np.matmul(self.joint_jacobian.T, wrenches, out=out)

    def wrenches(self, x: np.ndarray) -> np.ndarray:
        """Return F = T x + F0 (6 psi,) [N, N·m], world axes about each task frame."""
        if self.has_offset:
            return self.transform @ x[:self.nx] + self.offset
        return self.transform @ x[:self.nx]
