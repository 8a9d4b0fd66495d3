"""The closed-form legs of :mod:`pkmkit.batch.closed_legs` over a block of poses, one
leg at a time, poses in SIMD lanes (numba; LLVM vectorises the loop over the block).

Poses come as a structure of arrays (rotations by rows as nine rows of one array,
positions as three more) and so do the results, in one array, so that each lane reads and writes
contiguous numbers. There is one function per kind of leg, each compiled with its kind
a constant, so that the loop over lanes holds no branch: a crank's angle needs atan2
and acos, which keep its loop scalar.
"""

from __future__ import annotations

from .closed_legs import closed_leg, moving_work
from .compiled import inlined
from .leg_classes import DIR, LEG_CRANK, LEG_SLIDE, LEG_STRUT, ORG

__all__ = ["LANES", "closed_block"]

LANES = 16
"""Poses per block: a multiple of the widest SIMD register (8 doubles)."""


@inlined
def _lanes(kind, par, c_line, moving, n_moving, poses, n, res):  # pragma: no cover
    for lane in range(n):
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
        p = (poses[9 * LANES + lane], poses[10 * LANES + lane], poses[11 * LANES + lane])
        code, value, value_B, energy, m, u, pS, q, cq, sq = closed_leg(
            kind, par, c_line, R, p, poses[12 * LANES + lane]
        )
        (
            res[0 * LANES + lane],
            res[1 * LANES + lane],
            res[2 * LANES + lane],
            res[3 * LANES + lane],
        ) = code, value, value_B, energy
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


@inlined
def closed_block(kind, par, c_line, moving, n_moving, poses, n, res):  # pragma: no cover
    """One leg over the first ``n`` poses of a block (``poses``, 13 rows of LANES
    numbers, flat: rotations by rows, positions, the length scale): ``res`` (16 rows of
    LANES, flat; one array with rows at constant offsets, so that LLVM sees that no
    store falls on a load of another lane) receives the status, the
    closing and transmission conditions, the compliance along the line and the free
    wrench [m; f] (rows 0 to 9), and scratch (10 to 15), pose by pose in columns."""
    if kind == LEG_STRUT:
        _lanes(LEG_STRUT, par, c_line, moving, n_moving, poses, n, res)
    elif kind == LEG_SLIDE:
        _lanes(LEG_SLIDE, par, c_line, moving, n_moving, poses, n, res)
    elif kind == LEG_CRANK:
        _lanes(LEG_CRANK, par, c_line, moving, n_moving, poses, n, res)
