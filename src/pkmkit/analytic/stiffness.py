"""Stiffness and compliance of the legs and of a 6-leg machine (§6.2.3), as pure
functions of the Jacobians, for one pose or a stack of poses.

Units: actuator and link stiffnesses in N·m/rad. Cartesian matrices are in the book
order ``rx ry rz x y z`` on both sides (wrench ``[m; f]`` about the platform centre,
small twist ``[δθ; δp]``), world axes.

Flexible links follow the lumped model: the in-plane bending of link 1 is coaxial with
the actuator, hence in series with it, k_i1 = (1/k_act + 1/k_link)⁻¹; the out-of-plane
bending θ_i2 has k_i2 = k_link. Since B1 and B2 are diagonal, each leg acts along its
wrench m_i with one compliance c_i = b_i1²/k_i1 + b_i2²/k_i2, and

* (6.12) K = Jᵀ K_J J with J = B⁻¹A becomes Aᵀ diag(1/c) A (c_i = b_i1²/k_act);
* (6.22) κ = J′ K_J⁻¹ J′ᵀ with J′ = A⁻¹B becomes A⁻¹ diag(c) A⁻ᵀ;
* (6.23) K = κ⁻¹ becomes Aᵀ diag(1/c) A, with no inverse of A.

Everything is computed through compliances, so k_link = ∞ (rigid links) is the exact
limit, and k_link = 10¹⁵ loses nothing to cancellation.
"""

from __future__ import annotations

import numpy as np

from ..numerics.linalg import symmetric

__all__ = [
    "compliance_from_legs",
    "compound_compliance",
    "joint_compliances",
    "leg_compliances",
    "stiffness_from_legs",
]


def compound_compliance(k_act: np.ndarray | float, k_link: float | None) -> np.ndarray:
    """1/k_i1 = 1/k_act + 1/k_link: actuator in series with in-plane bending (rad/(N·m))."""
    link = 0.0 if k_link is None else 1.0 / k_link
    return 1.0 / np.asarray(k_act, dtype=float) + link


def joint_compliances(k_act: np.ndarray, k_link: float | None) -> np.ndarray:
    """K_J⁻¹ of (6.24) as a vector (1/k_11, 1/k_12, 1/k_21, …), in rad/(N·m).

    With ``k_link=None`` (rigid links) the entries 1/k_i2 are exactly 0.
    """
    k_act = np.asarray(k_act, dtype=float)
    compliance = np.empty(2 * k_act.size)
    compliance[0::2] = compound_compliance(k_act, k_link)
    compliance[1::2] = 0.0 if k_link is None else 1.0 / k_link
    return compliance


def leg_compliances(
    b1: np.ndarray, b2: np.ndarray, k_act: np.ndarray, k_link: float | None
) -> np.ndarray:
    """c_i = b_i1²/k_i1 + b_i2²/k_i2, each leg's compliance along its wrench m_i
    (m³/N, with b in m²/rad and k in N·m/rad), shape (..., n)."""
    link = 0.0 if k_link is None else 1.0 / k_link
    return b1**2 * compound_compliance(k_act, k_link) + b2**2 * link


def stiffness_from_legs(A: np.ndarray, leg_c: np.ndarray) -> np.ndarray:
    """K = Aᵀ diag(1/c) A, the legs' stiffness summed ((6.12), (6.23)); (..., 6, 6)."""
    return symmetric((np.swapaxes(A, -1, -2) / leg_c[..., None, :]) @ A)


def compliance_from_legs(A_inv: np.ndarray, leg_c: np.ndarray) -> np.ndarray:
    """C = A⁻¹ diag(c) A⁻ᵀ of (6.22), from A⁻¹ (6×6 or a stack)."""
    return symmetric((A_inv * leg_c[..., None, :]) @ np.swapaxes(A_inv, -1, -2))
