"""The virtual-joint method (VJM) for the Cartesian stiffness of a serial chain.

For a chain whose end frame moves by ``t = J_θ θ̇ + J_q q̇`` (spring joints θ with
compliances C_θ, passive joints q), the Cartesian stiffness is the top-left block of

    [[J_θ C_θ J_θᵀ, J_q],
     [J_qᵀ,         0 ]]⁻¹

(Pashkevich, Chablat and Wenger, *Mech. Mach. Theory* 44 (2009)). The functions here
are generic: they know nothing about a particular leg, and work for any twist ordering
as long as the wrench uses the dual one (``[m; f]`` with ``[ω; v]``, or ``[f; m]`` with
``[v; ω]``). Every route shares them.

Legs in parallel add their stiffnesses, K_L = Σ K_i. A constraining leg whose passive
(real) joints J_r leave the platform only n < 6 motions restricts the machine to them:
with rigid links C = J_r (J_rᵀ K_L J_r)⁻¹ J_rᵀ (rank n). With its virtual joints J_v as
springs (C_v), in the leg's joint coordinates the Schur complement of the real block of
J'ᵀ K_L J' vanishes (K_L has rank n), which leaves

    C = J_r K_rr⁻¹ J_rᵀ + N C_v Nᵀ,  K_rr = J_rᵀ K_L J_r,  N = J_v − J_r K_rr⁻¹ J_rᵀ K_L J_v,

exact and free of the cancellation that inverting K would bring for stiff links
(:func:`constrained_compliance`).
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from ..core.validate import check_flag_limit, check_option, real_array
from ..errors import InvalidParameter, SingularConfiguration
from ..numerics.linalg import condition_2norm, left_null_vector, passive_condition, symmetric

__all__ = [
    "VJMMethod",
    "constrained_compliance",
    "free_wrench",
    "leg_stiffness",
    "rank_one_stiffness",
    "reciprocal_basis",
    "spring_compliance",
    "virtual_joint_stiffness",
]

VJMMethod = Literal["auto", "block"]


def free_wrench(passive: np.ndarray, link2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The wrench [m; f] that a leg's passive columns (..., 6, 5) leave free, scaled so
    that its force is the link-2 vector ``link2`` (..., 3), i.e. the leg's row of A;
    and the condition number of those columns (:func:`pkmkit.numerics.linalg.passive_condition`).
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
            :func:`rank_one_stiffness` with w = :func:`pkmkit.numerics.linalg.left_null_vector`.

    Returns:
        K with ``K t`` the wrench for a small displacement ``t``; rank 6 − p when the
        passive joints are independent, and ``K J_q = 0``.

    Raises:
        InvalidParameter: for a negative or non-finite compliance or bad shapes.
        SingularConfiguration: if the block matrix is singular.
    """
    check_option("method", method, ("auto", "block"))
    J = real_array("spring_jacobian", spring_jacobian, "m, rad per unit")
    c = real_array("spring_compliances", spring_compliances, "m/N, rad/(N·m)")
    if not np.all(np.isfinite(J)):
        raise InvalidParameter("spring_jacobian", "not finite", "every entry must be finite")
    if J.ndim != 2 or J.shape[0] != 6 or c.shape != (J.shape[1],):
        raise InvalidParameter("spring Jacobian/compliances", (J.shape, c.shape), "need 6×m and m")
    if not np.all(np.isfinite(c)) or np.any(c < 0):
        raise InvalidParameter("spring_compliances", c.tolist(), "must be finite and ≥ 0")
    S = (J * c) @ J.T
    Jq = (
        np.zeros((6, 0))
        if passive_jacobian is None
        else real_array("passive_jacobian", passive_jacobian, "m, rad per unit")
    )
    if Jq.ndim != 2 or Jq.shape[0] != 6 or Jq.shape[1] > 5 or not np.all(np.isfinite(Jq)):
        raise InvalidParameter("passive_jacobian", Jq.shape, "need 6×p finite, p < 6")
    limit = check_flag_limit("limit", limit)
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


def spring_compliance(
    spring_jacobian: np.ndarray, spring_compliances: np.ndarray
) -> tuple[np.ndarray | None, np.ndarray]:
    """C = J_θ C_θ J_θᵀ and K = C⁻¹ (None where C has not full rank) of a mechanism whose
    spring joints θ alone move its end (no passive joint left: a serial arm, or a closed
    mechanism in the coordinates of its spring joints)."""
    C = symmetric((spring_jacobian * spring_compliances) @ spring_jacobian.T)
    singular = np.linalg.svd(C, compute_uv=False)
    full = singular.size == 6 and singular[-1] > singular[0] * 1e-12
    return (symmetric(np.linalg.inv(C)) if full else None), C


def reciprocal_basis(passive: np.ndarray) -> np.ndarray:
    """An orthonormal basis N (6×(6−p)) of the wrenches that do no work on the p
    independent passive columns (wᵀ P = 0): what a leg transmits to the platform."""
    if passive.shape[1] == 0:
        return np.eye(6)
    _, singular, vt = np.linalg.svd(passive.T)
    rank = int(np.sum(singular > singular[0] * 1e-12))
    return vt[rank:].T


def leg_stiffness(
    spring_jacobian: np.ndarray,
    spring_compliances: np.ndarray,
    passive_jacobian: np.ndarray,
    limit: float = 1e12,
    wrenches: np.ndarray | None = None,
) -> np.ndarray:
    """The virtual-joint stiffness of a leg with exact elimination of its passive joints:
    K = N (Nᵀ S N)⁻¹ Nᵀ with N = :func:`reciprocal_basis` and S = J_θ C_θ J_θᵀ; the same
    matrix as :func:`virtual_joint_stiffness`, without the block system. ``wrenches`` is
    N when the caller already has it (it is not recomputed from ``passive_jacobian``).

    Raises:
        SingularConfiguration: if the springs do not take up every transmitted wrench.
    """
    N = reciprocal_basis(passive_jacobian) if wrenches is None else wrenches
    if N.shape[1] == 0:
        return np.zeros((6, 6))
    S = (spring_jacobian * spring_compliances) @ spring_jacobian.T
    transmitted = N.T @ S @ N
    condition = condition_2norm(transmitted)
    if not condition <= limit:
        raise SingularConfiguration("springs on the transmitted wrenches", condition, limit)
    return symmetric(N @ np.linalg.solve(transmitted, N.T))


def constrained_compliance(
    K_legs: np.ndarray,
    J_real: np.ndarray,
    J_virtual: np.ndarray | None = None,
    virtual_compliances: np.ndarray | None = None,
    limit: float = 1e12,
) -> np.ndarray:
    """Compliance of legs K_legs constrained by a passive leg (module docstring).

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
