"""The Newton solve of a leg that constrains the platform: its free joints set the task
coordinates, the rest of the pose follows. The passive leg of §6.3.2.1 and every
constraining leg of a chain design use it, with poses stacked (a single pose is a stack
of one). The solver needs only the chain's forward kinematics, so that the analytic
route (the screw model of :mod:`pkmkit.kinematics.screws`) and the Pinocchio route (the
URDF model) each pass their own. Every pose that fails keeps the reason and the value
that shows it, which a single-pose caller raises as
:class:`~pkmkit.errors.UnreachablePose` and a batched caller masks.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import UnreachablePose
from ..numerics.linalg import safe_inverse
from ..spatial.pose import Pose, PoseInput
from ..spatial.task_space import task_jacobian_batch, task_values_batch
from .screws import ScrewChain, chain_forward_batch

__all__ = [
    "NEWTON_ITERATIONS",
    "NEWTON_TOLERANCE",
    "ForwardBatch",
    "PassiveSolution",
    "PoseInput",
    "check_allowed",
    "solve_constraining_leg",
]


ForwardBatch = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]
"""Passive-leg joint values (N, 6) → platform positions (N, 3), rotations (N, 3, 3) and
J'_{n+1} (N, 6, 6; book order, at the platform centre, world axes)."""

NEWTON_ITERATIONS = 50
NEWTON_TOLERANCE = 1e-12
"""Largest accepted task residual of the passive leg's IK (m and rad)."""

_REACHED, _BELOW_BASE, _NO_CONVERGENCE, _SLIDE = 0, 1, 2, 3


@dataclass(frozen=True, eq=False)
class PassiveSolution:
    """The passive leg solved for N task-coordinate rows.

    Attributes:
        q: Joint values (N, 6), chain order.
        positions, rotations: Platform poses, (N, 3) and (N, 3, 3).
        jacobian: J'_{n+1} at ``q``, (N, 6, 6).
        reason: 0 where reached, else the code of the first failure, (N,).
        value: The value that shows the failure (z, the residual or a slide length).
        joint: Index of the offending slide where ``reason`` is a slide length.
        joint_names: Names of the leg's joints, for messages.
        leg: The leg's label in messages (None: "the passive leg").
    """

    q: np.ndarray
    positions: np.ndarray
    rotations: np.ndarray
    jacobian: np.ndarray
    reason: np.ndarray
    value: np.ndarray
    joint: np.ndarray
    joint_names: tuple[str, ...] = ()
    leg: str | None = None

    @property
    def reached(self) -> np.ndarray:
        """Rows whose pose the leg reaches."""
        return self.reason == _REACHED

    def error(self, row: int) -> UnreachablePose | None:
        """The :class:`UnreachablePose` of ``row``, or None where it was reached."""
        code, value, leg = int(self.reason[row]), float(self.value[row]), self.leg
        if code == _BELOW_BASE:
            return UnreachablePose(leg, "z", value, "the platform must be above the base")
        if code == _NO_CONVERGENCE:
            return UnreachablePose(leg, "task residual", value, "its IK did not converge")
        if code == _SLIDE:
            name = self.joint_names[int(self.joint[row])]
            return UnreachablePose(leg, f"length of slide '{name}'", value)
        return None


def solve_constraining_leg(
    leg: ScrewChain,
    free: Sequence[int],
    names: Sequence[str],
    reference: Pose,
    tasks: np.ndarray,
    forward: ForwardBatch | None = None,
    lengths: Sequence[float] | None = None,
    label: str | None = None,
) -> PassiveSolution:
    """Joint values of a leg whose free joints ``free`` set the task coordinates
    ``names`` of the platform, for each row of ``tasks`` (N, n), SI.

    Newton's method on the free joints from the reference (all joints 0), the others
    held at 0; ``forward`` is the leg's kinematics (default: the screw model), and
    ``lengths`` the extent of each slide at 0 (it must stay positive).
    """
    if forward is None:

        def forward(q):
            return chain_forward_batch(leg, q, reference)

    names = tuple(names)
    tasks = np.asarray(tasks, dtype=float).reshape(-1, len(names))
    n_joints = len(leg.screws)
    N, real = len(tasks), np.array(free)
    q = np.zeros((N, n_joints))
    reason, value, joint = np.zeros(N, np.int8), np.full(N, np.nan), np.zeros(N, int)
    if "z" in names:
        z = tasks[:, names.index("z")]
        reason[z <= 0], value[z <= 0] = _BELOW_BASE, z[z <= 0]
    active = reason == _REACHED
    residual = np.full(N, np.inf)
    for _ in range(NEWTON_ITERATIONS):
        rows = np.flatnonzero(active)
        if rows.size == 0:
            break
        position, rotation, J = forward(q[rows])
        error = tasks[rows] - task_values_batch(position, rotation, names)
        residual[rows] = np.abs(error).max(axis=1)
        moving = residual[rows] > 1e-15
        active[rows[~moving]] = False
        rows = rows[moving]
        step_matrix = task_jacobian_batch(rotation[moving], names) @ J[moving][..., real]
        inverse, solvable = safe_inverse(step_matrix)
        steps = np.einsum("pij,pj->pi", inverse[solvable], error[moving][solvable])
        q[rows[solvable][:, None], real[None, :]] += steps
        active[rows[~solvable]] = False
        active[rows] &= np.all(np.isfinite(q[rows]), axis=1)
    failed = (reason == _REACHED) & ~(residual <= NEWTON_TOLERANCE)
    reason[failed], value[failed] = _NO_CONVERGENCE, residual[failed]
    lengths = np.full(n_joints, np.inf) if lengths is None else np.asarray(lengths, float)
    slides = lengths + q
    short = (reason == _REACHED) & np.any(slides <= 0, axis=1)
    joint[short] = np.argmax(slides[short] <= 0, axis=1)
    reason[short], value[short] = _SLIDE, slides[short, joint[short]]
    q[~np.isfinite(q)] = 0.0  # failed rows: keep the final forward free of NaN
    position, rotation, J = forward(q)
    joint_names = tuple(
        getattr(j, "name", str(k)) for k, j in enumerate(getattr(leg, "joints", ()))
    )
    return PassiveSolution(q, position, rotation, J, reason, value, joint, joint_names, label)


def check_allowed(solved: Pose, asked: Pose, leg: str | None) -> None:
    """Refuse a pose asked of a machine of lower mobility that its constraining leg
    (``leg``; None: the passive leg) does not allow: ``solved`` is the pose the leg
    reaches for the asked pose's task coordinates."""
    gap = max(
        np.abs(solved.position - asked.position).max(),
        np.abs(solved.rotation - asked.rotation).max(),
    )
    if gap > 1e-9:
        raise UnreachablePose(leg, "distance to the allowed pose", float(gap))
