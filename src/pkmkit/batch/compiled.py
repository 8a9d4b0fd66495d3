"""Small dense linear algebra for the compiled kernels (numba): LU with partial pivoting
of a 6×6 matrix, a solve, and the inverse with its Frobenius condition number.

Each function is compiled lazily on its first call from a kernel (``cache=True``, NumPy's
error model: a division by zero gives inf or nan, which the callers test, rather than a
Python exception). Without numba they stay plain Python functions, and
:func:`numba_available` is False so that no kernel is chosen.
"""

from __future__ import annotations

import math

import numpy as np

try:
    import numba
except ImportError:  # pragma: no cover - exercised only without numba
    numba = None

__all__ = [
    "frobenius_inverse6",
    "inverse6",
    "inverse_n",
    "jit",
    "lu_factor6",
    "lu_factor_n",
    "lu_solve6",
    "lu_solve_n",
    "numba",
    "numba_available",
    "select",
]


def numba_available() -> bool:
    """True when numba is installed."""
    return numba is not None


def jit(function):
    """``function`` compiled by numba on first use (plain Python without numba)."""
    if numba is None:  # pragma: no cover
        return function
    return numba.njit(cache=True, error_model="numpy")(function)


def _select_python(flag, a, b):
    return a if flag else b


if numba is None:  # pragma: no cover
    select = _select_python
else:
    from numba.extending import intrinsic

    @intrinsic
    def _select(typingctx, flag, a, b):  # pragma: no cover - compiled by numba
        def codegen(context, builder, signature, args):
            return builder.select(args[0], args[1], args[2])

        return numba.types.float64(
            numba.types.boolean, numba.types.float64, numba.types.float64
        ), codegen

    select = _select
    """a if ``flag`` else b, for floats, as one LLVM ``select``: no branch, so that a
    loop of them stays one basic block (numba compiles ``a if flag else b`` as a
    branch, and takes far longer over thousands of them) and is vectorised."""


def inlined(function):
    """As :func:`jit`, and inlined into the kernels that call it: for small functions
    called per leg and per pose, whose call overhead (and reference counting of their
    array arguments) would cost more than their arithmetic."""
    if numba is None:  # pragma: no cover
        return function
    return numba.njit(cache=True, error_model="numpy", inline="always")(function)


@inlined
def lu_factor6(A, piv):  # pragma: no cover - compiled by numba
    """LU with partial pivoting of a 6×6 A in place (row order in ``piv``); False if A
    is singular."""
    for k in range(6):
        piv[k] = k
    for k in range(6):
        pivot, best = k, abs(A[k, k])
        for r in range(k + 1, 6):
            if abs(A[r, k]) > best:
                pivot, best = r, abs(A[r, k])
        if best == 0.0:
            return False
        if pivot != k:
            for c in range(6):
                A[k, c], A[pivot, c] = A[pivot, c], A[k, c]
            piv[k], piv[pivot] = piv[pivot], piv[k]
        inverse = 1.0 / A[k, k]
        for r in range(k + 1, 6):
            factor = A[r, k] * inverse
            A[r, k] = factor
            for c in range(k + 1, 6):
                A[r, c] -= factor * A[k, c]
    return True


@inlined
def lu_solve6(A, piv, b, x):  # pragma: no cover - compiled by numba
    """x with (the factored 6×6) A x = b."""
    for r in range(6):
        value = b[piv[r]]
        for c in range(r):
            value -= A[r, c] * x[c]
        x[r] = value
    for r in range(5, -1, -1):
        value = x[r]
        for c in range(r + 1, 6):
            value -= A[r, c] * x[c]
        x[r] = value / A[r, r]


