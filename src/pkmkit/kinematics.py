"""Closed-form inverse kinematics of R-U-S legs, (6.25)–(6.47).

For a platform pose every leg gives its actuated angle θ_i1 in closed form
((6.29)–(6.36)), and with it the points and vectors that the Jacobians of
:mod:`pkmkit.jacobians` are made of. All legs are solved at once, as arrays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .design import MachineDesign
from .errors import UnreachablePose
from .pose import Pose

__all__ = ["LegKinematics", "inverse_kinematics"]


@dataclass(frozen=True)
class LegKinematics:
    """The solved legs of a machine at one pose (world axes; m and rad).

    Every array has one row per leg, in the design's leg order.

    Attributes:
        design: The machine.
        pose: The platform pose.
        theta1: θ_i1, actuated angles (6.36), shape (n,).
        H: H_i of (6.35), the discriminant (m²); negative means unreachable.
        base_points: b_i, actuator centres B_i, shape (n, 3).
        knee_points: b'_i, Hooke-joint centres B'_i (6.25)–(6.27), shape (n, 3).
        platform_points: p_i, spherical-joint centres P_i, shape (n, 3).
        platform_offsets: Q r'_i, from P to P_i, shape (n, 3).
        actuator_rates: d_i1 = ∂b'_i/∂θ_i1 (6.66), equal to e_i of (6.55), m/rad.
        bending_rates: d_i2 = ∂b'_i/∂θ_i2 (6.66) at θ_i2 = 0, m/rad.
    """

    design: MachineDesign
    pose: Pose
    theta1: np.ndarray
    H: np.ndarray
    base_points: np.ndarray
    knee_points: np.ndarray
    platform_points: np.ndarray
    platform_offsets: np.ndarray
    actuator_rates: np.ndarray
    bending_rates: np.ndarray

    @property
    def link2_vectors(self) -> np.ndarray:
        """p_i − b'_i, the second links (m), shape (n, 3)."""
        return self.platform_points - self.knee_points


def _frame_q0(angle: np.ndarray) -> np.ndarray:
    """Q_i0 of (6.47) for angles θ_bi + β_i, shape (n, 3, 3)."""
    s, c = np.sin(angle), np.cos(angle)
    zero, one = np.zeros_like(angle), np.ones_like(angle)
    return np.stack(
        [
            np.stack([-s, zero, c], axis=-1),
            np.stack([c, zero, s], axis=-1),
            np.stack([zero, one, zero], axis=-1),
        ],
        axis=-2,
    )


def _frame_q1(theta1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Q_i1 of (6.46) and its derivative with respect to θ_i1 (6.65), shape (n, 3, 3)."""
    s, c = np.sin(theta1), np.cos(theta1)
    zero, one = np.zeros_like(theta1), np.ones_like(theta1)
    q1 = np.stack(
        [
            np.stack([c, zero, s], axis=-1),
            np.stack([s, zero, -c], axis=-1),
            np.stack([zero, one, zero], axis=-1),
        ],
        axis=-2,
    )
    dq1 = np.stack(
        [
            np.stack([-s, zero, c], axis=-1),
            np.stack([c, zero, s], axis=-1),
            np.stack([zero, zero, zero], axis=-1),
        ],
        axis=-2,
    )
    return q1, dq1


def inverse_kinematics(design: MachineDesign, pose: Pose) -> LegKinematics:
    """Solve every leg of ``design`` for the platform ``pose``.

    Implements (6.29)–(6.36) for θ_i1, (6.25)–(6.27) for B'_i and (6.45)–(6.47),
    (6.66) for the rate vectors d_i1, d_i2, with θ_i2 = 0 (unloaded links).

    Raises:
        UnreachablePose: if H_i < 0 for some leg (naming the leg and H_i), or the
            leg's E_i = F_i = 0 so that (6.33)–(6.34) are undefined.
    """
    base = design.base_points
    offsets = design.platform_points_local @ pose.rotation.T
    points = pose.position + offsets
    angle = np.array([leg.base_angle + leg.beta for leg in design.legs])
    s, c = np.sin(angle), np.cos(angle)
    l1, l2 = design.link1_lengths, design.link2_lengths
    rel = points - base
    E = rel[:, 1] * c - rel[:, 0] * s  # (6.30)
    F = rel[:, 2]  # (6.31)
    G = (np.einsum("ij,ij->i", rel, rel) + l1**2 - l2**2) / (2 * l1)  # (6.32)
    H = E**2 + F**2 - G**2  # (6.35)
    denom = E**2 + F**2
    for i, leg in enumerate(design.legs):
        if denom[i] <= 1e-24:
            raise UnreachablePose(leg.number, "E^2+F^2", float(denom[i]), "P_i on the axis")
        if not H[i] >= 0.0:
            raise UnreachablePose(leg.number, "H", float(H[i]), "(6.35) is negative")
    root = np.sqrt(H)
    K = design.branches
    sin1 = (F * G + K * E * root) / denom  # (6.33)
    cos1 = (E * G - K * F * root) / denom  # (6.34)
    theta1 = np.arctan2(sin1, cos1)  # (6.36)
    q0 = _frame_q0(angle)
    q1, dq1 = _frame_q1(theta1)
    a2 = np.stack([l1, np.zeros_like(l1), np.zeros_like(l1)], axis=1)  # (6.46), θ_i2 = 0
    da2 = np.stack([np.zeros_like(l1), l1, np.zeros_like(l1)], axis=1)  # (6.64) / θ̇_i2
    q0q1 = q0 @ q1
    knee = base + np.einsum("nij,nj->ni", q0q1, a2)  # (6.45), a_i1 = 0
    d1 = np.einsum("nij,nj->ni", q0 @ dq1, a2)  # (6.66)
    d2 = np.einsum("nij,nj->ni", q0q1, da2)  # (6.66)
    arrays = (theta1, H, base, knee, points, offsets, d1, d2)
    for array in arrays:
        array.setflags(write=False)
    return LegKinematics(design, pose, *arrays)
