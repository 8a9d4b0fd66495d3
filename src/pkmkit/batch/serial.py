"""The batched route for serial arms: the Pinocchio model's IK, pose after pose, each
seeded with the previous solution, then the end-effector stiffness."""

from __future__ import annotations

import numpy as np

from ..design.arm import ArmDesign
from ..errors import SingularConfiguration, UnreachablePose
from ..pinocchio import SerialArm
from ..spatial.pose import Pose
from ..statics.result import SINGULAR, UNREACHABLE

__all__ = ["arm_evaluate"]

_ARMS: dict[str, SerialArm] = {}


def arm_evaluate(design: ArmDesign, tasks: np.ndarray, k_link: float | None, limit: float):
    """K, C, status, condition of the Jacobian, and of B (1) of a chunk of task rows."""
    key = f"{design.urdf}:{design.frame}:{design.k_act}:{limit}"
    arm = _ARMS.get(key) or _ARMS.setdefault(key, SerialArm(design, limit))
    N = len(tasks)
    K, C = np.full((N, 6, 6), np.nan), np.full((N, 6, 6), np.nan)
    status = np.zeros(N, np.int8)
    condition, cond_B = np.full(N, np.nan), np.full(N, np.nan)
    seed = arm.ready
    for row, task in enumerate(tasks):
        try:
            q = arm.inverse_kinematics(Pose.from_xyz_rpy(*task), seed)
            result = arm.stiffness(None, k_link, joints=q)
        except UnreachablePose:
            status[row] = UNREACHABLE
            continue
        except SingularConfiguration as err:
            status[row], condition[row] = SINGULAR, err.condition_number
            continue
        seed = q
        K[row], C[row] = result.stiffness, result.compliance
        condition[row], cond_B[row] = result.condition_A, 1.0
    return K, C, status, condition, cond_B
