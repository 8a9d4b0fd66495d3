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

from typing import Literal

import numpy as np

from ..errors import InvalidParameter, SingularConfiguration
from ..linalg import condition_2norm, left_null_vector, passive_condition, symmetric
from ..validate import check_option

__all__ = ["VJMMethod", "free_wrench", "rank_one_stiffness", "virtual_joint_stiffness"]

VJMMethod = Literal["auto", "block"]


def free_wrench(passive: np.ndarray, link2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The wrench [m; f] that a leg's passive columns (..., 6, 5) leave free, scaled so
    that its force is the link-2 vector ``link2`` (..., 3), i.e. the leg's row of A;
    and the condition number of those columns (:func:`pkmkit.linalg.passive_condition`).
    """
    wrench = left_null_vector(passive)
    condition = passive_condition(passive, wrench, np.linalg.norm(link2, axis=-1))
    force = wrench[..., 3:]
    with np.errstate(invalid="ignore", divide="ignore"):
        scale = np.einsum("...i,...i->...", link2, force) / np.einsum(
            "...i,...i->...", force, force
        )
    return wrench * scale[..., None], condition


def rank_one_stiffness(
    wrench: np.ndarray, spring_jacobian: np.ndarray, spring_compliances: np.ndarray
) -> np.ndarray:
    """K = w wᵀ / (wᵀ J_θ C_θ J_θᵀ w): the virtual-joint stiffness of a chain whose passive
    joints leave the single wrench w (..., 6) free; J_θ is (..., 6, m), C_θ's diagonal
    (..., m). Any scaling of w gives the same K."""
    work = np.einsum("...ik,...i->...k", spring_jacobian, wrench)
    energy = np.einsum("...k,...k->...", work**2, spring_compliances)
    with np.errstate(invalid="ignore", divide="ignore"):
        return wrench[..., :, None] * wrench[..., None, :] / energy[..., None, None]


def virtual_joint_stiffness(
    spring_jacobian: np.ndarray,
    spring_compliances: np.ndarray,
    passive_jacobian: np.ndarray | None = None,
    limit: float = 1e12,
    method: VJMMethod = "auto",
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
            :func:`rank_one_stiffness` with w = :func:`pkmkit.linalg.left_null_vector`.

    Returns:
        K with ``K t`` the wrench for a small displacement ``t``; rank 6 − p when the
        passive joints are independent, and ``K J_q = 0``.

    Raises:
        InvalidParameter: for a negative or non-finite compliance or bad shapes.
        SingularConfiguration: if the block matrix is singular.
    """
    check_option("method", method, ("auto", "block"))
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
        K = rank_one_stiffness(left_null_vector(Jq), J, c)
        if not np.all(np.isfinite(K)) or not np.trace(K) > 0:
            raise SingularConfiguration("VJM: wᵀ S w of the free wrench", np.inf, limit)
        return K
    # Scaling the passive columns is a change of passive coordinates: it leaves the
    # top-left block unchanged and balances the two blocks for the solver.
    norms = np.linalg.norm(Jq, axis=0)
    scale = np.sqrt(np.linalg.norm(S, 2)) / np.where(norms > 0, norms, 1.0)
    Jq_scaled = Jq * scale
    M = np.block([[S, Jq_scaled], [Jq_scaled.T, np.zeros((p, p))]])
    cond = condition_2norm(M)
    if not cond <= limit:
        raise SingularConfiguration("VJM block matrix", cond, limit)
    rhs = np.vstack([np.eye(6), np.zeros((p, 6))])
    return symmetric(np.linalg.solve(M, rhs)[:6])
