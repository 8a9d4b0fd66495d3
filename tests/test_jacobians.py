"""Analytic Jacobians A, B, B2 and J = B⁻¹A (6.4)–(6.11), against finite differences."""

from __future__ import annotations

import numpy as np
import pytest

from pkmkit import Pose, SingularConfiguration, analytic_stiffness, inverse_kinematics
from pkmkit.jacobians import (
    compliant_B,
    condition_number_A,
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


def test_singular_B_at_workspace_boundary(design6):
    """Where H_i → 0 the two links align, b_i1 → 0, and the pose is refused."""
    low, high = 0.68, 1.5
    for _ in range(200):
        middle = 0.5 * (low + high)
        try:
            inverse_kinematics(design6, Pose.from_xyz_rpy(0, 0, middle))
            low = middle
        except Exception:
            high = middle
    pose = Pose.from_xyz_rpy(0, 0, low)
    assert inverse_kinematics(design6, pose).H.min() < 1e-14
    with pytest.raises(SingularConfiguration) as info:
        analytic_stiffness(design6, pose)
    assert info.value.leg is not None and info.value.condition_number > 1e6
    assert "B" in info.value.matrix and f"leg {info.value.leg}" in str(info.value)


def test_singular_A_under_yaw(design6):
    """A changes sign between yaw 30° and 40° at the reference height: refused there."""

    def det_A(yaw):
        kin = inverse_kinematics(design6, Pose.from_xyz_rpy(0, 0, 0.68, 0, 0, yaw))
        return np.linalg.det(jacobian_A(kin))

    low, high = np.radians(30), np.radians(40)
    assert det_A(low) * det_A(high) < 0
    for _ in range(100):
        middle = 0.5 * (low + high)
        if det_A(low) * det_A(middle) <= 0:
            high = middle
        else:
            low = middle
    pose = Pose.from_xyz_rpy(0, 0, 0.68, 0, 0, low)
    kin = inverse_kinematics(design6, pose)
    assert condition_number_A(jacobian_A(kin), design6.platform_radius) > 1e6
    with pytest.raises(SingularConfiguration) as info:
        analytic_stiffness(design6, pose)
    assert info.value.matrix.startswith("A") and "condition number" in str(info.value)
