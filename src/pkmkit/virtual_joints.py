"""The virtual-joint method (VJM) for the Cartesian stiffness of a serial chain.

For a chain whose end frame moves by ``t = J_θ θ̇ + J_q q̇`` (spring joints θ with
compliances C_θ, passive joints q), the Cartesian stiffness is the top-left block of

    [[J_θ C_θ J_θᵀ, J_q],
     [J_qᵀ,         0 ]]⁻¹

(Pashkevich, Chablat and Wenger, *Mech. Mach. Theory* 44 (2009)). The function below
is generic: it knows nothing about legs, and works for any twist ordering as long as
the wrench uses the dual one (``[m; f]`` with ``[ω; v]``, or ``[f; m]`` with ``[v; ω]``).
"""

from __future__ import annotations

import numpy as np

from .errors import InvalidParameter, SingularConfiguration

__all__ = ["left_null_vector", "virtual_joint_stiffness"]

_MINOR_ROWS = np.array([[r for r in range(6) if r != j] for j in range(6)])
_SIGNS = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])


def left_null_vector(P: np.ndarray) -> np.ndarray:
    """w with wᵀ P = 0 for a 6×5 matrix P (or a stack (..., 6, 5)): the generalised cross
    product of its columns.

    w_j = (−1)^j det(P without row j). Exact, without an SVD; |w| is the 5-volume
    spanned by the columns, 0 when they lose rank.
    """
    return _SIGNS * np.linalg.det(P[..., _MINOR_ROWS, :])


def virtual_joint_stiffness(
    spring_jacobian: np.ndarray,
    spring_compliances: np.ndarray,
    passive_jacobian: np.ndarray | None = None,
    limit: float = 1e12,
    method: str = "auto",
) -> np.ndarray:
    """Cartesian stiffness (6×6) of a chain by the virtual-joint method.

    Args:
        spring_jacobian: J_θ (6×m), the twist of the end frame per unit rate of each
            spring joint (actuators and virtual joints).
        spring_compliances: Diagonal of C_θ = K_θ⁻¹ (m,), ≥ 0; 0 is a rigid spring.
        passive_jacobian: J_q (6×p) of the passive joints, or ``None``.
        limit: Largest accepted condition number of the (equilibrated) block matrix.
        method: ``"block"`` solves the block system; ``"auto"`` uses, when the passive
            columns leave a 1-D space of wrenches (p = 5), its exact closed form
            K = w wᵀ / (wᵀ S w) with w = :func:`left_null_vector` and S = J_θ C_θ J_θᵀ.

    Returns:
        K with ``K t`` the wrench for a small displacement ``t``; rank 6 − p when the
        passive joints are independent, and ``K J_q = 0``.

    Raises:
        InvalidParameter: for a negative or non-finite compliance or bad shapes.
        SingularConfiguration: if the block matrix is singular.
    """
    J = np.asarray(spring_jacobian, dtype=float)
    c = np.asarray(spring_compliances, dtype=float)
    if J.ndim != 2 or J.shape[0] != 6 or c.shape != (J.shape[1],):
        raise InvalidParameter("spring Jacobian/compliances", (J.shape, c.shape), "need 6×m and m")
    if not np.all(np.isfinite(c)) or np.any(c < 0):
        raise InvalidParameter("spring_compliances", c.tolist(), "must be finite and ≥ 0")
    S = (J * c) @ J.T
    Jq = np.zeros((6, 0)) if passive_jacobian is None else np.asarray(passive_jacobian, float)
    p = Jq.shape[1]
    if p == 5 and method == "auto":
        w = left_null_vector(Jq)
        energy = w @ S @ w
        if not energy > 0 or not np.isfinite(energy):
            raise SingularConfiguration("VJM: wᵀ S w of the free wrench", np.inf, limit)
        return np.outer(w, w) / energy
    # Scaling the passive columns is a change of passive coordinates: it leaves the
    # top-left block unchanged and balances the two blocks for the solver.
    norms = np.linalg.norm(Jq, axis=0)
    scale = np.sqrt(np.linalg.norm(S, 2)) / np.where(norms > 0, norms, 1.0)
    Jq_scaled = Jq * scale
    M = np.block([[S, Jq_scaled], [Jq_scaled.T, np.zeros((p, p))]])
    cond = np.linalg.cond(M)
    if not np.isfinite(cond) or cond > limit:
        raise SingularConfiguration("VJM block matrix", float(cond), limit)
    rhs = np.vstack([np.eye(6), np.zeros((p, 6))])
    K = np.linalg.solve(M, rhs)[:6]
    return 0.5 * (K + K.T)
