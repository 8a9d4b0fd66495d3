"""The screw route: kinetostatics of chain designs from the product of exponentials.

For a platform pose every leg is closed (:func:`~pkmkit.kinematics.chains.chain_pose`)
by the product of exponentials of its joint screws; its Jacobian at the platform
centre goes to :func:`pkmkit.statics.kinetostatics.machine_stiffness`, the virtual-joint method
with exact elimination of passive joints that the Pinocchio route on chain designs
shares. No Pinocchio, no formula of the book.
"""

from __future__ import annotations

from ..core.validate import check_stiffness
from ..design.chain import ChainDesign
from ..kinematics.chains import chain_pose
from ..numerics.linalg import DEFAULT_CONDITION_LIMIT
from ..spatial.pose import PoseInput
from ..statics.kinetostatics import leg_terms, machine_stiffness
from ..statics.result import StiffnessResult

__all__ = ["screw_stiffness"]


def screw_stiffness(
    design: ChainDesign,
    pose: PoseInput = None,
    k_link: float | None = None,
    limit: float = DEFAULT_CONDITION_LIMIT,
) -> StiffnessResult:
    """Stiffness and compliance of a chain design at ``pose`` (see the module doc), with
    the arguments and errors of :func:`pkmkit.analytic_stiffness`; ``k_link`` is the
    stiffness of virtual joints without their own (N·m/rad, or N/m for slides)."""
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    pose, task, solution = chain_pose(design, pose)
    legs = leg_terms(design, [J[0] for J in solution.jacobians], k_link)
    K, C, cond_A, cond_B = machine_stiffness(design, legs, limit, pose.position)
    return StiffnessResult(  # mechanism, method, pose, task, k_link, K, C, conditions
        design.name,
        "screw",
        pose,
        task,
        k_link,
        K,
        C,
        cond_A,
        cond_B,
    )
