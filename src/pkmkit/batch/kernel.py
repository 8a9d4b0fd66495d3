"""A compiled kernel (numba) of the batched route for machines of six legs without a
passive leg.

It does, pose by pose and in parallel, what :mod:`pkmkit.batch.rus_numpy` does with
NumPy stacks: the inverse kinematics (6.29)–(6.37), the rows of A (6.6), b_i1 and b_i2
(6.11), the checks of :mod:`pkmkit.numerics.linalg` (transmission of B, Frobenius condition of
the dimensionless A), K = Aᵀ diag(1/c) A and C = A⁻¹ diag(c) A⁻ᵀ (6.22)–(6.23), with A
inverted by LU with partial pivoting (:mod:`pkmkit.batch.compiled`). It is the one deliberate second copy of those
formulas; the tests hold it to the NumPy route and to the single-pose route to 1e-12.

numba is optional: without it :func:`kernel_applies` is False and the NumPy code runs.
"""

from __future__ import annotations

import math

import numpy as np

from ..design.rus import RusDesign
from ..errors import InvalidParameter
from ..statics.result import FREE_MOTION, NOT_FINITE, OK, SINGULAR, UNREACHABLE
from .compiled import inverse6, numba, rotation_rpy_into
from .compiled import numba_available as kernel_available
from .rus_legs import leg_arrays, leg_row
from .scaffold import kernel, mark_failed, run_in_threads

__all__ = ["kernel_applies", "kernel_available", "kernel_evaluate"]


def kernel_applies(design: RusDesign) -> bool:
    """True when numba is installed and ``design`` has six legs and no passive leg."""
    return kernel_available() and design.n_legs == 6 and design.passive_leg is None


def _poses(
    lo,
    hi,
    tasks,
    geometry,
    link,
    radius,
    limit,
    K,
    C,
    status,
    condition,
    condition_B,
):  # pragma: no cover - compiled by numba
    n = geometry[0].shape[0]
    # scratch space, once per chunk of poses
    R, A, LU, X = np.empty((3, 3)), np.empty((6, 6)), np.empty((6, 6)), np.empty((6, 6))
    WA, XW = np.empty((6, 6)), np.empty((6, 6))
    legs, piv = np.empty(6), np.empty(6, np.int64)
    for p in range(lo, hi):
        x, y, z = tasks[p, 0], tasks[p, 1], tasks[p, 2]
        rotation_rpy_into(R, tasks[p, 3], tasks[p, 4], tasks[p, 5])
        state, worst_B = OK, 0.0
        for k in range(6):
            if not math.isfinite(tasks[p, k]):
                state = UNREACHABLE
        for i in range(n if state == OK else 0):
            reached, transmission = leg_row(i, R, x, y, z, geometry, link, A, legs)
            if not reached:
                state = UNREACHABLE
                break
            worst_B = max(worst_B, transmission)
            if not transmission <= limit:
                state = SINGULAR
        status[p] = state
        condition_B[p] = worst_B
        if state == UNREACHABLE:
            condition[p], condition_B[p] = np.nan, np.nan
            mark_failed(status, K, C, p, UNREACHABLE, True)
            continue
        if state == SINGULAR:
            condition[p] = np.inf
            mark_failed(status, K, C, p, SINGULAR, True)
            continue
        if not inverse6(A, LU, piv, X):  # X = A⁻¹, by LU
            condition[p] = np.inf
            mark_failed(status, K, C, p, FREE_MOTION, True)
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
            mark_failed(status, K, C, p, FREE_MOTION, True)
            continue
        # K = Aᵀ diag(1/c) A and C = X diag(c) Xᵀ, from the weighted rows and columns.
        for i in range(6):
            weight = 1.0 / legs[i]
            for c in range(6):
                WA[i, c] = A[i, c] * weight
                XW[c, i] = X[c, i] * legs[i]
        finite = True
        for r in range(6):
            for c in range(r, 6):
                k_rc, c_rc = 0.0, 0.0
                for i in range(6):
                    k_rc += WA[i, r] * A[i, c]
                    c_rc += XW[r, i] * X[c, i]
                K[p, r, c] = k_rc
                K[p, c, r] = k_rc
                C[p, r, c] = c_rc
                C[p, c, r] = c_rc
                finite = finite and math.isfinite(k_rc) and math.isfinite(c_rc)
        if not finite:  # as the NumPy route marks it
            mark_failed(status, K, C, p, NOT_FINITE, True)


_poses_compiled = kernel(_poses, "six-leg R-U-S", 5.0)
"""The kernel: poses ``lo`` to ``hi`` - 1, compiled once (see
:mod:`pkmkit.batch.scaffold`), run on threads by ``run_in_threads``."""


def kernel_evaluate(
    design: RusDesign, tasks: np.ndarray, k_link: float | None, limit: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """K, C, status, condition of A and of B of a chunk of tasks (x y z roll pitch yaw).

    Raises:
        InvalidParameter: without numba, or for a design the kernel does not handle.
    """
    if numba is None:  # pragma: no cover
        raise InvalidParameter("engine", "kernel", "the compiled kernel needs numba")
    if not kernel_applies(design):
        raise InvalidParameter(
            "engine", "kernel", f"'{design.name}': the kernel handles six legs, no passive leg"
        )
    N = len(tasks)
    K, C = np.empty((N, 6, 6)), np.empty((N, 6, 6))
    status, condition, condition_B = np.zeros(N, np.int8), np.zeros(N), np.zeros(N)
    run_in_threads(
        _poses_compiled,
        N,
        np.array(tasks, dtype=float),
        leg_arrays(design),
        0.0 if k_link is None else 1.0 / k_link,
        float(design.platform_radius),
        float(limit),
        K,
        C,
        status,
        condition,
        condition_B,
    )
    return K, C, status, condition, condition_B


kernel_evaluate.checks_itself = True
"""It marks non-finite task rows and results itself (see iter_batches)."""
