"""Stiffness and compliance about another point of the platform (a tool centre point).

Twists are [ω; v] and wrenches [m; f] (book order, world axes). The platform body's
velocity at a point displaced by r from the platform centre is v + ω × r, so twists
map as t_T = X t_P with

    X = [[I, 0], [−[r]×, I]],

and, because the power wᵀ t does not depend on the point, wrenches map as w_P = Xᵀ w_T
(a force f at the tool has the moment r × f about the centre). Hence

    C_T = X C_P Xᵀ,    K_T = X⁻ᵀ K_P X⁻¹,    X⁻¹ = [[I, 0], [[r]×, I]].

Both are exact: no linearisation beyond the one that defines K and C.
"""

from __future__ import annotations

import numpy as np

from .pose import skew

__all__ = ["compliance_at", "stiffness_at", "twist_transfer"]


def twist_transfer(offset) -> np.ndarray:
    """X (6×6): the twist [ω; v] of the platform at the centre → at the point ``offset``
    (m, world axes, from the centre)."""
    X = np.eye(6)
    X[3:, :3] = -skew(np.asarray(offset, dtype=float))
    return X


def compliance_at(compliance: np.ndarray, offset) -> np.ndarray:
    """C about the point ``offset`` (m, world axes, from the platform centre)."""
    X = twist_transfer(offset)
    C = X @ compliance @ X.T
    return 0.5 * (C + C.T)


def stiffness_at(stiffness: np.ndarray | None, offset) -> np.ndarray | None:
    """K about the point ``offset`` (m, world axes, from the platform centre); None
    stays None (a machine rigid in a constrained direction)."""
    if stiffness is None:
        return None
    X_inv = twist_transfer(-np.asarray(offset, dtype=float))
    K = X_inv.T @ stiffness @ X_inv
    return 0.5 * (K + K.T)
