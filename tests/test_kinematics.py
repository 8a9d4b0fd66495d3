"""Closed-form inverse kinematics (6.25)–(6.47)."""

from __future__ import annotations

import numpy as np
import pytest

from helpers.machines import random_reachable_poses
from pkmkit import inverse_kinematics


def test_reference_angles(design6):
    """The first check of docs/design-notes.md: 116.03° (odd legs) and 119.58° (even legs)."""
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


def _q0(angle):
    """Q_i0 of (6.47)."""
    s, c = np.sin(angle), np.cos(angle)
    return np.array([[-s, 0, c], [c, 0, s], [0, 1, 0]])


def _q1(theta):
    """Q_i1 of (6.46) and its derivative in θ_i1 (6.65)."""
    s, c = np.sin(theta), np.cos(theta)
    return np.array([[c, 0, s], [s, 0, -c], [0, 1, 0]]), np.array(
        [[-s, 0, c], [c, 0, s], [0, 0, 0]]
    )


def test_knee_and_rates_match_6_45_to_6_66(design6, pose):
    """The DH form of the flexible-link chain, (6.45)–(6.47) and (6.66) at θ_i2 = 0,
    gives the same B'_i, d_i1 and d_i2 as the rigid-link forms (6.37)–(6.39), (6.55)."""
    kin = inverse_kinematics(design6, pose)
    for i, leg in enumerate(design6.legs):
        q0 = _q0(leg.base_angle + leg.beta)
        q1, dq1 = _q1(kin.theta1[i])
        l1 = leg.link1_length
        a2, da2 = np.array([l1, 0, 0]), np.array([0, l1, 0])
        np.testing.assert_allclose(
            kin.knee_points[i], kin.base_points[i] + q0 @ q1 @ a2, atol=1e-15
        )
        np.testing.assert_allclose(kin.actuator_rates[i], q0 @ dq1 @ a2, atol=1e-15)
        np.testing.assert_allclose(kin.bending_rates[i], q0 @ q1 @ da2, atol=1e-15)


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
