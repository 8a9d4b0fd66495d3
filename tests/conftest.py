"""Shared fixtures: the reference machines and a set of test poses."""

from __future__ import annotations

import numpy as np
import pytest

from pkmkit import Pose, load_design

SIX_DOF_MACHINES = ["rus6"]

# Reference, off-centre, tilted, and a mixed pose (m, degrees).
POSES_XYZ_RPY_DEG = {
    "reference": (0.0, 0.0, 0.68, 0.0, 0.0, 0.0),
    "off-centre": (0.03, -0.02, 0.66, 0.0, 0.0, 0.0),
    "tilted": (0.0, 0.0, 0.70, 6.0, -4.0, 0.0),
    "mixed": (-0.025, 0.015, 0.72, -3.0, 5.0, 8.0),
}


def make_pose(values: tuple[float, ...]) -> Pose:
    x, y, z, roll, pitch, yaw = values
    return Pose.from_xyz_rpy(x, y, z, *np.radians([roll, pitch, yaw]))


@pytest.fixture(params=SIX_DOF_MACHINES)
def design6(request):
    return load_design(request.param)


@pytest.fixture(params=list(POSES_XYZ_RPY_DEG), ids=list(POSES_XYZ_RPY_DEG))
def pose(request) -> Pose:
    return make_pose(POSES_XYZ_RPY_DEG[request.param])


def random_reachable_poses(design, count: int, seed: int) -> list[Pose]:
    """Random poses around the reference pose, kept only if every leg reaches them."""
    from pkmkit import UnreachablePose, inverse_kinematics

    rng = np.random.default_rng(seed)
    poses = []
    while len(poses) < count:
        x, y = rng.uniform(-0.04, 0.04, 2)
        z = rng.uniform(0.62, 0.74)
        angles = np.radians(rng.uniform(-8.0, 8.0, 3))
        candidate = Pose.from_xyz_rpy(x, y, z, *angles)
        try:
            inverse_kinematics(design, candidate)
        except UnreachablePose:
            continue
        poses.append(candidate)
    return poses
