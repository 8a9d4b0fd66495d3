"""Closed-form inverse kinematics of R-U-S legs, (6.25)–(6.47), and the legs' frames.

For a platform pose every leg gives its actuated angle θ_i1 in closed form
((6.29)–(6.36)), and with it the points and vectors that the Jacobians of
:mod:`pkmkit.analytic.jacobians` are made of. All legs are solved at once, as arrays.
The actuator frames Q_i0 of (6.47) are defined here once, for the analytic route, the
URDF writer and (through the IK) the Pinocchio seeds.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..design.base import require_kind
from ..design.rus import RusDesign
from ..errors import InvalidParameter, UnreachablePose
from ..spatial.pose import Pose

__all__ = ["LegKinematics", "actuator_frames", "inverse_kinematics", "solve_legs"]


def actuator_frames(design: RusDesign) -> np.ndarray:
    """Q_i0 of (6.47) for every leg, shape (n, 3, 3): columns u_i (link 1 at θ_i1 = 0),
    a_i × u_i (vertical) and the actuator axis a_i. Link 1 points along
    Q_i0 (cos θ_i1, sin θ_i1, 0)."""
    u, axes = design.swing_axes, design.actuator_axes
    frames = np.stack([u, np.cross(axes, u), axes], axis=-1)
    frames.setflags(write=False)
    return frames


@dataclass(frozen=True, eq=False)
class LegKinematics:
    """The solved legs of a machine at one pose (world axes; m and rad).

    Every array has one row per leg, in the design's leg order, after any leading batch
    dimensions (see :func:`solve_legs`).

    Attributes:
        design: The machine.
        pose: The platform pose (``None`` for a batch).
        theta1: θ_i1, actuated angles (6.36), shape (n,).
        H: H_i of (6.35), the discriminant (m²); negative means unreachable.
        base_points: b_i, actuator centres B_i, shape (n, 3).
        knee_points: b'_i, Hooke-joint centres B'_i (6.25)–(6.27), shape (n, 3).
        platform_points: p_i, spherical-joint centres P_i, shape (n, 3).
        platform_offsets: Q r'_i, from P to P_i, shape (n, 3).
        actuator_rates: e_i of (6.55) = d_i1 of (6.66) = ∂b'_i/∂θ_i1, m/rad.
        bending_rates: d_i2 of (6.66) at θ_i2 = 0, = l_i1 a_i: ∂b'_i/∂θ_i2, m/rad.
    """

    design: RusDesign
    pose: Pose | None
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


def solve_legs(design: RusDesign, positions: np.ndarray, rotations: np.ndarray) -> LegKinematics:
    """Solve every leg for platform positions (..., 3) and rotations (..., 3, 3).

    Leading dimensions are batch dimensions: nothing loops over poses. Nothing is
    checked either: an unreachable leg has H_i < 0 (and NaN angles), which the caller
    tests (:func:`inverse_kinematics` raises; the batched route masks).

    Implements (6.29)–(6.36) for θ_i1, and (6.37)–(6.39), (6.55) for B'_i and d_i1.
    With θ_i2 = 0, (6.45)–(6.47) give the same B'_i, and (6.66) the same d_i1 and
    d_i2 = l_i1 a_i (the actuator axis): the tests check both forms against each other.
    """
    base, frames = design.base_points, actuator_frames(design)
    offsets = np.einsum("...ij,nj->...ni", rotations, design.platform_points_local)
    points = np.asarray(positions)[..., None, :] + offsets
    u, axes = design.swing_axes, design.actuator_axes
    l1, l2 = design.link1_lengths, design.link2_lengths
    rel = points - base
    E = rel[..., 1] * u[:, 1] + rel[..., 0] * u[:, 0]  # (6.30): u = (−sin, cos, 0)
    F = rel[..., 2]  # (6.31)
    G = (np.einsum("...i,...i->...", rel, rel) + l1**2 - l2**2) / (2 * l1)  # (6.32)
    denom = E**2 + F**2
    H = denom - G**2  # (6.35)
    with np.errstate(invalid="ignore", divide="ignore"):
        root = np.sqrt(H)
        K = design.branches
        sin1 = (F * G + K * E * root) / denom  # (6.33)
        cos1 = (E * G - K * F * root) / denom  # (6.34)
    theta1 = np.arctan2(sin1, cos1)  # (6.36)
    s, c = np.sin(theta1)[..., None], np.cos(theta1)[..., None]
    swing, up = frames[..., 0], frames[..., 1]
    knee = base + l1[:, None] * (c * swing + s * up)  # (6.37)–(6.39)
    d1 = l1[:, None] * (c * up - s * swing)  # (6.55)
    d2 = np.broadcast_to(l1[:, None] * axes, knee.shape)  # (6.66) at θ_i2 = 0
    arrays = (theta1, H, np.broadcast_to(base, knee.shape), knee, points, offsets, d1, d2)
    for array in arrays:
        array.setflags(write=False)
    return LegKinematics(design, None, *arrays)


def inverse_kinematics(design: RusDesign, pose: Pose) -> LegKinematics:
    """Solve every leg of ``design`` for the platform ``pose`` (see :func:`solve_legs`).

    Args:
        design: An R-U-S design.
        pose: The platform pose (m, rad).

    Raises:
        UnreachablePose: if H_i < 0 for some leg (naming the leg and H_i), or the
            leg's E_i = F_i = 0 so that (6.33)–(6.34) are undefined.
    """
    if not isinstance(pose, Pose):
        raise InvalidParameter("pose", pose, "must be a Pose")
    kin = solve_legs(
        require_kind(design, "rus", what="the R-U-S inverse kinematics"),
        pose.position,
        pose.rotation,
    )
    link2 = kin.platform_points - kin.base_points
    for i, leg in enumerate(design.legs):
        u = design.swing_axes[i]
        denom = (link2[i] @ u) ** 2 + link2[i, 2] ** 2
        if denom <= 1e-24:
            raise UnreachablePose(leg.number, "E^2+F^2", float(denom), "P_i on the axis")
        if not kin.H[i] >= 0.0:
            raise UnreachablePose(leg.number, "H", float(kin.H[i]), "(6.35) is negative")
    return replace(kin, pose=pose)
