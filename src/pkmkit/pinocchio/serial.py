"""Serial arms on the Pinocchio route: inverse kinematics from the neutral configuration
and the virtual-joint stiffness at the end effector.

With every joint a spring of compliance 1/k_act and no passive joint, the virtual-joint
method reduces to C = J diag(1/k) Jᵀ and K = C⁻¹ (J: Pinocchio's frame Jacobian at the
end effector, LOCAL_WORLD_ALIGNED, in the book's order [ω; v]).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..design.arm import ArmDesign
from ..errors import InvalidParameter, ModelFileError, UnreachablePose
from ..numerics.linalg import (
    DEFAULT_CONDITION_LIMIT,
    check_condition,
    condition_2norm,
    equilibrate,
)
from ..spatial.pose import BOOK_FROM_PINOCCHIO, Pose, PoseInput
from ..spatial.task_space import task_array
from ..statics.result import StiffnessResult
from ..statics.vjm import spring_compliance
from .models import build_model, read_model_file

__all__ = ["SerialArm"]

IK_TOLERANCE = 1e-12
"""Largest accepted end-effector error of the IK (m and rad)."""


class SerialArm:
    """A serial arm's Pinocchio model, its end-effector frame and its joint stiffness."""

    def __init__(self, design: ArmDesign, limit: float = DEFAULT_CONDITION_LIMIT) -> None:
        self.design, self.limit = design, limit
        full = build_model(read_model_file(design.urdf), design.urdf)
        missing = [n for n in design.locked if not full.existJointName(n)]
        if missing or not full.existFrame(design.frame):
            raise ModelFileError(design.urdf, f"lacks joint {missing} or frame '{design.frame}'")
        locked = [full.getJointId(n) for n in design.locked]
        neutral = pin.neutral(full)
        self.model = pin.buildReducedModel(full, locked, neutral) if locked else full
        if self.model.nq != self.model.nv:
            raise ModelFileError(design.urdf, "joints with more than one coordinate")
        self.data = self.model.createData()
        self.frame_id = self.model.getFrameId(design.frame)
        self.neutral = pin.neutral(self.model)
        self.ready = np.array(design.ready, dtype=float) if design.ready else self.neutral.copy()
        if self.ready.size != self.model.nq:
            raise ModelFileError(
                design.urdf, f"the ready configuration needs {self.model.nq} values"
            )
        self.reference_pose = self.forward(self.ready)
        reach = [np.linalg.norm(p.translation) for p in self.data.oMi[1:]]
        self.length_scale = max(1e-3, float(np.linalg.norm(self.reference_pose.position)), *reach)

    def forward(self, q: np.ndarray) -> Pose:
        """The end-effector pose at joint values ``q`` (rad)."""
        pin.framesForwardKinematics(self.model, self.data, np.asarray(q, dtype=float))
        placement = self.data.oMf[self.frame_id]
        return Pose(placement.translation.copy(), placement.rotation.copy())

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """The end effector's twist [ω; v] per joint rate (6 × nv), world axes."""
        J = pin.computeFrameJacobian(
            self.model,
            self.data,
            np.asarray(q, dtype=float),
            self.frame_id,
            pin.LOCAL_WORLD_ALIGNED,
        )
        return J[BOOK_FROM_PINOCCHIO]

    def inverse_kinematics(self, pose: Pose, seed: np.ndarray | None = None) -> np.ndarray:
        """Joint values reaching ``pose``, by damped Newton on SE(3) from ``seed``; by
        default from the neutral configuration, then, if that fails (the UR arms are
        stretched and singular there), from the ready one. Least-norm steps for a
        redundant arm; joint limits are not imposed.

        Raises:
            UnreachablePose: if the error does not fall to :data:`IK_TOLERANCE`.
        """
        if seed is not None:
            return self._newton(pose, np.array(seed, dtype=float))
        try:
            return self._newton(pose, self.neutral.copy())
        except UnreachablePose:
            return self._newton(pose, self.ready.copy())

    def _newton(self, pose: Pose, q: np.ndarray) -> np.ndarray:
        target = pin.SE3(pose.rotation, pose.position)
        residual = np.inf
        for _ in range(200):
            pin.framesForwardKinematics(self.model, self.data, q)
            current = self.data.oMf[self.frame_id]
            error = pin.log6(current.actInv(target)).vector  # local frame, [v; ω]
            residual = float(np.abs(error).max())
            if residual <= IK_TOLERANCE:
                break
            J = pin.computeFrameJacobian(self.model, self.data, q, self.frame_id, pin.LOCAL)
            damping = 1e-12 if residual < 1e-3 else 1e-6
            q = q + J.T @ np.linalg.solve(J @ J.T + damping * np.eye(6), error)
        if not residual <= IK_TOLERANCE:
            raise UnreachablePose(
                self.design.name, "end-effector error", residual, "IK did not converge"
            )
        return q

    def configuration(self, pose: PoseInput = None, joints: np.ndarray | None = None):
        """Joint values and end-effector pose from ``joints`` (rad), or from ``pose``
        (``None`` for the ready configuration, a Pose, or x y z roll pitch yaw)."""
        if joints is not None:
            try:
                q = np.asarray(joints, dtype=float).ravel()
            except (TypeError, ValueError) as err:
                raise InvalidParameter("joints", joints, "must be numbers") from err
            if q.size != self.model.nq or not np.all(np.isfinite(q)):
                raise InvalidParameter("joints", q.tolist(), f"need {self.model.nq} finite values")
            return q, self.forward(q)
        if pose is None:
            return self.ready.copy(), self.reference_pose
        if not isinstance(pose, Pose):
            pose = Pose.from_xyz_rpy(*task_array(pose, self.design.task_coordinates))
        return self.inverse_kinematics(pose), pose

    def stiffness(
        self, pose: PoseInput = None, k_link: float | None = None, joints: np.ndarray | None = None
    ) -> StiffnessResult:
        """Cartesian stiffness at the end effector (``k_link`` has no joint to act on)."""
        q, pose = self.configuration(pose, joints)
        J = self.jacobian(q)
        scaled = J.copy()
        scaled[3:] /= self.length_scale
        condition = check_condition(
            "end-effector Jacobian",
            condition_2norm(equilibrate(scaled.T, columns=False)),
            self.limit,
        )
        K, C = spring_compliance(J, np.full(J.shape[1], 1.0 / self.design.k_act))
        name, task = self.design.name, pose.xyz_rpy()
        return StiffnessResult(name, "pinocchio", pose, task, k_link, K, C, condition, 1.0)
