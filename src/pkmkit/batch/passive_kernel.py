"""A compiled kernel (numba) of the batched route for R-U-S machines with a passive
constraining leg (§6.3): rus5p, rus4p, rus3p and designs like them.

Pose by pose and in parallel it does what :mod:`pkmkit.batch.rus_numpy` does with NumPy
stacks: the passive leg's inverse kinematics by Newton on its real joints from the
reference (:func:`pkmkit.kinematics.platform.solve_constraining_leg`: the product of
exponentials of its screws, the tool-axis task coordinates and their Jacobian of
:mod:`pkmkit.spatial.task_space`), each actuated leg's closed form
(:mod:`pkmkit.batch.rus_legs`), the checks of :mod:`pkmkit.numerics.linalg` (transmission of B,
Frobenius condition of the equilibrated A·J_{n+1}), G = J_{n+1} (A J_{n+1})⁻¹, the
compliance (6.78) and, for flexible links, its exact closed form with the virtual
joints and the stiffness (6.97) (:mod:`pkmkit.analytic.ndof`). It is a deliberate
second copy of those formulas; the tests hold it to the single-pose analytic route to
1e-12, with the same status and condition codes as the NumPy route.
"""

from __future__ import annotations

import math

import numpy as np

from ..design.rus import RusDesign
from ..errors import InvalidParameter
from ..kinematics.screws import chain_forward_batch
from ..spatial.task_space import task_jacobian_batch, task_values_batch
from ..statics.result import FREE_MOTION, NOT_FINITE, OK, SINGULAR, UNREACHABLE
from .chain_forward import forward_into, sincos_step
from .compiled import inverse_n, lu_factor6, lu_factor_n, lu_solve6, lu_solve_n, numba
from .first_step import packed_curvature, second_order_step
from .memo import per_design
from .rus_legs import leg_arrays, leg_row
from .scaffold import (
    CURVATURE_STEP,
    NEWTON_ITERATIONS,
    NEWTON_TOLERANCE,
    kernel,
    mark_failed,
    run_in_threads,
)

__all__ = ["passive_kernel_applies", "passive_kernel_evaluate"]

_TASKS = {"x": 0, "y": 1, "z": 2, "roll": 3, "pitch": 4}


def passive_kernel_applies(design: RusDesign) -> bool:
    """True for an R-U-S design with a passive leg of six joints, with numba."""
    leg = design.passive_leg
    return numba is not None and leg is not None and len(leg.joints) == 6


