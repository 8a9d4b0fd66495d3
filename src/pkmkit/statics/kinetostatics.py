"""Kinetostatics of chain designs from the legs' Jacobians, shared by the screw route
and the Pinocchio route on chain designs.

Each leg's Jacobian at the platform centre (book order) is split into actuated,
passive and virtual columns. Each leg's stiffness is the virtual-joint method with exact
elimination of its passive joints (:func:`~pkmkit.statics.vjm.leg_stiffness`, no penalty
springs); the legs add up, and a constraining leg restricts the machine to the motions
it allows (:func:`~pkmkit.statics.vjm.constrained_compliance`), so that a rigid machine of lower
mobility gives its rank-deficient compliance.

The checks are those of :mod:`pkmkit.numerics.linalg`, made dimensionless with the design's
length scale L (:attr:`~pkmkit.design.chain.ChainDesign.length_scale`): each leg's
closing joints, each leg's transmission (the squared inverse cosine between its free
wrenches and its actuated joints), and the wrenches of the legs together (like A, or
A·J_{n+1} with a constraining leg).
"""

from __future__ import annotations

import numpy as np

from ..design.chain import Chain, ChainDesign
from ..errors import SingularConfiguration
from ..numerics.linalg import (
    check_condition,
    check_free_motion,
    condition_2norm,
    condition_A,
    condition_AJ,
    equilibrate,
    symmetric,
)
from .vjm import constrained_compliance, leg_stiffness, reciprocal_basis

__all__ = ["LegTerms", "leg_terms", "machine_stiffness", "network_stiffness"]


def _dimensionless(matrix: np.ndarray, scale: float, wrench: bool) -> np.ndarray:
    """Twists [ω; v] → [ω; v/L]; wrenches [m; f] → [m/L; f]."""
    scaled = np.array(matrix, dtype=float)
    scaled[(slice(0, 3) if wrench else slice(3, 6))] /= scale
    return scaled


class LegTerms:
    """One closed leg's columns by role, its free wrenches and its stiffness."""

    def __init__(self, design: ChainDesign, leg: Chain, J: np.ndarray, k_link: float | None):
        self.leg = leg
        self.J = J
        self.springs = J[:, design.springs(leg)]
        self.compliances = design.joint_compliances(leg, k_link)
        self.passive = J[:, leg.indices("passive")]
        self.actuated = J[:, leg.indices("actuated")]
        self.wrenches = reciprocal_basis(self.passive)  # 6 × r, columns


def leg_terms(
    design: ChainDesign, jacobians: list[np.ndarray], k_link: float | None
) -> list[LegTerms]:
    """The :class:`LegTerms` of every leg, from its Jacobian (6 × n_leg, book order, at
    the platform centre, design joint order)."""
    return [LegTerms(design, leg, J, k_link) for leg, J in zip(design.legs, jacobians)]


def _check_legs(design: ChainDesign, legs: list[LegTerms], limit: float) -> float:
    """Refuse a leg whose closing joints or transmission are singular; return the worst
    transmission condition (the chain designs' condition of B)."""
    L, worst = design.length_scale, 1.0
    for terms in legs:
        closing = _dimensionless(terms.J[:, terms.leg.closing], L, wrench=False).T
        square = closing.shape[0] == 6  # Frobenius where the compiled kernel can follow
        value = (
            condition_A(closing, 1.0) if square else condition_2norm(equilibrate(closing, False))
        )
        check_condition(f"closing joints of leg '{terms.leg.name}'", value, limit)
        if terms.actuated.shape[1] and terms.wrenches.shape[1]:
            wrench = equilibrate(_dimensionless(terms.wrenches, L, True).T, columns=False)
            motion = equilibrate(_dimensionless(terms.actuated, L, False).T, columns=False)
            cosines = np.linalg.svd(wrench @ motion.T, compute_uv=False)
            value = np.inf if cosines[-1] == 0 else float(1.0 / cosines[-1] ** 2)
            worst = max(
                worst, check_condition(f"transmission of leg '{terms.leg.name}'", value, limit)
            )
    return worst


def _wrench_condition(
    W: np.ndarray,
    design: ChainDesign,
    limit: float,
    name: str,
    centre: np.ndarray | None,
    basis: np.ndarray | None = None,
) -> float:
    """The checked condition of the legs' wrenches W (6 × R columns [m; f] about the
    platform centre), made dimensionless, or of W·J_real with a constraining leg's
    motions ``basis``; past ``limit`` the platform has a free motion
    (:func:`~pkmkit.numerics.linalg.check_free_motion`, named where ``centre`` is
    given)."""
    L = design.length_scale
    rows = _dimensionless(W, L, True).T
    if basis is not None:
        value = condition_AJ(rows, _dimensionless(basis, L, False))
    elif rows.shape[0] == 6:
        value = condition_A(rows, 1.0)
    else:
        value = condition_2norm(equilibrate(rows, False))
    return check_free_motion(name, value, limit, W.T, centre, L, basis)


