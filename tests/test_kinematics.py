"""Closed-form inverse kinematics (6.25)–(6.47)."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import random_reachable_poses
from pkmkit import inverse_kinematics


def test_reference_angles(design6):
    """The first check of the reference note: 116.03° (odd legs) and 119.58° (even legs)."""
    kin = inverse_kinematics(design6, design6.reference_pose)
    degrees = np.degrees(kin.theta1)
    assert degrees[0::2] == pytest.approx(116.03, abs=0.005)
    assert degrees[1::2] == pytest.approx(119.58, abs=0.005)


def test_knee_matches_6_25_to_6_27(design6, pose):
    """(6.45) with θ_i2 = 0 gives the same B'_i as the scalar equations (6.25)–(6.27)."""
    kin = inverse_kinematics(design6, pose)
    angle = np.array([leg.base_angle + leg.beta for leg in design6.legs])
    l1, t = design6.link1_lengths, kin.theta1
    b = design6.base_points
    expected = np.stack(
        [
            b[:, 0] - l1 * np.sin(angle) * np.cos(t),
            b[:, 1] + l1 * np.cos(angle) * np.cos(t),
            b[:, 2] + l1 * np.sin(t),
        ],
        axis=1,
    )
    np.testing.assert_allclose(kin.knee_points, expected, rtol=0, atol=1e-15)


@pytest.mark.parametrize("branch", [1, -1])
def test_closure_6_28(design6, branch):
    """Both branches put B'_i at distance l_i2 from P_i (6.28)."""
    from dataclasses import replace

    legs = tuple(replace(leg, branch=branch) for leg in design6.legs)
    design = replace(design6, legs=legs)
    for pose in random_reachable_poses(design, 10, seed=1):
        kin = inverse_kinematics(design, pose)
        lengths = np.linalg.norm(kin.link2_vectors, axis=1)
        np.testing.assert_allclose(lengths, design.link2_lengths, rtol=1e-13)
        np.testing.assert_allclose(
            np.linalg.norm(kin.knee_points - kin.base_points, axis=1),
            design.link1_lengths,
            rtol=1e-13,
        )


def test_branches_differ(design6):
    from dataclasses import replace

    other = replace(design6, legs=tuple(replace(leg, branch=-1) for leg in design6.legs))
    up = inverse_kinematics(design6, design6.reference_pose).theta1
    down = inverse_kinematics(other, other.reference_pose).theta1
    assert np.all(np.abs(up - down) > 0.1)


def test_rate_vectors(design6, pose):
    """d_i1 of (6.66) equals e_i of (6.55); d_i2 is l_i1 times the actuator axis."""
    kin = inverse_kinematics(design6, pose)
    l1 = design6.link1_lengths[:, None]
    u, z = design6.swing_axes, np.array([0.0, 0.0, 1.0])
    s, c = np.sin(kin.theta1)[:, None], np.cos(kin.theta1)[:, None]
    np.testing.assert_allclose(kin.actuator_rates, l1 * (-s * u + c * z), atol=1e-15)
    np.testing.assert_allclose(kin.bending_rates, l1 * design6.actuator_axes, atol=1e-15)


def test_actuated_angle_by_finite_difference_of_knee(design6):
    """d_i1 is the derivative of B'_i along the actuated angle: check on (6.25)–(6.27)."""
    kin = inverse_kinematics(design6, design6.reference_pose)
    h = 1e-6
    angle = np.array([leg.base_angle for leg in design6.legs])
    l1 = design6.link1_lengths

    def knee(t):
        return np.stack(
            [-l1 * np.sin(angle) * np.cos(t), l1 * np.cos(angle) * np.cos(t), l1 * np.sin(t)],
            axis=1,
        )

    numeric = (knee(kin.theta1 + h) - knee(kin.theta1 - h)) / (2 * h)
    np.testing.assert_allclose(numeric, kin.actuator_rates, atol=1e-10)
