"""The closed-form legs of :mod:`pkmkit.batch.closed_legs` and the kernel's tail
(:mod:`pkmkit.batch.lane_tail`) over a block of poses, in lanes: the dispatch to the
generated loops of :mod:`pkmkit.batch.lanes_generated`, and the results of a block
written back pose by pose.

Poses come as a structure of arrays (rotations by rows as nine rows of one flat array,
positions as three more, then the length scale) and so do the results, in flat arrays
with rows at constant offsets, so that each lane reads and writes contiguous numbers
and no store can fall on another lane's load. The loops hold no call and no branch on
the pose; LLVM compiles them to SIMD instructions (AVX2 on the machines measured). A
crank's angle, which needs atan2 and acos, comes from a scalar loop before its leg's.
"""

from __future__ import annotations

import numpy as np

from .compiled import inlined, rotation_rpy_into
from .lane_pose import LARGE_ANGLE
from .lane_source import LANES
from .lane_tail import OUT, POSE_ROWS, RES, WORK
from .lanes_generated import (
    crank_angle_lanes,
    crank_lanes,
    crank_moving_lanes,
    pose_lanes,
    slide_lanes,
    slide_moving_lanes,
    strut_lanes,
    strut_moving_lanes,
    tail_inverse_lanes,
    tail_legs_lanes,
    tail_results_lanes,
)
from .leg_classes import LEG_CRANK, LEG_SLIDE, LEG_STRUT
from .scaffold import kernel

__all__ = ["LANES", "RES", "closed_block", "fill_block", "lanes_kernel", "write_block"]


@inlined
def fill_block(tasks, p, n, Rt, scale, poses):  # pragma: no cover - compiled by numba
    """The block of poses p to p + n - 1 as :func:`closed_block` takes it
    (:data:`~pkmkit.batch.lane_tail.POSE_ROWS`): the task rows copied in, then their
    rotations in lanes (:mod:`pkmkit.batch.lane_pose`), and again by libm for a row
    with an angle above :data:`~pkmkit.batch.lane_pose.LARGE_ANGLE`."""
    for k in range(n):
        for i in range(3):
            poses[(9 + i) * LANES + k] = tasks[p + k, i]
            poses[(14 + i) * LANES + k] = tasks[p + k, 3 + i]
        poses[12 * LANES + k] = scale
    pose_lanes(poses, n)
    for k in range(n):
        large = False
        for i in range(3):
            large = large or abs(tasks[p + k, 3 + i]) >= LARGE_ANGLE
        if large and poses[13 * LANES + k] > 0.5:
            rotation_rpy_into(Rt, tasks[p + k, 3], tasks[p + k, 4], tasks[p + k, 5])
            for i in range(3):
                for j in range(3):
                    poses[(3 * i + j) * LANES + k] = Rt[i, j]


@inlined
def closed_block(kind, par, line, moving, n_moving, poses, n, res, base):  # pragma: no cover
    """One closed-form leg over the first ``n`` poses of a block (``poses``): its
    :data:`RES` rows of results from ``res[base]`` (``line``: its link's constant
    compliance along the line, one number; ``moving``: its springs before the U or S,
    ``n_moving`` of them)."""
    if kind == LEG_STRUT:
        strut_lanes(par, line, poses, res, n, base)
    elif kind == LEG_SLIDE:
        slide_lanes(par, line, poses, res, n, base)
    elif kind == LEG_CRANK:
        crank_angle_lanes(par, poses, res, n, base)
        crank_lanes(par, line, poses, res, n, base)
    for s in range(n_moving):
        if kind == LEG_STRUT:
            strut_moving_lanes(moving[s], par, res, n, base)
        elif kind == LEG_SLIDE:
            slide_moving_lanes(moving[s], par, res, n, base)
        else:
            crank_moving_lanes(moving[s], par, res, n, base)


@inlined
def write_block(out, p, n, status, condition, cond_B, K, C):  # pragma: no cover
    """The tail's results (``out``, :data:`~pkmkit.batch.lane_tail.OUT` rows) to the
    poses p to p + n - 1 (K and C flat, 36 numbers a pose)."""
    for lane in range(n):
        status[p + lane] = int(out[lane])
        condition[p + lane] = out[LANES + lane]
        cond_B[p + lane] = out[2 * LANES + lane]
        k, at = 3, 36 * (p + lane)
        for r in range(6):
            for c in range(r, 6):
                K[at + 6 * r + c] = K[at + 6 * c + r] = out[k * LANES + lane]
                C[at + 6 * r + c] = C[at + 6 * c + r] = out[(21 + k) * LANES + lane]
                k += 1


def _lanes(lo, hi, tasks, kinds, pars, c_line, moving, n_moving, scale, cfg, K, C, status, condition, cond_B):  # fmt: skip  # pragma: no cover
    """The poses ``lo`` to ``hi`` - 1 of a machine of six closed-form legs, block by
    block, everything in lanes; K and C flat (36 numbers a pose)."""
    Rt, poses = np.empty((3, 3)), np.empty(POSE_ROWS * LANES)
    res, out = np.empty(kinds.shape[0] * RES * LANES), np.empty(OUT * LANES)
    work = np.empty(WORK * LANES)
    for start in range(lo, hi, LANES):
        n = min(LANES, hi - start)
        fill_block(tasks, start, n, Rt, scale, poses)
        for leg in range(kinds.shape[0]):
            base = leg * RES * LANES
            line = c_line[leg : leg + 1]
            closed_block(
                kinds[leg], pars[leg], line, moving[leg], n_moving[leg], poses, n, res, base
            )
        tail_legs_lanes(res, poses, cfg, out, work, n)
        tail_inverse_lanes(work, n)
        tail_results_lanes(out, work, cfg, n)
        write_block(out, start, n, status, condition, cond_B, K, C)


lanes_kernel = kernel(_lanes, "chain (closed-form legs)", 23.0)
"""The kernel of the chain designs whose six legs all have closed forms: poses ``lo``
to ``hi`` - 1, compiled once (:mod:`pkmkit.batch.scaffold`)."""
