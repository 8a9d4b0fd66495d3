"""Serial kinematics of a chain of joint screws: the product of exponentials.

Any chain with ``screws`` (the unit screws of its joints at the reference pose, where
every joint value is 0) works: the passive constraining leg of §6.3 and the legs of a
chain design. Pure NumPy, independent of the URDF models that :mod:`pkmkit.urdf` writes
for the Pinocchio route. Twists are in the book order ``[ω; v]`` (6.3); Jacobians are
taken at the platform centre, in world axes.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from ..spatial.pose import Pose, rodrigues, rotation_log

__all__ = ["ScrewChain", "chain_forward", "chain_forward_batch", "pose_error"]


class ScrewChain(Protocol):
    """Anything with the unit screws [ω; v] of its joints at the reference pose."""

    screws: tuple[np.ndarray, ...]


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b over the last axis (np.cross costs ~30 µs a call on small arrays)."""
    return np.stack(
        [
            a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
            a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
            a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0],
        ],
        axis=-1,
    )


def chain_forward_batch(
    leg: ScrewChain, q: np.ndarray, reference: Pose
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Platform positions (..., 3), rotations (..., 3, 3) and the chain's Jacobian
    (..., 6, n) at joint values ``q`` (..., n): the product of exponentials, with batch
    dimensions in front. For the passive leg the Jacobian is J'_{n+1} of (6.49)."""
    q = np.asarray(q, dtype=float)
    shape = q.shape[:-1]
    R = np.broadcast_to(np.eye(3), (*shape, 3, 3))
    p = np.zeros((*shape, 3))
    columns = []
    for k, screw in enumerate(leg.screws):
        w = R @ screw[:3]
        v = R @ screw[3:] + _cross(p, w)
        columns.append((w, v))
        angle = q[..., k, None, None]
        axis, linear = screw[:3], screw[3:]
        if axis.any():
            Rk = rodrigues(axis, angle[..., 0, 0])
            pk = (np.eye(3) - Rk) @ _cross(axis, linear) + axis * (axis @ linear) * angle[..., 0]
        else:
            Rk = np.broadcast_to(np.eye(3), (*shape, 3, 3))
            pk = linear * angle[..., 0]
        p = (R @ pk[..., None])[..., 0] + p
        R = R @ Rk
    position = R @ reference.position + p
    J = np.stack(
        [np.concatenate([w, v + _cross(w, position)], axis=-1) for w, v in columns], axis=-1
    )
    return position, R @ reference.rotation, J


def chain_forward(leg: ScrewChain, q: np.ndarray, reference: Pose) -> tuple[Pose, np.ndarray]:
    """Platform pose and the chain's Jacobian at joint values ``q`` (n,).

    Returns:
        The pose, and the 6×n matrix whose column k is the platform twist (book order,
        at the platform centre, world axes) per unit rate of joint k.
    """
    position, rotation, J = chain_forward_batch(leg, q, reference)
    return Pose(position, rotation), J


def pose_error(position, rotation, target_position, target_rotation) -> np.ndarray:
    """[δθ; δp] (..., 6), book order: the small displacement that moves the frame
    (``position``, ``rotation``) onto the target (a chain's end onto the platform)."""
    rotation_error = rotation_log(target_rotation @ np.swapaxes(rotation, -1, -2))
    return np.concatenate([rotation_error, target_position - position], axis=-1)
