"""The analytic route: the book's closed-form stiffness of a machine at a pose.

It chains :func:`~pkmkit.kinematics.inverse_kinematics`, the matrices of
:mod:`pkmkit.jacobians` and the formulas of :mod:`pkmkit.stiffness`:

* rigid links: K = Jᵀ K_J J (6.12), C = J⁻¹ K_J⁻¹ J⁻ᵀ;
* flexible links: C = κ of (6.22) and K of (6.23), with the compound k_i1.
"""

from __future__ import annotations

import numpy as np

from .design import MachineDesign
from .jacobians import (
    DEFAULT_CONDITION_LIMIT,
    check_actuation,
    compliant_B,
    condition_number_A,
    jacobian_A,
    jacobian_B1,
    velocity_jacobian,
)
from .kinematics import inverse_kinematics
from .pose import Pose
from .result import StiffnessResult
from .stiffness import (
    check_stiffness,
    compliance_from_joint_space,
    joint_compliances,
    stiffness_from_joint_space,
    stiffness_rigid,
)

__all__ = ["analytic_stiffness"]


def analytic_stiffness(
    design: MachineDesign,
    pose: Pose | None = None,
    k_link: float | None = None,
    limit: float = DEFAULT_CONDITION_LIMIT,
) -> StiffnessResult:
    """Stiffness and compliance of a 6-leg machine at ``pose`` by the book's formulas.

    Args:
        design: A machine with six actuated legs.
        pose: Platform pose; the design's reference pose if ``None``.
        k_link: Lumped link stiffness (N·m/rad); ``None`` for rigid links.
        limit: Largest accepted condition number of A and B.

    Raises:
        UnreachablePose, SingularConfiguration, InvalidParameter.
    """
    pose = design.reference_pose if pose is None else pose
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    k_act = design.actuator_stiffnesses
    kin = inverse_kinematics(design, pose)
    cond_B = check_actuation(kin, limit)
    J = velocity_jacobian(kin, limit)
    A = jacobian_A(kin)
    if k_link is None:
        K = stiffness_rigid(J, k_act)
        C = compliance_from_joint_space(A, jacobian_B1(kin), 1.0 / k_act)
    else:
        B = compliant_B(kin)
        compliances = joint_compliances(k_act, k_link)
        K = stiffness_from_joint_space(A, B, compliances)
        C = compliance_from_joint_space(A, B, compliances)
    for matrix in (K, C):
        matrix.setflags(write=False)
    return StiffnessResult(
        mechanism=design.name,
        method="analytic",
        pose=pose,
        k_link=k_link,
        stiffness=np.asarray(K),
        compliance=np.asarray(C),
        condition_A=condition_number_A(A, design.platform_radius),
        condition_B=cond_B,
    )
