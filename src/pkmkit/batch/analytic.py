"""The batched analytic route: the book's model for N poses at once, as arrays.

No Python loop runs over poses: the inverse kinematics
(:func:`~pkmkit.kinematics.legs.solve_legs`), the passive leg's Newton iterations
(:func:`~pkmkit.kinematics.platform.solve_passive_leg`), the Jacobians and the
stiffness formulas of :mod:`pkmkit.analytic` all act on stacks. Poses are processed in
chunks, so that 10⁶ of them fit in bounded memory; a pose that is unreachable or
singular is masked (``status``) and never spoils the others. The checks are those of
:mod:`pkmkit.numerics.linalg`, so a pose refused here is refused by the single-pose routes.

For machines of six legs without a passive leg a compiled kernel
(:mod:`pkmkit.batch.kernel`, numba) does the same arithmetic pose by pose, many times
faster; the NumPy code below is the reference it is tested against, and the fallback
where numba is missing.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Literal

import numpy as np

from ..analytic import (
    compliance_from_legs,
    compliance_ndof,
    jacobian_A,
    leg_b1,
    leg_b2,
    leg_compliances,
    mobility_map,
    stiffness_flexible,
    stiffness_from_legs,
    virtual_residual,
)
from ..core.progress import progress
from ..core.validate import check_option, check_stiffness
from ..design.arm import ArmDesign
from ..design.chain import ChainDesign
from ..design.machine import MachineDesign, require_design
from ..errors import InvalidParameter
from ..kinematics.legs import solve_legs
from ..kinematics.platform import solve_passive_leg
from ..numerics.linalg import (
    DEFAULT_CONDITION_LIMIT,
    condition_A,
    condition_AJ,
    safe_inverse,
    transmission_condition,
)
from ..spatial.pose import rotation_rpy
from ..statics.result import NOT_FINITE, OK, SINGULAR, UNREACHABLE, BatchResult

__all__ = ["Engine", "batch_stiffness", "iter_batches"]

Engine = Literal["auto", "numpy", "kernel"]
ENGINES = ("auto", "numpy", "kernel")


def _evaluate(design: MachineDesign, tasks: np.ndarray, k_link: float | None, limit: float):
    """K (or None), C, status, condition of A and of B of one chunk, by NumPy stacks."""
    N = len(tasks)
    status = np.zeros(N, np.int8)
    passive = design.passive_leg
    if passive is None:
        position, rotation = tasks[:, :3], rotation_rpy(tasks[:, 3], tasks[:, 4], tasks[:, 5])
    else:
        solution = solve_passive_leg(design, tasks)
        status[~solution.reached] = UNREACHABLE
        position, rotation, J_prime = solution.positions, solution.rotations, solution.jacobian
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        kin = solve_legs(design, position, rotation)
        reach = np.all(kin.H >= 0, axis=1) & np.all(np.isfinite(kin.theta1), axis=1)
        status[(status == OK) & ~reach] = UNREACHABLE
        A, b1, b2 = jacobian_A(kin), leg_b1(kin), leg_b2(kin)
        cond_B = transmission_condition(b1, design.link1_lengths, design.link2_lengths).max(-1)
        status[(status == OK) & ~(cond_B <= limit)] = SINGULAR
        legs = leg_compliances(b1, b2, design.actuator_stiffnesses, k_link)
        if passive is None:
            condition = condition_A(A, design.platform_radius, status == OK)
        else:
            J_real, J_virtual = J_prime[..., passive.real], J_prime[..., passive.virtual]
            condition = condition_AJ(A, J_real, status == OK)
        status[(status == OK) & ~(condition <= limit)] = SINGULAR
        ok = status == OK
        if passive is None:
            A_inv, _ = safe_inverse(A, ok)
            K, C = stiffness_from_legs(A, legs), compliance_from_legs(A_inv, legs)
        else:
            G, _ = mobility_map(A, J_real, ok)
            if k_link is None:
                K, C = None, compliance_ndof(G, legs)
            else:
                N_v = virtual_residual(A, G, J_virtual)
                C = compliance_ndof(G, legs, N_v, np.full(len(passive.virtual), 1.0 / k_link))
                J_inv, _ = safe_inverse(J_prime, ok)
                stiffness = np.array([0.0 if j.role == "real" else k_link for j in passive.joints])
                K = stiffness_flexible(A, legs, J_inv, stiffness)
    for matrix in (K, C):
        if matrix is not None:
            matrix[~ok] = np.nan
    unreachable = status == UNREACHABLE
    condition[unreachable], cond_B[unreachable] = np.nan, np.nan
    return K, C, status, condition, cond_B


def iter_batches(
    design: MachineDesign,
    tasks: np.ndarray,
    k_link: float | None = None,
    limit: float = DEFAULT_CONDITION_LIMIT,
    chunk_size: int | None = None,
    show_progress: bool = False,
    engine: Engine = "auto",
) -> Iterator[BatchResult]:
    """Evaluate ``tasks`` (N, m) chunk by chunk, yielding one BatchResult per chunk.

    ``engine`` is ``"numpy"``, ``"kernel"`` (compiled; six legs without a passive leg)
    or ``"auto"`` (the kernel where it applies and numba is installed). ``chunk_size``
    (poses) defaults to all of them on a compiled kernel, whose memory is its results,
    and to 16384 on the NumPy routes, whose temporaries grow with the chunk.
    """
    if not isinstance(design, ArmDesign):
        require_design(design, chains=True)
    k_link = check_stiffness("k_link", k_link, allow_none=True)
    check_option("engine", engine, ENGINES)
    try:
        tasks = np.asarray(tasks, dtype=float)
    except (TypeError, ValueError) as err:
        raise InvalidParameter(
            "tasks", type(tasks).__name__, "must be an array of numbers"
        ) from err
    if tasks.ndim != 2 or tasks.shape[1] != design.dof:
        raise InvalidParameter("tasks", tasks.shape, f"need shape (N, {design.dof})")
    evaluate, compiled = _evaluate, False
    if isinstance(design, ArmDesign):
        from .serial import arm_evaluate

        evaluate = arm_evaluate
    elif isinstance(design, ChainDesign):
        from .chain_kernel import chain_kernel_applies, chain_kernel_evaluate
        from .screw import screw_evaluate

        compiled = engine == "kernel" or (engine != "numpy" and chain_kernel_applies(design))
        evaluate = chain_kernel_evaluate if compiled else screw_evaluate
    elif engine != "numpy" and design.passive_leg is not None:
        from .passive_kernel import passive_kernel_applies, passive_kernel_evaluate

        if engine == "kernel" or passive_kernel_applies(design):
            evaluate, compiled = passive_kernel_evaluate, True
    elif engine != "numpy":
        from .kernel import kernel_applies, kernel_evaluate

        if engine == "kernel" or kernel_applies(design):
            evaluate, compiled = kernel_evaluate, True
    if chunk_size is None:
        chunk_size = max(len(tasks), 1) if compiled else 16384
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
        raise InvalidParameter("chunk_size", chunk_size, "must be a positive whole number")
    starts = range(0, len(tasks), chunk_size)
    checks_itself = getattr(evaluate, "checks_itself", False)
    for start in progress(starts, f"{design.name} batches", show_progress):
        chunk = tasks[start : start + chunk_size]
        if checks_itself:  # a kernel that marks bad rows and results as below, itself
            K, C, status, condition, cond_B = evaluate(design, chunk, k_link, limit)
            yield BatchResult(design.name, k_link, chunk, K, C, status, condition, cond_B)
            continue
        finite = np.all(np.isfinite(chunk), axis=1)
        K, C, status, condition, cond_B = evaluate(
            design, np.where(finite[:, None], chunk, 0.0), k_link, limit
        )
        status[~finite] = UNREACHABLE
        condition[~finite], cond_B[~finite] = np.nan, np.nan
        for matrix in (K, C):
            if matrix is not None:
                matrix[~finite] = np.nan
                status[(status == OK) & ~np.all(np.isfinite(matrix), axis=(1, 2))] = NOT_FINITE
        for matrix in (K, C):
            if matrix is not None:
                matrix[status != OK] = np.nan
        yield BatchResult(design.name, k_link, chunk, K, C, status, condition, cond_B)


def batch_stiffness(
    design: MachineDesign,
    tasks: np.ndarray,
    k_link: float | None = None,
    *,
    engine: Engine = "auto",
    limit: float = DEFAULT_CONDITION_LIMIT,
    chunk_size: int | None = None,
) -> BatchResult:
    """All of :func:`iter_batches` in one BatchResult (N 6×6 matrices in memory)."""
    parts = list(iter_batches(design, tasks, k_link, limit, chunk_size, False, engine))
    if not parts:
        empty = np.zeros((0, 6, 6))
        stiffness = None if design.constrained and k_link is None else empty
        return BatchResult(
            design.name,
            k_link,
            np.zeros((0, design.dof)),
            stiffness,
            empty,
            np.zeros(0, np.int8),
            np.zeros(0),
            np.zeros(0),
        )
    return BatchResult.joined(parts)
