"""The loop that every batched route shares: task rows in chunks through one evaluator,
non-finite rows and results masked, one :class:`~pkmkit.statics.result.BatchResult` per
chunk.

An *evaluator* maps ``(design, tasks, k_link, limit)`` to ``K`` (or None), ``C``, the
status, the condition of A and that of B for a chunk of task rows. One whose attribute
``checks_itself`` is true marks bad rows and results itself (the compiled kernels); one
whose attribute ``writes_into`` is true also takes ``out=`` (the five arrays, to be
filled), so that a stream whose consumer is done with each chunk before the next
(``reuse``) writes every chunk into the same memory: fresh pages cost more than the
chain kernel's arithmetic.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any, Literal

import numpy as np

from ..core.progress import progress
from ..errors import InvalidParameter, SingularConfiguration, UnreachablePose
from ..statics.result import NOT_FINITE, OK, UNREACHABLE, BatchResult, refusal_status

__all__ = [
    "ENGINES",
    "SMALL_BATCH",
    "Engine",
    "Evaluator",
    "empty_result",
    "pose_by_pose",
    "run_chunks",
]

Engine = Literal["auto", "numpy", "kernel"]
"""How a batched route computes: its compiled kernel, its NumPy stacks, or the first
that applies (``"auto"``)."""

ENGINES: tuple[Engine, ...] = ("auto", "numpy", "kernel")

SMALL_BATCH = 10_000
"""Below this many poses, ``engine="auto"`` takes the NumPy route: small work (a table, a
few poses, a small map, a study's workspace grid) never waits for a compile. The rule
depends on the number of poses alone, so that the same work gives the same numbers in
every process (a study's workers and its serial run); the two routes agree to 1e-12."""

Evaluator = Callable[[Any, np.ndarray, "float | None", float], tuple]
"""``(design, tasks, k_link, limit) -> (K | None, C, status, condition, cond_B)``."""

NUMPY_CHUNK = 16384
"""Poses per chunk on the NumPy routes, whose temporaries grow with the chunk."""


def run_chunks(
    design: Any,
    tasks: np.ndarray,
    evaluate: Evaluator,
    compiled: bool,
    k_link: float | None,
    limit: float,
    chunk_size: int | None = None,
    show_progress: bool = False,
    reuse: bool = False,
) -> Iterator[BatchResult]:
    """Evaluate ``tasks`` (N, dof) chunk by chunk, yielding one BatchResult per chunk.

    Args:
        design: The design that ``evaluate`` takes.
        tasks: Task-coordinate rows (SI), already checked for shape.
        evaluate: The route's evaluator (module doc).
        compiled: True for a compiled kernel, whose memory is its results: the chunk
            then defaults to all rows.
        k_link: Lumped link stiffness, or None for rigid links.
        limit: Condition number above which a pose is singular.
        chunk_size: Poses per chunk (default: all for a kernel, else
            :data:`NUMPY_CHUNK`).
        show_progress: Show a progress bar on stderr.
        reuse: Write every chunk's arrays into the same memory, where the evaluator
            can (``writes_into``): a chunk's arrays are then overwritten by the next.

    Raises:
        InvalidParameter: for a chunk size that is not a positive whole number.
    """
    if chunk_size is None:
        chunk_size = max(len(tasks), 1) if compiled else NUMPY_CHUNK
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
        raise InvalidParameter("chunk_size", chunk_size, "must be a positive whole number")
    checks_itself = getattr(evaluate, "checks_itself", False)
    buffers: tuple[np.ndarray, ...] | None = None
    if reuse and checks_itself and getattr(evaluate, "writes_into", False):
        n = min(chunk_size, len(tasks))
        buffers = (np.empty((n, 6, 6)), np.empty((n, 6, 6)), np.empty(n, np.int8))
        buffers += (np.empty(n), np.empty(n))
    writer: Any = evaluate  # with buffers, one that takes out= (writes_into)
    for start in progress(
        range(0, len(tasks), chunk_size), f"{design.name} batches", show_progress
    ):
        chunk = tasks[start : start + chunk_size]
        if checks_itself:
            into = {} if buffers is None else {"out": tuple(a[: len(chunk)] for a in buffers)}
            K, C, status, condition, cond_B = writer(design, chunk, k_link, limit, **into)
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


def empty_result(design: Any, k_link: float | None) -> BatchResult:
    """The result of no poses (K is None where a constrained design has rigid links).

    Args:
        design: The design.
        k_link: Lumped link stiffness (N·m/rad), or None.
    """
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


def pose_by_pose(single: Callable[[Any, np.ndarray, float | None], Any]) -> Evaluator:
    """An evaluator that runs a single-pose route row after row: for the routes that
    have no stacked form (the MSA route, Pinocchio on chain designs). A row the route
    refuses gets the status of its error.

    Args:
        single: A single-pose route: ``(design, task, k_link) -> StiffnessResult``.
    """

    def evaluate(design: Any, tasks: np.ndarray, k_link: float | None, limit: float) -> tuple:
        N = len(tasks)
        K, C = np.full((N, 6, 6), np.nan), np.full((N, 6, 6), np.nan)
        status = np.zeros(N, np.int8)
        condition, cond_B = np.full(N, np.nan), np.full(N, np.nan)
        for row, task in enumerate(tasks):
            try:
                result = single(design, task, k_link)
            except (SingularConfiguration, UnreachablePose) as err:
                status[row] = refusal_status(err)
                if isinstance(err, SingularConfiguration):
                    condition[row] = err.condition_number
                continue
            if result.stiffness is not None:
                K[row] = result.stiffness
            C[row] = result.compliance
            condition[row] = result.condition_A
            cond_B[row] = result.condition_B
        rigid = design.constrained and k_link is None
        return (None if rigid else K), C, status, condition, cond_B

    return evaluate
