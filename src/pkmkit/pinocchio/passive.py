"""The passive constraining leg on the Pinocchio route, and how it combines with the legs.

The passive leg's kinematics come from its URDF model (frame Jacobian at the platform
centre, LOCAL_WORLD_ALIGNED). Its stiffness is the virtual-joint method with the
virtual joints as springs and the real joints as passive joints; how it combines with
the legs is :func:`pkmkit.statics.vjm.constrained_compliance`.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..design.rus import RusDesign
from ..spatial.pose import BOOK_FROM_PINOCCHIO, Pose
from ..statics.vjm import virtual_joint_stiffness
from ..urdf.legs import passive_leg_urdf
from ..urdf.names import PASSIVE_LEG_FILE
from .models import PassiveLegModel, passive_leg_model

__all__ = ["PinocchioPassiveLeg"]


class PinocchioPassiveLeg:
    """The passive leg's URDF model, with the design's joint order and roles."""

    def __init__(self, design: RusDesign, urdf: str | None = None, source: str = "") -> None:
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