def network_stiffness(
    design: ChainDesign,
    legs: list[LegTerms],
    limit: float,
    centre: np.ndarray | None = None,
) -> tuple[np.ndarray | None, np.ndarray, float]:
    """K (None where some leg is rigid along a wrench it transmits), C and the condition
    of the legs' wrenches, for any legs in parallel.

    Leg i transmits wrenches f_i = N_i λ_i (N_i reciprocal to its passive joints, 6×r_i:
    its actuation and, for a leg of fewer than six non-virtual joints, its constraint
    wrenches); its springs give the platform twist's work-conjugate N_iᵀ t = G_i λ_i, with
    G_i = N_iᵀ J_θ C_θ J_θᵀ N_i; equilibrium is Σ f_i = w. With W = [N_1 … N_L] (6×R):

    * every G_i invertible: K = Σ N_i G_i⁻¹ N_iᵀ, C = K⁻¹;
    * R = 6 (no redundant constraint): C = W⁻ᵀ diag(G_i) W⁻¹, exact with rigid
      directions (G_i singular), where K does not exist;
    * R > 6 with rigid directions (overconstrained): the saddle system
      [[G, Wᵀ], [W, 0]], whose solution exists only if the redundant constraint forces
      load some spring.
    """
    N = [t.wrenches for t in legs]
    G = [n.T @ (t.springs * t.compliances) @ t.springs.T @ n for n, t in zip(N, legs)]
    W = np.concatenate(N, axis=1)
    cond_A = _wrench_condition(W, design, limit, "wrenches of the legs (A)", centre)
    flexible = all(
        g.size == 0 or np.linalg.eigvalsh(g)[0] > 1e-12 * np.linalg.eigvalsh(g)[-1] for g in G
    )
    if flexible:
        K = sum(n @ np.linalg.solve(g, n.T) for n, g in zip(N, G) if g.size)
        return symmetric(K), symmetric(np.linalg.inv(K)), cond_A
    blocks = np.zeros((W.shape[1], W.shape[1]))
    start = 0
    for g in G:
        blocks[start : start + len(g), start : start + len(g)] = g
        start += len(g)
    if W.shape[1] == 6:
        W_inv = np.linalg.inv(W)
        return None, symmetric(W_inv.T @ blocks @ W_inv), cond_A
    R = W.shape[1]
    saddle = np.block([[blocks, W.T], [W, np.zeros((6, 6))]])
    scale = 1.0 / np.sqrt(np.maximum(np.abs(np.diag(saddle)), 1e-300))
    scale[R:] = 1.0 / max(float(np.abs(W).max()), 1e-300)
    scaled = scale[:, None] * saddle * scale[None, :]
    condition = float(np.linalg.cond(scaled))
    if not condition <= limit**2:
        raise SingularConfiguration(
            "overconstrained legs with rigid links (give the links a stiffness: their "
            "constraint forces are indeterminate)",
            condition,
            limit**2,
        )
    rhs = np.vstack([np.zeros((R, 6)), np.eye(6)])
    solution = scale[:, None] * np.linalg.solve(scaled, scale[:, None] * rhs)
    return None, symmetric(-solution[R:]), cond_A


def machine_stiffness(
    design: ChainDesign,
    legs: list[LegTerms],
    limit: float,
    centre: np.ndarray | None = None,
) -> tuple[np.ndarray | None, np.ndarray, float, float]:
    """K (None where the machine is rigid in a constrained direction), C, and the
    condition numbers of the legs' wrenches (A) and of their transmission (B).

    Raises :class:`~pkmkit.errors.FreeMotion` where the legs' wrenches do not hold the
    platform, naming the free twist when the platform ``centre`` (m, world) is given."""
    cond_B = _check_legs(design, legs, limit)
    if design.constraining_legs and design.constraining_leg is None:
        K, C, cond_A = network_stiffness(design, legs, limit, centre)
        return K, C, cond_A, cond_B
    constraining = design.constraining_leg
    acting = [t for t in legs if t.leg is not constraining]
    K_legs = sum(
        leg_stiffness(t.springs, t.compliances, t.passive, limit**2, t.wrenches) for t in acting
    )
    wrenches = np.concatenate([t.wrenches for t in acting], axis=1)
    if constraining is None:
        cond_A = _wrench_condition(wrenches, design, limit, "wrenches of the legs (A)", centre)
        return symmetric(K_legs), symmetric(np.linalg.inv(K_legs)), cond_A, cond_B
    terms = next(t for t in legs if t.leg is constraining)
    J_real = terms.J[:, constraining.closing]
    cond_A = _wrench_condition(
        wrenches, design, limit, "A·J_{n+1} of the legs", centre, basis=J_real
    )
    virtual = constraining.indices("virtual")
    c_virtual = terms.compliances[[design.springs(constraining).index(i) for i in virtual]]
    J_virtual = terms.J[:, virtual]
    C = constrained_compliance(K_legs, J_real, J_virtual, c_virtual)
    K = None  # rigid in a direction the leg constrains, unless every virtual joint gives
    if c_virtual.size and np.all(c_virtual > 0):
        K = symmetric(K_legs + leg_stiffness(J_virtual, c_virtual, J_real, limit**2))
    return K, symmetric(C), cond_A, cond_B
