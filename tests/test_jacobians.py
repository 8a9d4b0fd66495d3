"""Analytic Jacobians A, B, B2 and J = B⁻¹A (6.4)–(6.11), against finite differences."""

from __future__ import annotations

import numpy as np

from pkmkit import inverse_kinematics
from pkmkit.analytic import (
    compliant_B,
    jacobian_A,
    jacobian_B1,
    jacobian_B2,
    velocity_jacobian,
)

TWISTS = np.eye(6)  # unit rotation vectors about x, y, z, then unit translations


def test_J_matches_central_differences_of_ik(design6, pose):
    """θ(pose ⊕ h t) − θ(pose ⊖ h t) = 2h J t + O(h³).

    With h = 1e-6 the truncation error is ~h² = 1e-12 and the rounding error
    ~1e-16 / h = 1e-10 rad per unit twist, so 1e-8 is a safe bound.
    """
    J = velocity_jacobian(inverse_kinematics(design6, pose))
    h = 1e-6
    for twist in TWISTS:
        plus = inverse_kinematics(design6, pose.displaced(h * twist)).theta1
        minus = inverse_kinematics(design6, pose.displaced(-h * twist)).theta1
        np.testing.assert_allclose((plus - minus) / (2 * h), J @ twist, rtol=0, atol=1e-8)


def test_compliant_B_structure(design6, pose):
    kin = inverse_kinematics(design6, pose)
    B = compliant_B(kin)
    assert B.shape == (6, 12)
    np.testing.assert_array_equal(np.diag(B[:, 0::2]), np.diag(jacobian_B1(kin)))
    np.testing.assert_array_equal(np.diag(B[:, 1::2]), np.diag(jacobian_B2(kin)))
    off = B.copy()
    off[np.arange(6), 2 * np.arange(6)] = 0
    off[np.arange(6), 2 * np.arange(6) + 1] = 0
    assert not off.any()


def test_A_rows_are_leg_wrenches(design6, pose):
    """Row i of A is the wrench of a force p_i − b'_i through P_i, about P (6.6)."""
    kin = inverse_kinematics(design6, pose)
    A = jacobian_A(kin)
    force = kin.platform_points - kin.knee_points
    moment = np.cross(kin.platform_points - pose.position, force)
    np.testing.assert_allclose(A, np.hstack([moment, force]), atol=1e-16)
