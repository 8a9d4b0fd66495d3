"""The generic virtual-joint method, checked on a serial arm (UR5 of example-robot-data,
loaded as pkmkit loads arms)."""

from __future__ import annotations

import numpy as np
import pytest

from pkmkit import InvalidParameter, load_design
from pkmkit.pinocchio import SerialArm
from pkmkit.statics.vjm import virtual_joint_stiffness


@pytest.fixture(scope="module")
def ur5_jacobian():
    arm = SerialArm(load_design("ur5"))
    assert arm.model.nq == 6
    return arm.jacobian(np.array([0.3, -1.1, 1.4, -0.9, 1.2, 0.4]))


COMPLIANCES = np.array([1e-6, 2e-6, 1.5e-6, 5e-6, 4e-6, 8e-6])  # rad/(N·m)


def test_without_passive_joints_equals_inverse_compliance(ur5_jacobian):
    J = ur5_jacobian
    K = virtual_joint_stiffness(J, COMPLIANCES)
    expected = np.linalg.inv(J @ np.diag(COMPLIANCES) @ J.T)
    assert np.linalg.norm(K - expected) / np.linalg.norm(expected) < 1e-12


@pytest.mark.parametrize("passive", range(6))
def test_a_passive_joint_drops_rank_and_annihilates_its_twist(ur5_jacobian, passive):
    J = ur5_jacobian
    springs = [j for j in range(6) if j != passive]
    K = virtual_joint_stiffness(J[:, springs], COMPLIANCES[springs], J[:, [passive]])
    singular = np.linalg.svd(K, compute_uv=False)
    assert singular[4] > 1e-9 * singular[0] and singular[5] < 1e-12 * singular[0]
    assert np.linalg.norm(K @ J[:, passive]) < 1e-12 * singular[0] * np.linalg.norm(J[:, passive])
    np.testing.assert_array_equal(K, K.T)


def test_bad_arguments(ur5_jacobian):
    with pytest.raises(InvalidParameter):
        virtual_joint_stiffness(ur5_jacobian, -COMPLIANCES)
    with pytest.raises(InvalidParameter):
        virtual_joint_stiffness(ur5_jacobian[:, :5], COMPLIANCES)
    with pytest.raises(InvalidParameter):
        virtual_joint_stiffness(ur5_jacobian, COMPLIANCES * np.nan)
