"""Stiffness of the 6-dof machine: (6.12), (6.22)–(6.23) and their algebraic properties."""

from __future__ import annotations

import numpy as np
import pytest

from pkmkit import InvalidParameter, analytic_stiffness, inverse_kinematics
from pkmkit.analytic import compliant_B, jacobian_A, jacobian_B1, joint_compliances

K_LINKS = [1e3, 1e4, 1e6, 1e8]


def _relative(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


@pytest.mark.parametrize("k_link", [*K_LINKS, None])
def test_symmetric_positive_definite(design6, pose, k_link):
    result = analytic_stiffness(design6, pose, k_link)
    K, C = result.stiffness, result.compliance
    np.testing.assert_array_equal(K, K.T)
    assert np.linalg.eigvalsh(K).min() > 0
    # K C = I up to the conditioning of K (about 1e3 in these units).
    np.testing.assert_allclose(K @ C, np.eye(6), atol=1e-11)


@pytest.mark.parametrize("k_link", K_LINKS)
def test_flexible_below_rigid_in_loewner_order(design6, pose, k_link):
    rigid = analytic_stiffness(design6, pose).stiffness
    flexible = analytic_stiffness(design6, pose, k_link).stiffness
    gap = np.linalg.eigvalsh(rigid - flexible)
    assert gap.min() > -1e-12 * np.abs(gap).max()
    assert gap.max() > 0


def test_flexible_converges_to_rigid(design6, pose):
    """The gap to the rigid K falls as 1/k_link, and still does at k_link = 1e15.

    At 1e15 the true relative gap is ~1e-12, a thousand times the rounding error,
    so the 1/k law holding there to 1 % shows the compliance form loses nothing.
    """
    rigid = analytic_stiffness(design6, pose).stiffness
    gaps = [
        _relative(analytic_stiffness(design6, pose, k).stiffness, rigid)
        for k in (1e5, 1e7, 1e9, 1e15)
    ]
    assert gaps[1] / gaps[0] == pytest.approx(1e-2, rel=0.02)
    assert gaps[2] / gaps[1] == pytest.approx(1e-2, rel=0.02)
    assert gaps[3] / gaps[2] == pytest.approx(1e-6, rel=0.01)


def test_6_23_equals_explicit_inverse_of_6_22(design6, pose):
    """K of (6.23) built as [J′ K_J⁻¹ J′ᵀ]⁻¹ with J′ = A⁻¹B, literally."""
    kin = inverse_kinematics(design6, pose)
    J_prime = np.linalg.inv(jacobian_A(kin)) @ compliant_B(kin)
    KJ_inv = np.diag(joint_compliances(design6.actuator_stiffnesses, 1e4))
    kappa = J_prime @ KJ_inv @ J_prime.T
    result = analytic_stiffness(design6, pose, 1e4)
    assert _relative(result.compliance, kappa) < 1e-13
    assert _relative(result.stiffness, np.linalg.inv(kappa)) < 1e-12


def test_rigid_6_12_equals_compliance_route(design6, pose):
    """(6.12) and the inverse of J⁻¹ K_J⁻¹ J⁻ᵀ agree."""
    kin = inverse_kinematics(design6, pose)
    A, B = jacobian_A(kin), jacobian_B1(kin)
    J = np.linalg.solve(B, A)
    C = np.linalg.inv(J) @ np.diag(1 / design6.actuator_stiffnesses) @ np.linalg.inv(J).T
    result = analytic_stiffness(design6, pose)
    assert _relative(result.compliance, C) < 1e-13
    assert _relative(result.stiffness, np.linalg.inv(C)) < 1e-12


def test_stiffness_scales_with_actuators(design6, pose):
    """Rigid links: K is linear in k_act."""
    base = analytic_stiffness(design6, pose).stiffness
    doubled = analytic_stiffness(design6.with_actuator_stiffness(2000.0), pose).stiffness
    assert _relative(doubled, 2 * base) < 1e-14


def test_compound_series_convention(design6):
    """With k_link = k_act, the in-plane spring halves the actuator: k_i1 = k_act / 2."""
    compliance = joint_compliances(design6.actuator_stiffnesses, 1000.0)
    np.testing.assert_allclose(compliance[0::2], 2e-3)
    np.testing.assert_allclose(compliance[1::2], 1e-3)


@pytest.mark.parametrize("k_link", ["stiff", True, [1e3]])
def test_bad_link_stiffness(design6, k_link):
    with pytest.raises(InvalidParameter) as info:
        analytic_stiffness(design6, None, k_link)
    assert "k_link" in str(info.value)