# One function, past the complexity limit: the poses of a chunk with their scratch space
# as one unit, since calls out of the pose loop would cost more than their arithmetic.
# The leg's structure comes in as arrays (``n`` task coordinates and their codes
# ``names``, the ``real`` and ``virtual`` joints), so that one compiled kernel serves
# every passive leg: compiled once, and cached on disk, rather than once per structure.
def _poses(  # noqa: C901
    lo,
    hi,
    n,
    nv,
    names,
    real,
    virtual,
    tasks,
    screws,
    lengths,
    ref_p,
    ref_R,
    geometry,
    link,
    k_link,
    limit,
    first_step,
    curvature,
    reference_task,
    iterations,
    tolerance,
    K,
    C,
    status,
    condition,
    condition_B,
):  # pragma: no cover - compiled by numba
    flexible = k_link > 0.0
    # scratch space, once per chunk of poses
    J, T, S, S_inv = np.empty((6, 6)), np.empty((6, 6)), np.empty((6, 6)), np.empty((6, 6))
    LU, A, G, Nv = np.empty((6, 6)), np.empty((6, 6)), np.empty((6, 6)), np.empty((6, 6))
    J_inv, Rt, end3, D3 = np.empty((6, 6)), np.eye(3), np.empty((3, 3)), np.empty((3, 3))
    q, sin_q, cos_q = np.empty(6), np.empty(6), np.empty(6)
    e, error, step, legs = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    values, pt, piv = np.empty(5), np.zeros(3), np.empty(6, np.int64)
    T_inv, rows, columns, unit = np.empty((6, 6)), np.empty(6), np.empty(6), np.empty(6)
    for p in range(lo, hi):
        state = OK
        for k in range(n):
            if not math.isfinite(tasks[p, k]) or (names[k] == 2 and tasks[p, k] <= 0.0):
                state = UNREACHABLE
        # The passive leg: Newton on its real joints, the others held at 0.
        for k in range(q.size):  # q = 0 (an explicit loop: no slice views)
            q[k], sin_q[k], cos_q[k] = 0.0, 0.0, 1.0
        residual, fresh = np.inf, False
        if state == OK:  # at q = 0 the leg is at the reference: its first step is known
            for k in range(n):
                error[k] = tasks[p, k] - reference_task[k]
            second_order_step(first_step, curvature, error, n, unit, step)
            for k in range(n):
                sincos_step(q, sin_q, cos_q, real[k], step[k])
        for _ in range(iterations - 1 if state == OK else 0):
            forward_into(screws, 6, q, sin_q, cos_q, ref_p, ref_R, J, Rt, pt, e, end3, D3, False)
            fresh = True
            ax, ay, az = end3[0, 2], end3[1, 2], end3[2, 2]
            rho = math.hypot(ax, az)
            values[0], values[1], values[2] = -e[3], -e[4], -e[5]
            values[3], values[4] = math.atan2(-ay, rho), math.atan2(ax, az)
            residual = 0.0
            for k in range(n):
                error[k] = tasks[p, k] - values[names[k]]
                residual = max(residual, abs(error[k]))
            if residual <= 1e-15:
                break
            # d(task)/dt (rows of T), with ȧ = ω × a for the tool axis a: for
            # an angle its ω part T[k, :3]; a position's row is a unit one.
            for k in range(n):
                name = names[k]
                if name >= 3:
                    if name == 3:
                        g0, g1, g2 = ay * ax / rho, -rho, ay * az / rho
                    else:
                        r2 = rho * rho
                        g0, g1, g2 = az / r2, 0.0, -ax / r2
                    T[k, 0] = -g1 * az + g2 * ay
                    T[k, 1] = g0 * az - g2 * ax
                    T[k, 2] = -g0 * ay + g1 * ax
            for k in range(n):  # S = T J_real; a position's row of T is a unit one
                for c in range(n):
                    if names[k] < 3:
                        S[k, c] = J[3 + names[k], real[c]]
                    else:
                        S[k, c] = T[k, 0] * J[0, real[c]] + T[k, 1] * J[1, real[c]]
                        S[k, c] += T[k, 2] * J[2, real[c]]
            if not lu_factor_n(S, n, piv):
                break
            lu_solve_n(S, n, piv, error, step)
            finite = True
            for k in range(n):
                finite = finite and math.isfinite(step[k])
            if not finite:
                break
            for k in range(n):
                sincos_step(q, sin_q, cos_q, real[k], step[k])
            fresh = False
        if state == OK and not residual <= tolerance:
            state = UNREACHABLE
        if state == OK:
            for j in range(6):
                if lengths[j] + q[j] <= 0.0:
                    state = UNREACHABLE
        if state == OK and not fresh:  # J' and the pose at the final q
            forward_into(screws, 6, q, sin_q, cos_q, ref_p, ref_R, J, Rt, pt, e, end3, D3, False)
        # The actuated legs at the pose the passive leg reached.
        worst_B = 0.0
        for i in range(n if state == OK else 0):
            reached, transmission = leg_row(i, end3, -e[3], -e[4], -e[5], geometry, link, A, legs)
            if not reached:
                state = UNREACHABLE
                break
            worst_B = max(worst_B, transmission)
        if state == UNREACHABLE:
            condition[p], condition_B[p] = np.nan, np.nan
            mark_failed(status, K, C, p, UNREACHABLE, flexible)
            continue
        condition_B[p] = worst_B
        if not worst_B <= limit:
            condition[p] = np.inf
            mark_failed(status, K, C, p, SINGULAR, flexible)
            continue
        # A·J_{n+1} (n×n) in S; its condition with rows, then columns, of unit length.
        for k in range(n):
            for c in range(n):
                value = 0.0
                for r in range(6):
                    value += A[k, r] * J[r, real[c]]
                S[k, c] = value
        for k in range(n):  # T = diag(rows) S diag(columns), 1/norms
            norm = 0.0
            for c in range(n):
                norm += S[k, c] * S[k, c]
            rows[k] = 1.0 / math.sqrt(norm) if norm > 0.0 else 1.0
            for c in range(n):
                T[k, c] = S[k, c] * rows[k]
        for c in range(n):
            norm = 0.0
            for k in range(n):
                norm += T[k, c] * T[k, c]
            columns[c] = 1.0 / math.sqrt(norm) if norm > 0.0 else 1.0
            for k in range(n):
                T[k, c] *= columns[c]
        cond, invertible = np.inf, inverse_n(T, n, LU, piv, T_inv)
        if invertible:
            a, b = 0.0, 0.0
            for k in range(n):
                for c in range(n):
                    a += T[k, c] * T[k, c]
                    b += T_inv[k, c] * T_inv[k, c]
            cond = math.sqrt(a * b)
            if cond != cond:
                cond = np.inf
        condition[p] = cond
        if invertible:  # S⁻¹ = diag(columns) T⁻¹ diag(rows), the scales applied
            for k in range(n):
                for c in range(n):
                    S_inv[k, c] = T_inv[k, c] * columns[k] * rows[c]
        if not cond <= limit:
            mark_failed(status, K, C, p, FREE_MOTION, flexible)
            continue
        status[p] = OK
        # G = J_{n+1} (A J_{n+1})⁻¹, 6×n; C = G diag(c) Gᵀ (6.78).
        for r in range(6):
            for c in range(n):
                value = 0.0
                for k in range(n):
                    value += J[r, real[k]] * S_inv[k, c]
                G[r, c] = value
        if flexible:  # N = J_v − G A J_v, 6×(6−n); C += N Nᵀ / k_link
            for v in range(nv):
                for k in range(n):
                    value = 0.0
                    for r in range(6):
                        value += A[k, r] * J[r, virtual[v]]
                    T[k, v] = value  # A J_v
                for r in range(6):
                    value = J[r, virtual[v]]
                    for k in range(n):
                        value -= G[r, k] * T[k, v]
                    Nv[r, v] = value
        for r in range(6):
            for k in range(n):
                T[r, k] = G[r, k] * legs[k]  # G diag(c)
            for v in range(nv):
                S[r, v] = Nv[r, v] * link  # N / k_link
        finite = True
        for r in range(6):
            for c in range(r, 6):
                value = 0.0
                for k in range(n):
                    value += T[r, k] * G[c, k]
                if flexible:
                    for v in range(nv):
                        value += S[r, v] * Nv[c, v]
                C[p, r, c] = value
                C[p, c, r] = value
                finite = finite and math.isfinite(value)
        if not flexible:
            if not finite:  # as the NumPy route marks it
                mark_failed(status, K, C, p, NOT_FINITE, False)
            continue
        # K of (6.97): J'⁻ᵀ diag(k at virtual joints) J'⁻¹ + Aᵀ diag(1/c) A.
        # Rows v of J'⁻¹ for the virtual joints only: J'ᵀ x = e_v, by one LU of J'ᵀ.
        for r in range(6):
            for c in range(6):
                LU[r, c] = J[c, r]
        if not lu_factor6(LU, piv):  # J' singular: K is not finite
            mark_failed(status, K, C, p, NOT_FINITE, True)
            continue
        for v in range(nv):
            for r in range(6):
                unit[r] = 1.0 if r == virtual[v] else 0.0
            lu_solve6(LU, piv, unit, step)
            for r in range(6):
                J_inv[v, r] = step[r]
        for k in range(n):
            weight = 1.0 / legs[k]
            for r in range(6):
                T[k, r] = A[k, r] * weight  # diag(1/c) A
        for r in range(6):
            for c in range(r, 6):
                value = 0.0
                for v in range(nv):
                    value += J_inv[v, r] * J_inv[v, c]
                value *= k_link
                for k in range(n):
                    value += T[k, r] * A[k, c]
                K[p, r, c] = value
                K[p, c, r] = value
                finite = finite and math.isfinite(value)
        if not finite:
            mark_failed(status, K, C, p, NOT_FINITE, True)


