"""The MCB's end-effector tasks: supports (6.13) and interactions (6.3), as the cQP sees them.

A support may start inactive (``active=False``): it stays in the fixed-size cQP (6.108)-(6.112)
with its contact rows relaxed by a large finite b (:mod:`balance.control.reduced_wrench_qp`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from balance.control.compliance import CartesianCompliance
from balance.control.gains import McbGains
from balance.control.support_reduction import SupportReduction
from feasibility.contacts import Contact
from feasibility.spatial import Transform

__all__ = ["EQUALITY_BAND", "InteractionTask", "SupportTask", "interaction_compliance"]

#: Half-width [N, N·m per unit row] of the row pairs that stand for a switchable support's
#: equalities (an interior-point solver needs an interior; 1e-4 N·m is below every tolerance
#: of the validation).
EQUALITY_BAND = 1e-4


@dataclass(frozen=True)
class SupportTask:
    """A support end-effector: a robot frame and its contact model (6.13).

    Attributes:
        name: the contact's name.
        frame: robot contact frame.
        a_local: inequality rows (r, 6) on the local wrench (f; tau) about the frame origin,
            contact axes (the contact's face matrix).
        b: (r,) right-hand side [N, N·m].
        a_eq_local: equality rows (e, 6), same axes (a frictionless point contact's); may be
            empty.
        b_eq: (e,).
        surface_rotation: R_S (3, 3), the surface's contact axes to world (z the normal into
            the robot), fixed when the contact is made (Assumption 3.2, thesis 3.4.3): the rows
            act on the wrench in these axes, whatever the link's rotation. None: the link's
            rotation at the controller's first step.
        active: whether the contact model holds from the start (False: its rows are relaxed,
            (6.111) with b_i -> large; its Q block defaults to the interaction weight q_int).
            A support that starts inactive keeps all 6 wrench coordinates, its equalities as
            row pairs A_eq F <= b_eq + EQUALITY_BAND, -A_eq F <= -b_eq + EQUALITY_BAND (so
            that they can be relaxed too); one that starts active has them substituted out
            and cannot be made inactive when it has any.
    """

    name: str
    frame: str
    a_local: np.ndarray
    b: np.ndarray
    a_eq_local: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))
    b_eq: np.ndarray = field(default_factory=lambda: np.zeros(0))
    surface_rotation: np.ndarray | None = None
    active: bool = True

    @classmethod
    def from_contact(cls, contact: Contact, frame: str, *, active: bool = True) -> SupportTask:
        """Build from a feasibility contact (its face matrix, (3.42) / (3.44) / polygon).

        The rows are held in the contact's own axes (its surface), not the link's.
        """
        face = contact.face_matrix()
        return cls(contact.name, frame, np.asarray(face.A, float), np.asarray(face.b, float),
                   np.asarray(face.A_eq, float).reshape(-1, 6),
                   np.asarray(face.b_eq, float).reshape(-1),
                   np.array(contact.transform_contact_to_world.rotation, dtype=float),
                   active=active)

    def stacked_rows(self) -> tuple[np.ndarray, np.ndarray]:
        """Return (A, b) with the equalities as +- inequality pairs (the reference cQP's rows)."""
        return (np.vstack([self.a_local, self.a_eq_local, -self.a_eq_local]),
                np.concatenate([self.b, self.b_eq, -self.b_eq]))

    def reduction(self) -> SupportReduction:
        """Return the reduced coordinates: the equalities substituted out when it is active.

        An inactive support's equalities become banded row pairs (see `active`).
        """
        if self.active or not self.a_eq_local.shape[0]:
            return SupportReduction.from_rows(self.a_local, self.b, self.a_eq_local, self.b_eq)
        band = EQUALITY_BAND * np.linalg.norm(self.a_eq_local, axis=1)
        return SupportReduction.from_rows(
            np.vstack([self.a_local, self.a_eq_local, -self.a_eq_local]),
            np.concatenate([self.b, self.b_eq + band, band - self.b_eq]), np.zeros((0, 6)),
            np.zeros(0))


@dataclass(frozen=True)
class InteractionTask:
    """An interaction end-effector held by a compliance (6.3) plus a feedforward wrench.

    Attributes:
        name: task name.
        frame: robot frame.
        transform_target_to_world: set point pose.
        feedforward: wrench (6,) [N, N·m] the robot exerts on the environment, world axes, about
            the frame (e.g. +z to hold a box, Exp. 2's 62 N).
        stiffness: diagonal (6,) [N/m, N·m/rad] of this task's compliance (default: the gains'
            ``int_stiffness``); damping: its (6,) [N·s/m, N·m·s/rad] (default ``int_damping``).
    """

    name: str
    frame: str
    transform_target_to_world: Transform
    feedforward: np.ndarray = field(default_factory=lambda: np.zeros(6))
    stiffness: np.ndarray | None = None
    damping: np.ndarray | None = None


def interaction_compliance(task: InteractionTask, gains: McbGains) -> CartesianCompliance:
    """Return the compliance (6.3) of `task`: its own diagonal gains, else the gains' int_*."""
    stiffness = np.asarray(gains.int_stiffness if task.stiffness is None else task.stiffness)
    damping = np.asarray(gains.int_damping if task.damping is None else task.damping)
    return CartesianCompliance(np.diag(stiffness[:3]), np.diag(stiffness[3:]), np.diag(damping))
