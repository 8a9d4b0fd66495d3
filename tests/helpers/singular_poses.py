"""Singular and boundary poses of the reference machines, located by bisection."""

from __future__ import annotations

import numpy as np

from pkmkit import Pose, UnreachablePose, inverse_kinematics, load_design
from pkmkit.analytic import jacobian_A
from pkmkit.kinematics import passive_jacobian, rus_pose


def _bisect(function, low, high, steps=100):
    """A root of ``function`` between ``low`` and ``high`` (a sign change)."""
    sign = np.sign(function(low))
    for _ in range(steps):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if np.sign(function(middle)) == sign else (low, middle)
    return float(low)


def rus6_boundary_height():
    """Just inside the workspace boundary above the centre: H_i → 0, b_i1 → 0."""
    design = load_design("rus6")

    def smallest_H(z):
        try:
            return inverse_kinematics(design, Pose.from_xyz_rpy(0, 0, z)).H.min()
        except UnreachablePose as err:
            return err.value

    return _bisect(smallest_H, 0.68, 1.5)


def rus6_singular_yaw():
    """Yaw (degrees) between 30° and 40° where det A changes sign at the reference height."""
    design = load_design("rus6")

    def det(yaw):
        pose = Pose.from_xyz_rpy(0, 0, 0.68, 0, 0, np.radians(yaw))
        return np.linalg.det(jacobian_A(inverse_kinematics(design, pose)))

    return _bisect(det, 30.0, 40.0)


def rus4p_singular_height():
    """rus4p lowered along z: det(A J_{n+1}) changes sign near z = 0.32 m."""
    design = load_design("rus4p")

    def det(z):
        pose, _, q = rus_pose(design, [0.0, z, 0.0, 0.0])
        A = jacobian_A(inverse_kinematics(design, pose))
        return np.linalg.det(A @ passive_jacobian(design, q)[:, design.passive_leg.real])

    grid = np.linspace(0.30, 0.34, 41)
    signs = np.sign([det(z) for z in grid])
    k = int(np.flatnonzero(signs[:-1] != signs[1:])[0])
    return _bisect(det, grid[k], grid[k + 1])
