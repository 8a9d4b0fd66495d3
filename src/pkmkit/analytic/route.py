"""The analytic route: the book's closed-form stiffness of a machine at a pose.

It chains the closed-form inverse kinematics, the matrices of
:mod:`pkmkit.analytic.jacobians` and the formulas of :mod:`pkmkit.analytic.stiffness`
(6-dof machine, §6.2) or :mod:`pkmkit.analytic.ndof` (machines with a passive leg, §6.3):

* 6 legs: K = Aᵀ diag(1/c) A ((6.12) rigid, (6.23) flexible) and C = A⁻¹ diag(c) A⁻ᵀ
  (6.22), with the compound k_i1;
* passive leg, rigid links: C of (6.78) (rank n) and no finite K;
* passive leg, flexible links: K of (6.97) and its exact inverse.

The batched route (:mod:`pkmkit.batch.rus_numpy`) calls the same formulas on stacks.
"""

from __future__ import annotations

import numpy as np

from ..core.validate import check_stiffness
from ..design.rus import RusDesign
from ..kinematics.legs import inverse_kinematics
from ..kinematics.platform import passive_jacobian, rus_pose
from ..numerics.linalg import (
    DEFAULT_CONDITION_LIMIT,
    check_free_motion,
    condition_A,
    condition_AJ,
)
from ..spatial.pose import PoseInput
from ..statics.result import StiffnessResult
from .jacobians import check_actuation, jacobian_A, leg_b1, leg_b2
from .ndof import compliance_ndof, mobility_map, stiffness_flexible, virtual_residual
from .stiffness import compliance_from_legs, leg_compliances, stiffness_from_legs

__all__ = ["analytic_stiffness"]


def analytic_stiffness(
    design: RusDesign,
    pose: PoseInput = None,
    k_link: float | None = None,
    limit: float = DEFAULT_CONDITION_LIMIT,
) -> StiffnessResult:
    """Stiffness and compliance of ``design`` at ``pose`` by the book's formulas.

    Args:
        design: The machine.
        pose: See :func:`~pkmkit.kinematics.platform.rus_pose`.
        k_link: Lumped link stiffness (N·m/rad); ``None`` for rigid links.
        limit: Largest accepted condition number of A, B (or A·J_{n+1}).

    Raises:
        InvalidParameter: for a link stiffness that is not positive or a bad pose.
        UnreachablePose: where a leg cannot reach the pose.
        SingularConfiguration: where A, B (or A·J_{n+1}) is past ``limit``.
    """
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    pose, task, q = rus_pose(design, pose)
    kin = inverse_kinematics(design, pose)
    cond_B = check_actuation(kin, limit)
    A = jacobian_A(kin)
    legs = leg_compliances(leg_b1(kin), leg_b2(kin), design.actuator_stiffnesses, k_link)
    if q is None:
        cond_A = check_free_motion(
            "A of (6.4)",
            condition_A(A, design.platform_radius),
            limit,
            A,
            pose.position,
            design.platform_radius,
        )
        K = stiffness_from_legs(A, legs)
        C = compliance_from_legs(np.linalg.inv(A), legs)
    else:
        leg = design.passive_leg
        J_prime = passive_jacobian(design, q)
        J_real, J_virtual = J_prime[:, leg.real], J_prime[:, leg.virtual]
        cond_A = check_free_motion(
            "A·J_{n+1}",
            condition_AJ(A, J_real),
            limit,
            A,
            pose.position,
            design.platform_radius,
            J_real,
        )
        G, _ = mobility_map(A, J_real)
        if k_link is None:
            K, C = None, compliance_ndof(G, legs)
        else:
            N = virtual_residual(A, G, J_virtual)
            C = compliance_ndof(G, legs, N, np.full(len(leg.virtual), 1.0 / k_link))
            passive = np.array([0.0 if j.role == "real" else k_link for j in leg.joints])
            K = stiffness_flexible(A, legs, np.linalg.inv(J_prime), passive)
    for matrix in (K, C):
        if matrix is not None:
            matrix.setflags(write=False)
    return StiffnessResult(
        mechanism=design.name,
        method="analytic",
        pose=pose,
        task=task,
        k_link=k_link,
        stiffness=K,
        compliance=C,
        condition_A=cond_A,
        condition_B=cond_B,
    )
