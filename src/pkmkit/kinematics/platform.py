"""The platform pose of an R-U-S machine from its task coordinates.

For a 6-dof machine the task coordinates are the pose. For a machine with a passive
leg, the leg's inverse kinematics (§6.3.2.1) completes it, by the constraining-leg
Newton of :mod:`pkmkit.kinematics.constraining` on the leg's real joints.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..design.base import require_kind
from ..design.rus import RusDesign
from ..errors import InvalidParameter
from ..spatial.pose import Pose
from ..spatial.task_space import task_array, task_values
from .constraining import (
    ForwardBatch,
    PassiveSolution,
    PoseInput,
    check_allowed,
    solve_constraining_leg,
)
from .screws import chain_forward_batch

__all__ = ["passive_jacobian", "rus_pose", "solve_passive_leg"]


def solve_passive_leg(
    design: RusDesign, tasks: np.ndarray, forward: ForwardBatch | None = None
) -> PassiveSolution:
    """Joint values of the passive leg that reach each row of ``tasks`` (N, n), SI
    (:func:`solve_constraining_leg` with the design's passive leg and slide lengths)."""
    leg = design.passive_leg
    lengths = [j.length if j.type == "prismatic" else np.inf for j in leg.joints]
    return solve_constraining_leg(
        leg, leg.real, design.task_coordinates, design.reference_pose, tasks, forward, lengths
    )


def passive_jacobian(design: RusDesign, q: np.ndarray) -> np.ndarray:
    """J'_{n+1} of (6.49) at passive-leg joint values ``q`` (6×6, book order)."""
    return chain_forward_batch(design.passive_leg, q, design.reference_pose)[2]


def rus_pose(
    design: RusDesign, pose: PoseInput = None, forward: ForwardBatch | None = None
) -> tuple[Pose, np.ndarray, np.ndarray | None]:
    """The platform pose of an R-U-S design, its task coordinates, and the passive leg's
    joint values (None without a passive leg).

    Args:
        design: An R-U-S design.
        pose: ``None`` (the reference pose), a :class:`Pose`, or the task coordinates (SI
            units; ``design.task_coordinates`` says which). For a machine with a passive
            leg, :func:`solve_passive_leg` (with the leg's kinematics ``forward``) gives
            the rest of the pose; a :class:`Pose` must be one that the leg allows.
        forward: The passive leg's kinematics (default: its screw model).

    Raises:
        InvalidParameter: for a design of another kind, the wrong number of task
            coordinates, or non-finite ones.
        UnreachablePose: if the passive leg cannot reach the pose.
    """
    names = require_kind(design, "rus", what="the R-U-S pose").task_coordinates
    if pose is None:
        pose = design.reference_pose
    elif not isinstance(pose, (Pose, Sequence, np.ndarray)):
        raise InvalidParameter("pose", pose, "must be a Pose, task coordinates or None")
    if design.passive_leg is None:
        if not isinstance(pose, Pose):
            pose = Pose.from_xyz_rpy(*task_array(pose, names))
        return pose, pose.xyz_rpy(), None
    target = task_values(pose, names) if isinstance(pose, Pose) else task_array(pose, names)
    solution = solve_passive_leg(design, target[None], forward)
    error = solution.error(0)
    if error is not None:
        raise error
    solved = Pose(solution.positions[0], solution.rotations[0])
    if isinstance(pose, Pose):
        check_allowed(solved, pose, None)
    return solved, target, solution.q[0]
