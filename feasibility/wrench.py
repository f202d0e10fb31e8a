"""Wrench frame changes: the adjoint of thesis Def. 3.2 and its uses (3.5), (3.8).

A wrench is (f, tau) with tau = r x f about a named point (house rule, thesis-ch3.md A1); arrays
are ordered (f_x, f_y, f_z, tau_x, tau_y, tau_z), force [N] first, torque [N·m] second.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from feasibility.spatial import Transform, skew
from feasibility.spatial import _finite_array as _array  # shared shape/finiteness check

__all__ = ["adjoint", "shift_wrench", "wrench_to_contact_matrix", "wrench_to_world_matrix"]



def adjoint(rotation: npt.ArrayLike, translation: npt.ArrayLike) -> np.ndarray:
    """Return the adjoint Ad(R, x) = [[R, S(x) R], [0, R]] of thesis Def. 3.2.

    With R = R_AB and x = ^A x_AB (pose of frame B in frame A), Ad maps twists of B to twists
    of A (3.4) and its transpose maps wrenches the other way, ^B F = Ad^T ^A F (3.5).

    Args:
        rotation: R, shape (3, 3) (not checked for orthonormality).
        translation: x [m], shape (3,).

    Returns:
        Ad(R, x), shape (6, 6).
    """
    r = _array(rotation, "rotation", (3, 3))
    x = _array(translation, "translation", (3,))
    ad = np.zeros((6, 6))
    ad[:3, :3] = r
    ad[:3, 3:] = skew(x) @ r
    ad[3:, 3:] = r
    return ad


def wrench_to_world_matrix(transform_contact_to_world: Transform) -> np.ndarray:
    """Return Ad(R, x)^{-T}: contact wrench about the contact origin -> about the world origin.

    For the pose (R, x) of the contact frame in the world, a wrench (f, tau) about the contact
    origin in contact axes maps to (R f, x x R f + R tau) about the world origin in world axes
    (thesis (3.5) with A = world, B = contact; Fig. 3.11 step 1 with the rotation kept, A3):

    .. math:: Ad(R, x)^{-T} = [[R, 0], [S(x) R, R]]

    Args:
        transform_contact_to_world: pose of the contact frame in the world frame.

    Returns:
        The (6, 6) matrix acting on (f [N], tau [N·m]).
    """
    r = transform_contact_to_world.rotation
    m = np.zeros((6, 6))
    m[:3, :3] = r
    m[3:, :3] = skew(transform_contact_to_world.translation) @ r
    m[3:, 3:] = r
    return m


def wrench_to_contact_matrix(transform_contact_to_world: Transform) -> np.ndarray:
    """Return Ad(R, x)^T: wrench about the world origin (world axes) -> contact frame.

    The inverse of :func:`wrench_to_world_matrix` (thesis (3.5)): (f, tau) about the world
    origin in world axes maps to (R^T f, R^T (tau - x x f)) about the contact origin in contact
    axes. A contact's world H-rows are its local rows times this matrix (Fig. 3.11 step 1, A3).

    Args:
        transform_contact_to_world: pose of the contact frame in the world frame.

    Returns:
        The (6, 6) matrix Ad(R, x)^T.
    """
    return adjoint(
        transform_contact_to_world.rotation, transform_contact_to_world.translation
    ).T


def shift_wrench(
    wrench: npt.ArrayLike, from_point: npt.ArrayLike, to_point: npt.ArrayLike
) -> np.ndarray:
    r"""Move a wrench to another reference point, keeping its axes (thesis (3.8)).

    .. math:: f_{to} = f_{from}, \quad \tau_{to} = \tau_{from} + (x_{from} - x_{to}) \times f

    Args:
        wrench: (f [N], tau [N·m]) about `from_point`, shape (6,), any axes (world usually).
        from_point: the current reference point [m], shape (3,), same axes.
        to_point: the new reference point [m], shape (3,), same axes.

    Returns:
        (f, tau) about `to_point`, same axes, shape (6,).
    """
    w = _array(wrench, "wrench", (6,))
    p_from = _array(from_point, "from_point", (3,))
    p_to = _array(to_point, "to_point", (3,))
    out = w.copy()
    out[3:] = w[3:] + np.cross(p_from - p_to, w[:3])
    return out