@jit
def inverse6(M, A, piv, out):  # pragma: no cover - compiled by numba
    """out = M⁻¹ of a 6×6 M, False if M is singular: M factored as P M = L U in A (M is
    kept), then L U X = P solved for all six columns at once, row by row."""
    for r in range(6):
        for c in range(6):
            A[r, c] = M[r, c]
    if not lu_factor6(A, piv):
        return False
    for r in range(6):  # L Y = P
        for c in range(6):
            out[r, c] = 1.0 if piv[r] == c else 0.0
        for k in range(r):
            factor = A[r, k]
            for c in range(6):
                out[r, c] -= factor * out[k, c]
    for r in range(5, -1, -1):  # U X = Y
        for k in range(r + 1, 6):
            factor = A[r, k]
            for c in range(6):
                out[r, c] -= factor * out[k, c]
        inverse = 1.0 / A[r, r]
        for c in range(6):
            out[r, c] *= inverse
    return True


@jit
def frobenius_inverse6(M, A, piv, out):  # pragma: no cover - compiled by numba
    """‖M‖_F ‖M⁻¹‖_F of a 6×6 M (inf if singular), M⁻¹ left in ``out`` (A is scratch)."""
    if not inverse6(M, A, piv, out):
        return np.inf
    a, b = 0.0, 0.0
    for r in range(6):
        for c in range(6):
            a += M[r, c] * M[r, c]
            b += out[r, c] * out[r, c]
    value = math.sqrt(a * b)
    return value if value == value else np.inf


@inlined
def lu_factor_n(A, n, piv):  # pragma: no cover - compiled by numba
    """LU with partial pivoting of A[:n, :n] in place (row order in ``piv``); False if
    it is singular."""
    for r in range(n):
        piv[r] = r
    for k in range(n):
        pivot, best = k, abs(A[k, k])
        for r in range(k + 1, n):
            if abs(A[r, k]) > best:
                pivot, best = r, abs(A[r, k])
        if best == 0.0:
            return False
        if pivot != k:
            for c in range(n):
                A[k, c], A[pivot, c] = A[pivot, c], A[k, c]
            piv[k], piv[pivot] = piv[pivot], piv[k]
        inverse = 1.0 / A[k, k]
        for r in range(k + 1, n):
            factor = A[r, k] * inverse
            A[r, k] = factor
            for c in range(k + 1, n):
                A[r, c] -= factor * A[k, c]
    return True


@inlined
def lu_solve_n(A, n, piv, b, x):  # pragma: no cover - compiled by numba
    """x[:n] with (the n×n factored by :func:`lu_factor_n`) A x = b."""
    for r in range(n):
        value = b[piv[r]]
        for c in range(r):
            value -= A[r, c] * x[c]
        x[r] = value
    for r in range(n - 1, -1, -1):
        value = x[r]
        for c in range(r + 1, n):
            value -= A[r, c] * x[c]
        x[r] = value / A[r, r]


@inlined
def inverse_n(M, n, A, piv, out):  # pragma: no cover - compiled by numba
    """out[:n, :n] = M[:n, :n]⁻¹ by LU with partial pivoting, False if singular (M is
    kept; A and piv are scratch space of at least n)."""
    for r in range(n):
        for c in range(n):
            A[r, c] = M[r, c]
    if not lu_factor_n(A, n, piv):
        return False
    for r in range(n):
        for c in range(n):
            out[r, c] = 1.0 if piv[r] == c else 0.0
        for k in range(r):
            for c in range(n):
                out[r, c] -= A[r, k] * out[k, c]
    for r in range(n - 1, -1, -1):
        for k in range(r + 1, n):
            for c in range(n):
                out[r, c] -= A[r, k] * out[k, c]
        inverse = 1.0 / A[r, r]
        for c in range(n):
            out[r, c] *= inverse
    return True


@inlined
def rotation_rpy_into(R, roll, pitch, yaw):  # pragma: no cover - compiled by numba
    """R = Rz(yaw) Ry(pitch) Rx(roll), as :func:`pkmkit.spatial.pose.rotation_rpy`, in place."""
    cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    R[0, 0], R[0, 1], R[0, 2] = cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr
    R[1, 0], R[1, 1], R[1, 2] = sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr
    R[2, 0], R[2, 1], R[2, 2] = -sp, cp * sr, cp * cr
