"""A point contact at the contact-frame origin with a friction pyramid (thesis 3.4.3, (3.43)).

The contact transmits a force f in the pyramid and no torque about its origin. Friction 0 is the
thesis's frictionless point contact (3.44): f_x = f_y = tau_x = tau_y = tau_z = 0 and
f_z >= fmin. The thesis writes those five equalities as pairs of opposite inequalities; here they
are equality rows (``A_eq``) so that the set's dimension is explicit. A point contact with
friction is not in the thesis (its A9 open choice); it is the usual pyramid of (3.37).
"""

from __future__ import annotations

import numpy as np

from feasibility.contacts.contact import Contact, pyramid_forces

__all__ = ["PointContact"]

_NO_TORQUE = np.eye(6)[3:]
_FRICTIONLESS = np.eye(6)[[0, 1, 3, 4, 5]]


class PointContact(Contact):
    """A point contact at the origin of its frame (hands, toe-off edges; thesis Fig. 3.8).

    Its face form is, in the contact frame: -f_z <= -fmin (3.43), the pyramid faces on
    (f_x, f_y, f_z) (none for friction 0) and the equalities tau = 0 (and f_x = f_y = 0 for
    friction 0, (3.44)). Its span form has the pyramid edges (0, 0, 1, 0, 0, 0 for friction 0)
    as rays, normalised to f_z = 1. See :class:`Contact` for the attributes.
    """

    def force_points(self) -> np.ndarray:
        """Return the single force point, the contact-frame origin [m], shape (1, 3)."""
        return np.zeros((1, 3))

    def _cone_rows(self) -> tuple[np.ndarray, np.ndarray]:
        if self._friction == 0:
            return np.zeros((0, 6)), _FRICTIONLESS.copy()
        rows = np.zeros((self._pyramid.edges, 6))
        rows[:, :3] = self._pyramid.face_rows(self._friction)
        return rows, _NO_TORQUE.copy()

    def _cone_generators(self) -> np.ndarray:
        forces = pyramid_forces(self._pyramid, self._friction)
        return np.hstack([forces, np.zeros((forces.shape[0], 3))])
