"""The closed-form legs of :mod:`pkmkit.batch.closed_legs` over a block of poses, one
leg at a time, the poses in lanes.

Poses come as a structure of arrays (rotations by rows as nine rows of one flat array,
positions as three more) and so do the results, in one flat array with rows at constant
offsets, so that each lane reads and writes contiguous numbers and no store can fall on
another lane's load. The loop over lanes holds no branch on the pose (the kind of leg is
the same in every lane); a crank's angle, which needs atan2 and acos, comes from a
scalar loop before it.

Whether LLVM turns the loop into SIMD instructions depends on how the small vector
helpers are compiled. Inlined by numba into the loop (``inline="always"``), they are
vectorised (AVX2: 1.8e6 Stewart poses/s on two threads against 0.9e6), but numba then
takes about 120 s to compile the chain kernel; compiled once each and inlined by LLVM,
the kernel compiles in about 20 s and the loop stays scalar. The package takes the
second: a first run should not wait two minutes.
"""

from __future__ import annotations

from ..statics.result import OK
from .closed_legs import closed_leg, crank_angle, moving_work
from .compiled import inlined
from .leg_classes import DIR, LEG_CRANK, ORG

__all__ = ["LANES", "closed_block"]

LANES = 16
"""Poses per block: a multiple of the widest SIMD register (8 doubles)."""


@inlined
def _pose(poses, lane):  # pragma: no cover - compiled by numba
    R = (
        poses[0 * LANES + lane],
        poses[1 * LANES + lane],
        poses[2 * LANES + lane],
        poses[3 * LANES + lane],
        poses[4 * LANES + lane],
        poses[5 * LANES + lane],
        poses[6 * LANES + lane],
        poses[7 * LANES + lane],
        poses[8 * LANES + lane],
    )
    return R, (poses[9 * LANES + lane], poses[10 * LANES + lane], poses[11 * LANES + lane])


@inlined
def closed_block(kind, par, c_line, moving, n_moving, poses, n, res):  # pragma: no cover
    """One leg over the first ``n`` poses of a block (``poses``, 13 rows of LANES
    numbers, flat: rotations by rows, positions, the length scale): ``res`` (16 rows of
    LANES, flat; one array with rows at constant offsets, so that LLVM sees that no
    store falls on a load of another lane) receives the status, the closing and
    transmission conditions, the compliance along the line and the free wrench [m; f]
    (rows 0 to 9), and scratch (10 to 15), pose by pose in columns."""
    if kind == LEG_CRANK:  # its angle by atan2 and acos: a scalar loop of its own
        for lane in range(n):
            R, p = _pose(poses, lane)
            code, q, cq, sq = crank_angle(par, R, p)
            res[0 * LANES + lane], res[13 * LANES + lane] = code, q
            res[14 * LANES + lane], res[15 * LANES + lane] = cq, sq
    for lane in range(n):  # no branch on the pose
        R, p = _pose(poses, lane)
        crank = (OK, 0.0, 1.0, 0.0)  # the rows below hold a crank's angle only
        if kind == LEG_CRANK:
            crank = (
                int(res[0 * LANES + lane]),
                res[13 * LANES + lane],
                res[14 * LANES + lane],
                res[15 * LANES + lane],
            )
        code, value, value_B, m, u, pS, q, cq, sq = closed_leg(
            kind, par, R, p, poses[12 * LANES + lane], crank
        )
        res[0 * LANES + lane], res[1 * LANES + lane] = code, value
        res[2 * LANES + lane], res[3 * LANES + lane] = value_B, c_line
        res[4 * LANES + lane], res[5 * LANES + lane], res[6 * LANES + lane] = m
        res[7 * LANES + lane], res[8 * LANES + lane], res[9 * LANES + lane] = u
        res[10 * LANES + lane], res[11 * LANES + lane], res[12 * LANES + lane] = pS
        res[13 * LANES + lane], res[14 * LANES + lane], res[15 * LANES + lane] = q, cq, sq
    d = (par[DIR], par[DIR + 1], par[DIR + 2])
    o = (par[ORG], par[ORG + 1], par[ORG + 2])
    for s in range(n_moving):  # springs on a carriage or crank: lanes innermost
        c = moving[s, 8]
        for lane in range(n):
            u = (res[7 * LANES + lane], res[8 * LANES + lane], res[9 * LANES + lane])
            pS = (res[10 * LANES + lane], res[11 * LANES + lane], res[12 * LANES + lane])
            work = moving_work(
                kind,
                moving[s],
                u,
                pS,
                d,
                o,
                res[13 * LANES + lane],
                res[14 * LANES + lane],
                res[15 * LANES + lane],
            )
            res[3 * LANES + lane] += c * work * work
