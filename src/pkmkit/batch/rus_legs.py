"""One R-U-S leg at one platform pose, for the compiled kernels (numba): the closed-form
inverse kinematics (6.29)–(6.37), the leg's row m_i of A (6.6), b_i1 and b_i2 (6.11),
its compliance along m_i (:func:`pkmkit.analytic.stiffness.leg_compliances`) and the
transmission κ_B = (l_i1 l_i2 / b_i1)² of :func:`pkmkit.numerics.linalg.transmission_condition`.
"""

from __future__ import annotations

import math

import numpy as np

from .compiled import inlined

__all__ = ["leg_arrays", "leg_row"]


@inlined
def leg_row(i, R, x, y, z, geometry, link, A, legs):  # pragma: no cover - compiled by numba
    """Row i of A and legs[i] = b_i1² (1/k_act + 1/k_link) + b_i2² / k_link for the
    platform at (x, y, z) with rotation R, the legs' ``geometry`` being
    :func:`leg_arrays`; returns (reached, κ_B)."""
    base, local, swing, axes, l1, l2, branch, c_act = geometry
    ox = R[0, 0] * local[i, 0] + R[0, 1] * local[i, 1] + R[0, 2] * local[i, 2]
    oy = R[1, 0] * local[i, 0] + R[1, 1] * local[i, 1] + R[1, 2] * local[i, 2]
    oz = R[2, 0] * local[i, 0] + R[2, 1] * local[i, 1] + R[2, 2] * local[i, 2]
    rx, ry, rz = x + ox - base[i, 0], y + oy - base[i, 1], z + oz - base[i, 2]
    E = rx * swing[i, 0] + ry * swing[i, 1]
    F = rz
    G = (rx * rx + ry * ry + rz * rz + l1[i] ** 2 - l2[i] ** 2) / (2 * l1[i])
    denom = E * E + F * F
    H = denom - G * G
    if not (H >= 0.0 and denom > 1e-24):
        return False, np.nan
    root = math.sqrt(H)
    s1 = (F * G + branch[i] * E * root) / denom
    c1 = (E * G - branch[i] * F * root) / denom
    # L = p_i − b'_i, with b'_i = b_i + l1 (c1 u + s1 e_z) of (6.37).
    Lx = rx - l1[i] * c1 * swing[i, 0]
    Ly = ry - l1[i] * c1 * swing[i, 1]
    Lz = rz - l1[i] * s1
    b1 = l1[i] * (-s1 * (Lx * swing[i, 0] + Ly * swing[i, 1]) + c1 * Lz)
    b2 = l1[i] * (Lx * axes[i, 0] + Ly * axes[i, 1] + Lz * axes[i, 2])
    A[i, 0] = oy * Lz - oz * Ly
    A[i, 1] = oz * Lx - ox * Lz
    A[i, 2] = ox * Ly - oy * Lx
    A[i, 3], A[i, 4], A[i, 5] = Lx, Ly, Lz
    legs[i] = b1 * b1 * (c_act[i] + link) + b2 * b2 * link
    transmission = (l1[i] * l2[i] / b1) ** 2 if b1 != 0.0 else np.inf
    return True, transmission


def leg_arrays(design) -> tuple[np.ndarray, ...]:
    """The design's leg data as :func:`leg_row` takes them: base points, platform points
    (platform axes), swing and actuator axes, link lengths, branches, 1/k_act."""
    return tuple(
        np.array(a, dtype=float)
        for a in (
            design.base_points,
            design.platform_points_local,
            design.swing_axes,
            design.actuator_axes,
            design.link1_lengths,
            design.link2_lengths,
            design.branches,
            1.0 / design.actuator_stiffnesses,
        )
    )