_poses_compiled = kernel(_poses, "passive-leg R-U-S", 20.0)
"""The kernel: poses ``lo`` to ``hi`` - 1, compiled once (see
:mod:`pkmkit.batch.scaffold`), run on threads by ``run_in_threads``."""


@per_design
def _first_step(design: RusDesign) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The passive leg's first Newton step from q = 0 (the reference pose) to order two
    in the task error δ (:mod:`pkmkit.batch.first_step`): M⁻¹ (M the Newton matrix at
    q = 0, n×n), ½ M⁻¹ H packed (H the second derivatives of the task coordinates by
    the real joints, by central differences of M) and the reference's task
    coordinates."""
    leg, names = design.passive_leg, design.task_coordinates
    real = list(leg.real)
    joints = np.zeros((1 + 2 * len(real), 6))
    for b, joint in enumerate(real):
        joints[1 + 2 * b, joint], joints[2 + 2 * b, joint] = CURVATURE_STEP, -CURVATURE_STEP
    position, rotation, J = chain_forward_batch(leg, joints, design.reference_pose)
    matrices = task_jacobian_batch(rotation, names) @ J[:, :, real]
    inverse = np.linalg.inv(matrices[0])
    # H[k, a, b] = ∂M[k, a]/∂q_b
    H = np.stack(
        [
            (matrices[1 + 2 * b] - matrices[2 + 2 * b]) / (2 * CURVATURE_STEP)
            for b in range(len(real))
        ],
        axis=-1,
    )
    H = 0.5 * (H + np.swapaxes(H, 1, 2))
    curvature = packed_curvature(inverse, H)
    return inverse, curvature, task_values_batch(position[0], rotation[0], names)


def passive_kernel_evaluate(
    design: RusDesign, tasks: np.ndarray, k_link: float | None, limit: float
) -> tuple[np.ndarray | None, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """K (None for rigid links), C, status, condition of A·J_{n+1} and of B of a chunk
    of task rows (the design's task coordinates, SI).

    Raises:
        InvalidParameter: without numba, or for a design the kernel does not handle.
    """
    if not passive_kernel_applies(design):
        raise InvalidParameter(
            "engine", "kernel", f"'{design.name}': not an R-U-S design with a passive leg"
        )
    leg = design.passive_leg
    names = tuple(_TASKS[name] for name in design.task_coordinates)
    N = len(tasks)
    K = None if k_link is None else np.empty((N, 6, 6))
    C = np.empty((N, 6, 6))
    status, condition, condition_B = np.zeros(N, np.int8), np.zeros(N), np.zeros(N)
    run_in_threads(
        _poses_compiled,
        N,
        len(names),
        len(leg.virtual),
        np.array(names, dtype=np.int64),
        np.array(leg.real, dtype=np.int64),
        np.array(leg.virtual, dtype=np.int64),
        np.ascontiguousarray(tasks, dtype=float),
        np.array(leg.screws, dtype=float),
        np.array([j.length if j.type == "prismatic" else np.inf for j in leg.joints]),
        np.array(design.reference_pose.position, dtype=float),
        np.array(design.reference_pose.rotation, dtype=float),
        leg_arrays(design),
        0.0 if k_link is None else 1.0 / k_link,
        0.0 if k_link is None else float(k_link),
        float(limit),
        *_first_step(design),
        NEWTON_ITERATIONS,
        NEWTON_TOLERANCE,
        np.empty((0, 6, 6)) if K is None else K,
        C,
        status,
        condition,
        condition_B,
    )
    return K, C, status, condition, condition_B


passive_kernel_evaluate.checks_itself = True
"""It marks non-finite task rows and results itself (see iter_batches)."""
