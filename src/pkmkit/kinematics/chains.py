"""Closing the legs of a chain design on platform poses, and closed-loop FK.

Inverse kinematics: the platform pose comes from the task coordinates (all six, or the
constraining legs' Newton on the others, :func:`~pkmkit.kinematics.lower_mobility.
solve_constrained_platform`); then every other leg is closed on it by Newton's method on
SE(3) over its non-virtual joints, the virtual joints held at 0 (the unloaded geometry).
A pose below the base plane, or with a joint outside its range, is marked, never a
result. Poses are stacked; a single pose is a stack of one.

Forward kinematics: actuated joint values → platform pose, by Newton on the closure
equations of all legs at once (:func:`forward_kinematics`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core.validate import check_count, real_array
from ..design.chain import Chain, ChainDesign
from ..errors import InvalidParameter, UnreachablePose
from ..numerics.linalg import safe_inverse
from ..spatial.pose import Pose, rodrigues, rotation_rpy
from ..spatial.task_space import task_array, task_values
from .constraining import PoseInput, check_allowed
from .limits import check_above_base, check_ranges, error_of, limit_error, new_marks
from .lower_mobility import solve_constrained_platform
from .screws import chain_forward_batch, pose_error

__all__ = [
    "CLOSURE_TOLERANCE",
    "ChainSolution",
    "chain_pose",
    "chain_task",
    "close_chains",
    "close_leg",
    "forward_kinematics",
]

CLOSURE_TOLERANCE = 1e-12
"""Largest accepted closure error of a leg (m and rad)."""
ITERATIONS = 40


def close_leg(
    leg: Chain,
    reference: Pose,
    positions: np.ndarray,
    rotations: np.ndarray,
    seed: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint values (N, n) closing ``leg`` on poses (N, 3), (N, 3, 3), the residuals (N,)
    (m and rad; ``inf`` where Newton failed) and the leg's Jacobians (N, 6, n) there."""
    closing = np.array(leg.closing)
    N = len(positions)
    q = np.zeros((N, len(leg.joints))) if seed is None else np.array(seed, dtype=float)
    residual = np.full(N, np.inf)
    active = np.ones(N, bool)
    for _ in range(ITERATIONS):
        rows = np.flatnonzero(active)
        if rows.size == 0:
            break
        p, R, J = chain_forward_batch(leg, q[rows], reference)
        error = pose_error(p, R, positions[rows], rotations[rows])
        residual[rows] = np.abs(error).max(axis=1)
        done = ~(residual[rows] > 1e-15)
        active[rows[done]] = False
        rows, error, J = rows[~done], error[~done], J[~done]
        inverse, solvable = safe_inverse(J[..., closing])
        q[rows[solvable][:, None], closing[None, :]] += np.einsum(
            "pij,pj->pi", inverse[solvable], error[solvable]
        )
        active[rows[~solvable]] = False
        active[rows] &= np.all(np.isfinite(q[rows]), axis=1)
    q[~np.isfinite(q)] = 0.0
    residual[~(residual <= CLOSURE_TOLERANCE)] = np.inf
    _, _, J = chain_forward_batch(leg, q, reference)
    return q, residual, J


@dataclass(frozen=True, eq=False)
class ChainSolution:
    """The legs of a chain design closed on N poses.

    Attributes:
        positions, rotations: Platform poses, (N, 3) and (N, 3, 3).
        q: Joint values of each leg, (N, n_leg), design order.
        jacobians: Each leg's Jacobian at the platform centre (N, 6, n_leg), book order.
        failed_leg: Per row, the name of the first leg that cannot close ("" if none).
        quantity, value: What shows the failure, per row.
        out_of_range: Rows that every leg reaches, but with a joint outside its range
            (``failed_leg``, ``quantity`` (the joint) and ``value`` (its reading) name
            the first such joint, ``bound`` the limit it passes).
        bound: The limit passed, per row (NaN elsewhere).
    """

    positions: np.ndarray
    rotations: np.ndarray
    q: tuple[np.ndarray, ...]
    jacobians: tuple[np.ndarray, ...]
    failed_leg: np.ndarray
    quantity: np.ndarray
    value: np.ndarray
    out_of_range: np.ndarray
    bound: np.ndarray

    @property
    def reached(self) -> np.ndarray:
        """Rows where every leg closes within its joints' ranges."""
        return self.failed_leg == ""

    @property
    def unreachable(self) -> np.ndarray:
        """Rows where some leg cannot close at all."""
        return ~self.reached & ~self.out_of_range

    def error(self, row: int) -> UnreachablePose | None:
        """The :class:`UnreachablePose` (:class:`JointOutOfRange` for a joint outside
        its range) of ``row``, or None where every leg closes within range."""
        marks = (self.failed_leg, self.quantity, self.value, self.out_of_range, self.bound)
        return error_of(marks, row)


