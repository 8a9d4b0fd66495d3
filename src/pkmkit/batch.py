"""The batched analytic route: the book's model for N poses at once, as arrays.

No Python loop runs over poses: the inverse kinematics (:func:`~pkmkit.kinematics.
solve_legs`), the passive leg's screw kinematics and Newton iterations, the Jacobians
and the stiffness formulas all act on stacks. Poses are processed in chunks, so that
10⁶ of them fit in bounded memory; a pose that is unreachable or singular is masked
(``status``) and never spoils the others.

For machines without a passive leg a compiled kernel (:mod:`pkmkit.batch_kernel`,
numba) does the same arithmetic pose by pose, many times faster; the NumPy code below
is the reference it is tested against, and the fallback where numba is missing.

Singularity masking uses the Frobenius condition number ‖M‖_F ‖M⁻¹‖_F of the
dimensionless A (or A·J_{n+1}), an upper bound of the 2-norm condition number that the
single-pose route uses: near the limit the batch refuses slightly earlier.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from .design import MachineDesign
from .jacobians import DEFAULT_CONDITION_LIMIT, jacobian_A, leg_b1, leg_b2
from .kinematics import solve_legs
from .passive_leg import passive_forward_batch
from .pose import rotation_rpy
from .progress import progress
from .stacks import equilibrate, frobenius_condition, safe_inverse
from .stiffness import check_stiffness
from .task_space import task_jacobian_batch, task_values_batch

__all__ = [
    "SINGULAR",
    "STATUS_NAMES",
    "UNREACHABLE",
    "BatchResult",
    "batch_stiffness",
    "iter_batches",
]

OK, UNREACHABLE, SINGULAR = 0, 1, 2
STATUS_NAMES = {UNREACHABLE: "unreachable", SINGULAR: "singular"}


@dataclass(frozen=True)
class BatchResult:
    """Stiffness and compliance of N poses (book order, world axes, platform centre).

    Attributes:
        mechanism: Design name.
        k_link: Link stiffness (N·m/rad), ``None`` for rigid links.
        tasks: The task coordinates, shape (N, m), SI.
        stiffness: Shape (N, 6, 6), NaN where masked; ``None`` where K is infinite
            (rigid links with a passive leg).
        compliance: Shape (N, 6, 6), NaN where masked.
        status: 0 (computed), 1 (unreachable) or 2 (singular), shape (N,).
        condition: Frobenius condition number of the dimensionless A or A·J_{n+1}.
    """

    mechanism: str
    k_link: float | None
    tasks: np.ndarray
    stiffness: np.ndarray | None
    compliance: np.ndarray
    status: np.ndarray
    condition: np.ndarray

    @property
    def valid(self) -> np.ndarray:
        """Poses that were computed."""
        return self.status == OK

    def failures(self) -> dict[str, int]:
        """Count of masked poses by reason."""
        return {
            name: int(np.sum(self.status == code))
            for code, name in STATUS_NAMES.items()
            if np.any(self.status == code)
        }


def _passive_poses(design: MachineDesign, tasks: np.ndarray, status: np.ndarray):
    """Vectorised Newton on the passive leg: joint values and poses of every task."""
    leg, names = design.passive_leg, design.task_coordinates
    q = np.zeros((len(tasks), 6))
    if "z" in names:
        status[tasks[:, names.index("z")] <= 0] = UNREACHABLE
    active = status == OK
    residual = np.full(len(tasks), np.inf)
    for _ in range(50):
        if not active.any():
            break
        position, rotation, J = passive_forward_batch(leg, q[active], design.reference_pose)
        error = tasks[active] - task_values_batch(position, rotation, names)
        residual[active] = np.abs(error).max(axis=1)
        moving = residual[active] > 1e-15
        rows = np.flatnonzero(active)[moving]
        if rows.size == 0:
            break
        step_matrix = task_jacobian_batch(rotation[moving], names) @ J[moving][..., leg.real]
        inverse, solvable = safe_inverse(step_matrix, np.ones(len(rows), bool))
        steps = np.einsum("pij,pj->pi", inverse[solvable], error[moving][solvable])
        q[rows[solvable][:, None], np.array(leg.real)[None, :]] += steps
        active[rows[~solvable]] = False
        active[rows] &= np.all(np.isfinite(q[rows]), axis=1)
    status[~(residual <= 1e-12)] = UNREACHABLE
    lengths = np.array([j.length if j.type == "prismatic" else np.inf for j in leg.joints])
    status[np.any(lengths + q <= 0, axis=1)] = UNREACHABLE
    position, rotation, J = passive_forward_batch(leg, q, design.reference_pose)
    return position, rotation, J


def _evaluate(design: MachineDesign, tasks: np.ndarray, k_link: float | None, limit: float):
    """K (or None), C, status and condition of one chunk, by NumPy stacks."""
    N = len(tasks)
    status = np.zeros(N, np.int8)
    if design.passive_leg is None:
        position, rotation = tasks[:, :3], rotation_rpy(tasks[:, 3], tasks[:, 4], tasks[:, 5])
    else:
        position, rotation, J_prime = _passive_poses(design, tasks, status)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        kin = solve_legs(design, position, rotation)
        reach = np.all(kin.H >= 0, axis=1) & np.all(np.isfinite(kin.theta1), axis=1)
        status[(status == OK) & ~reach] = UNREACHABLE
        A, b1, b2 = jacobian_A(kin), leg_b1(kin), leg_b2(kin)
        scale = design.link1_lengths * design.link2_lengths
        bad_B = np.any(np.abs(b1) / scale < 1.0 / limit, axis=1)
        status[(status == OK) & bad_B] = SINGULAR
        link = 0.0 if k_link is None else 1.0 / k_link
        c_act = 1.0 / design.actuator_stiffnesses
        legs = b1**2 * (c_act + link) + b2**2 * link
        scaled = A.copy()
        scaled[..., :3] /= design.platform_radius
        if design.passive_leg is None:
            M = A
        else:
            real, virtual = design.passive_leg.real, design.passive_leg.virtual
            J_real, J_virtual = J_prime[..., real], J_prime[..., virtual]
            M = A @ J_real
            scaled = M
        M_inv, invertible = safe_inverse(M, status == OK)
        tilde = equilibrate(scaled, columns=design.passive_leg is not None)
        tilde_inv, _ = safe_inverse(tilde, invertible)
        condition = np.where(invertible, frobenius_condition(tilde, tilde_inv), np.inf)
        status[(status == OK) & ~(condition <= limit)] = SINGULAR
        ok = status == OK
        if design.passive_leg is None:
            X = M_inv  # A⁻¹: C = A⁻¹ diag(c) A⁻ᵀ, K = Aᵀ diag(1/c) A
            C = (X * legs[:, None, :]) @ np.swapaxes(X, -1, -2)
            K = (np.swapaxes(A, -1, -2) / legs[:, None, :]) @ A
        else:
            G = J_real @ M_inv  # J_{n+1} (A J_{n+1})⁻¹
            if k_link is None:
                compliance = b1**2 * c_act
                C = (G * compliance[:, None, :]) @ np.swapaxes(G, -1, -2)
                K = None
            else:
                N_v = J_virtual - G @ (A @ J_virtual)
                C = (G * legs[:, None, :]) @ np.swapaxes(G, -1, -2)
                C = C + (N_v @ np.swapaxes(N_v, -1, -2)) * link
                J_inv, _ = safe_inverse(J_prime, ok)
                passive = np.array(
                    [0.0 if j.role == "real" else k_link for j in design.passive_leg.joints]
                )
                K = (np.swapaxes(J_inv, -1, -2) * passive) @ J_inv
                K = K + (np.swapaxes(A, -1, -2) / legs[:, None, :]) @ A
    C[~ok] = np.nan
    C = 0.5 * (C + np.swapaxes(C, -1, -2))
    if K is not None:
        K[~ok] = np.nan
        K = 0.5 * (K + np.swapaxes(K, -1, -2))
    condition[~ok & (status == UNREACHABLE)] = np.nan
    return K, C, status, condition


def iter_batches(
    design: MachineDesign,
    tasks: np.ndarray,
    k_link: float | None = None,
    limit: float = DEFAULT_CONDITION_LIMIT,
    chunk_size: int = 16384,
    show_progress: bool = False,
    engine: str = "auto",
) -> Iterator[BatchResult]:
    """Evaluate ``tasks`` (N, m) chunk by chunk, yielding one BatchResult per chunk.

    ``engine`` is ``"numpy"``, ``"kernel"`` (compiled; machines without a passive leg)
    or ``"auto"`` (the kernel where it applies and numba is installed).
    """
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    tasks = np.asarray(tasks, dtype=float)
    if tasks.ndim != 2 or tasks.shape[1] != design.dof:
        from .errors import InvalidParameter

        raise InvalidParameter("tasks", tasks.shape, f"need shape (N, {design.dof})")
    evaluate = _evaluate
    if engine != "numpy" and design.passive_leg is None:
        from .batch_kernel import kernel_available, kernel_evaluate

        if kernel_available() or engine == "kernel":
            evaluate = kernel_evaluate
    starts = range(0, len(tasks), chunk_size)
    for start in progress(starts, f"{design.name} batches", show_progress):
        chunk = tasks[start : start + chunk_size]
        finite = np.all(np.isfinite(chunk), axis=1)
        K, C, status, condition = evaluate(
            design, np.where(finite[:, None], chunk, 0.0), k_link, limit
        )
        status[~finite] = UNREACHABLE
        C[~finite] = np.nan
        if K is not None:
            K[~finite] = np.nan
        yield BatchResult(design.name, k_link, chunk, K, C, status, condition)


def batch_stiffness(
    design: MachineDesign,
    tasks: np.ndarray,
    k_link: float | None = None,
    limit: float = DEFAULT_CONDITION_LIMIT,
    chunk_size: int = 16384,
    show_progress: bool = False,
    engine: str = "auto",
) -> BatchResult:
    """All of :func:`iter_batches` in one BatchResult (N 6×6 matrices in memory)."""
    parts = list(iter_batches(design, tasks, k_link, limit, chunk_size, show_progress, engine))
    if not parts:
        empty = np.zeros((0, 6, 6))
        return BatchResult(
            design.name,
            k_link,
            np.zeros((0, design.dof)),
            empty,
            empty,
            np.zeros(0, np.int8),
            np.zeros(0),
        )
    stiffness = None if parts[0].stiffness is None else np.concatenate([p.stiffness for p in parts])
    return BatchResult(
        design.name,
        k_link,
        np.concatenate([p.tasks for p in parts]),
        stiffness,
        np.concatenate([p.compliance for p in parts]),
        np.concatenate([p.status for p in parts]),
        np.concatenate([p.condition for p in parts]),
    )
