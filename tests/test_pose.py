"""Orientation convention and axis reordering."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from pkmkit import BOOK_AXES, CARTESIAN_AXES, InvalidParameter, Pose
from pkmkit.spatial.pose import reorder, rotation_rpy


@pytest.mark.parametrize("angles", [(0.1, -0.2, 0.3), (1.2, 0.4, -2.5), (0.0, 0.0, 0.0)])
def test_rpy_matches_pinocchio(angles):
    np.testing.assert_allclose(rotation_rpy(*angles), pin.rpy.rpyToMatrix(*angles), atol=1e-15)
    pose = Pose.from_xyz_rpy(0, 0, 0, *angles)
    np.testing.assert_allclose(pose.rpy(), angles, atol=1e-14)


def test_reorder_round_trip():
    M = np.arange(36.0).reshape(6, 6)
    there = reorder(M, BOOK_AXES, CARTESIAN_AXES)
    np.testing.assert_array_equal(there[0], M[3, [3, 4, 5, 0, 1, 2]])
    np.testing.assert_array_equal(reorder(there, CARTESIAN_AXES, BOOK_AXES), M)
    np.testing.assert_array_equal(
        reorder(np.arange(6), BOOK_AXES, CARTESIAN_AXES), [3, 4, 5, 0, 1, 2]
    )


def test_displaced_is_left_rotation():
    pose = Pose.from_xyz_rpy(0.1, 0.2, 0.3, 0.1, 0.2, 0.3)
    moved = pose.displaced(np.array([0, 0, np.pi / 2, 1, 0, 0]))
    np.testing.assert_allclose(moved.rotation, rotation_rpy(0, 0, np.pi / 2) @ pose.rotation)
    np.testing.assert_allclose(moved.position, [1.1, 0.2, 0.3])


@pytest.mark.parametrize("args", [(np.nan, 0, 0), (0, np.inf, 0), (0, 0, 0, np.nan, 0, 0)])
def test_bad_pose_values(args):
    with pytest.raises(InvalidParameter):
        Pose.from_xyz_rpy(*args)


def test_bad_rotation():
    with pytest.raises(InvalidParameter):
        Pose(np.zeros(3), 2 * np.eye(3))
    with pytest.raises(InvalidParameter):
        reorder(np.zeros(6), ("x", "y"), CARTESIAN_AXES)


def test_value_objects_compare_by_value():
    """Designs and poses compare by value; results holding arrays compare by identity."""
    import pkmkit

    first, second = pkmkit.load_design("rus5p"), pkmkit.load_design("rus5p")
    assert first == second and first != pkmkit.load_design("rus4p")
    assert Pose.from_xyz_rpy(0, 0, 0.68) == Pose.from_xyz_rpy(0, 0, 0.68)
    assert Pose.from_xyz_rpy(0, 0, 0.68) != Pose.from_xyz_rpy(0, 0, 0.69)
    assert len({Pose.from_xyz_rpy(0, 0, 0.68), Pose.from_xyz_rpy(0, 0, 0.68)}) == 1
    result = pkmkit.analytic_stiffness(first)
    assert result == result and result != pkmkit.analytic_stiffness(second)


def test_vjm_method_is_checked():
    from pkmkit import virtual_joint_stiffness

    with pytest.raises(InvalidParameter, match="method"):
        virtual_joint_stiffness(np.eye(6), np.ones(6), method="penalty")
