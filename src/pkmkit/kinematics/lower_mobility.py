"""The platform pose of a machine of lower mobility from its task coordinates.

The legs with fewer than six non-virtual joints constrain the platform: each allows it
only the motions its joints span. Given the task coordinates (``n`` of them), the
other pose coordinates (the parasitic motions) follow from those constraints. One
Newton iteration solves them, for every kind of leg alike (a passive strut, a leg that
drives and constrains as in a 3-PRS, several of them): its unknowns are the platform's
small displacement (a twist [δθ; δp] at the platform centre, world axes) and the
non-virtual joints of every constraining leg; its equations are the task residuals
(``n``) and each constraining leg's closure on the platform (six each). Without
redundant constraints the system is square; an overconstrained machine (more
constraint wrenches than 6 − n) gives more equations than unknowns, solved in the least-
squares sense, consistent at the solution. Poses are stacked (a single pose is a stack
of one); every leg supplies its own forward kinematics, so that the screw model and
the Pinocchio model each pass theirs.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import UnreachablePose
from ..numerics.linalg import safe_inverse
from ..spatial.pose import Pose, rodrigues_batch, rotation_rpy
from ..spatial.task_space import task_jacobian_batch, task_values_batch
from .screws import chain_forward_batch, pose_error

__all__ = ["ConstrainedSolution", "solve_constrained_platform"]

LegForward = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]
"""A leg's joint values (N, n) → end positions (N, 3), rotations (N, 3, 3) and its
Jacobian (N, 6, n; book order, at the end frame's origin, world axes)."""

ITERATIONS = 50
TOLERANCE = 1e-12
"""Largest accepted residual (m and rad) of the task coordinates and of each closure."""

_REACHED, _BELOW_BASE, _NO_CONVERGENCE = 0, 1, 2


@dataclass(frozen=True, eq=False)
class ConstrainedSolution:
    """The constraining legs solved for N task rows.

    Attributes:
        positions, rotations: Platform poses, (N, 3) and (N, 3, 3).
        q: Each constraining leg's joint values (N, n_leg), in the order given.
        jacobians: Each constraining leg's Jacobian there (N, 6, n_leg).
        reason: 0 where reached, else the code of the failure, (N,).
        value: The value that shows the failure (z, or the residual).
        leg: Per row, the leg that closes worst where Newton failed ("" else).
    """

    positions: np.ndarray
    rotations: np.ndarray
    q: tuple[np.ndarray, ...]
    jacobians: tuple[np.ndarray, ...]
    reason: np.ndarray
    value: np.ndarray
    leg: np.ndarray

    @property
    def reached(self) -> np.ndarray:
        """Rows whose pose the constraining legs reach."""
        return self.reason == _REACHED

    def error(self, row: int) -> UnreachablePose | None:
        """The :class:`UnreachablePose` of ``row``, or None where it was reached."""
        code, value, leg = int(self.reason[row]), float(self.value[row]), str(self.leg[row])
        if code == _BELOW_BASE:
            return UnreachablePose(leg, "z", value, "the platform must be above the base")
        if code == _NO_CONVERGENCE:
            return UnreachablePose(
                leg, "closure residual", value, "its constraints cannot be met there"
            )
        return None


def _start(reference: Pose, names: Sequence[str], tasks: np.ndarray):
    """The reference pose with the asked task coordinates put in: Newton's start."""
    start = np.tile(reference.xyz_rpy(), (len(tasks), 1))
    for k, name in enumerate(names):
        start[:, ["x", "y", "z", "roll", "pitch"].index(name)] = tasks[:, k]
    return start[:, :3].copy(), rotation_rpy(start[:, 3], start[:, 4], start[:, 5])


def _solve(M: np.ndarray, rhs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Least-squares steps of the stacked systems M x = rhs, and where they exist."""
    if M.shape[-2] == M.shape[-1]:
        inverse, solvable = safe_inverse(M)
    else:
        normal = np.swapaxes(M, -1, -2) @ M
        inverse, solvable = safe_inverse(normal)
        inverse = inverse @ np.swapaxes(M, -1, -2)
    steps = np.einsum("pij,pj->pi", inverse[solvable], rhs[solvable])
    return steps, solvable


def solve_constrained_platform(
    legs: Sequence,
    names: Sequence[str],
    reference: Pose,
    tasks: np.ndarray,
    forwards: Sequence[LegForward] | None = None,
) -> ConstrainedSolution:
    """Platform poses for task rows ``tasks`` (N, n) of coordinates ``names`` (SI),
    from the constraints of ``legs`` (chains: ``closing``, ``screws`` and ``name``).

    Newton on the platform's displacement and the legs' non-virtual joints from the
    reference with the asked coordinates put in (module docstring); ``forwards`` are
    the legs' kinematics (default: their screw models at ``reference``).
    """
    names = tuple(names)
    tasks = np.asarray(tasks, dtype=float).reshape(-1, len(names))
    if forwards is None:
        forwards = [(lambda q, leg=leg: chain_forward_batch(leg, q, reference)) for leg in legs]
    N = len(tasks)
    closing = [np.array(leg.closing) for leg in legs]
    q = [np.zeros((N, len(leg.screws))) for leg in legs]
    columns = np.cumsum([6] + [len(c) for c in closing])
    position, rotation = _start(reference, names, tasks)
    reason, value = np.zeros(N, np.int8), np.full(N, np.nan)
    worst = np.full(N, "", dtype=object)
    if "z" in names:
        low = tasks[:, names.index("z")] <= 0
        reason[low], value[low] = _BELOW_BASE, tasks[low, names.index("z")]
    active = reason == _REACHED
    residual = np.full(N, np.inf)
    n, rows_total = len(names), len(names) + 6 * len(legs)
    for _ in range(ITERATIONS):
        rows = np.flatnonzero(active)
        if rows.size == 0:
            break
        M = np.zeros((rows.size, rows_total, columns[-1]))
        rhs = np.empty((rows.size, rows_total))
        M[:, :n, :6] = task_jacobian_batch(rotation[rows], names)
        rhs[:, :n] = tasks[rows] - task_values_batch(position[rows], rotation[rows], names)
        for i, (forward, real) in enumerate(zip(forwards, closing)):
            p, R, J = forward(q[i][rows])
            r = slice(n + 6 * i, n + 6 * i + 6)
            M[:, r, :6] = np.eye(6)
            M[:, r, columns[i] : columns[i + 1]] = -J[..., real]
            rhs[:, r] = -pose_error(p, R, position[rows], rotation[rows])
        residual[rows] = np.abs(rhs).max(axis=1)
        moving = residual[rows] > 1e-15
        active[rows[~moving]] = False
        rows, M, rhs = rows[moving], M[moving], rhs[moving]
        steps, solvable = _solve(M, rhs)
        good = rows[solvable]
        position[good] += steps[:, 3:6]
        rotation[good] = rodrigues_batch(steps[:, :3]) @ rotation[good]
        for i, real in enumerate(closing):
            q[i][good[:, None], real[None, :]] += steps[:, columns[i] : columns[i + 1]]
        active[rows[~solvable]] = False
        finite = np.all(np.isfinite(position[rows]), axis=1)
        active[rows] &= finite
    failed = (reason == _REACHED) & ~(residual <= TOLERANCE)
    reason[failed], value[failed] = _NO_CONVERGENCE, residual[failed]
    below = (reason == _REACHED) & (position[:, 2] <= 0)
    reason[below], value[below] = _BELOW_BASE, position[below, 2]
    for values in q:
        values[~np.isfinite(values)] = 0.0
    jacobians = []
    gaps = np.zeros((N, len(legs)))
    for i, forward in enumerate(forwards):
        p, R, J = forward(q[i])
        jacobians.append(J)
        error = pose_error(p, R, position, rotation)
        gaps[:, i] = np.abs(error).max(axis=1)
    labels = np.array([leg.name for leg in legs], dtype=object)
    worst[failed] = labels[np.argmax(np.nan_to_num(gaps[failed], nan=np.inf), axis=1)]
    worst[below] = labels[0]
    position[~np.isfinite(position)] = 0.0
    return ConstrainedSolution(position, rotation, tuple(q), tuple(jacobians), reason, value, worst)
