"""A compiled kernel (numba) of the batched route for machines of six legs without a
passive leg.

It does, pose by pose and in parallel, what :mod:`pkmkit.batch.analytic` does with
NumPy stacks: the inverse kinematics (6.29)–(6.37), the rows of A (6.6), b_i1 and b_i2
(6.11), the checks of :mod:`pkmkit.linalg` (transmission of B, Frobenius condition of
the dimensionless A), K = Aᵀ diag(1/c) A and C = A⁻¹ diag(c) A⁻ᵀ (6.22)–(6.23), with A
inverted by LU with partial pivoting (:mod:`pkmkit.batch.compiled`). It is the one deliberate second copy of those
formulas; the tests hold it to the NumPy route and to the single-pose route to 1e-12.

numba is optional: without it :func:`kernel_applies` is False and the NumPy code runs.
"""

from __future__ import annotations

import math

import numpy as np

from ..design.machine import MachineDesign
from ..errors import InvalidParameter
from .compiled import inverse6, numba
from .compiled import numba_available as kernel_available

__all__ = ["kernel_applies", "kernel_available", "kernel_evaluate"]


def kernel_applies(design: MachineDesign) -> bool:
    """True when numba is installed and ``design`` has six legs and no passive leg."""
    return kernel_available() and design.n_legs == 6 and design.passive_leg is None


def _kernel(
    tasks,
    base,
    local,
    swing,
    axes,
    l1,
    l2,
    branch,
    c_act,
    link,
    radius,
    limit,
    K,
    C,
    status,
    condition,
    condition_B,
    scratch,
):  # pragma: no cover - compiled by numba
    n = base.shape[0]
    for p in numba.prange(tasks.shape[0]):
        work = scratch[numba.get_thread_id()]
        R, A, LU, X = work[0, :3, :3], work[1], work[2], work[3]
        legs, o = work[4, 0], work[4, 2, :3]
        x, y, z = tasks[p, 0], tasks[p, 1], tasks[p, 2]
        roll, pitch, yaw = tasks[p, 3], tasks[p, 4], tasks[p, 5]
        cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
        cy, sy = math.cos(yaw), math.sin(yaw)
        R[0, 0], R[0, 1], R[0, 2] = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
        R[1, 0], R[1, 1], R[1, 2] = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
        R[2, 0], R[2, 1], R[2, 2] = -sp, cp * sr, cp * cr
        state = 0
        worst_B = 0.0
        for i in range(n):
            for r in range(3):
                o[r] = R[r, 0] * local[i, 0] + R[r, 1] * local[i, 1] + R[r, 2] * local[i, 2]
            rx, ry, rz = x + o[0] - base[i, 0], y + o[1] - base[i, 1], z + o[2] - base[i, 2]
            E = rx * swing[i, 0] + ry * swing[i, 1]
            F = rz
            G = (rx * rx + ry * ry + rz * rz + l1[i] ** 2 - l2[i] ** 2) / (2 * l1[i])
            denom = E * E + F * F
            H = denom - G * G
            if not (H >= 0.0 and denom > 1e-24):
                state = 1
                break
            root = math.sqrt(H)
            s1 = (F * G + branch[i] * E * root) / denom
            c1 = (E * G - branch[i] * F * root) / denom
            # L = p_i − b'_i, with b'_i = b_i + l1 (c1 u + s1 e_z) of (6.37).
            Lx = rx - l1[i] * c1 * swing[i, 0]
            Ly = ry - l1[i] * c1 * swing[i, 1]
            Lz = rz - l1[i] * s1
            b1 = l1[i] * (-s1 * (Lx * swing[i, 0] + Ly * swing[i, 1]) + c1 * Lz)
            b2 = l1[i] * (Lx * axes[i, 0] + Ly * axes[i, 1] + Lz * axes[i, 2])
            transmission = (l1[i] * l2[i] / b1) ** 2 if b1 != 0.0 else np.inf
            worst_B = max(worst_B, transmission)
            if not transmission <= limit:
                state = 2
            A[i, 0] = o[1] * Lz - o[2] * Ly
            A[i, 1] = o[2] * Lx - o[0] * Lz
            A[i, 2] = o[0] * Ly - o[1] * Lx
            A[i, 3], A[i, 4], A[i, 5] = Lx, Ly, Lz
            legs[i] = b1 * b1 * (c_act[i] + link) + b2 * b2 * link
        status[p] = state
        condition_B[p] = worst_B
        if state == 1:
            condition[p] = np.nan
            condition_B[p] = np.nan
            K[p, :, :] = np.nan
            C[p, :, :] = np.nan
            continue
        singular = not inverse6(A, LU, work[4, 3], X)  # X = A⁻¹, by LU
        if state == 2 or singular:
            status[p], condition[p] = 2, np.inf
            K[p, :, :] = np.nan
            C[p, :, :] = np.nan
            continue
        # Frobenius condition of the dimensionless A: angular columns / R_p, rows unit.
        total = 0.0
        for k in range(6):
            row = 0.0
            for c in range(6):
                scale = 1.0 / radius if c < 3 else 1.0
                row += (A[k, c] * scale) ** 2
            row = math.sqrt(row)
            for j in range(6):
                scale = radius if j < 3 else 1.0
                total += (X[j, k] * scale * row) ** 2
        cond = math.sqrt(6.0 * total)
        condition[p] = cond
        if not cond <= limit:
            state = 2
        status[p] = state
        if state != 0:
            K[p, :, :] = np.nan
            C[p, :, :] = np.nan
            continue
        for r in range(6):
            for c in range(r, 6):
                k_rc, c_rc = 0.0, 0.0
                for i in range(6):
                    k_rc += A[i, r] * A[i, c] / legs[i]
                    c_rc += X[r, i] * X[c, i] * legs[i]
                K[p, r, c] = K[p, c, r] = k_rc
                C[p, r, c] = C[p, c, r] = c_rc


_compiled = None


def kernel_evaluate(
    design: MachineDesign, tasks: np.ndarray, k_link: float | None, limit: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """K, C, status, condition of A and of B of a chunk of tasks (x y z roll pitch yaw).

    Raises:
        InvalidParameter: without numba, or for a design the kernel does not handle.
    """
    global _compiled
    if numba is None:  # pragma: no cover
        raise InvalidParameter("engine", "kernel", "the compiled kernel needs numba")
    if not kernel_applies(design):
        raise InvalidParameter(
            "engine", "kernel", f"'{design.name}': the kernel handles six legs, no passive leg"
        )
    if _compiled is None:
        _compiled = numba.njit(parallel=True, cache=True, fastmath=False)(_kernel)
    N = len(tasks)
    K, C = np.empty((N, 6, 6)), np.empty((N, 6, 6))
    status, condition, condition_B = np.zeros(N, np.int8), np.zeros(N), np.zeros(N)
    scratch = np.zeros((numba.config.NUMBA_NUM_THREADS, 5, 6, 6))
    arrays = [
        np.array(a, dtype=float)
        for a in (
            design.base_points,
            design.platform_points_local,
            design.swing_axes,
            design.actuator_axes,
            design.link1_lengths,
            design.link2_lengths,
            design.branches,
            1.0 / design.actuator_stiffnesses,
        )
    ]
    _compiled(
        np.array(tasks, dtype=float),
        *arrays,
        0.0 if k_link is None else 1.0 / k_link,
        float(design.platform_radius),
        float(limit),
        K,
        C,
        status,
        condition,
        condition_B,
        scratch,
    )
    return K, C, status, condition, condition_B
