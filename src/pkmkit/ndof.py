"""Kinetostatics of the n-dof machines with a passive constraining leg (§6.3.4–6.3.5).

Pure functions of the Jacobians. J_{n+1} (6×n) holds the twists of the passive leg's
real joints and J_v (6×(6−n)) those of its virtual joints, so J'_{n+1} = [J_{n+1} J_v]
up to column order; A (n×6), B1 and B2 (n×n) are those of (6.72)–(6.77). Units and
orders as in :mod:`pkmkit.stiffness`.

The flexible compliance has an exact closed form, used instead of inverting (6.97) so
that the constrained directions stay accurate for stiff links: in the passive leg's
joint coordinates the Schur complement of the real block is exactly the diagonal of
virtual-joint stiffnesses, which gives

    C = G diag(c_i) Gᵀ + N K_v⁻¹ Nᵀ,  G = J_{n+1} (A J_{n+1})⁻¹,  N = J_v − G A J_v,

with c_i = b_i1²/k_i1 + b_i2²/k_i2 the compliance of leg i along its wrench. For
k_link → ∞ it tends to (6.78).
"""

from __future__ import annotations

import numpy as np

from .errors import SingularConfiguration

__all__ = [
    "closed_loop_jacobian",
    "compliance_flexible",
    "compliance_rigid",
    "condition_number_AJ",
    "stiffness_flexible",
]


def condition_number_AJ(A: np.ndarray, J_real: np.ndarray) -> float:
    """Condition number of A·J_{n+1} after scaling its rows and columns to unit norm."""
    M = A @ J_real
    rows = np.linalg.norm(M, axis=1, keepdims=True)
    M = M / np.where(rows > 0, rows, 1)
    cols = np.linalg.norm(M, axis=0, keepdims=True)
    M = M / np.where(cols > 0, cols, 1)
    singular = np.linalg.svd(M, compute_uv=False)
    return float(np.inf if singular[-1] == 0 else singular[0] / singular[-1])


def _mobility_map(A: np.ndarray, J_real: np.ndarray, limit: float) -> np.ndarray:
    """G = J_{n+1} (A J_{n+1})⁻¹ (6×n): platform twist per unit leg-wrench rate."""
    cond = condition_number_AJ(A, J_real)
    if cond > limit:
        raise SingularConfiguration("A·J_{n+1}", cond, limit)
    return np.linalg.solve((A @ J_real).T, J_real.T).T


def closed_loop_jacobian(
    A: np.ndarray, B: np.ndarray, J_real: np.ndarray, limit: float
) -> np.ndarray:
    """t = J_{n+1} (A J_{n+1})⁻¹ B θ̇: platform twist per actuated rate (6×n)."""
    return _mobility_map(A, J_real, limit) @ B


def compliance_rigid(
    A: np.ndarray,
    B: np.ndarray,
    J_real: np.ndarray,
    actuator_compliances: np.ndarray,
    limit: float,
) -> np.ndarray:
    """C_c = J_{n+1} (A J_{n+1})⁻¹ B C Bᵀ (A J_{n+1})⁻ᵀ J_{n+1}ᵀ of (6.78); rank n."""
    G = closed_loop_jacobian(A, B, J_real, limit)
    C = (G * actuator_compliances) @ G.T
    return 0.5 * (C + C.T)


def compliance_flexible(
    A: np.ndarray,
    J_real: np.ndarray,
    J_virtual: np.ndarray,
    leg_compliances: np.ndarray,
    virtual_compliances: np.ndarray,
    limit: float,
) -> np.ndarray:
    """The exact inverse of (6.97), in the closed form of the module docstring."""
    G = _mobility_map(A, J_real, limit)
    N = J_virtual - G @ (A @ J_virtual)
    C = (G * leg_compliances) @ G.T + (N * virtual_compliances) @ N.T
    return 0.5 * (C + C.T)


def stiffness_flexible(
    A: np.ndarray,
    B1: np.ndarray,
    B2: np.ndarray,
    k1: np.ndarray,
    k2: np.ndarray,
    J_prime: np.ndarray,
    passive_stiffness: np.ndarray,
) -> np.ndarray:
    """K of (6.97), literally: J′⁻ᵀ K_{n+1} J′⁻¹ + Aᵀ B1⁻ᵀ K_j1 W⁻¹ A, W of (6.93).

    Args:
        k1, k2: Diagonals of K_j1 (compound k_i1) and K_j2 (k_i2) of (6.84)–(6.85).
        J_prime: J'_{n+1} of (6.49), 6×6, all joints of the passive leg in chain order.
        passive_stiffness: Diagonal of K_{n+1}: 0 at real joints, k at virtual ones.
    """
    Kj1, Kj2_inv = np.diag(k1), np.diag(1.0 / k2)
    B1_inv_T = np.linalg.inv(B1).T
    W = B1 + B2 @ Kj2_inv @ B2.T @ B1_inv_T @ Kj1  # (6.93)
    J_inv = np.linalg.inv(J_prime)
    K = J_inv.T @ np.diag(passive_stiffness) @ J_inv + A.T @ B1_inv_T @ Kj1 @ np.linalg.solve(W, A)
    return 0.5 * (K + K.T)
