"""A compiled kernel (numba) of the batched route for machines of six legs without a
passive leg.

It does, pose by pose, what :mod:`pkmkit.batch.rus_numpy` does with NumPy stacks: the
inverse kinematics (6.29)–(6.37), the rows of A (6.6), b_i1 and b_i2 (6.11), the checks
of :mod:`pkmkit.numerics.linalg` (transmission of B, Frobenius condition of the
dimensionless A), K = Aᵀ diag(1/c) A and C = A⁻¹ diag(c) A⁻ᵀ (6.22)–(6.23). It runs in
SIMD lanes, blocks of poses at a time: the formulas of :mod:`pkmkit.batch.lane_rus`,
traced into the loops of :mod:`pkmkit.batch.lanes_generated`, with the rotations and the
tail (the pivoted inverse of the dimensionless A, C) that the chain kernel shares. It
is the one deliberate second copy of those formulas; the tests hold it to the NumPy
route and to the single-pose route to 1e-12.

numba is optional: without it :func:`kernel_applies` is False and the NumPy code runs.
"""

from __future__ import annotations

import numpy as np

from ..design.rus import RusDesign
from ..errors import InvalidParameter
from .closed_lanes import LANES, fill_block, write_block
from .compiled import numba
from .compiled import numba_available as kernel_available
from .lane_rus import LEG_PAR, LEG_RES
from .lane_tail import OUT, POSE_ROWS, WORK
from .lanes_generated import (
    rus_leg_lanes,
    rus_tail_legs_lanes,
    tail_inverse_lanes,
    tail_results_lanes,
)
from .rus_legs import leg_arrays
from .scaffold import kernel, run_in_threads

__all__ = ["kernel_applies", "kernel_available", "kernel_evaluate"]


def kernel_applies(design: RusDesign) -> bool:
    """True when numba is installed and ``design`` has six legs and no passive leg."""
    return kernel_available() and design.n_legs == 6 and design.passive_leg is None


def _poses(lo, hi, tasks, pars, cfg, K, C, status, condition, cond_B):  # pragma: no cover
    """Poses ``lo`` to ``hi`` - 1, block by block in lanes (module docstring); K and C
    flat (36 numbers a pose)."""
    Rt, poses = np.empty((3, 3)), np.empty(POSE_ROWS * LANES)
    res, out = np.empty(pars.shape[0] * LEG_RES * LANES), np.empty(OUT * LANES)
    work = np.empty(WORK * LANES)
    for start in range(lo, hi, LANES):
        n = min(LANES, hi - start)
        fill_block(tasks, start, n, Rt, 1.0, poses)
        for leg in range(pars.shape[0]):
            rus_leg_lanes(pars[leg], poses, res, n, leg * LEG_RES * LANES)
        rus_tail_legs_lanes(res, poses, cfg, out, work, n)
        tail_inverse_lanes(work, n)
        tail_results_lanes(out, work, cfg, n)
        write_block(out, start, n, status, condition, cond_B, K, C)


_poses_compiled = kernel(_poses, "six-leg R-U-S", 13.0)
"""The kernel: poses ``lo`` to ``hi`` - 1, compiled once (see
:mod:`pkmkit.batch.scaffold`), run on threads by ``run_in_threads``."""


def _legs(design: RusDesign, k_link: float | None) -> np.ndarray:
    """Each leg's :data:`~pkmkit.batch.lane_rus.LEG_PAR` parameters."""
    base, local, swing, axes, l1, l2, branch, c_act = leg_arrays(design)
    pars = np.zeros((design.n_legs, LEG_PAR))
    pars[:, 0:3], pars[:, 3:6], pars[:, 6:8], pars[:, 8:11] = base, local, swing[:, :2], axes
    pars[:, 11], pars[:, 12], pars[:, 13], pars[:, 14] = l1, l2, branch, c_act
    pars[:, 15] = 0.0 if k_link is None else 1.0 / k_link
    return pars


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
    cfg = np.array([1.0 / float(design.platform_radius), float(limit)])
    run_in_threads(
        _poses_compiled,
        N,
        np.ascontiguousarray(tasks, dtype=float),
        _legs(design, k_link),
        cfg,
        K.reshape(-1),
        C.reshape(-1),
        status,
        condition,
        condition_B,
    )
    return K, C, status, condition, condition_B


kernel_evaluate.checks_itself = True
"""It marks non-finite task rows and results itself (see iter_batches)."""
