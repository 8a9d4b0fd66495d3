"""The book's analytic Jacobian matrices, built from solved legs.

Pure functions: each takes a :class:`~pkmkit.kinematics.legs.LegKinematics` of one pose
or of a stack of poses and returns matrices, nothing else. All twists are in the book
order ``t = [ω; ṗ]`` (6.3), world axes, at the platform centre.

* ``A`` of (6.4)/(6.61)/(6.72): row i is m_iᵀ = [(Q r'_i × (p_i − b'_i))ᵀ, (p_i − b'_i)ᵀ]
  (6.6), in m² (angular columns) and m (linear columns).
* ``B`` of (6.5)/(6.61) = ``B1`` of (6.73): diag((p_i − b'_i)ᵀ d_i1), in m²/rad.
* ``B2`` of (6.74): diag((p_i − b'_i)ᵀ d_i2), in m²/rad.
* The compliant ``B`` (6×12) of (6.10) interleaves B1 and B2 leg by leg.
"""

from __future__ import annotations

import numpy as np

from ..kinematics.legs import LegKinematics
from ..numerics.linalg import (
    DEFAULT_CONDITION_LIMIT,
    check_free_motion,
    check_transmission,
    condition_A,
)

__all__ = [
    "check_actuation",
    "checked_velocity_jacobian",
    "compliant_B",
    "jacobian_A",
    "jacobian_B1",
    "jacobian_B2",
    "leg_b1",
    "leg_b2",
    "velocity_jacobian",
]


def jacobian_A(kin: LegKinematics) -> np.ndarray:
    """A of (6.4) with rows m_i of (6.6), shape (..., n, 6), book order."""
    link2 = kin.link2_vectors
    return np.concatenate([np.cross(kin.platform_offsets, link2), link2], axis=-1)


def leg_b1(kin: LegKinematics) -> np.ndarray:
    """b_i1 = (p_i − b'_i)ᵀ d_i1 of (6.11)/(6.76), m²/rad, shape (..., n)."""
    return np.einsum("...i,...i->...", kin.link2_vectors, kin.actuator_rates)


def leg_b2(kin: LegKinematics) -> np.ndarray:
    """b_i2 = (p_i − b'_i)ᵀ d_i2 of (6.11)/(6.77), m²/rad, shape (..., n)."""
    return np.einsum("...i,...i->...", kin.link2_vectors, kin.bending_rates)


def _diagonal(values: np.ndarray) -> np.ndarray:
    return values[..., :, None] * np.eye(values.shape[-1])


def jacobian_B1(kin: LegKinematics) -> np.ndarray:
    """B of (6.5) (= B1 of (6.73)): b_i1 on the diagonal, shape (..., n, n)."""
    return _diagonal(leg_b1(kin))


def jacobian_B2(kin: LegKinematics) -> np.ndarray:
    """B2 of (6.74): b_i2 on the diagonal, shape (..., n, n)."""
    return _diagonal(leg_b2(kin))


def compliant_B(kin: LegKinematics) -> np.ndarray:
    """The compliant B of (6.10)–(6.11), shape (n, 2n), columns θ_11 θ_12 θ_21 and so on."""
    n = len(kin.theta1)
    B = np.zeros((n, 2 * n))
    B[:, 0::2] = jacobian_B1(kin)
    B[:, 1::2] = jacobian_B2(kin)
    return B


def check_actuation(kin: LegKinematics, limit: float = DEFAULT_CONDITION_LIMIT) -> float:
    """Refuse a leg whose b_i1 vanishes (B singular); return the condition number of B.

    Each leg's transmission condition (l_i1 l_i2 / b_i1)² is the squared inverse cosine
    of its transmission angle (:func:`pkmkit.numerics.linalg.transmission_condition`).
    """
    design = kin.design
    numbers = [leg.number for leg in design.legs]
    return check_transmission(
        leg_b1(kin), design.link1_lengths, design.link2_lengths, numbers, limit
    )


def checked_velocity_jacobian(
    kin: LegKinematics, limit: float = DEFAULT_CONDITION_LIMIT
) -> tuple[np.ndarray, float, float]:
    """J = B⁻¹ A of (6.7) with the condition numbers of A and B it was checked against.

    Returns ``(J, cond_A, cond_B)``; cond_A is NaN when A is not square.

    Raises:
        SingularConfiguration: if B is singular (see :func:`check_actuation`) or if A
            is square and the condition number of the dimensionless A
            (:func:`pkmkit.numerics.linalg.condition_A`) exceeds ``limit``.
    """
    cond_B = check_actuation(kin, limit)
    A = jacobian_A(kin)
    cond_A = float("nan")
    if A.shape[0] == A.shape[1]:
        radius = kin.design.platform_radius
        centre = None if kin.pose is None else kin.pose.position
        cond_A = check_free_motion("A of (6.4)", condition_A(A, radius), limit, A, centre, radius)
    return A / leg_b1(kin)[:, None], cond_A, cond_B


def velocity_jacobian(kin: LegKinematics, limit: float = DEFAULT_CONDITION_LIMIT) -> np.ndarray:
    """J = B⁻¹ A of (6.7): θ̇ = J t, shape (n, 6) (rad per unit of t).

    Raises:
        SingularConfiguration: as :func:`checked_velocity_jacobian`.
    """
    return checked_velocity_jacobian(kin, limit)[0]
