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
from ..numerics.linalg import (
    check_condition,
    condition_2norm,
    condition_A,
    condition_AJ,
    equilibrate,
    symmetric,
)
from .vjm import constrained_compliance, leg_stiffness, reciprocal_basis

__all__ = ["LegTerms", "leg_terms", "machine_stiffness"]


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


def machine_stiffness(
    design: ChainDesign, legs: list[LegTerms], limit: float
) -> tuple[np.ndarray | None, np.ndarray, float, float]:
    """K (None where the machine is rigid in a constrained direction), C, and the
    condition numbers of the legs' wrenches (A) and of their transmission (B)."""
    cond_B = _check_legs(design, legs, limit)
    constraining = design.constraining_leg
    acting = [t for t in legs if t.leg is not constraining]
    K_legs = sum(
        leg_stiffness(t.springs, t.compliances, t.passive, limit**2, t.wrenches) for t in acting
    )
    wrenches = np.concatenate([t.wrenches for t in acting], axis=1)
    W = _dimensionless(wrenches, design.length_scale, True).T
    if constraining is None:
        square = W.shape[0] == 6
        cond_A = condition_A(W, 1.0) if square else condition_2norm(equilibrate(W, False))
        check_condition("wrenches of the legs (A)", cond_A, limit)
        return symmetric(K_legs), symmetric(np.linalg.inv(K_legs)), cond_A, cond_B
    terms = next(t for t in legs if t.leg is constraining)
    J_real = terms.J[:, constraining.closing]
    J_real_scaled = _dimensionless(J_real, design.length_scale, False)
    cond_A = check_condition("A·J_{n+1} of the legs", condition_AJ(W, J_real_scaled), limit)
    virtual = constraining.indices("virtual")
    c_virtual = terms.compliances[[design.springs(constraining).index(i) for i in virtual]]
    J_virtual = terms.J[:, virtual]
    C = constrained_compliance(K_legs, J_real, J_virtual, c_virtual)
    K = None  # rigid in a direction the leg constrains, unless every virtual joint gives
    if c_virtual.size and np.all(c_virtual > 0):
        K = symmetric(K_legs + leg_stiffness(J_virtual, c_virtual, J_real, limit**2))
    return K, symmetric(C), cond_A, cond_B
