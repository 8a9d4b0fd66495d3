"""Kinetostatics of the n-dof machines with a passive constraining leg (§6.3.4–6.3.5).

Pure functions of the Jacobians, for one pose or a stack of poses. J_{n+1} (6×n) holds
the twists of the passive leg's real joints and J_v (6×(6−n)) those of its virtual
joints, so J'_{n+1} = [J_{n+1} J_v] up to column order; A (n×6) is that of (6.72).
Units and orders as in :mod:`pkmkit.analytic.stiffness`; c_i is each leg's compliance
along its wrench (:func:`~pkmkit.analytic.stiffness.leg_compliances`).

* Rigid links, (6.78): C = G diag(c) Gᵀ with G = J_{n+1} (A J_{n+1})⁻¹; rank n.
* Flexible links, (6.97): K = J′⁻ᵀ K_{n+1} J′⁻¹ + Aᵀ B1⁻ᵀ K_j1 W⁻¹ A, W of (6.93). With B1,
  B2, K_j1 and K_j2 diagonal, B1⁻ᵀ K_j1 W⁻¹ = diag(1/c), so the second term is the legs'
  Aᵀ diag(1/c) A.
* Its compliance has an exact closed form, used instead of inverting K so that the
  constrained directions stay accurate for stiff links: in the passive leg's joint
  coordinates the Schur complement of the real block is exactly the diagonal of
  virtual-joint stiffnesses, which gives

      C = G diag(c) Gᵀ + N K_v⁻¹ Nᵀ,  N = J_v − G A J_v,

  and for k_link → ∞ it tends to (6.78).
"""

from __future__ import annotations

import numpy as np

from ..numerics.linalg import (
    DEFAULT_CONDITION_LIMIT,
    check_free_motion,
    condition_AJ,
    safe_inverse,
    symmetric,
)
from .stiffness import stiffness_from_legs

__all__ = [
    "closed_loop_jacobian",
    "compliance_ndof",
    "mobility_map",
    "stiffness_flexible",
    "virtual_residual",
]


def mobility_map(
    A: np.ndarray, J_real: np.ndarray, ok: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """G = J_{n+1} (A J_{n+1})⁻¹ (6×n, or a stack), platform twist per unit leg-wrench
    rate, and the mask of the poses where A J_{n+1} is invertible (NaN elsewhere)."""
    inverse, invertible = safe_inverse(A @ J_real, ok)
    return J_real @ inverse, invertible


def closed_loop_jacobian(
    A: np.ndarray, B: np.ndarray, J_real: np.ndarray, limit: float = DEFAULT_CONDITION_LIMIT
) -> np.ndarray:
    """t = J_{n+1} (A J_{n+1})⁻¹ B θ̇: platform twist per actuated rate (6×n).

    Raises:
        SingularConfiguration: if A·J_{n+1} is closer to singular than ``limit``.
    """
    check_free_motion("A·J_{n+1}", condition_AJ(A, J_real), limit)
    return mobility_map(A, J_real)[0] @ B


def virtual_residual(A: np.ndarray, G: np.ndarray, J_virtual: np.ndarray) -> np.ndarray:
    """N = J_v − G A J_v: the virtual joints' twists that the legs do not take up."""
    return J_virtual - G @ (A @ J_virtual)


def compliance_ndof(
    G: np.ndarray,
    leg_c: np.ndarray,
    N: np.ndarray | None = None,
    virtual_c: np.ndarray | None = None,
) -> np.ndarray:
    """C = G diag(c) Gᵀ (+ N diag(c_v) Nᵀ with flexible links): (6.78), or the exact
    inverse of (6.97) (module docstring)."""
    C = (G * leg_c[..., None, :]) @ np.swapaxes(G, -1, -2)
    if N is not None:
        C = C + (N * virtual_c) @ np.swapaxes(N, -1, -2)
    return symmetric(C)


def stiffness_flexible(
    A: np.ndarray, leg_c: np.ndarray, J_prime_inv: np.ndarray, passive_stiffness: np.ndarray
) -> np.ndarray:
    """K of (6.97) (module docstring), from J'_{n+1}⁻¹ and the diagonal of K_{n+1}
    (0 at real joints, the virtual joints' stiffness at virtual ones)."""
    passive = (np.swapaxes(J_prime_inv, -1, -2) * passive_stiffness) @ J_prime_inv
    return symmetric(passive + stiffness_from_legs(A, leg_c))
