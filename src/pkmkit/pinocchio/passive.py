"""The passive constraining leg on the Pinocchio route, and how it combines with the legs.

The passive leg's kinematics come from its URDF model (frame Jacobian at the platform
centre, LOCAL_WORLD_ALIGNED). Its stiffness is the virtual-joint method with the
virtual joints as springs and the real joints as passive joints.

With rigid links the machine's compliance is that of the legs restricted to the motions
the passive leg allows: with K_L the sum of the legs' stiffnesses and J_r the twists of
the passive leg's real joints, C = J_r (J_rᵀ K_L J_r)⁻¹ J_rᵀ. With flexible links, in
the passive leg's joint coordinates, the Schur complement of the real block of
J'ᵀ K_L J' vanishes (K_L has rank n), which leaves

    C = J_r K_rr⁻¹ J_rᵀ + N K_v⁻¹ Nᵀ,  K_rr = J_rᵀ K_L J_r,  N = J_v − J_r K_rr⁻¹ J_rᵀ K_L J_v,

exact and free of the cancellation that inverting K would bring for stiff links.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..design.machine import MachineDesign
from ..errors import SingularConfiguration
from ..linalg import condition_2norm, symmetric
from ..pose import BOOK_FROM_PINOCCHIO, Pose
from ..urdf.legs import passive_leg_urdf
from ..urdf.names import PASSIVE_LEG_FILE
from .models import PassiveLegModel, passive_leg_model
from .vjm import virtual_joint_stiffness

__all__ = ["PinocchioPassiveLeg", "constrained_compliance"]


class PinocchioPassiveLeg:
    """The passive leg's URDF model, with the design's joint order and roles."""

    def __init__(self, design: MachineDesign, urdf: str | None = None, source: str = "") -> None:
        self.design = design
        self.leg = design.passive_leg
        self.model: PassiveLegModel = passive_leg_model(
            urdf or passive_leg_urdf(design), design, source or PASSIVE_LEG_FILE
        )

    def forward(self, q: np.ndarray) -> tuple[Pose, np.ndarray]:
        """Platform pose and J'_{n+1} (6×6, book order, design joint order) at ``q``."""
        m = self.model
        q_model = np.zeros(m.model.nq)
        q_model[m.joints] = q
        J = pin.computeFrameJacobian(m.model, m.data, q_model, m.frame_id, pin.LOCAL_WORLD_ALIGNED)
        pin.updateFramePlacements(m.model, m.data)
        placement = m.data.oMf[m.frame_id]
        pose = Pose(placement.translation.copy(), placement.rotation.copy())
        return pose, J[BOOK_FROM_PINOCCHIO][:, m.joints]

    def forward_batch(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`forward` for rows of joint values (N, 6): positions (N, 3), rotations
        (N, 3, 3) and J'_{n+1} (N, 6, 6), as the passive-leg solver of
        :mod:`pkmkit.kinematics.platform` takes them."""
        solved = [self.forward(row) for row in np.asarray(q, dtype=float).reshape(-1, 6)]
        return (
            np.array([pose.position for pose, _ in solved]).reshape(-1, 3),
            np.array([pose.rotation for pose, _ in solved]).reshape(-1, 3, 3),
            np.array([J for _, J in solved]).reshape(-1, 6, 6),
        )

    def stiffness(self, J_prime: np.ndarray, k_link: float) -> np.ndarray:
        """The passive leg's Cartesian stiffness (virtual joints as springs of k_link)."""
        compliances = np.full(len(self.leg.virtual), 1.0 / k_link)
        return virtual_joint_stiffness(
            J_prime[:, self.leg.virtual], compliances, J_prime[:, self.leg.real]
        )


def constrained_compliance(
    K_legs: np.ndarray,
    J_real: np.ndarray,
    J_virtual: np.ndarray | None = None,
    virtual_compliances: np.ndarray | None = None,
    limit: float = 1e12,
) -> np.ndarray:
    """Compliance of legs K_legs constrained by a passive leg (see the module docstring).

    Without ``J_virtual`` the passive leg is rigid and the result has rank n.
    """
    K_rr = J_real.T @ K_legs @ J_real
    cond = condition_2norm(K_rr)
    if not cond <= limit:
        raise SingularConfiguration("J_rᵀ K_L J_r (legs on the passive leg's motions)", cond, limit)
    G = np.linalg.solve(K_rr, J_real.T).T  # J_r K_rr⁻¹
    C = G @ J_real.T
    if J_virtual is not None:
        N = J_virtual - G @ (J_real.T @ K_legs @ J_virtual)
        C = C + (N * virtual_compliances) @ N.T
    return symmetric(C)
