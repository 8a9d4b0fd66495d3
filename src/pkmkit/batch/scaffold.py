"""What every compiled kernel shares: one way to compile it, one set of numba flags, the
Newton limits, the step of the second-order first Newton step, and how a failed pose is
marked.

The status codes are those of :mod:`pkmkit.statics.result` (OK, UNREACHABLE, SINGULAR,
NOT_FINITE): numba reads module globals as compile-time constants, so the kernels use
the names, not the numbers.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any

import numpy as np

from ..kinematics.constraining import NEWTON_ITERATIONS, NEWTON_TOLERANCE
from .compiled import inlined, numba

__all__ = [
    "CLOSURE_EXACT",
    "CURVATURE_STEP",
    "KERNEL_FLAGS",
    "NEWTON_ITERATIONS",
    "NEWTON_TOLERANCE",
    "SMALL_BATCH",
    "compile_kernel",
    "mark_failed",
    "thread_chunks",
]

KERNEL_FLAGS: dict[str, Any] = {
    "parallel": True,
    "cache": True,
    "error_model": "numpy",
    "fastmath": False,
}
"""numba's flags for every kernel: poses in parallel (``prange``), compiled code cached
on disk, NumPy's error model (a division by zero gives inf or nan, which the kernels
test, rather than a Python exception), and no fast-math rewrite, not even fused
multiply-adds: a kernel then rounds as the NumPy route does, so that a pose on the edge
of the workspace (a discriminant of exactly 0) is refused alike by both."""

CLOSURE_EXACT = 1e-14
"""Residual (m and rad) below which a leg's Newton stops early: closed to rounding."""

CURVATURE_STEP = 1e-3
"""Joint step (rad or m) of the central differences that give the second derivatives of
the first Newton step at q = 0: truncation O(step²) ≈ 1e-6 and rounding ≈ ε/step² ≈
1e-10 of the second-order term, which only shift the first Newton iterate; Newton then
removes them."""

from .chunks import SMALL_BATCH  # noqa: E402  (where the rule lives, numba-free)

_KERNELS: dict[Hashable, Callable[..., Any]] = {}


def compile_kernel(key: Hashable, build: Callable[[], Callable[..., Any]]) -> Callable[..., Any]:
    """The kernel ``build()`` compiled with :data:`KERNEL_FLAGS`, once per ``key`` per
    process (numba's own cache then keeps it on disk across processes).

    Args:
        key: What identifies the kernel: its name, and for a kernel built per structure
            the structure's constants.
        build: Returns the Python function to compile.
    """
    kernel = _KERNELS.get(key)
    if kernel is None:
        kernel = _KERNELS.setdefault(key, numba.njit(**KERNEL_FLAGS)(build()))
    return kernel


def thread_chunks(poses: int) -> int:
    """Chunks of poses a kernel's ``prange`` spreads over the threads: 64 per thread (for
    load balance), at most one per pose."""
    return min(poses, 64 * numba.get_num_threads())


@inlined
def mark_failed(status, K, C, p, code, with_K):  # pragma: no cover - compiled by numba
    """Pose ``p`` failed with status ``code``: its K (if ``with_K``) and C are NaN."""
    status[p] = code
    if with_K:
        K[p, :, :] = np.nan
    C[p, :, :] = np.nan
