"""The mobility checks of a chain design, at its reference pose: each leg's closing
joints independent, the legs' constraints leaving the platform as many motions as it
has task coordinates (which must set them), and no mechanism (the platform held by
every actuator). Each refusal names the legs and what is wrong."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..errors import InvalidDesign
from ..spatial.task_space import task_jacobian_batch
from ..spatial.twists import describe_twist, free_twist
from .chain_joint import Chain

__all__ = ["check_mobility"]


def _scaled(leg: Chain, joints: list[int], scale: float) -> np.ndarray:
    """The twists [ω; v/L] of ``joints`` of ``leg`` at the reference (6 × n)."""
    if not joints:
        return np.zeros((6, 0))
    J = np.stack([leg.screws[i] for i in joints], axis=1).copy()
    J[3:] /= scale
    return J


def _reciprocal(J: np.ndarray) -> np.ndarray:
    """Rows: a basis of the wrenches [m·L; f]... that do no work on the columns of J."""
    if J.shape[1] == 0:
        return np.eye(6)
    _, singular, vt = np.linalg.svd(J.T)
    rank = int(np.sum(singular > 1e-9 * singular[0]))
    return vt[rank:]


def check_mobility(self: Any) -> None:
    """Each leg's non-virtual joints are independent; the legs' constraint wrenches
    (reciprocal to all the non-virtual joints of a leg with fewer than six) leave the
    platform as many motions as it has task coordinates, and those coordinates set
    them; and the machine is not a mechanism (:meth:`_check_free_motion`)."""
    scale = max(float(np.linalg.norm(self.reference_pose.position)), 1e-3)
    constraints: list[np.ndarray] = []
    for leg in self.legs:
        J = _scaled(leg, leg.closing, scale)
        singular = np.linalg.svd(J, compute_uv=False)
        rank = int(np.sum(singular > 1e-9 * singular[0]))
        if rank < len(leg.closing):
            raise InvalidDesign(
                f"leg[{leg.name}].joints",
                [leg.joints[i].name for i in leg.closing],
                f"its non-virtual joints span {rank} of {len(leg.closing)} motions",
                self.source,
            )
        constraints.extend(_reciprocal(J))
    m = len(self.task_coordinates)
    W = np.array(constraints).reshape(-1, 6)
    singular = np.linalg.svd(W, compute_uv=False) if len(W) else np.zeros(0)
    rank = int(np.sum(singular > 1e-9 * singular[0])) if singular.size else 0
    if rank != 6 - m:
        shapes = [(leg.name, len(leg.closing)) for leg in self.legs]
        raise InvalidDesign(
            "leg",
            shapes,
            f"the legs' {len(W)} constraint wrenches leave the platform {6 - rank} "
            f"motions, but the design has {m} task coordinates "
            f"({' '.join(self.task_coordinates)}): a leg of n non-virtual joints "
            "constrains 6 − n directions",
            self.source,
        )
    if m < 6:
        _check_task_coordinates(self, W, scale)
    _check_free_motion(self, scale)


def _check_task_coordinates(self: Any, W: np.ndarray, scale: float) -> None:
    """The task coordinates must set the motions the legs allow at the reference."""
    vt = np.linalg.svd(W)[2]
    allowed = vt[6 - len(self.task_coordinates) :].T.copy()  # twists [ω; v/L], origin
    allowed[3:] *= scale
    centre = self.reference_pose.position
    allowed[3:] += np.cross(allowed[:3].T, centre).T  # velocity of the centre
    T = task_jacobian_batch(self.reference_pose.rotation, self.task_coordinates) @ allowed
    cosines = np.linalg.svd(T, compute_uv=False) / np.linalg.norm(T, 2)
    if cosines[-1] < 1e-9:
        raise InvalidDesign(
            "task_coordinates",
            list(self.task_coordinates),
            "they do not set the motions that the legs allow at the reference pose",
            self.source,
        )


def _check_free_motion(self: Any, scale: float) -> None:
    """Refuse a mechanism: the wrenches that the legs transmit with every actuator
    held (reciprocal to each leg's passive joints) must span all six directions at
    the reference pose, or the platform moves with every actuator held (the message
    names that motion)."""
    wrenches: list[np.ndarray] = []
    for leg in self.legs:
        wrenches.extend(_reciprocal(_scaled(leg, leg.indices("passive"), scale)))
    W = np.array(wrenches).reshape(-1, 6)
    singular = np.linalg.svd(W, compute_uv=False) if len(W) else np.zeros(0)
    rank = int(np.sum(singular > 1e-9 * singular[0])) if singular.size else 0
    if rank == 6:
        return
    rows = W.copy() if len(W) else np.zeros((1, 6))  # paired with [ω; v/L]: f·L here
    rows[:, 3:] /= scale  # wrenches [m; f] about the origin
    twist = free_twist(rows, np.zeros(3), scale)
    raise InvalidDesign(
        "leg",
        [leg.name for leg in self.legs],
        f"a mechanism, not a machine: {len(W)} actuated and constraint wrenches span "
        f"{rank} of 6 directions, so that the platform moves with every actuator held; "
        f"free motion at the reference pose: {describe_twist(twist, self.reference_pose.position)}",
        self.source,
    )
