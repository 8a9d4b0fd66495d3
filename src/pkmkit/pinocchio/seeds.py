"""Exact starting points for closing a leg model: the analytic IK in joint values.

Given θ_i1 and the sphere centre P_i from the closed-form IK, the Hooke angles follow
from pointing link 2 at P_i, and the spherical angles from turning the platform frame
onto the pose. Only the model's own joint placements are used, so the seed fits the
URDF exactly; Newton (in :mod:`pkmkit.pinocchio.legs`) then checks the closure.
Everything is vectorised over poses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import InvalidParameter
from ..spatial.pose import rotation_about, rpy_from_rotation
from .models import LegModel

__all__ = ["LegFrames", "leg_frames", "seed_joints"]

_AXES = {"JointModelRX": 0, "JointModelRY": 1, "JointModelRZ": 2}


@dataclass(frozen=True, eq=False)
class LegFrames:
    """Constant placements of a leg model that the seed needs.

    Attributes:
        axis: Coordinate axis (0, 1, 2) of the actuated revolute.
        before: Rotation and translation of the actuated joint's placement.
        after: Actuated frame → Hooke cross frame, with the virtual joints at 0.
        hooke: Placement rotation of the second Hooke revolute.
        fixed: Placement rotation of the platform frame on the spherical-joint body.
    """

    axis: int
    before: tuple[np.ndarray, np.ndarray]
    after: tuple[np.ndarray, np.ndarray]
    hooke: np.ndarray
    fixed: np.ndarray


def leg_frames(leg: LegModel) -> LegFrames:
    """Read the constant placements of ``leg`` from its model."""
    model, data = leg.model, leg.data
    act = model.getJointId(model.names[1])
    shortname = model.joints[act].shortname()
    if shortname not in _AXES:
        raise InvalidParameter("actuated joint", shortname, "expected RX, RY or RZ")
    pin.forwardKinematics(model, data, np.zeros(model.nq))
    before = model.jointPlacements[act]
    after = before.actInv(data.oMi[leg.hooke_joint])
    return LegFrames(
        _AXES[shortname],
        (before.rotation.copy(), before.translation.copy()),
        (after.rotation.copy(), after.translation.copy()),
        model.jointPlacements[leg.hooke_joint + 1].rotation.copy(),
        model.frames[leg.frame_id].placement.rotation.copy(),
    )


def seed_joints(
    leg: LegModel,
    frames: LegFrames,
    rotations: np.ndarray,
    theta1: np.ndarray,
    spheres: np.ndarray,
) -> np.ndarray:
    """Joint values (N, nq) of ``leg`` for platform rotations (N, 3, 3), actuated angles
    (N,) and sphere centres (N, 3) from the analytic IK; virtual joints at 0."""
    spin = rotation_about(frames.axis, theta1)
    R_before, t_before = frames.before
    R_after, t_after = frames.after
    cross_R = R_before @ spin @ R_after
    cross_t = t_before + (R_before @ spin @ t_after[:, None])[..., 0]
    direction = np.einsum("pji,pj->pi", cross_R, spheres - cross_t)
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    # Rz(h1) R_h Ry(h2) e_x = direction: h2 from the z-component (the root nearer 0),
    # then h1 from the azimuth.
    hooke = frames.hooke
    a, b = hooke[2, 0], -hooke[2, 2]
    phase, radius = np.arctan2(b, a), np.hypot(a, b)
    spread = np.arccos(np.clip(direction[:, 2] / radius, -1.0, 1.0))
    options = np.stack([phase + spread, phase - spread])
    wrapped = np.abs(np.angle(np.exp(1j * options)))
    h2 = np.take_along_axis(options, np.argmin(wrapped, axis=0)[None], 0)[0]
    link2 = np.stack([np.cos(h2), np.zeros_like(h2), -np.sin(h2)], axis=1) @ hooke.T
    h1 = np.arctan2(direction[:, 1], direction[:, 0]) - np.arctan2(link2[:, 1], link2[:, 0])
    body = cross_R @ rotation_about(2, h1) @ hooke @ rotation_about(1, h2)
    rpy = rpy_from_rotation(np.swapaxes(body, -1, -2) @ rotations @ frames.fixed.T)
    q = np.zeros((len(theta1), leg.model.nq))
    q[:, leg.actuated[0]] = theta1
    q[:, leg.passive] = np.stack([h1, h2, rpy[:, 2], rpy[:, 1], rpy[:, 0]], axis=1)
    return q
