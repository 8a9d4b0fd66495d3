"""What every compiled kernel shares: one way to compile it and to spread its poses over
threads, one set of numba flags, the Newton limits, the step of the second-order first
Newton step, and how a failed pose is marked.

A kernel is a function ``poses(lo, hi, *arrays)`` that computes the poses ``lo`` to
``hi`` - 1 in series. It is compiled once per kind of kernel (the structure of legs
comes in as arrays), without numba's ``parallel``, and releases the GIL, so that
:func:`run_in_threads` runs chunks of poses on Python threads. A ``prange`` over the
whole body made numba compile it twice and took it three times as long (58 s against
16 s for the passive-leg kernel on this 2-core machine).

The status codes are those of :mod:`pkmkit.statics.result` (OK, UNREACHABLE, SINGULAR,
NOT_FINITE, OUT_OF_RANGE, FREE_MOTION): numba reads module globals as compile-time
constants, so the kernels use the names, not the numbers.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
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
    "announce_compile",
    "kernel",
    "mark_failed",
    "run_in_threads",
]

KERNEL_FLAGS: dict[str, Any] = {
    "nogil": True,
    "cache": True,
    "error_model": "numpy",
    "fastmath": False,
}
"""numba's flags for every kernel: the GIL released (threads run chunks of poses side by
side), compiled code cached on disk, NumPy's error model (a division by zero gives inf
or nan, which the kernels test, rather than a Python exception), and no fast-math rewrite, not even fused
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

THREADED_BATCH = 256
"""Poses below which a kernel runs on the calling thread alone."""

_POOL: list[ThreadPoolExecutor] = []
os.register_at_fork(after_in_child=_POOL.clear)  # a forked child has none of its threads


def kernel(function: Callable[..., Any], what: str, seconds: float):
    """``function(lo, hi, *arrays)`` compiled by numba with :data:`KERNEL_FLAGS` on
    first use (plain Python without numba); ``what`` names it and ``seconds`` is its
    cold compile's length (measured on a 2-core x86_64 machine by
    ``scripts/first_calls.py``), for :func:`announce_compile`."""
    if numba is None:  # pragma: no cover
        return function
    compiled = numba.njit(**KERNEL_FLAGS)(function)
    compiled.pkmkit_what, compiled.pkmkit_seconds = what, seconds
    return compiled


def announce_compile(compiled: Any) -> None:
    """Where ``compiled`` has neither a compiled version in this process nor one in
    numba's on-disk cache, say so in one line on stderr (to a terminal only: a user
    waits; a pipe or a test reads its output whole)."""
    if not sys.stderr.isatty() or getattr(compiled, "signatures", [None]):
        return
    try:
        cached = Path(compiled._cache._cache_file._index_path).exists()
    except (AttributeError, OSError):  # numba's cache layout is its own
        return
    if not cached:
        print(
            f"pkmkit: compiling the {compiled.pkmkit_what} kernel, once (numba caches it "
            f"on disk): about {compiled.pkmkit_seconds:.0f} s",
            file=sys.stderr,
            flush=True,
        )


def run_in_threads(poses: Callable[..., Any], N: int, *arrays: Any) -> None:
    """Run the kernel ``poses(lo, hi, *arrays)`` over the poses 0 to N - 1: in chunks
    (8 per thread, for load balance) on numba's number of threads
    (``NUMBA_NUM_THREADS``), or on this thread for fewer than :data:`THREADED_BATCH`
    poses. A chunk's error is raised here."""
    announce_compile(poses)
    threads = numba.get_num_threads() if numba is not None else 1
    if threads == 1 or N < THREADED_BATCH:
        poses(0, N, *arrays)
        return
    if not _POOL or _POOL[0]._max_workers != threads:
        _POOL[:] = [ThreadPoolExecutor(threads, thread_name_prefix="pkmkit-kernel")]
    chunks = min(N, 8 * threads)
    bounds = [(c * N // chunks, (c + 1) * N // chunks) for c in range(chunks)]
    futures = [_POOL[0].submit(poses, lo, hi, *arrays) for lo, hi in bounds]
    for future in futures:
        future.result()


@inlined
def mark_failed(status, K, C, p, code, with_K):  # pragma: no cover - compiled by numba
    """Pose ``p`` failed with status ``code``: its K (if ``with_K``) and C are NaN."""
    status[p] = code
    if with_K:
        K[p, :, :] = np.nan
    C[p, :, :] = np.nan
