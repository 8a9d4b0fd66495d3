"""Property-based tests over random valid designs and reachable poses (hypothesis).

The examples are drawn around the four reference machines (dimensions, attachment
angles, actuator tilt β and stiffness all vary). In CI the ``ci`` profile makes the
draws deterministic (see conftest.py).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from helpers.strategies import designs, poses, rotated_data
from pkmkit import PinocchioMachine, Pose, analytic_stiffness, inverse_kinematics
from pkmkit.design import design_from_dict
from pkmkit.kinematics import rus_pose

K_LINKS = st.sampled_from([None, 1e2, 1e3, 1e4, 1e5, 1e6, 1e8])


def _rel(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


def _cross_matrix(r):
    return np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])


@settings(max_examples=150)
@given(data=st.data(), k_link=K_LINKS)
def test_symmetric_and_positive(data, k_link):
    design, _ = data.draw(designs())
    result = analytic_stiffness(design, data.draw(poses(design)), k_link)
    C = result.compliance
    np.testing.assert_array_equal(C, C.T)
    eigenvalues = np.linalg.eigvalsh(C)
    assert eigenvalues.min() >= -1e-14 * eigenvalues.max()
    if result.stiffness is not None:
        K = result.stiffness
        np.testing.assert_array_equal(K, K.T)
        assert np.linalg.eigvalsh(K).min() > 0
    else:  # rigid links with a passive leg: rank n
        assert np.sum(eigenvalues > 1e-12 * eigenvalues.max()) == design.dof


@settings(max_examples=100)
@given(data=st.data(), k_link=K_LINKS, angle=st.floats(-math.pi, math.pi))
def test_change_of_frame(data, k_link, angle):
    """Turning the whole machine and the pose about z turns K: K' = R K Rᵀ."""
    design, raw = data.draw(designs())
    pose = data.draw(poses(design))
    turned = design_from_dict(rotated_data(raw, angle))
    c, s = math.cos(angle), math.sin(angle)
    Rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    turned_pose = Pose(Rz @ pose.position, Rz @ pose.rotation @ Rz.T)
    R6 = np.kron(np.eye(2), Rz)
    original = analytic_stiffness(design, pose, k_link)
    moved = analytic_stiffness(turned, turned_pose, k_link)
    assert _rel(moved.compliance, R6 @ original.compliance @ R6.T) < 1e-9
    if original.stiffness is not None:
        assert _rel(moved.stiffness, R6 @ original.stiffness @ R6.T) < 1e-9


@settings(max_examples=100)
@given(data=st.data(), k_link=K_LINKS, offset=st.tuples(*[st.floats(-0.15, 0.15)] * 3))
def test_change_of_reference_point(data, k_link, offset):
    """The same machine with its platform frame moved by d (platform axes): the adjoint
    map of the twist, t_P = T t_c with T = [[I, 0], [[r]×, I]], r = Q d, gives
    K_c = Tᵀ K_P T and C_c = T⁻¹ C_P T⁻ᵀ."""
    design, _ = data.draw(designs())
    pose = data.draw(poses(design))
    d = np.array(offset)
    reference = design.reference_pose
    shifted = replace(
        design,
        platform_offset=tuple(-d),
        reference_pose=Pose(reference.position + reference.rotation @ d, reference.rotation),
    )
    original = analytic_stiffness(design, pose, k_link)
    r = pose.rotation @ d
    moved = analytic_stiffness(shifted, Pose(pose.position + r, pose.rotation), k_link)
    T = np.block([[np.eye(3), np.zeros((3, 3))], [_cross_matrix(r), np.eye(3)]])
    T_inv = np.linalg.inv(T)
    assert _rel(moved.compliance, T_inv @ original.compliance @ T_inv.T) < 1e-9
    if original.stiffness is not None:
        assert _rel(moved.stiffness, T.T @ original.stiffness @ T) < 1e-9


@settings(max_examples=100)
@given(data=st.data(), k_link=st.sampled_from([1e2, 1e3, 1e4, 1e6, 1e8]))
def test_flexible_below_rigid(data, k_link):
    """Loewner order: K_flexible ≤ K_rigid, i.e. C_flexible ≥ C_rigid."""
    design, _ = data.draw(designs())
    pose = data.draw(poses(design))
    rigid = analytic_stiffness(design, pose).compliance
    flexible = analytic_stiffness(design, pose, k_link).compliance
    gap = np.linalg.eigvalsh(flexible - rigid)
    assert gap.min() >= -1e-12 * np.abs(gap).max()
    assert gap.max() > 0


@settings(max_examples=40)
@given(data=st.data(), k_link=K_LINKS)
def test_analytic_equals_pinocchio(data, k_link):
    design, _ = data.draw(designs())
    pose = data.draw(poses(design))
    book = analytic_stiffness(design, pose, k_link)
    ours = PinocchioMachine(design).stiffness(pose, k_link)
    assert _rel(ours.compliance, book.compliance) < 1e-9
    if book.stiffness is not None:
        assert _rel(ours.stiffness, book.stiffness) < 1e-9


@settings(max_examples=150)
@given(data=st.data())
def test_ik_then_forward_kinematics_returns_the_pose(data):
    """Each leg rebuilt from θ_i1 alone meets its platform point at distance l_i2; the
    passive leg's forward kinematics of its IK solution is the pose."""
    design, _ = data.draw(designs())
    pose = data.draw(poses(design))
    kin = inverse_kinematics(design, pose)
    angle = np.array([leg.base_angle + leg.beta for leg in design.legs])
    t, l1 = kin.theta1, design.link1_lengths
    knee = design.base_points + l1[:, None] * np.stack(
        [-np.sin(angle) * np.cos(t), np.cos(angle) * np.cos(t), np.sin(t)], axis=1
    )
    platform = pose.position + design.platform_points_local @ pose.rotation.T
    np.testing.assert_allclose(
        np.linalg.norm(platform - knee, axis=1), design.link2_lengths, rtol=1e-12
    )
    if design.passive_leg is not None:
        from pkmkit.kinematics import chain_forward

        q = rus_pose(design, pose)[2]
        again = chain_forward(design.passive_leg, q, design.reference_pose)[0]
        np.testing.assert_allclose(again.position, pose.position, atol=1e-12)
        np.testing.assert_allclose(again.rotation, pose.rotation, atol=1e-12)
