"""Stiffness and compliance matrices of §6.2.3, as pure functions of the Jacobians.

Units: actuator and link stiffnesses in N·m/rad. Cartesian matrices are in the
book order ``rx ry rz x y z`` on both sides (wrench ``[m; f]`` about the platform
centre, small twist ``[δθ; δp]``), world axes.

Flexible links follow the lumped model of the reference note: the in-plane bending
of link 1 is coaxial with the actuator, hence in series with it,
k_i1 = (1/k_act + 1/k_link)⁻¹; the out-of-plane bending θ_i2 has k_i2 = k_link.
Everything is computed through compliances, so k_link = ∞ (rigid links) is the
exact limit, and k_link = 10¹⁵ loses nothing to cancellation.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import InvalidParameter

__all__ = [
    "check_stiffness",
    "compliance_from_joint_space",
    "compound_compliance",
    "joint_compliances",
    "stiffness_from_joint_space",
    "stiffness_rigid",
]


def check_stiffness(name: str, value: float | None, allow_none: bool = False) -> float | None:
    """Return ``value`` as a float if it is a positive finite stiffness, else raise.

    ``None`` (rigid) is accepted only when ``allow_none``.
    """
    if value is None and allow_none:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)):
        raise InvalidParameter(name, value, "must be a number (N·m/rad)")
    if not math.isfinite(value) or value <= 0:
        raise InvalidParameter(name, value, "stiffness must be positive and finite (N·m/rad)")
    return float(value)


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


def stiffness_rigid(J: np.ndarray, k_act: np.ndarray) -> np.ndarray:
    """K = Jᵀ K_J J of (6.12), with K_J = diag(k_act) and J = B⁻¹A of (6.7)."""
    K = J.T @ (np.asarray(k_act, dtype=float)[:, None] * J)
    return 0.5 * (K + K.T)


def _joint_space_compliance(B: np.ndarray, compliances: np.ndarray) -> np.ndarray:
    """S = B K_J⁻¹ Bᵀ, the compliance of the legs along their wrenches (n×n)."""
    return (B * compliances) @ B.T


def compliance_from_joint_space(
    A: np.ndarray, B: np.ndarray, compliances: np.ndarray
) -> np.ndarray:
    """κ = J′ K_J⁻¹ J′ᵀ of (6.22), with J′ = A⁻¹B of (6.14); A square (6×6)."""
    S = _joint_space_compliance(B, compliances)
    Ainv_S = np.linalg.solve(A, S)
    kappa = np.linalg.solve(A, Ainv_S.T).T
    return 0.5 * (kappa + kappa.T)


def stiffness_from_joint_space(A: np.ndarray, B: np.ndarray, compliances: np.ndarray) -> np.ndarray:
    """K = [J′ K_J⁻¹ J′ᵀ]⁻¹ of (6.23), evaluated as Aᵀ (B K_J⁻¹ Bᵀ)⁻¹ A.

    The two are equal for a square invertible A, since κ = A⁻¹ S A⁻ᵀ; the second form
    needs no inverse of A and stays exact as the link compliances vanish.
    """
    S = _joint_space_compliance(B, compliances)
    K = A.T @ np.linalg.solve(S, A)
    return 0.5 * (K + K.T)