def close_chains(design: ChainDesign, tasks: np.ndarray) -> ChainSolution:
    """Close every leg of ``design`` for each row of task coordinates ``tasks`` (N, m):
    the constraining legs set the pose coordinates that are not task coordinates
    (:func:`~pkmkit.kinematics.lower_mobility.solve_constrained_platform`), and every
    other leg closes on the pose. Poses below the base, and joints outside their range,
    are marked."""
    tasks = np.asarray(tasks, dtype=float).reshape(-1, design.dof)
    marks = new_marks(len(tasks))
    failed, quantity, value, out_of_range, bound = marks
    constraining = design.constraining_legs
    solved: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    if not constraining:
        positions = tasks[:, :3]
        rotations = rotation_rpy(tasks[:, 3], tasks[:, 4], tasks[:, 5])
    else:
        solution = solve_constrained_platform(
            constraining, design.task_coordinates, design.reference_pose, tasks
        )
        positions, rotations = solution.positions, solution.rotations
        for row in np.flatnonzero(~solution.reached):
            error = solution.error(row)
            failed[row], quantity[row], value[row] = error.leg, error.quantity, error.value
        for leg, q, J in zip(constraining, solution.q, solution.jacobians):
            solved[leg.name] = (q, J)
    check_above_base(design, positions, rotations, marks)
    for leg in design.legs:
        if leg.name in solved:
            continue
        q, residual, J = close_leg(leg, design.reference_pose, positions, rotations)
        bad = (failed == "") & ~np.isfinite(residual)
        failed[bad], quantity[bad], value[bad] = leg.name, "closure residual", np.inf
        solved[leg.name] = (q, J)
    q_all = [solved[leg.name][0] for leg in design.legs]
    check_ranges(design, q_all, failed == "", marks)
    return ChainSolution(
        positions,
        rotations,
        tuple(q_all),
        tuple(solved[leg.name][1] for leg in design.legs),
        failed,
        quantity,
        value,
        out_of_range,
        bound,
    )


def chain_task(design: ChainDesign, pose: PoseInput = None) -> tuple[Pose | None, np.ndarray]:
    """The asked pose (the reference for None; None for task coordinates) and its task
    coordinates (SI)."""
    names = design.task_coordinates
    if pose is None:
        pose = design.reference_pose
    if isinstance(pose, Pose):
        return pose, pose.xyz_rpy() if design.dof == 6 else task_values(pose, names)
    return None, task_array(pose, names)


def chain_pose(
    design: ChainDesign, pose: PoseInput = None
) -> tuple[Pose, np.ndarray, ChainSolution]:
    """The platform pose, its task coordinates and the closed legs (a stack of one).

    Raises:
        InvalidParameter: for wrong task coordinates.
        UnreachablePose: naming the leg that cannot close, and the pose.
    """
    pose, task = chain_task(design, pose)
    solution = close_chains(design, task[None])
    error = solution.error(0)
    if error is not None:
        raise error
    solved = Pose(solution.positions[0], solution.rotations[0])
    if isinstance(pose, Pose):
        legs = design.constraining_legs
        check_allowed(solved, pose, ", ".join(leg.name for leg in legs) or None)
    return solved, task, solution


def forward_kinematics(
    design: ChainDesign, actuated: np.ndarray, iterations: int = 50
) -> tuple[Pose, float]:
    """The platform pose for actuated joint values (one per actuated joint, legs in
    design order), by Newton on the closure of all legs at once from the reference.

    Returns:
        The pose and the final residual (m and rad).

    Raises:
        InvalidParameter: for the wrong number of values.
        UnreachablePose: if Newton does not converge (naming the residual).
    """
    iterations = check_count("iterations", iterations, 10_000)
    actuated = real_array("joints", actuated, "m, rad").ravel()
    slots = [(i, k) for i, leg in enumerate(design.legs) for k in leg.indices("actuated")]
    if actuated.size != len(slots) or not np.all(np.isfinite(actuated)):
        raise InvalidParameter("joints", actuated.tolist(), f"need {len(slots)} finite values")
    q = [np.zeros(len(leg.joints)) for leg in design.legs]
    for (i, k), v in zip(slots, actuated):
        q[i][k] = v
    free = [[k for k in leg.indices("passive")] for leg in design.legs]
    position, rotation = design.reference_pose.position.copy(), design.reference_pose.rotation
    residual = np.inf
    for _ in range(iterations):
        rows, errors = [], []
        for leg, values, unknown in zip(design.legs, q, free):
            p, R, J = chain_forward_batch(leg, values, design.reference_pose)
            errors.append(pose_error(p, R, position, rotation))  # leg end → platform
            rows.append((J, unknown))
        e = np.concatenate(errors)
        residual = float(np.abs(e).max())
        if residual <= 1e-14:
            break
        # Unknowns: the platform twist (6) and every leg's passive joints.
        sizes = [len(u) for u in free]
        M = np.zeros((6 * len(design.legs), 6 + sum(sizes)))
        column = 6
        for block, ((J, unknown), size) in enumerate(zip(rows, sizes)):
            M[6 * block : 6 * block + 6, :6] = np.eye(6)
            M[6 * block : 6 * block + 6, column : column + size] = -J[:, unknown]
            column += size
        step, *_ = np.linalg.lstsq(M, -e, rcond=None)
        position = position + step[3:6]
        angle = np.linalg.norm(step[:3])
        if angle > 0:
            rotation = rodrigues(step[:3] / angle, angle) @ rotation
        column = 6
        for values, unknown, size in zip(q, free, sizes):
            values[unknown] += step[column : column + size]
            column += size
    if not residual <= CLOSURE_TOLERANCE:
        raise UnreachablePose(
            "the machine",
            "closure residual",
            residual,
            f"no pose closes every leg at these joint values: Newton stopped after "
            f"{iterations} steps from the reference pose",
        )
    error = limit_error(design, position, rotation, q)
    if error is not None:
        raise error
    return Pose(position, rotation), residual
