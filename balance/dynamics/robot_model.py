"""`RobotModel`: the Pinocchio model of a profile's MJCF or URDF file, with its contact frames.

Pinocchio conventions stay inside this adapter: configurations q (nq,) hold the base quaternion as
(x, y, z, w) and velocities v (nv,) hold the base twist in base (local) axes; see
:mod:`balance.conventions` for the MuJoCo side. ``data.oMf`` (Pinocchio's "origin-to-frame"
placements) is read only here.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import numpy.typing as npt
import pinocchio as pin

from balance.exceptions import RobotModelError
from balance.robots.profile import RobotProfile
from feasibility.spatial import Transform

__all__ = ["RobotModel"]

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


class RobotModel:
    """A floating-base robot: mass, CoM, M(q), g(q), frame poses and Jacobians.

    Call :meth:`update` with (q, v) before reading kinematic quantities; they refer to the last
    update.

    Raises:
        RobotModelError: on construction, when the file cannot be parsed, has no free joint, or a
            profile frame names a body the model lacks.
    """

    def __init__(self, profile: RobotProfile) -> None:
        path = profile.model_path()
        model = self._build(path)
        if model.nq != model.nv + 1 or model.joints[1].shortname() != "JointModelFreeFlyer":
            raise RobotModelError(f"robot model {path} has no floating base (free joint)")
        self.profile = profile
        self._frame_ids: dict[str, int] = {}
        for frame in profile.contact_frames:
            if not model.existBodyName(frame.body):
                raise RobotModelError(f"robot {profile.name!r}: contact frame {frame.name!r} "
                                      f"is on body {frame.body!r}, which the model lacks")
            body_id = model.getBodyId(frame.body)
            parent = model.frames[body_id]
            t = frame.transform_frame_to_body
            placement = parent.placement * pin.SE3(t.rotation, t.translation)
            new = pin.Frame(f"contact:{frame.name}", parent.parentJoint, body_id, placement,
                            pin.FrameType.OP_FRAME)
            self._frame_ids[frame.name] = model.addFrame(new, append_inertia=False)
        self.model = model
        self.data = model.createData()
        self.joint_names: tuple[str, ...] = tuple(model.names[2:])
        self.n_joints = model.nv - 6
        self.mass = float(pin.computeTotalMass(model))
        self.torque_limits = np.array(model.effortLimit[6:], dtype=float)
        self.q_lower = np.array(model.lowerPositionLimit[7:], dtype=float)
        self.q_upper = np.array(model.upperPositionLimit[7:], dtype=float)
        self.q = pin.neutral(model)
        self.v = np.zeros(model.nv)
        self._mass_matrix = np.zeros((model.nv, model.nv))
        self._lower = np.tril_indices(model.nv, -1)
        # Pinocchio 3 fills only M's upper triangle, later versions all of it: check once
        probe = model.createData()
        upper = np.array(pin.crba(model, probe, pin.neutral(model)))
        self._crba_symmetric = bool(np.allclose(upper, upper.T, rtol=0.0, atol=1e-12))

    @staticmethod
    def _build(path) -> pin.Model:
        """Pinocchio model of an MJCF (free joint from the file) or URDF (floating root link)."""
        try:
            if path.suffix.lower() == ".urdf":
                return pin.buildModelFromUrdf(str(path), pin.JointModelFreeFlyer())
            return pin.buildModelFromMJCF(str(path), pin.JointModelFreeFlyer())
        except (ValueError, RuntimeError, TypeError) as exc:  # Pinocchio's errors, with reason
            try:
                if path.suffix.lower() != ".urdf":
                    return pin.buildModelFromMJCF(str(path))
            except (ValueError, RuntimeError, TypeError):  # the first error is the one to report
                pass
            raise RobotModelError(f"cannot build a Pinocchio model from {path}: {exc}") from exc

    def add_frame(self, name: str, body: str, translation: npt.ArrayLike) -> None:
        """Add frame `name` on model body `body` at `translation` [m] (body axes, body frame).

        Its axes are the body's. For load points (:mod:`balance.sim.scene_loads`); the frame is
        read like a contact frame (:meth:`frame_id`, :meth:`frame_state`).

        Raises:
            RobotModelError: the model has no body `body`, or `name` is taken.
        """
        model = self.model
        if name in self._frame_ids:
            raise RobotModelError(f"robot {self.profile.name!r} already has a frame {name!r}")
        if not model.existBodyName(body):
            raise RobotModelError(f"robot {self.profile.name!r} has no body {body!r}")
        parent = model.frames[model.getBodyId(body)]
        placement = parent.placement * pin.SE3(np.eye(3), np.asarray(translation, float))
        new = pin.Frame(name, parent.parentJoint, model.getBodyId(body), placement,
                        pin.FrameType.OP_FRAME)
        self._frame_ids[name] = model.addFrame(new, append_inertia=False)
        self.data = model.createData()

    def body_names(self) -> tuple[str, ...]:
        """Return the model's body names (its BODY frames), the floating base first."""
        return tuple(f.name for f in self.model.frames if f.type == pin.FrameType.BODY)

    def body_linear_jacobian(self, body: str) -> np.ndarray:
        """Return the linear velocity Jacobian (3, nv) of body `body`'s origin, world axes.

        At the last :meth:`update` (joint Jacobians computed there).
        """
        frame_id = self.model.getFrameId(body, pin.FrameType.BODY)
        pin.updateFramePlacement(self.model, self.data, frame_id)
        return np.array(pin.getFrameJacobian(self.model, self.data, frame_id, _LWA)[:3])

    def scale_mass(self, factor: float) -> None:
        """Multiply every body's mass and rotational inertia by `factor` (> 0); CoMs stay.

        :attr:`mass` becomes `factor` times the model's; torque limits are unchanged.
        """
        if not factor > 0.0:
            raise RobotModelError(f"mass scale must be > 0, got {factor}")
        model = self.model
        for k in range(1, len(model.inertias)):
            inertia = model.inertias[k]
            model.inertias[k] = pin.Inertia(inertia.mass * factor, inertia.lever.copy(),
                                            inertia.inertia * factor)
        self.mass = float(pin.computeTotalMass(model))
        self.data = model.createData()

    def frame_id(self, name: str) -> int:
        """Return the Pinocchio id of contact frame `name` (RobotModelError if unknown)."""
        if name not in self._frame_ids:
            self.profile.frame(name)  # raises with the list of frames
        return self._frame_ids[name]

    def update(self, q: npt.ArrayLike, v: npt.ArrayLike | None = None) -> None:
        """Compute kinematics, frame placements, joint Jacobians and the CoM at (q, v)."""
        self.q = np.asarray(q, dtype=float)
        self.v = np.zeros(self.model.nv) if v is None else np.asarray(v, dtype=float)
        pin.forwardKinematics(self.model, self.data, self.q, self.v)
        pin.computeJointJacobians(self.model, self.data, self.q)
        pin.updateFramePlacements(self.model, self.data)
        pin.centerOfMass(self.model, self.data, self.q, self.v, compute_subtree_coms=False)
        pin.jacobianCenterOfMass(self.model, self.data, self.q, compute_subtree_coms=False)

    def update_dynamics(self, q: npt.ArrayLike, v: npt.ArrayLike) -> None:
        """Kinematics and M(q) at (q, v), each Pinocchio pass once (the controller's minimal set).

        One position-level forward kinematics at q; the CoM Jacobian pass also fills the joint
        Jacobians and the CoM position; M(q) by the CRBA (upper triangle mirrored where
        Pinocchio leaves it, so that :meth:`mass_matrix_view` is symmetric with any version).
        Unlike :meth:`update` it computes no velocities (the caller forms them from the
        Jacobians and `v`: CoM velocity J_com v, frame twists J_i v) and no frame placements
        (:meth:`read_frames` updates the frames it reads).
        """
        model, data = self.model, self.data
        self.q = np.asarray(q, dtype=float)
        self.v = np.asarray(v, dtype=float)
        pin.forwardKinematics(model, data, self.q)
        pin.jacobianCenterOfMass(model, data, compute_subtree_coms=False)
        mass = pin.crba(model, data, self.q)  # a new array each call
        if not self._crba_symmetric:
            mass[self._lower] = mass.T[self._lower]  # mirror the upper triangle
        self._mass_matrix = mass

    def mass_matrix_view(self) -> np.ndarray:
        """Return M(q) (nv, nv) of the last :meth:`update_dynamics` (not a copy; do not modify)."""
        return self._mass_matrix

    def frame_state(self, name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Return (origin (3,) [m], frame-to-world rotation (3, 3), J_i (6, nv) world axes).

        One read of the frame's placement and Jacobian at the last update (see
        :meth:`frame_position`, :meth:`frame_rotation`, :meth:`frame_jacobian`).
        """
        frame_id = self._frame_ids.get(name)
        if frame_id is None:
            frame_id = self.frame_id(name)
        placement = self.data.oMf[frame_id]
        return (placement.translation, placement.rotation,
                pin.getFrameJacobian(self.model, self.data, frame_id, _LWA))

    def read_frames(self, frame_ids: Sequence[int], poses: np.ndarray,
                    jacobians: np.ndarray) -> None:
        """Write the placements and Jacobians of frames `frame_ids` (from :meth:`frame_id`).

        Into poses (psi, 4, 4) (homogeneous frame-to-world transforms, [m]) and jacobians
        (psi, 6, nv) (LOCAL_WORLD_ALIGNED), at the last update or :meth:`update_dynamics`:
        :meth:`frame_state` for all of them in one loop, each placement recomputed from its
        joint's (so it also serves after :meth:`update_dynamics`, which updates no frame).
        """
        model, data = self.model, self.data
        place = pin.updateFramePlacement  # returns data.oMf[frame_id], updated
        for k, frame_id in enumerate(frame_ids):
            poses[k] = place(model, data, frame_id).homogeneous
            jacobians[k] = pin.getFrameJacobian(model, data, frame_id, _LWA)

    def com(self) -> np.ndarray:
        """Return the CoM x_c [m], world frame, shape (3,)."""
        return np.array(self.data.com[0])

    def com_velocity(self) -> np.ndarray:
        """Return the CoM velocity [m/s], world frame, shape (3,)."""
        return np.array(self.data.vcom[0])

    def com_jacobian(self) -> np.ndarray:
        """Return J_com (3, nv) [m]: x_c_dot = J_com v, world axes, Pinocchio's v."""
        return np.array(self.data.Jcom)

    def base_rotation(self) -> np.ndarray:
        """Return R_b (3, 3), base-to-world rotation."""
        return np.array(self.data.oMi[1].rotation)

    def base_angular_velocity(self) -> np.ndarray:
        """Return omega_b [rad/s], world axes, shape (3,)."""
        return self.base_rotation() @ self.v[3:6]

    def frame_transform(self, name: str) -> Transform:
        """Return the pose of contact frame `name`: p_world = R p_frame + t."""
        placement = self.data.oMf[self.frame_id(name)]  # oMf: frame -> world placement
        return Transform(placement.rotation, placement.translation)

    def frame_position(self, name: str) -> np.ndarray:
        """Return the origin [m] of contact frame `name`, world frame, shape (3,)."""
        return np.array(self.data.oMf[self.frame_id(name)].translation)

    def frame_rotation(self, name: str) -> np.ndarray:
        """Return the frame-to-world rotation (3, 3) of contact frame `name`."""
        return np.array(self.data.oMf[self.frame_id(name)].rotation)

    def frame_jacobian(self, name: str) -> np.ndarray:
        """Return J_i (6, nv): (x_dot_i; omega_i) in world axes (LOCAL_WORLD_ALIGNED) = J_i v."""
        return pin.getFrameJacobian(self.model, self.data, self.frame_id(name), _LWA)

    def frame_twist(self, name: str) -> np.ndarray:
        """Return (x_dot_i [m/s]; omega_i [rad/s]) of frame `name`, world axes, shape (6,)."""
        return self.frame_jacobian(name) @ self.v

    def mass_matrix(self) -> np.ndarray:
        """Return M(q) (nv, nv) [kg, kg·m, kg·m^2] in Pinocchio's coordinates (3.9)."""
        upper = pin.crba(self.model, self.data, self.q)
        return np.triu(upper) + np.triu(upper, 1).T

    def gravity(self) -> np.ndarray:
        """Return g(q) (nv,) [N, N·m], the generalised gravity force of (3.9), Pinocchio's v."""
        return np.array(pin.computeGeneralizedGravity(self.model, self.data, self.q))

    def integrate(self, q: npt.ArrayLike, dv: npt.ArrayLike) -> np.ndarray:
        """Return q (+) dv on the configuration manifold, shape (nq,)."""
        return np.array(pin.integrate(self.model, np.asarray(q, float), np.asarray(dv, float)))

    def configuration(self, *, base_position: npt.ArrayLike, base_quat_wxyz: npt.ArrayLike,
                      joints: npt.ArrayLike) -> np.ndarray:
        """Return q (nq,) of a base pose (position [m], world; quaternion w, x, y, z) and joints."""
        from balance.conventions import quat_wxyz_to_xyzw

        return np.concatenate([np.asarray(base_position, float),
                               quat_wxyz_to_xyzw(base_quat_wxyz), np.asarray(joints, float)])
