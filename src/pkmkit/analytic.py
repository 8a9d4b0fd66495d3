"""The analytic route: the book's closed-form stiffness of a machine at a pose.

It chains the closed-form inverse kinematics, the matrices of :mod:`pkmkit.jacobians`
and the formulas of :mod:`pkmkit.stiffness` (6-dof machine, §6.2) or :mod:`pkmkit.ndof`
(machines with a passive leg, §6.3):

* 6 legs, rigid links: K = Jᵀ K_J J (6.12) and C = J⁻¹ K_J⁻¹ J⁻ᵀ;
* 6 legs, flexible links: C = κ of (6.22) and K of (6.23), with the compound k_i1;
* passive leg, rigid links: C of (6.78) (rank n) and no finite K;
* passive leg, flexible links: K of (6.97) and its exact inverse.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from .design import MachineDesign
from .errors import UnreachablePose
from .jacobians import (
    DEFAULT_CONDITION_LIMIT,
    check_actuation,
    checked_velocity_jacobian,
    compliant_B,
    jacobian_A,
    jacobian_B1,
    jacobian_B2,
)
from .kinematics import inverse_kinematics
from .ndof import compliance_flexible, compliance_rigid, condition_number_AJ, stiffness_flexible
from .passive_leg import passive_forward
from .pose import Pose
from .result import StiffnessResult
from .stiffness import (
    check_stiffness,
    compliance_from_joint_space,
    compound_compliance,
    joint_compliances,
    stiffness_from_joint_space,
    stiffness_rigid,
)
from .task_space import solve_passive_ik, task_array, task_values

__all__ = ["analytic_stiffness", "passive_jacobian", "platform_pose"]

PoseInput = Pose | Sequence[float] | np.ndarray | None


def passive_jacobian(design: MachineDesign, q: np.ndarray) -> np.ndarray:
    """J'_{n+1} of (6.49) at passive-leg joint values ``q`` (6×6, book order)."""
    return passive_forward(design.passive_leg, q, design.reference_pose)[1]


PassiveForward = Callable[[np.ndarray], tuple[Pose, np.ndarray]]
"""Passive-leg joint values (6,) → platform pose and J'_{n+1} (6×6, book order)."""


def platform_pose(
    design: MachineDesign, pose: PoseInput = None, forward: PassiveForward | None = None
) -> tuple[Pose, np.ndarray, np.ndarray | None]:
    """The platform pose, its task coordinates, and the passive leg's joint values.

    ``pose`` is ``None`` (the reference pose), a :class:`Pose`, or the task coordinates
    (SI units; ``design.task_coordinates`` says which). For a machine with a passive
    leg, its inverse kinematics (§6.3.2.1) gives the rest of the pose, using the
    leg's kinematics ``forward`` (by default the screw model of
    :func:`~pkmkit.passive_leg.passive_forward`).

    Raises:
        InvalidParameter: for the wrong number of task coordinates, or non-finite ones.
        UnreachablePose: if the passive leg cannot reach the pose.
    """
    names = design.task_coordinates
    if pose is None:
        pose = design.reference_pose
    if design.passive_leg is None:
        if not isinstance(pose, Pose):
            pose = Pose.from_xyz_rpy(*task_array(pose, names))
        return pose, pose.xyz_rpy(), None
    target = task_values(pose, names) if isinstance(pose, Pose) else task_array(pose, names)
    leg = design.passive_leg
    if forward is None:

        def forward(q):
            return passive_forward(leg, q, design.reference_pose)

    def forward_real(q_real):
        q = np.zeros(6)
        q[leg.real] = q_real
        solved, J = forward(q)
        return solved, J[:, leg.real]

    q = np.zeros(6)
    q[leg.real] = solve_passive_ik(target, names, forward_real, np.zeros(leg.dof))
    for joint, value in zip(leg.joints, q):
        if joint.type == "prismatic" and joint.length + value <= 0:
            raise UnreachablePose(None, f"length of slide '{joint.name}'", joint.length + value)
    solved = forward(q)[0]
    if isinstance(pose, Pose):
        gap = max(
            np.abs(solved.position - pose.position).max(),
            np.abs(solved.rotation - pose.rotation).max(),
        )
        if gap > 1e-9:
            raise UnreachablePose(None, "distance to the allowed pose", float(gap))
    return solved, target, q


def analytic_stiffness(
    design: MachineDesign,
    pose: PoseInput = None,
    k_link: float | None = None,
    limit: float = DEFAULT_CONDITION_LIMIT,
) -> StiffnessResult:
    """Stiffness and compliance of ``design`` at ``pose`` by the book's formulas.

    Args:
        design: The machine.
        pose: See :func:`platform_pose`.
        k_link: Lumped link stiffness (N·m/rad); ``None`` for rigid links.
        limit: Largest accepted condition number of A, B (or A·J_{n+1}).

    Raises:
        InvalidParameter, UnreachablePose, SingularConfiguration.
    """
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    pose, task, q = platform_pose(design, pose)
    k_act = design.actuator_stiffnesses
    kin = inverse_kinematics(design, pose)
    A = jacobian_A(kin)
    if q is None:
        J, cond_A, cond_B = checked_velocity_jacobian(kin, limit)
        if k_link is None:
            K = stiffness_rigid(J, k_act)
            C = compliance_from_joint_space(A, jacobian_B1(kin), 1.0 / k_act)
        else:
            B = compliant_B(kin)
            compliances = joint_compliances(k_act, k_link)
            K = stiffness_from_joint_space(A, B, compliances)
            C = compliance_from_joint_space(A, B, compliances)
    else:
        cond_B = check_actuation(kin, limit)
        leg = design.passive_leg
        J_prime = passive_jacobian(design, q)
        J_real, J_virtual = J_prime[:, leg.real], J_prime[:, leg.virtual]
        B1, B2 = jacobian_B1(kin), jacobian_B2(kin)
        cond_A = condition_number_AJ(A, J_real)
        if k_link is None:
            K, C = None, compliance_rigid(A, B1, J_real, 1.0 / k_act, limit)
        else:
            c1 = compound_compliance(k_act, k_link)
            legs = np.diag(B1) ** 2 * c1 + np.diag(B2) ** 2 / k_link
            virtual = np.full(len(leg.virtual), 1.0 / k_link)
            C = compliance_flexible(A, J_real, J_virtual, legs, virtual, limit)
            passive = np.array([0.0 if j.role == "real" else k_link for j in leg.joints])
            K = stiffness_flexible(
                A, B1, B2, 1.0 / c1, np.full(len(k_act), k_link), J_prime, passive
            )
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
