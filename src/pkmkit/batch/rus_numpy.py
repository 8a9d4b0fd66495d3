"""The batched analytic route of R-U-S designs in NumPy: the book's model for N poses at
once, as arrays.

No Python loop runs over poses: the inverse kinematics
(:func:`~pkmkit.kinematics.legs.solve_legs`), the passive leg's Newton iterations
(:func:`~pkmkit.kinematics.platform.solve_passive_leg`), the Jacobians and the
stiffness formulas of :mod:`pkmkit.analytic` all act on stacks. Poses are processed in
chunks, so that 10⁶ of them fit in bounded memory; a pose that is unreachable or
singular is masked (``status``) and never spoils the others. The checks are those of
:mod:`pkmkit.numerics.linalg`, so a pose refused here is refused by the single-pose routes.

For machines of six legs without a passive leg a compiled kernel
(:mod:`pkmkit.batch.kernel`, numba) does the same arithmetic pose by pose, many times
faster; the NumPy code below is the reference it is tested against, and the fallback
where numba is missing.
"""

from __future__ import annotations

import numpy as np

from ..analytic import (
    compliance_from_legs,
    compliance_ndof,
    jacobian_A,
    leg_b1,
    leg_b2,
    leg_compliances,
    mobility_map,
    stiffness_flexible,
    stiffness_from_legs,
    virtual_residual,
)
from ..design.rus import RusDesign
from ..kinematics.legs import solve_legs
from ..kinematics.platform import solve_passive_leg
from ..numerics.linalg import (
    condition_A,
    condition_AJ,
    safe_inverse,
    transmission_condition,
)
from ..spatial.pose import rotation_rpy
from ..statics.result import FREE_MOTION, OK, SINGULAR, UNREACHABLE

__all__ = ["rus_evaluate"]


def rus_evaluate(design: RusDesign, tasks: np.ndarray, k_link: float | None, limit: float):
    """K (or None), C, status, condition of A and of B of one chunk, by NumPy stacks."""
    N = len(tasks)
    status = np.zeros(N, np.int8)
    passive = design.passive_leg
    if passive is None:
        position, rotation = tasks[:, :3], rotation_rpy(tasks[:, 3], tasks[:, 4], tasks[:, 5])
    else:
        solution = solve_passive_leg(design, tasks)
        status[~solution.reached] = UNREACHABLE
        position, rotation, J_prime = solution.positions, solution.rotations, solution.jacobian
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        kin = solve_legs(design, position, rotation)
        reach = np.all(kin.H >= 0, axis=1) & np.all(np.isfinite(kin.theta1), axis=1)
        status[(status == OK) & ~reach] = UNREACHABLE
        A, b1, b2 = jacobian_A(kin), leg_b1(kin), leg_b2(kin)
        cond_B = transmission_condition(b1, design.link1_lengths, design.link2_lengths).max(-1)
        status[(status == OK) & ~(cond_B <= limit)] = SINGULAR
        legs = leg_compliances(b1, b2, design.actuator_stiffnesses, k_link)
        if passive is None:
            condition = condition_A(A, design.platform_radius, status == OK)
        else:
            J_real, J_virtual = J_prime[..., passive.real], J_prime[..., passive.virtual]
            condition = condition_AJ(A, J_real, status == OK)
        status[(status == OK) & ~(condition <= limit)] = FREE_MOTION
        ok = status == OK
        if passive is None:
            A_inv, _ = safe_inverse(A, ok)
            K, C = stiffness_from_legs(A, legs), compliance_from_legs(A_inv, legs)
        else:
            G, _ = mobility_map(A, J_real, ok)
            if k_link is None:
                K, C = None, compliance_ndof(G, legs)
            else:
                N_v = virtual_residual(A, G, J_virtual)
                C = compliance_ndof(G, legs, N_v, np.full(len(passive.virtual), 1.0 / k_link))
                J_inv, _ = safe_inverse(J_prime, ok)
                stiffness = np.array([0.0 if j.role == "real" else k_link for j in passive.joints])
                K = stiffness_flexible(A, legs, J_inv, stiffness)
    for matrix in (K, C):
        if matrix is not None:
            matrix[~ok] = np.nan
    unreachable = status == UNREACHABLE
    condition[unreachable], cond_B[unreachable] = np.nan, np.nan
    return K, C, status, condition, cond_B
