"""Extreme eigenvalues of the symmetric 3×3 diagonal blocks of stacks of 6×6 matrices,
compiled (numba) where it is installed: the blocks of compliance matrices that the
stiffness indices (:mod:`pkmkit.analysis.indices`) read, for the 10⁶ poses of a map.

Cyclic Jacobi rotations, which keep a high relative accuracy also for the tiny
eigenvalues of nearly held directions (a closed form by the characteristic polynomial
loses them to cancellation). Without numba, LAPACK (``numpy.linalg.eigvalsh``).
"""

from __future__ import annotations

import numpy as np

__all__ = ["block_eigenvalue_extremes"]


def _rotate(app, aqq, apq):  # pragma: no cover - compiled by numba
    """The Jacobi rotation that zeroes apq of the pair (p, q): t = tan θ, cos θ, sin θ."""
    if apq == 0.0:
        return 0.0, 1.0, 0.0
    tau = (aqq - app) / (2.0 * apq)
    t = (1.0 if tau >= 0.0 else -1.0) / (abs(tau) + np.sqrt(1.0 + tau * tau))
    c = 1.0 / np.sqrt(1.0 + t * t)
    return t, c, t * c


def _sweep(a00, a01, a02, a11, a12, a22):  # pragma: no cover - compiled by numba
    """One cyclic sweep of Jacobi rotations, pairs (0, 1), (0, 2), (1, 2)."""
    t, c, s = _rotate_compiled(a00, a11, a01)
    a00, a11, a01 = a00 - t * a01, a11 + t * a01, 0.0
    a02, a12 = c * a02 - s * a12, s * a02 + c * a12
    t, c, s = _rotate_compiled(a00, a22, a02)
    a00, a22, a02 = a00 - t * a02, a22 + t * a02, 0.0
    a01, a12 = c * a01 - s * a12, s * a01 + c * a12
    t, c, s = _rotate_compiled(a11, a22, a12)
    a11, a22, a12 = a11 - t * a12, a22 + t * a12, 0.0
    a01, a02 = c * a01 - s * a02, s * a01 + c * a02
    return a00, a01, a02, a11, a12, a22


def _converged(a00, a01, a02, a11, a12, a22):  # pragma: no cover - compiled by numba
    off = abs(a01) + abs(a02) + abs(a12)
    return off == 0.0 or off <= 1e-18 * (abs(a00) + abs(a11) + abs(a22))


def _ends(a, b, c):  # pragma: no cover - compiled by numba
    return min(a, min(b, c)), max(a, max(b, c))


def _extremes(M, out):  # pragma: no cover - compiled by numba
    """out[p, b] = (smallest, largest) eigenvalue of the symmetric part of the diagonal
    block b of M[p] (6×6): rows and columns 0–2, then 3–5. The two blocks are rotated in
    the same loop, so that their chains of divisions and square roots overlap."""
    for p in _prange(M.shape[0]):
        a00, a11, a22 = M[p, 0, 0], M[p, 1, 1], M[p, 2, 2]
        a01 = 0.5 * (M[p, 0, 1] + M[p, 1, 0])
        a02 = 0.5 * (M[p, 0, 2] + M[p, 2, 0])
        a12 = 0.5 * (M[p, 1, 2] + M[p, 2, 1])
        b00, b11, b22 = M[p, 3, 3], M[p, 4, 4], M[p, 5, 5]
        b01 = 0.5 * (M[p, 3, 4] + M[p, 4, 3])
        b02 = 0.5 * (M[p, 3, 5] + M[p, 5, 3])
        b12 = 0.5 * (M[p, 4, 5] + M[p, 5, 4])
        # 0·x is 0 for finite x and NaN otherwise
        good_a = 0.0 * (a00 + a11 + a22) + 0.0 * (a01 + a02 + a12) == 0.0
        good_b = 0.0 * (b00 + b11 + b22) + 0.0 * (b01 + b02 + b12) == 0.0
        done_a = not good_a or _converged_compiled(a00, a01, a02, a11, a12, a22)
        done_b = not good_b or _converged_compiled(b00, b01, b02, b11, b12, b22)
        for _ in range(30):
            if done_a and done_b:
                break
            if not done_a:
                a00, a01, a02, a11, a12, a22 = _sweep_compiled(a00, a01, a02, a11, a12, a22)
                done_a = _converged_compiled(a00, a01, a02, a11, a12, a22)
            if not done_b:
                b00, b01, b02, b11, b12, b22 = _sweep_compiled(b00, b01, b02, b11, b12, b22)
                done_b = _converged_compiled(b00, b01, b02, b11, b12, b22)
        if good_a:
            out[p, 0, 0], out[p, 0, 1] = _ends_compiled(a00, a11, a22)
        else:
            out[p, 0, 0] = out[p, 0, 1] = np.nan
        if good_b:
            out[p, 1, 0], out[p, 1, 1] = _ends_compiled(b00, b11, b22)
        else:
            out[p, 1, 0] = out[p, 1, 1] = np.nan


try:
    import numba as _numba
except ImportError:  # pragma: no cover - numba is a dependency
    _numba = None
if _numba is not None:
    _prange = _numba.prange
    _inline = _numba.njit(cache=True, error_model="numpy", inline="always")
    _rotate_compiled, _sweep_compiled = _inline(_rotate), _inline(_sweep)
    _converged_compiled, _ends_compiled = _inline(_converged), _inline(_ends)
    _extremes_compiled = _numba.njit(parallel=True, cache=True, error_model="numpy")(_extremes)
else:  # pragma: no cover
    _extremes_compiled = None


def _lapack(blocks: np.ndarray) -> np.ndarray:  # pragma: no cover - without numba
    good = np.all(np.isfinite(blocks), axis=(-2, -1))
    values = np.linalg.eigvalsh(np.where(good[..., None, None], blocks, 0.0))
    values[~good] = np.nan
    return values


def block_eigenvalue_extremes(matrices: np.ndarray) -> np.ndarray:
    """The smallest and largest eigenvalue of both 3×3 diagonal blocks of each symmetric
    6×6 matrix of a stack (..., 6, 6), in one pass: (..., 2, 2), the block of rows 0–2
    first (in the book's order, the rotational one), each ascending; NaN where a block
    is not finite."""
    M = np.asarray(matrices, dtype=float)
    flat = M if M.ndim == 3 else M.reshape(-1, 6, 6)
    if _extremes_compiled is None:  # pragma: no cover
        values = np.stack([_lapack(flat[:, :3, :3]), _lapack(flat[:, 3:, 3:])], axis=1)
        out = values[..., [0, 2]]
    else:
        out = np.empty((len(flat), 2, 2))
        _extremes_compiled(flat, out)
    return out.reshape(*M.shape[:-2], 2, 2)
